// compensated_sum.hpp — TwoSum for the CPU references: the C++ twin of COMPENSATED_ADD in
// kernels/common/compensated.h, used by velocity_verlet_reference.hpp and through it by the DEM
// reference (libcompute/simulators/dem/dem_reference.cpp).
#pragma once

namespace viper::reference {

// (hi, lo) += d: y = d + lo, then TwoSum (Knuth, TAOCP vol. 2, 4.2.2, Theorem B; Møller 1965)
// of hi and y, so that hi + lo gains y exactly: s = fl(hi + y) and e = (hi − (s − b)) + (y − b)
// with b = s − hi give s + e = hi + y in round-to-nearest, for any magnitudes. Needs IEEE
// evaluation in Real (no -ffast-math, which folds e to 0). No products, so fma contraction
// cannot change it.
template <class Real>
constexpr void compensated_add(Real& hi, Real& lo, Real d) {
    const Real y = d + lo;
    const Real s = hi + y;
    const Real b = s - hi;
    lo = (hi - (s - b)) + (y - b);
    hi = s;
}

}  // namespace viper::reference

// velocity_verlet_reference.hpp — CPU reference of kernels/integrators/velocity_verlet.cl for
// one particle, in any floating-point type (the same update rules, written plainly).
#pragma once

#include <array>
#include <cmath>

namespace viper::reference {

template <class Real>
using Vector3 = std::array<Real, 3>;

// TwoSum: (hi, lo) += d exactly up to the rounding of lo (kernels/common/compensated.h).
template <class Real>
void compensated_add(Real& hi, Real& lo, Real d) {
    const Real y = d + lo;
    const Real s = hi + y;
    const Real b = s - hi;
    lo = (hi - (s - b)) + (y - b);
    hi = s;
}

// v += dt/2 F/m; x += dt v (compensated).
template <class Real>
void advance_position(Vector3<Real>& hi, Vector3<Real>& lo, Vector3<Real>& v,
                      const Vector3<Real>& force, Real mass, Real dt) {
    const Real kick = Real(0.5) * dt / mass;
    for (int c = 0; c < 3; ++c) {
        v[c] = v[c] + kick * force[c];
        compensated_add(hi[c], lo[c], dt * v[c]);
    }
}

// v += dt/2 F/m.
template <class Real>
void advance_velocity(Vector3<Real>& v, const Vector3<Real>& force, Real mass, Real dt) {
    const Real kick = Real(0.5) * dt / mass;
    for (int c = 0; c < 3; ++c)
        v[c] = v[c] + kick * force[c];
}

}  // namespace viper::reference

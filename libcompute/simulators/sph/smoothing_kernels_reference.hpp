// smoothing_kernels_reference.hpp — CPU reference of kernels/sph/smoothing_kernels.h: the SPH
// smoothing kernels of Müller, Charypar & Gross (SCA 2003, eqs. 20–22) in 3D with support h,
// in double or float. For verification only; radial functions of r = |x|.
#pragma once

#include <algorithm>
#include <numbers>

namespace viper::sph::reference {

template <class Real>
struct SmoothingKernels {
    Real h;

    static constexpr Real pi = std::numbers::pi_v<Real>;

    // W_poly6(r) = 315 / (64 π h⁹) (h² − r²)³
    Real poly6(Real r) const {
        const Real d = std::max(h * h - r * r, Real(0));
        return Real(315) / (Real(64) * pi * pow9()) * d * d * d;
    }
    // dW_poly6/dr = −945 / (32 π h⁹) (h² − r²)² r   (∇W = dW/dr · x̂)
    Real poly6_derivative(Real r) const {
        const Real d = std::max(h * h - r * r, Real(0));
        return -Real(945) / (Real(32) * pi * pow9()) * d * d * r;
    }
    // ∇²W_poly6(r) = −945 / (32 π h⁹) (h² − r²)(3h² − 7r²)
    Real poly6_laplacian(Real r) const {
        const Real d = std::max(h * h - r * r, Real(0));
        return -Real(945) / (Real(32) * pi * pow9()) * d * (Real(3) * h * h - Real(7) * r * r);
    }
    // W_spiky(r) = 15 / (π h⁶) (h − r)³
    Real spiky(Real r) const {
        const Real d = std::max(h - r, Real(0));
        return Real(15) / (pi * pow6()) * d * d * d;
    }
    // dW_spiky/dr = −45 / (π h⁶) (h − r)²
    Real spiky_derivative(Real r) const {
        const Real d = std::max(h - r, Real(0));
        return -Real(45) / (pi * pow6()) * d * d;
    }
    // W_viscosity(r) = 15 / (2 π h³) (−r³/(2h³) + r²/h² + h/(2r) − 1), r > 0
    Real viscosity(Real r) const {
        if (r >= h)
            return Real(0);
        const Real q = r / h;
        return Real(15) / (Real(2) * pi * h * h * h) *
               (-q * q * q / Real(2) + q * q + Real(1) / (Real(2) * q) - Real(1));
    }
    // ∇²W_viscosity(r) = 45 / (π h⁶) (h − r)
    Real viscosity_laplacian(Real r) const {
        return Real(45) / (pi * pow6()) * std::max(h - r, Real(0));
    }

  private:
    Real pow6() const { return h * h * h * h * h * h; }
    Real pow9() const { return pow6() * h * h * h; }
};

}  // namespace viper::sph::reference

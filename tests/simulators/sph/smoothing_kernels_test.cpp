// Specification: the SPH smoothing kernels (kernels/sph/smoothing_kernels.h, Müller et al. 2003)
// are normalised and their derivatives obey the integral identities, both for the exact radial
// functions and for the device's float32 values summed over a lattice, and the device agrees
// with the CPU reference point by point.
//
// Identities (support h, W(h) = W'(h) = 0):
//   ∫ W dV = 1                                   (poly6, spiky, viscosity)
//   ∫ x·∇W dV = −3 ∫ W dV = −3                   (divergence theorem; poly6, spiky)
//   ∫ r² ∇²W dV = ∫ W ∇²(r²) dV = 6              (Green's identity; poly6, viscosity — the
//                                                 1/r term of W_visc contributes r² δ = 0)
//   ∫ ∇²W_poly6 dV = 0                           (∇W_poly6 vanishes at r = h)
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <span>
#include <vector>

#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/simulators/sph/smoothing_kernels_reference.hpp"
#include "support/test_context.hpp"

namespace viper::sph {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Kernels = reference::SmoothingKernels<double>;

// ∫₀ʰ f(r) 4π r² dr by the midpoint rule on 20 000 intervals: the integrands are polynomials
// (or r·polynomials for W_visc, integrable at 0), so the error is ~1e-9 — far below the 1e-6
// asserted.
double radial_integral(double h, const std::function<double(double)>& f) {
    constexpr int kIntervals = 20000;
    const double dr = h / kIntervals;
    double sum = 0;
    for (int k = 0; k < kIntervals; ++k) {
        const double r = (k + 0.5) * dr;
        sum += f(r) * 4 * kPi * r * r * dr;
    }
    return sum;
}

TEST(SmoothingKernels, AreNormalisedAndObeyTheIntegralIdentities) {
    for (const double h : {0.05, 1.0, 3.0}) {
        SCOPED_TRACE("h = " + std::to_string(h));
        const Kernels w{h};
        EXPECT_NEAR(radial_integral(h, [&](double r) { return w.poly6(r); }), 1, 1e-6);
        EXPECT_NEAR(radial_integral(h, [&](double r) { return w.spiky(r); }), 1, 1e-6);
        EXPECT_NEAR(radial_integral(h, [&](double r) { return w.viscosity(r); }), 1, 1e-6);
        EXPECT_NEAR(radial_integral(h, [&](double r) { return r * w.poly6_derivative(r); }), -3,
                    1e-6);
        EXPECT_NEAR(radial_integral(h, [&](double r) { return r * w.spiky_derivative(r); }), -3,
                    1e-6);
        EXPECT_NEAR(radial_integral(h, [&](double r) { return r * r * w.poly6_laplacian(r); }), 6,
                    1e-6);
        EXPECT_NEAR(radial_integral(h, [&](double r) { return r * r * w.viscosity_laplacian(r); }),
                    6, 1e-6);
        // Relative to the scale of the integrand, 1/h² (∇² of a unit-mass kernel).
        EXPECT_NEAR(radial_integral(h, [&](double r) { return w.poly6_laplacian(r); }) * h * h, 0,
                    1e-6);
    }
}

TEST(SmoothingKernels, DerivativesAreThoseOfTheKernels) {
    // Central differences with step 1e-5 h: truncation ~1e-10 relative, rounding ~1e-11 / 1e-5.
    const double h = 1.3;
    const Kernels w{h};
    const double e = 1e-5 * h;
    for (double r = 0.05 * h; r < 0.99 * h; r += 0.07 * h) {
        SCOPED_TRACE("r / h = " + std::to_string(r / h));
        const double scale6 = 315 / (64 * kPi * std::pow(h, 10));  // |W'| ~ this
        EXPECT_NEAR(w.poly6_derivative(r), (w.poly6(r + e) - w.poly6(r - e)) / (2 * e),
                    1e-6 * scale6);
        const double scale_spiky = 45 / (kPi * std::pow(h, 7));
        EXPECT_NEAR(w.spiky_derivative(r), (w.spiky(r + e) - w.spiky(r - e)) / (2 * e),
                    1e-6 * scale_spiky);
        // ∇²W = W'' + (2/r) W' for a radial function.
        auto laplacian = [&](auto f) {
            return (f(r + e) - 2 * f(r) + f(r - e)) / (e * e) + (f(r + e) - f(r - e)) / (e * r);
        };
        EXPECT_NEAR(w.poly6_laplacian(r), laplacian([&](double s) { return w.poly6(s); }),
                    1e-4 * scale6 / h);
        EXPECT_NEAR(w.viscosity_laplacian(r), laplacian([&](double s) { return w.viscosity(s); }),
                    1e-4 * scale_spiky);
    }
}

// The device's kernel values at the points `x` (kernels/sph/smoothing_kernels_check.cl).
std::vector<cl_float8> device_values(const std::vector<cl_float4>& x, float h) {
    auto& context = testing::test_context();
    auto& kernels = context.kernels();
    auto& buffers = context.buffers();
    const auto program = kernels.build_program("sph/smoothing_kernels_check.cl");
    const auto kernel = kernels.create_kernel(program, "sph_smoothing_kernels_check");
    const auto in = buffers.create("sph test points", x.size() * sizeof(cl_float4));
    const auto out = buffers.create("sph test values", x.size() * sizeof(cl_float8));
    buffers.write(in, std::span<const cl_float4>(x));
    kernels.set_args(kernel, in, out, h, static_cast<vp_uint>(x.size()));
    kernels.enqueue_elements(kernel, x.size(), VP_PARTICLE_LOCAL_SIZE);
    auto values = buffers.read_all<cl_float8>(out);
    buffers.destroy(in);
    buffers.destroy(out);
    values.resize(x.size());
    return values;
}

TEST(SmoothingKernels, DeviceMatchesTheReferencePointByPoint) {
    // Float32 evaluation of products of ≤ 8 factors: ≤ ~1e-6 relative to each function's
    // largest value; 1e-5 leaves room for PoCL's division and sqrt (≤ 3 ulp in OpenCL 1.2).
    const float h = 0.7f;
    std::vector<cl_float4> x;
    for (int k = 0; k <= 200; ++k) {
        const float r = 1.2f * h * float(k) / 200.f;                   // also past the support
        x.push_back(cl_float4{{r * 0.48f, -r * 0.6f, r * 0.64f, 0}});  // |(0.48, −0.6, 0.64)| = 1
    }
    const auto values = device_values(x, h);
    const Kernels w{h};
    const double peak_poly6 = w.poly6(0), peak_spiky = -w.spiky_derivative(0);
    const double peak_lap6 = -w.poly6_laplacian(0), peak_visc = w.viscosity_laplacian(0);
    const double peak_grad6 = -w.poly6_derivative(h / std::sqrt(5.0));  // |W'| is largest there
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto& p = x[i].s;
        const double r = std::sqrt(double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2]);
        SCOPED_TRACE("r / h = " + std::to_string(r / h));
        const auto& v = values[i].s;
        EXPECT_NEAR(v[0], w.poly6(r), 1e-5 * peak_poly6);
        EXPECT_NEAR(v[1], w.poly6_derivative(r), 1e-5 * peak_grad6);
        EXPECT_NEAR(v[2], w.poly6_laplacian(r), 1e-5 * peak_lap6);
        if (r > 0) {
            EXPECT_NEAR(v[3], w.spiky_derivative(r), 1e-5 * peak_spiky);
        }
        EXPECT_NEAR(v[4], w.viscosity_laplacian(r), 1e-5 * peak_visc);
        if (r >= h) {  // exactly zero outside the support, not merely small
            EXPECT_EQ(v[0], 0.f);
            EXPECT_EQ(v[4], 0.f);
        }
    }
}

TEST(SmoothingKernels, DeviceValuesSummedOverALatticeAreNormalised) {
    // Σ W(x_j) Δ³ over a cubic lattice of spacing Δ = h/10 (offset by a non-symmetric shift):
    // the discrete normalisation an SPH density sees, within the 1%. Measured on PoCL
    // (deviation from the exact value): Σ W 4e-7, Σ x·∇W_poly6 1.3e-4, Σ x·∇W_spiky 1.1e-5,
    // Σ r²∇²W_poly6 1.4e-3, Σ r²∇²W_visc 7.9e-5.
    const float h = 1.0f, spacing = h / 10;
    std::vector<cl_float4> x;
    for (int i = -11; i <= 11; ++i)
        for (int j = -11; j <= 11; ++j)
            for (int k = -11; k <= 11; ++k)
                x.push_back(cl_float4{{(float(i) + 0.31f) * spacing, (float(j) + 0.17f) * spacing,
                                       (float(k) + 0.43f) * spacing, 0}});
    const auto values = device_values(x, h);
    const double volume = double(spacing) * spacing * spacing;
    double poly6 = 0, poly6_virial = 0, spiky_virial = 0, poly6_r2_laplacian = 0,
           visc_r2_laplacian = 0;
    for (std::size_t n = 0; n < x.size(); ++n) {
        const auto& p = x[n].s;
        const double r = std::sqrt(double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2]);
        const auto& v = values[n].s;
        poly6 += v[0] * volume;
        poly6_virial += r * v[1] * volume;  // x·∇W = r dW/dr
        spiky_virial += r * v[3] * volume;
        poly6_r2_laplacian += r * r * v[2] * volume;
        visc_r2_laplacian += r * r * v[4] * volume;
    }
    EXPECT_NEAR(poly6, 1, 0.01);
    EXPECT_NEAR(poly6_virial, -3, 0.03);
    EXPECT_NEAR(spiky_virial, -3, 0.03);
    EXPECT_NEAR(poly6_r2_laplacian, 6, 0.06);
    EXPECT_NEAR(visc_r2_laplacian, 6, 0.06);
}

}  // namespace
}  // namespace viper::sph

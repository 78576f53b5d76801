// Specification: the integrator's CPU reference (integrators/velocity_verlet_reference.hpp) is
// velocity Verlet (docs/dem.md "Time integration") — checked against exact solutions of the
// scheme in double — its compensated positions keep steps below the float spacing, and in float
// it computes the bits of every device program that integrates: kernels/integrators/
// velocity_verlet.cl (VelocityVerlet) and the opening kick and drift of the fast SPH program
// (sph_fast_enter). The last two need the device compiler to round like the reference: no fma
// contraction (FP_CONTRACT OFF, kernels/common/compensated.h), which PoCL does by default.
#include "integrators/velocity_verlet_reference.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "integrators/compensated_sum.hpp"
#include "integrators/velocity_verlet.hpp"
#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "support/test_context.hpp"

namespace viper {
namespace {

using reference::Vector3;

// ---- exact solutions (double) ----

// Constant force: velocity Verlet is exact for constant acceleration (its position update is the
// Taylor series to second order, its velocity the average of equal accelerations), so in double
// only rounding separates it from x0 + v0 t + g t²/2. Per step a few roundings of |x| <= 6 and
// |v| <= 10 (2^-53 relative): over 1000 steps below 1000 · 4 · 10 · 1.1e-16 = 4.4e-12; 1e-11 is
// that with margin. A scheme with full kicks (symplectic Euler) errs by g dt t / 2 = 5e-3.
TEST(VelocityVerletReference, FallsExactlyUnderAConstantForce) {
    const double dt = 1e-3, mass = 2.0;
    const Vector3<double> g{0.5, -9.81, 3.0};
    const Vector3<double> force{mass * g[0], mass * g[1], mass * g[2]};
    const Vector3<double> x0{1.0, 2.0, -1.0}, v0{0.3, 4.0, -2.0};
    Vector3<double> x = x0, v = v0;
    constexpr int steps = 1000;
    for (int n = 0; n < steps; ++n) {
        reference::advance_position(x, v, force, mass, dt);
        reference::advance_velocity(v, force, mass, dt);
    }
    const double t = steps * dt;
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(x[c], x0[c] + v0[c] * t + 0.5 * g[c] * t * t, 1e-11) << "axis " << c;
        EXPECT_NEAR(v[c], v0[c] + g[c] * t, 1e-11) << "axis " << c;
    }
}

// Harmonic oscillator m x'' = −k x with x0 = 1, v0 = 0: velocity Verlet obeys
// x(n+1) − 2 x(n) + x(n−1) = −h² x(n) with h = ω dt, so x(n) = cos(n θ) exactly with
// cos θ = 1 − h²/2 (a phase error of ~h³/24 per step against cos(ω t)), and v(n) follows from
// the drift: v(n+1/2) = (x(n+1) − x(n))/dt. In double only rounding separates the reference from
// it: |x| <= 1, ~10 roundings per step, 2000 steps: 2000 · 10 · 1.1e-16 = 2.2e-12; bound 1e-11.
// The phase error of the scheme itself, 2000 h³/24 = 1e-2 at h = 0.05, is far above it, so any
// other integrator (or a kick in the wrong place) fails.
TEST(VelocityVerletReference, OscillatesWithTheSchemesExactDiscreteFrequency) {
    const double mass = 0.5, stiffness = 2.0, omega = std::sqrt(stiffness / mass);
    const double h = 0.05, dt = h / omega;
    const double theta = std::acos(1.0 - 0.5 * h * h);
    Vector3<double> x{1.0, 0.0, 0.0}, v{0.0, 0.0, 0.0};
    Vector3<double> force{-stiffness * x[0], 0.0, 0.0};
    constexpr int steps = 2000;
    double worst = 0, worst_vs_continuous = 0;
    for (int n = 1; n <= steps; ++n) {
        const double before = x[0];
        reference::advance_position(x, v, force, mass, dt);
        EXPECT_NEAR(v[0], (x[0] - before) / dt, 1e-11 / dt) << "half-step velocity, step " << n;
        force[0] = -stiffness * x[0];
        reference::advance_velocity(v, force, mass, dt);
        worst = std::max(worst, std::abs(x[0] - std::cos(n * theta)));
        worst_vs_continuous =
            std::max(worst_vs_continuous, std::abs(x[0] - std::cos(omega * n * dt)));
    }
    EXPECT_LT(worst, 1e-11);
    // The scheme's own phase error, so the bound above tells the schemes apart.
    EXPECT_GT(worst_vs_continuous, 1e-3);
}

// ---- compensated positions ----

// Steps of 1e-7 at x = 1000 (float spacing 6.1e-5): a plain float never moves, the compensated
// pair gains each increment y = fl(dt v + lo) exactly, so hi + lo misses the sum of the
// increments dt v only by the roundings of y: |y| <= |dt v| + ulp(1000)/2 < 2^-15, whose half
// ulp is 2^-39 = 1.8e-12, times 10000 steps: 1.8e-8 (a thousandth of the 1e-3 travelled).
TEST(VelocityVerletReference, CompensatedPositionsKeepStepsBelowTheFloatSpacing) {
    const float dt = 1e-4f, mass = 1.0f;
    const Vector3<float> force{0.0f, 0.0f, 0.0f};
    Vector3<float> hi{1000.0f, -1000.0f, 1000.5f}, lo{0.0f, 0.0f, 0.0f};
    Vector3<float> v{1e-3f, -7e-4f, 3e-4f};
    Vector3<float> plain = hi;
    const Vector3<float> start = hi;
    constexpr int steps = 10000;
    for (int n = 0; n < steps; ++n) {
        reference::advance_position(hi, lo, v, force, mass, dt);
        for (int c = 0; c < 3; ++c)
            plain[c] = plain[c] + dt * v[c];
    }
    for (int c = 0; c < 3; ++c) {
        const double increments = steps * static_cast<double>(dt * v[c]);  // dt v is constant
        const double moved = (static_cast<double>(hi[c]) - start[c]) + lo[c];
        EXPECT_NEAR(moved, increments, 1.8e-8) << "axis " << c;
        EXPECT_LE(std::abs(lo[c]), 0.5f * 6.104e-5f) << "axis " << c;  // |lo| <= ulp(hi)/2
        // What the compensation is for: the plain float sum loses (nearly) all of it.
        EXPECT_GT(std::abs((static_cast<double>(plain[c]) - start[c]) - increments), 1e-5)
            << "axis " << c;
    }
}

// TwoSum's error term is exact: s + e == a + b in double (exact for two floats) for random
// floats of any magnitudes, including cancellation and |b| > |a|.
TEST(CompensatedSum, ErrorTermIsExact) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> mantissa(-1.0f, 1.0f);
    std::uniform_int_distribution<int> exponent(-40, 40);
    for (int k = 0; k < 100000; ++k) {
        const float a = std::ldexp(mantissa(random), exponent(random));
        const float b = std::ldexp(mantissa(random), exponent(random));
        float s = a, e = 0.0f;
        reference::compensated_add(s, e, b);
        ASSERT_EQ(static_cast<double>(s) + static_cast<double>(e),
                  static_cast<double>(a) + static_cast<double>(b))
            << a << " + " << b;
        ASSERT_EQ(s, a + b);
    }
}

// ---- the device programs, bit for bit ----

struct Particles {
    std::vector<cl_float4> position, position_low, velocity, angular_velocity, force, torque;
    std::vector<float> mass, radius;
    std::size_t size() const { return mass.size(); }
};

// Positions up to |x| = 1000 with low parts below half their spacing, velocities and forces over
// several decades, so that every rounding of the update rules is exercised.
Particles random_particles(std::size_t n, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_int_distribution<int> decade(-3, 3);
    const auto scaled = [&](float scale) {
        return scale * unit(random) * std::pow(10.0f, float(decade(random)));
    };
    Particles p;
    for (std::size_t i = 0; i < n; ++i) {
        cl_float4 hi{}, lo{}, v{}, w{}, f{}, t{};
        for (int c = 0; c < 3; ++c) {
            hi.s[c] = 1000.0f * unit(random);
            lo.s[c] = 0.5f * std::nextafter(std::abs(hi.s[c]), INFINITY) - 0.5f * std::abs(hi.s[c]);
            lo.s[c] *= unit(random);
            v.s[c] = scaled(1.0f);
            w.s[c] = scaled(10.0f);
            f.s[c] = scaled(1.0f);
            t.s[c] = scaled(1e-3f);
        }
        p.position.push_back(hi);
        p.position_low.push_back(lo);
        p.velocity.push_back(v);
        p.angular_velocity.push_back(w);
        p.force.push_back(f);
        p.torque.push_back(t);
        p.mass.push_back(std::pow(10.0f, float(decade(random))) * (1.5f + unit(random)));
        p.radius.push_back(0.01f * (1.5f + unit(random)));
    }
    return p;
}

Vector3<float> xyz(const cl_float4& v) {
    return {v.s[0], v.s[1], v.s[2]};
}

void expect_bits(const cl_float4& device, const Vector3<float>& host, const char* what,
                 std::size_t i) {
    for (int c = 0; c < 3; ++c)
        EXPECT_EQ(std::bit_cast<std::uint32_t>(device.s[c]), std::bit_cast<std::uint32_t>(host[c]))
            << what << " of particle " << i << ", axis " << c << ": device " << device.s[c]
            << ", reference " << host[c];
}

template <class T>
BufferId upload(BufferManager& buffers, const std::string& name, const std::vector<T>& values) {
    const BufferId id = buffers.create(name, values.size() * sizeof(T));
    buffers.write(id, std::span<const T>(values));
    return id;
}

// VelocityVerlet (kernels/integrators/velocity_verlet.cl) and the reference, five steps with new
// forces each: the same bits (tolerance 0 ulp: the same IEEE operations in the same order).
TEST(VelocityVerletReference, GivesTheBitsOfTheIntegratorKernels) {
    auto& context = testing::test_context();
    auto& buffers = context.buffers();
    constexpr std::size_t n = 1000;
    Particles p = random_particles(n, 11);
    const float dt = 3e-4f;
    const TranslationBuffers translation{
        upload(buffers, "position", p.position), upload(buffers, "position_low", p.position_low),
        upload(buffers, "velocity", p.velocity), upload(buffers, "force", p.force),
        upload(buffers, "mass", p.mass)};
    const RotationBuffers rotation{
        upload(buffers, "angular_velocity", p.angular_velocity),
        upload(buffers, "orientation", std::vector<cl_float4>(n, cl_float4{{0, 0, 0, 1}})),
        upload(buffers, "torque", p.torque), translation.mass, upload(buffers, "radius", p.radius)};
    VelocityVerlet verlet(context);
    std::mt19937 random(3);
    std::uniform_real_distribution<float> factor(-2.0f, 2.0f);
    for (int step = 0; step < 5; ++step) {
        verlet.advance_positions(translation, n, dt);
        verlet.advance_rotations(rotation, n, dt);
        for (std::size_t i = 0; i < n; ++i) {
            Vector3<float> hi = xyz(p.position[i]), lo = xyz(p.position_low[i]);
            Vector3<float> v = xyz(p.velocity[i]), w = xyz(p.angular_velocity[i]);
            reference::advance_position(hi, lo, v, xyz(p.force[i]), p.mass[i], dt);
            reference::advance_angular_velocity(w, xyz(p.torque[i]), p.mass[i], p.radius[i], dt);
            p.position[i] = {{hi[0], hi[1], hi[2], 0}};
            p.position_low[i] = {{lo[0], lo[1], lo[2], 0}};
            p.velocity[i] = {{v[0], v[1], v[2], 0}};
            p.angular_velocity[i] = {{w[0], w[1], w[2], 0}};
        }
        // new forces, then the closing half kick
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) {
                p.force[i].s[c] *= factor(random);
                p.torque[i].s[c] *= factor(random);
            }
        buffers.write(translation.force, std::span<const cl_float4>(p.force));
        buffers.write(rotation.torque, std::span<const cl_float4>(p.torque));
        verlet.advance_velocities(translation, n, dt);
        verlet.advance_angular_velocities(rotation, n, dt);
        for (std::size_t i = 0; i < n; ++i) {
            Vector3<float> v = xyz(p.velocity[i]), w = xyz(p.angular_velocity[i]);
            reference::advance_velocity(v, xyz(p.force[i]), p.mass[i], dt);
            reference::advance_angular_velocity(w, xyz(p.torque[i]), p.mass[i], p.radius[i], dt);
            p.velocity[i] = {{v[0], v[1], v[2], 0}};
            p.angular_velocity[i] = {{w[0], w[1], w[2], 0}};
        }
        const auto position = buffers.read_all<cl_float4>(translation.position);
        const auto position_low = buffers.read_all<cl_float4>(translation.position_low);
        const auto velocity = buffers.read_all<cl_float4>(translation.velocity);
        const auto angular = buffers.read_all<cl_float4>(rotation.angular_velocity);
        for (std::size_t i = 0; i < n; ++i) {
            expect_bits(position[i], xyz(p.position[i]), "position", i);
            expect_bits(position_low[i], xyz(p.position_low[i]), "position_low", i);
            expect_bits(velocity[i], xyz(p.velocity[i]), "velocity", i);
            expect_bits(angular[i], xyz(p.angular_velocity[i]), "angular velocity", i);
            if (::testing::Test::HasFailure())
                break;
        }
        if (::testing::Test::HasFailure())
            break;
    }
    for (const BufferId id : {translation.position, translation.position_low, translation.velocity,
                              translation.force, translation.mass, rotation.angular_velocity,
                              rotation.orientation, rotation.torque, rotation.radius})
        buffers.destroy(id);
}

// sph_fast_enter (kernels/sph/sph_fast_step.cl) opens a step like verlet_advance_positions:
// v(n+1/2) = v(n) + dt/2 F/m, x(n+1) by TwoSum. With fma contraction (the program without
// FP_CONTRACT OFF) both round once instead of twice and differ from the reference in the last
// bit for some of the particles (~5% of these); so: 0 ulp, at both widths.
TEST(VelocityVerletReference, GivesTheBitsOfTheFastSphOpeningStep) {
    auto& context = testing::test_context();
    auto& buffers = context.buffers();
    auto& kernels = context.kernels();
    constexpr std::uint32_t n = 1000, pitch = 1008;  // rounded up to 16
    constexpr std::uint32_t state_arrays = 9;        // hi xyz, lo xyz, v xyz
    const Particles p = random_particles(n, 5);
    vp_sph_params params{};
    params.dt = 3e-4f;
    params.half_dt = 0.5f * params.dt;  // as sph_data.cpp
    params.mass = 0.37f;
    const BufferId position = upload(buffers, "position", p.position);
    const BufferId position_low = upload(buffers, "position_low", p.position_low);
    const BufferId velocity = upload(buffers, "velocity", p.velocity);
    const BufferId force = upload(buffers, "force", p.force);
    const BufferId state =
        buffers.create("state", std::size_t{state_arrays} * pitch * sizeof(float));
    const BufferId ids = buffers.create("ids", pitch * sizeof(std::uint32_t));
    for (const char* width : {"8", "16"}) {
        BuildOptions options;
        options.defines = {{"VW", width}, {"COMPENSATED_PAIRS", "0"}};
        const KernelId enter =
            kernels.create_kernel("sph/sph_fast_step.cl", "sph_fast_enter", options);
        kernels.set_args(enter, position, position_low, velocity, force, state, ids, params, n,
                         pitch);
        kernels.enqueue_elements(enter, pitch, 16);
        const auto values = buffers.read_all<float>(state);
        for (std::uint32_t i = 0; i < n; ++i) {
            Vector3<float> hi = xyz(p.position[i]), lo = xyz(p.position_low[i]);
            Vector3<float> v = xyz(p.velocity[i]);
            reference::advance_position(hi, lo, v, xyz(p.force[i]), params.mass, params.dt);
            const auto at = [&](std::uint32_t array) { return values[array * pitch + i]; };
            expect_bits({{at(0), at(1), at(2), 0}}, hi, "position", i);
            expect_bits({{at(3), at(4), at(5), 0}}, lo, "position_low", i);
            expect_bits({{at(6), at(7), at(8), 0}}, v, "velocity", i);
            if (::testing::Test::HasFailure())
                break;
        }
        if (::testing::Test::HasFailure()) {
            ADD_FAILURE() << "VW = " << width;
            break;
        }
    }
    for (const BufferId id : {position, position_low, velocity, force, state, ids})
        buffers.destroy(id);
}

}  // namespace
}  // namespace viper

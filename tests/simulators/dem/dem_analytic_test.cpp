// dem_analytic_test.cpp — the exact solutions of dem_analytic.hpp against their defining
// equations and against an independent fine RK4 integration of the same ODEs.
#include "libcompute/simulators/dem/dem_analytic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "libcompute/runtime/error.hpp"

namespace viper::dem {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ContactOscillator, Parameters) {
    const auto o = contact_oscillator(1e5, 20, 0.5);
    EXPECT_DOUBLE_EQ(o.omega_0, std::sqrt(2e5));
    EXPECT_DOUBLE_EQ(o.beta, 20.0);
    EXPECT_DOUBLE_EQ(o.zeta, 20 / std::sqrt(2e5));
    EXPECT_DOUBLE_EQ(o.omega_d, std::sqrt(2e5 - 400));
    EXPECT_DOUBLE_EQ(effective_mass(1, 2), 2.0 / 3.0);
    EXPECT_NEAR(contact_oscillator(1e5, damping_for_ratio(1e5, 0.5, 0.3), 0.5).zeta, 0.3, 1e-15);
}

TEST(ContactOscillator, RejectsInvalidOrOverdampedContacts) {
    EXPECT_THROW(contact_oscillator(0, 1, 1), Error);
    EXPECT_THROW(contact_oscillator(1, -1, 1), Error);
    EXPECT_THROW(contact_oscillator(1, 1, 0), Error);
    EXPECT_THROW(contact_oscillator(1, 2, 1), Error);  // ζ = 1
}

TEST(UnclampedCollision, EndsWhereTheOverlapVanishes) {
    for (const double zeta : {0.0, 0.05, 0.3, 0.9}) {
        const auto o = contact_oscillator(1e4, damping_for_ratio(1e4, 2, zeta), 2);
        const auto c = unclamped_collision(o);
        EXPECT_NEAR(c.duration, kPi / o.omega_d, 1e-15);
        EXPECT_NEAR(overlap(o, 1.5, c.duration), 0, 1e-15);
        EXPECT_NEAR(c.restitution, -overlap_rate(o, 1.5, c.duration) / 1.5, 1e-14);
        EXPECT_NEAR(c.restitution, std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta)), 1e-15);
    }
    EXPECT_EQ(unclamped_collision(contact_oscillator(1, 0, 1)).restitution, 1);
}

TEST(ClampedCollision, ForceVanishesAtTheEndAndIsPositiveBefore) {
    // ζ > 1/√2 makes ω_0² − 2β² negative: the atan2 branch keeps t_f in (0, π/ω_d).
    for (const double zeta : {0.01, 0.05, 0.3, 0.6, 0.75, 0.95}) {
        const double k = 1e4, m = 2, c = damping_for_ratio(k, m, zeta);
        const auto o = contact_oscillator(k, c, m);
        const auto clamped = clamped_collision(o);
        const auto unclamped = unclamped_collision(o);
        const auto force = [&](double t) {
            return k * overlap(o, 1, t) + c * overlap_rate(o, 1, t);
        };
        EXPECT_NEAR(force(clamped.duration), 0, 1e-10 * c) << zeta;
        for (int i = 1; i < 100; ++i)
            EXPECT_GT(force(clamped.duration * i / 100), 0) << zeta;
        EXPECT_GT(clamped.duration, 0);
        EXPECT_LT(clamped.duration, unclamped.duration);
        EXPECT_GT(overlap(o, 1, clamped.duration), 0);          // still overlapping, force-free
        EXPECT_GT(clamped.restitution, unclamped.restitution);  // Schwager & Pöschel 2008
        EXPECT_LT(clamped.restitution, 1);
        if (zeta > 1 / std::sqrt(2.0)) {
            EXPECT_LT(clamped.duration, kPi / (2 * o.omega_d)) << zeta;
        }
    }
    const auto elastic = clamped_collision(contact_oscillator(4, 0, 1));
    EXPECT_NEAR(elastic.duration, kPi / 2, 1e-15);
    EXPECT_NEAR(elastic.restitution, 1, 1e-15);
}

// m_eff ξ̈ = −max(0, k ξ + c ξ̇) from ξ = 0, ξ̇ = 1 with RK4 until the force ends (event located
// by bisection on the last step): e and t_f, independent of the closed forms.
CollisionOutcome integrate_clamped(double k, double c, double m) {
    struct State {
        double xi, rate;
    };
    const auto derivative = [&](const State& s) {
        return State{s.rate, -std::max(0.0, k * s.xi + c * s.rate) / m};
    };
    const auto rk4 = [&](const State& s, double h) {
        const State a = derivative(s);
        const State b = derivative({s.xi + h / 2 * a.xi, s.rate + h / 2 * a.rate});
        const State c3 = derivative({s.xi + h / 2 * b.xi, s.rate + h / 2 * b.rate});
        const State d = derivative({s.xi + h * c3.xi, s.rate + h * c3.rate});
        return State{s.xi + h / 6 * (a.xi + 2 * b.xi + 2 * c3.xi + d.xi),
                     s.rate + h / 6 * (a.rate + 2 * b.rate + 2 * c3.rate + d.rate)};
    };
    const double h = 1e-4 * std::sqrt(m / k);
    const auto unclamped = [&](const State& s) { return k * s.xi + c * s.rate; };
    State s{0, 1};
    double t = 0;
    while (true) {
        const State next = rk4(s, h);
        if (unclamped(next) <= 0) {
            double lo = 0, hi = h;  // the force-free part of the step does not matter: bisect
            for (int i = 0; i < 60; ++i) {
                const double mid = (lo + hi) / 2;
                (unclamped(rk4(s, mid)) > 0 ? lo : hi) = mid;
            }
            return {-rk4(s, lo).rate, t + lo};
        }
        s = next;
        t += h;
    }
}

TEST(ClampedCollision, MatchesNumericalIntegration) {
    for (const double zeta : {0.0, 0.05, 0.3, 0.75}) {
        const double k = 1e4, m = 2, c = damping_for_ratio(k, m, zeta);
        const auto exact = clamped_collision(contact_oscillator(k, c, m));
        const auto numeric = integrate_clamped(k, c, m);
        EXPECT_NEAR(numeric.restitution, exact.restitution, 1e-9) << zeta;
        EXPECT_NEAR(numeric.duration / exact.duration, 1, 1e-9) << zeta;
    }
}

TEST(SlidingToRolling, CoulombLimit) {
    const SlidingToRolling r{2, 0.4, 10, 0.25};
    EXPECT_DOUBLE_EQ(r.coulomb_end(), 2 * 2 / (7 * 0.4 * 10.0));  // t_r
    EXPECT_DOUBLE_EQ(r.speed(0), 2);
    EXPECT_DOUBLE_EQ(r.spin(0), 0);
    EXPECT_NEAR(r.speed(0.1), 2 - 0.4 * 10 * 0.1, 1e-15);
    EXPECT_NEAR(r.spin(0.1), 2.5 * 0.4 * 10 * 0.1, 1e-15);
    EXPECT_NEAR(r.speed(r.coulomb_end()), 10.0 / 7, 1e-15);
    EXPECT_DOUBLE_EQ(r.speed(1), 10.0 / 7);
    EXPECT_DOUBLE_EQ(r.spin(1), 10.0 / 7);
}

TEST(SlidingToRolling, FiniteDamperMatchesNumericalIntegration) {
    // m v̇ = −f, I ω̇ = f R, f = min(c_t s, μ m g) with s = v − ωR (Haff–Werner), RK4.
    const SlidingToRolling r{1, 0.3, 9.81, 0.5, 2, 50};
    const double inertia = 0.4 * r.mass * r.radius * r.radius;
    const auto friction = [&](double v, double w) {
        return std::min(r.tangential_damping * (v - w * r.radius), r.friction * r.mass * r.gravity);
    };
    double v = r.initial_speed, w = 0;
    const double h = 1e-6;
    for (int n = 1; n <= 200000; ++n) {  // 0.2 s, past t_1 = 0.0857 s
        const auto dv = [&](double vv, double ww) { return -friction(vv, ww) / r.mass; };
        const auto dw = [&](double vv, double ww) { return friction(vv, ww) * r.radius / inertia; };
        const double a1 = dv(v, w), b1 = dw(v, w);
        const double a2 = dv(v + h / 2 * a1, w + h / 2 * b1),
                     b2 = dw(v + h / 2 * a1, w + h / 2 * b1);
        const double a3 = dv(v + h / 2 * a2, w + h / 2 * b2),
                     b3 = dw(v + h / 2 * a2, w + h / 2 * b2);
        const double a4 = dv(v + h * a3, w + h * b3), b4 = dw(v + h * a3, w + h * b3);
        v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
        w += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
        if (n % 20000 == 0) {
            EXPECT_NEAR(v, r.speed(n * h), 1e-8) << n * h;
            EXPECT_NEAR(w * r.radius, r.spin(n * h), 1e-8) << n * h;
        }
    }
    // s_1 = μ m g/c_t = 0.118 m/s, t_1 = (v_0 − s_1)/(7/2 μ g) = 0.0857 s.
    EXPECT_NEAR(r.coulomb_end(), (1 - 0.3 * 2 * 9.81 / 50) / (3.5 * 0.3 * 9.81), 1e-15);
}

}  // namespace
}  // namespace viper::dem

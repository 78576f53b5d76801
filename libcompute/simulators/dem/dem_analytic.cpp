#include "libcompute/simulators/dem/dem_analytic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "libcompute/runtime/error.hpp"

namespace viper::dem {

ContactOscillator contact_oscillator(double stiffness, double damping, double effective_mass) {
    if (!(stiffness > 0) || !(damping >= 0) || !(effective_mass > 0))
        throw Error("contact oscillator: needs k > 0, c >= 0 and m_eff > 0");
    ContactOscillator o;
    o.omega_0 = std::sqrt(stiffness / effective_mass);
    o.beta = damping / (2 * effective_mass);
    o.zeta = o.beta / o.omega_0;
    if (!(o.zeta < 1))
        throw Error("contact oscillator: damping ratio " + std::to_string(o.zeta) +
                    " is not underdamped (< 1)");
    o.omega_d = o.omega_0 * std::sqrt(1 - o.zeta * o.zeta);
    return o;
}

double effective_mass(double mass_i, double mass_j) {
    return mass_i * mass_j / (mass_i + mass_j);
}

double damping_for_ratio(double stiffness, double effective_mass, double zeta) {
    return 2 * zeta * std::sqrt(stiffness * effective_mass);
}

double overlap(const ContactOscillator& o, double v0, double t) {
    return v0 / o.omega_d * std::exp(-o.beta * t) * std::sin(o.omega_d * t);
}

double overlap_rate(const ContactOscillator& o, double v0, double t) {
    return v0 * std::exp(-o.beta * t) *
           (std::cos(o.omega_d * t) - o.beta / o.omega_d * std::sin(o.omega_d * t));
}

CollisionOutcome unclamped_collision(const ContactOscillator& o) {
    return {std::exp(-std::numbers::pi * o.zeta / std::sqrt(1 - o.zeta * o.zeta)),
            std::numbers::pi / o.omega_d};
}

CollisionOutcome clamped_collision(const ContactOscillator& o) {
    // π − atan(B/A) on the branch (0, π): π − atan2(B, A) with B = 2βω_d ≥ 0.
    const double a = o.omega_0 * o.omega_0 - 2 * o.beta * o.beta;
    const double b = 2 * o.beta * o.omega_d;
    const double t_f = (std::numbers::pi - std::atan2(b, a)) / o.omega_d;
    return {-overlap_rate(o, 1.0, t_f), t_f};
}

double SlidingToRolling::coulomb_end() const {
    const double coulomb_slip = friction * mass * gravity / tangential_damping;  // 0 for c_t = ∞
    return std::max(0.0, initial_speed - coulomb_slip) / (3.5 * friction * gravity);
}

double SlidingToRolling::slip(double t) const {
    const double t1 = coulomb_end();
    if (t <= t1)
        return initial_speed - 3.5 * friction * gravity * t;
    if (std::isinf(tangential_damping))
        return 0;
    const double s1 = initial_speed - 3.5 * friction * gravity * t1;
    return s1 * std::exp(-3.5 * tangential_damping / mass * (t - t1));
}

}  // namespace viper::dem

// dem_analytic.hpp — exact solutions of the DEM contact model, for the verification tests.
//
// Collision of two bodies (or a body and a wall, m_eff = m) under the normal force of
// docs/dem.md, F = k ξ + c ξ̇, with no other force: the overlap obeys the damped oscillator
//     m_eff ξ̈ + c ξ̇ + k ξ = 0,   ξ(0) = 0, ξ̇(0) = v_0 (the approach speed),
// with ω_0 = √(k/m_eff), β = c/(2 m_eff), ζ = β/ω_0, ω_d = ω_0 √(1 − ζ²) (underdamped, ζ < 1):
//     ξ(t)  = (v_0/ω_d) e^(−βt) sin(ω_d t),
//     ξ̇(t) = v_0 e^(−βt) [cos(ω_d t) − (β/ω_d) sin(ω_d t)].
//
// Unclamped (the force may pull): contact ends when ξ returns to 0, at t_c = π/ω_d, and
//     e = −ξ̇(t_c)/v_0 = e^(−βπ/ω_d) = exp(−πζ/√(1 − ζ²)).
//
// Clamped (docs/dem.md: F_n = max(0, k ξ + c ξ̇)): the force first vanishes where
// k ξ + c ξ̇ = 0; with k = m_eff ω_0², c = 2 m_eff β this is
//     (ω_0² − 2β²) sin(ω_d t) + 2βω_d cos(ω_d t) = 0,
// whose root with ξ > 0, i.e. ω_d t in (0, π), is
//     t_f = [π − atan2(2βω_d, ω_0² − 2β²)]/ω_d
// (docs/physics.md; atan2 rather than atan(2βω_d/(ω_0² − 2β²)) keeps the branch for ζ > 1/√2,
// where the denominator is negative). Afterwards ξ̇ stays ξ̇(t_f) < 0 and k ξ + c ξ̇ only decreases,
// so the bodies separate force-free with e = −ξ̇(t_f)/v_0 (Schwager & Pöschel, Phys. Rev. E 78,
// 051304, 2008). The overlap at t_f is ξ(t_f) = −(c/k) ξ̇(t_f) > 0.
//
// Sliding → rolling of a solid sphere (I = 2/5 m R²) on a floor under gravity g, friction μ,
// tangential damper c_t (docs/dem.md Haff–Werner law), F_n = m g. Let s = v − ωR be the slip of
// the contact point (ω in the rolling sense). The friction force f at the contact changes
// m v by −f and I ω by f R, so m R v + I ω = m R v_0 is conserved whatever f is, giving
//     v = 5/7 v_0 + 2/7 s,   ωR = 5/7 v_0 − 5/7 s,   ds/dt = −(7/2) f/m.
// Coulomb phase (c_t s > μ m g): f = μ m g, s = v_0 − 7/2 μ g t, so v = v_0 − μ g t and
// ωR = 5/2 μ g t; with c_t → ∞ pure rolling v = 5/7 v_0 starts at t_r = 2 v_0/(7 μ g).
// With a finite c_t the Coulomb phase ends at s_1 = μ m g/c_t, t_1 = (v_0 − s_1)/(7/2 μ g), and
// the slip then decays viscously, s = s_1 exp(−7/2 (c_t/m)(t − t_1)).
#pragma once

#include <limits>

namespace viper::dem {

// The damped oscillator of one normal contact.
struct ContactOscillator {
    double omega_0 = 0;  // √(k/m_eff)
    double beta = 0;     // c/(2 m_eff)
    double zeta = 0;     // β/ω_0
    double omega_d = 0;  // ω_0 √(1 − ζ²)
};

// Requires k > 0, c ≥ 0, m_eff > 0 and ζ < 1 (else viper::Error).
ContactOscillator contact_oscillator(double stiffness, double damping, double effective_mass);
// m_i m_j / (m_i + m_j).
double effective_mass(double mass_i, double mass_j);
// The damper constant giving damping ratio ζ: c = 2 ζ √(k m_eff).
double damping_for_ratio(double stiffness, double effective_mass, double zeta);

// Overlap and its rate after first touch at t = 0 with approach speed v_0 (no clamping).
double overlap(const ContactOscillator& oscillator, double approach_speed, double t);
double overlap_rate(const ContactOscillator& oscillator, double approach_speed, double t);

struct CollisionOutcome {
    double restitution = 0;  // e = outgoing / incoming normal speed
    double duration = 0;     // from first touch to the end of the force
};
// F may become attractive: t_c = π/ω_d, e = exp(−πζ/√(1 − ζ²)).
CollisionOutcome unclamped_collision(const ContactOscillator& oscillator);
// F = max(0, k ξ + c ξ̇): t_f and e = −ξ̇(t_f)/v_0 as above.
CollisionOutcome clamped_collision(const ContactOscillator& oscillator);

// Sliding → rolling of a solid sphere released with speed v_0 and no spin (see above).
struct SlidingToRolling {
    double initial_speed = 0;  // v_0 > 0
    double friction = 0;       // μ > 0
    double gravity = 9.81;     // |g|
    double radius = 1;         // R
    double mass = 1;           // m (only with a finite c_t)
    double tangential_damping = std::numeric_limits<double>::infinity();  // c_t

    double rolling_speed() const { return 5.0 / 7.0 * initial_speed; }  // final v
    // End of the Coulomb phase: t_r = 2 v_0/(7 μ g) for c_t = ∞, else t_1.
    double coulomb_end() const;
    double slip(double t) const;                                                    // s = v − ωR
    double speed(double t) const { return rolling_speed() + 2.0 / 7.0 * slip(t); }  // v
    double spin(double t) const { return rolling_speed() - 5.0 / 7.0 * slip(t); }   // ωR
};

}  // namespace viper::dem

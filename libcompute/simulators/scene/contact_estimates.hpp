// contact_estimates.hpp — contact time and restitution of the linear spring-dashpot contact.
//
// For one contact of stiffness k (N/m), damper c (N·s/m) and effective mass
// m_eff = m_i m_j / (m_i + m_j) (m_eff = m_i against a wall), with the notation of
// docs/physics.md ("Exact solutions"):
//   ω_0 = √(k / m_eff), β = c / (2 m_eff), ζ = β / ω_0, ω_d = ω_0 √(1 − ζ²)
//   contact time t_c = π / ω_d, restitution e = exp(−π ζ / √(1 − ζ²))   (unclamped force)
// and, inversely, ζ = −ln e / √(π² + ln² e), c = 2 ζ √(k m_eff).
// An explicit integrator needs Δt ≤ t_c / 20 or so to resolve a contact; scenes warn above that.
// The clamped force (F_n ≥ 0) of docs/dem.md restitutes slightly more than the unclamped e.
#pragma once

namespace viper::scene {

struct ContactEstimate {
    double omega_0 = 0;       // undamped angular frequency (rad/s)
    double zeta = 0;          // damping ratio; ≥ 1: overdamped, no rebound
    double omega_d = 0;       // damped angular frequency (0 when overdamped)
    double contact_time = 0;  // π / ω_d (infinity when overdamped)
    double restitution = 0;   // unclamped coefficient of restitution (0 when overdamped)
};

// Requires k > 0, c ≥ 0, m_eff > 0 (else Error).
ContactEstimate estimate_contact(double stiffness, double damping, double effective_mass);
double contact_time(double stiffness, double damping, double effective_mass);
// The damper c that gives restitution e (0 < e ≤ 1) for this stiffness and effective mass.
double damping_for_restitution(double stiffness, double restitution, double effective_mass);
// Recommended largest time step, t_c / 20.
inline constexpr double kStepsPerContact = 20;

}  // namespace viper::scene

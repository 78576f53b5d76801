// contact_estimates.cpp — see contact_estimates.hpp.
#include "libcompute/simulators/scene/contact_estimates.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_analytic.hpp"

namespace viper::scene {

ContactEstimate estimate_contact(double k, double c, double m_eff) {
    if (!(k > 0) || !(c >= 0) || !(m_eff > 0)) {
        throw Error("estimate_contact: needs stiffness > 0, damping >= 0, effective mass > 0");
    }
    ContactEstimate e;
    e.omega_0 = std::sqrt(k / m_eff);
    e.zeta = c / (2 * m_eff) / e.omega_0;
    if (e.zeta >= 1) {  // overdamped: no rebound (dem_analytic covers underdamped contacts only)
        e.contact_time = std::numeric_limits<double>::infinity();
        return e;
    }
    // The oscillator and the unclamped solution of the DEM's analytic checks (dem_analytic.hpp).
    const auto oscillator = dem::contact_oscillator(k, c, m_eff);
    const auto collision = dem::unclamped_collision(oscillator);
    e.omega_d = oscillator.omega_d;
    e.contact_time = collision.duration;
    e.restitution = collision.restitution;
    return e;
}

double contact_time(double k, double c, double m_eff) {
    return estimate_contact(k, c, m_eff).contact_time;
}

double damping_for_restitution(double k, double restitution, double m_eff) {
    if (!(k > 0) || !(m_eff > 0) || !(restitution > 0 && restitution <= 1)) {
        throw Error(
            "damping_for_restitution: needs stiffness > 0, 0 < restitution <= 1, effective mass "
            "> 0");
    }
    const double log_e = std::log(restitution);
    const double zeta = -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
    return dem::damping_for_ratio(k, m_eff, zeta);
}

}  // namespace viper::scene

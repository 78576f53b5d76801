// contact_estimates.cpp — see contact_estimates.hpp.
#include "libcompute/simulators/scene/contact_estimates.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "libcompute/runtime/error.hpp"

namespace viper::scene {

ContactEstimate estimate_contact(double k, double c, double m_eff) {
    if (!(k > 0) || !(c >= 0) || !(m_eff > 0)) {
        throw Error("estimate_contact: needs stiffness > 0, damping >= 0, effective mass > 0");
    }
    ContactEstimate e;
    e.omega_0 = std::sqrt(k / m_eff);
    e.zeta = c / (2 * m_eff) / e.omega_0;
    if (e.zeta >= 1) {
        e.contact_time = std::numeric_limits<double>::infinity();
        return e;
    }
    const double root = std::sqrt(1 - e.zeta * e.zeta);
    e.omega_d = e.omega_0 * root;
    e.contact_time = std::numbers::pi / e.omega_d;
    e.restitution = std::exp(-std::numbers::pi * e.zeta / root);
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
    return 2 * zeta * std::sqrt(k * m_eff);
}

}  // namespace viper::scene

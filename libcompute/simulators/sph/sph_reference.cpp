#include "libcompute/simulators/sph/sph_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "broadphase/neighbour_reference.hpp"
#include "libcompute/runtime/error.hpp"

namespace viper::sph {

namespace {

// The constants of kernels/sph/smoothing_kernels.h, computed in the same order.
template <class Real>
struct KernelConstants {
    Real h, h2, poly6, poly6_gradient, spiky_gradient, viscosity_laplacian;
    explicit KernelConstants(Real length) {
        const Real pi = std::numbers::pi_v<Real>;
        const Real h3 = length * length * length;
        const Real h6 = h3 * h3;
        const Real h9 = h6 * h3;
        h = length;
        h2 = length * length;
        poly6 = Real(315) / (Real(64) * pi * h9);
        poly6_gradient = Real(-945) / (Real(32) * pi * h9);
        spiky_gradient = Real(-45) / (pi * h6);
        viscosity_laplacian = Real(45) / (pi * h6);
    }
};

// Distance to the nearer face of the (displaced) tank on each axis (kernels/sph/sph.cl,
// wall_distances). The corners are rounded to float first, as the device receives them.
template <class Real>
std::array<Real, 3> wall_distances(const Double3& centre, const Tank& tank) {
    std::array<Real, 3> d;
    for (int c = 0; c < 3; ++c) {
        const Real x = Real(centre[c]);
        d[c] =
            std::max(std::min(x - Real(float(tank.min[c])), Real(float(tank.max[c])) - x), Real(0));
    }
    return d;
}

}  // namespace

template <class Real>
SphReference<Real>::SphReference(const FluidParameters& fluid, std::vector<Double3> centres,
                                 std::vector<Vec> velocities)
    : fluid_(fluid),
      tank_(displaced_tank(fluid, boundary_)),
      centres_(std::move(centres)),
      velocities_(std::move(velocities)) {
    if (velocities_.size() != centres_.size())
        throw Error("SphReference: " + std::to_string(centres_.size()) + " centres but " +
                    std::to_string(velocities_.size()) + " velocities");
    const auto n = centres_.size();
    forces_.assign(n, Vec{});
    densities_.assign(n, Real(fluid_.rest_density));
    pressures_.assign(n, Real(0));
    neighbours_.assign(n, {});
}

template <class Real>
SphReference<Real> SphReference<Real>::from(const DataSet& data_set, std::string_view group) {
    const auto& fluid = data_set.group(group);
    std::vector<Double3> centres(fluid.size());
    std::vector<Vec> velocities(fluid.size());
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        centres[i] = dem::centre(fluid, i);
        const auto v = fluid.attribute("velocity").at<Float3>(i);
        velocities[i] = {Real(v.x), Real(v.y), Real(v.z)};
    }
    SphReference reference(fluid_parameters(data_set), std::move(centres), std::move(velocities));
    reference.set_boundary(read_moving_boundary(data_set.parameters()),
                           read_boundary_spring(data_set.parameters()));
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        const auto f = fluid.attribute("force").at<Float3>(i);
        reference.forces_[i] = {Real(f.x), Real(f.y), Real(f.z)};
        reference.densities_[i] = Real(fluid.attribute("density").at<float>(i));
        reference.pressures_[i] = Real(fluid.attribute("pressure").at<float>(i));
    }
    return reference;
}

template <class Real>
void SphReference<Real>::set_boundary(const MovingBoundary& boundary,
                                      const BoundarySpring& spring) {
    boundary_ = boundary;
    spring_ = spring;
    tank_ = displaced_tank(fluid_, boundary_);
}

template <class Real>
Real SphReference<Real>::pressure(Real density) const {
    const Real rest = Real(fluid_.rest_density);
    Real p;
    if (fluid_.equation_of_state == EquationOfState::IdealGas) {
        p = Real(fluid_.gas_constant) * (density - rest);
    } else {
        p = Real(fluid_.tait_stiffness) *
            (std::pow(density / rest, Real(fluid_.tait_exponent)) - Real(1));
    }
    return fluid_.clamp_negative_pressure ? std::max(p, Real(0)) : p;
}

template <class Real>
void SphReference<Real>::find_neighbours() {
    const std::vector<double> radii(centres_.size(), 0.5 * double(Real(fluid_.smoothing_length)));
    neighbours_ = reference::cell_list_neighbours(centres_, radii, 0.0);
}

template <class Real>
void SphReference<Real>::compute_densities() {
    const KernelConstants<Real> k(Real(fluid_.smoothing_length));
    const Real m = Real(fluid_.particle_mass);
    for (std::size_t i = 0; i < centres_.size(); ++i) {
        // Own term first: W(0) = poly6 · h⁶; then the mirror images behind the nearer face on
        // each axis (kernels/sph/sph.cl): the own image at 4 d_i², a neighbour's at r² + 4 d_i d_j.
        const auto poly6 = [&k](Real r2) {
            const Real w = std::max(k.h2 - r2, Real(0));
            return k.poly6 * w * w * w;
        };
        const auto wall = wall_distances<Real>(centres_[i], tank_);
        Real density = m * (k.poly6 * (k.h2 * k.h2 * k.h2));
        for (int c = 0; c < 3; ++c)
            density += m * poly6(Real(4) * wall[c] * wall[c]);
        for (const auto j : neighbours_[i]) {
            Real r2 = 0;
            for (int c = 0; c < 3; ++c) {
                const Real d = Real(centres_[i][c] - centres_[j][c]);
                r2 += d * d;
            }
            const auto wall_j = wall_distances<Real>(centres_[j], tank_);
            density += m * poly6(r2);
            for (int c = 0; c < 3; ++c)
                density += m * poly6(r2 + Real(4) * wall[c] * wall_j[c]);
        }
        densities_[i] = density;
        pressures_[i] = pressure(density);
    }
}

template <class Real>
void SphReference<Real>::compute_forces() {
    const KernelConstants<Real> k(Real(fluid_.smoothing_length));
    const Real m = Real(fluid_.particle_mass);
    const Real mu = Real(fluid_.viscosity);
    const Real sigma = Real(fluid_.surface_tension);
    const Real spiky = k.spiky_gradient * Real(fluid_.pressure_gradient_scale);
    for (std::size_t i = 0; i < centres_.size(); ++i) {
        const Real rho_i = densities_[i];
        const Real p_i = pressures_[i];
        const Vec& v_i = velocities_[i];
        Vec force{}, normal{};
        // Colour-field Laplacian, own term first: ∇²W_poly6(0) = poly6_gradient h² · 3h².
        Real laplacian = m / rho_i * (k.poly6_gradient * k.h2 * (Real(3) * k.h2));
        for (const auto j : neighbours_[i]) {
            Vec d;
            Real r2 = 0;
            for (int c = 0; c < 3; ++c) {
                d[c] = Real(centres_[i][c] - centres_[j][c]);
                r2 += d[c] * d[c];
            }
            const Real rho_j = densities_[j];
            const Real r = std::sqrt(r2);
            const Real inverse_r = r2 > Real(0) ? Real(1) / r : Real(0);
            const Real reach = std::max(k.h - r, Real(0));
            // Pressure, symmetric: −m² (p_i + p_j)/(ρ_i ρ_j) ∇W_spiky (docs/sph.md: Müller's
            // eq. 10 with the 1/2 gives ∇p/2).
            const Real pair_density = rho_i * rho_j;
            const Real pressure_scale = -(m * m) * (p_i + pressures_[j]) / pair_density *
                                        (spiky * reach * reach * inverse_r);
            // Viscosity (Müller eq. 14): μ m² (v_j − v_i)/(ρ_i ρ_j) ∇²W_visc.
            const Real viscosity_scale =
                mu * (m * m) / pair_density * (k.viscosity_laplacian * reach);
            const Real w = std::max(k.h2 - r2, Real(0));
            const Real colour = m / rho_j;
            for (int c = 0; c < 3; ++c) {
                force[c] += pressure_scale * d[c] + viscosity_scale * (velocities_[j][c] - v_i[c]);
                normal[c] += colour * (k.poly6_gradient * w * w) * d[c];
            }
            laplacian += colour * (k.poly6_gradient * w * (Real(3) * k.h2 - Real(7) * r2));
        }
        if (sigma > Real(0)) {
            const Real length =
                std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
            if (length >= Real(fluid_.surface_threshold)) {
                const Real scale = -(m / rho_i) * sigma * laplacian / length;
                for (int c = 0; c < 3; ++c)
                    force[c] += scale * normal[c];
            }
        }
        // Gravity, then the six penalty walls of the displaced tank, then the external force
        // (thesis §6.4 "push").
        const float boundary_velocity[3] = {boundary_.velocity.x, boundary_.velocity.y,
                                            boundary_.velocity.z};
        for (int c = 0; c < 3; ++c) {
            force[c] += m * Real(fluid_.gravity[c]);
            const Real x = Real(centres_[i][c]);
            const Real below =
                std::max(Real(fluid_.wall_distance) - (x - Real(float(tank_.min[c]))), Real(0));
            const Real above =
                std::max(Real(fluid_.wall_distance) - (Real(float(tank_.max[c])) - x), Real(0));
            // The dashpot damps only the approach to the walls, in their frame (sph.cl).
            const Real relative = v_i[c] - Real(boundary_velocity[c]);
            const Real approaching = below > Real(0)   ? std::min(relative, Real(0))
                                     : above > Real(0) ? std::max(relative, Real(0))
                                                       : Real(0);
            force[c] += m * (Real(fluid_.wall_stiffness) * (below - above) -
                             Real(fluid_.wall_damping) * approaching);
            force[c] += Real(float(fluid_.external_force[c]));
        }
        forces_[i] = force;
    }
}

template <class Real>
void SphReference<Real>::evaluate_forces() {
    find_neighbours();
    compute_densities();
    compute_forces();
}

template <class Real>
void SphReference<Real>::step() {
    const Real dt = Real(fluid_.dt);
    const Real kick = Real(0.5) * dt / Real(fluid_.particle_mass);
    for (std::size_t i = 0; i < centres_.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            velocities_[i][c] = velocities_[i][c] + kick * forces_[i][c];
            centres_[i][c] += double(dt * velocities_[i][c]);
        }
    // The walls move in the drift too, by the host arithmetic the simulator uses.
    advance(boundary_, spring_, static_cast<float>(fluid_.dt));
    tank_ = displaced_tank(fluid_, boundary_);
    evaluate_forces();
    for (std::size_t i = 0; i < centres_.size(); ++i)
        for (int c = 0; c < 3; ++c)
            velocities_[i][c] = velocities_[i][c] + kick * forces_[i][c];
}

template <class Real>
Double3 SphReference<Real>::momentum() const {
    Double3 total{};
    for (const auto& v : velocities_)
        for (int c = 0; c < 3; ++c)
            total[c] += fluid_.particle_mass * double(v[c]);
    return total;
}

template class SphReference<float>;
template class SphReference<double>;

}  // namespace viper::sph

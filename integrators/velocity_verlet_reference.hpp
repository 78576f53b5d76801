// velocity_verlet_reference.hpp — CPU reference of kernels/integrators/velocity_verlet.cl for
// one particle, in any floating-point type (the same update rules, written plainly, in the
// kernels' operation order: the kick factor 0.5 Δt / m first, I = 0.4 m R R). In float it gives
// the kernels' bits (tests/integrators/); the DEM reference integrates with it
// (libcompute/simulators/dem/dem_reference.cpp).
//
// Vec is any 3-vector with operator[] (std::array, Eigen::Vector3).
#pragma once

#include <array>

#include "integrators/compensated_sum.hpp"

namespace viper::reference {

template <class Real>
using Vector3 = std::array<Real, 3>;

// v += dt/2 F/m (verlet_advance_velocities).
template <class Vec, class Real>
void advance_velocity(Vec& v, const Vec& force, Real mass, Real dt) {
    const Real kick = Real(0.5) * dt / mass;
    for (int c = 0; c < 3; ++c)
        v[c] = v[c] + kick * force[c];
}

// v += dt/2 F/m; x += dt v with x the compensated pair (hi, lo) (verlet_advance_positions).
template <class Vec, class Real>
void advance_position(Vec& hi, Vec& lo, Vec& v, const Vec& force, Real mass, Real dt) {
    advance_velocity(v, force, mass, dt);
    for (int c = 0; c < 3; ++c)
        compensated_add(hi[c], lo[c], dt * v[c]);
}

// The same with a plain position x (the double "truth" of the references: x += dt v rounded).
template <class Vec, class Real>
void advance_position(Vec& x, Vec& v, const Vec& force, Real mass, Real dt) {
    advance_velocity(v, force, mass, dt);
    for (int c = 0; c < 3; ++c) {
        const Real d = dt * v[c];
        x[c] = x[c] + d;
    }
}

// w += dt/2 T/I for a solid sphere, I = 2/5 m R² (verlet_advance_angular_velocities).
template <class Vec, class Real>
void advance_angular_velocity(Vec& w, const Vec& torque, Real mass, Real radius, Real dt) {
    const Real inertia = Real(0.4) * mass * radius * radius;
    const Real kick = Real(0.5) * dt / inertia;
    for (int c = 0; c < 3; ++c)
        w[c] = w[c] + kick * torque[c];
}

}  // namespace viper::reference

// dem_reference.hpp — the CPU reference of the DEM of spheres, for verification only.
//
// A plain, readable C++ transcription of docs/dem.md: the Hooke contact with a clamped normal
// force and the Haff–Werner tangential force (docs/dem.md "Contact model"), the explicit velocity
// Verlet of LAMMPS nve/sphere (docs/dem.md "Time integration", steps 1–6; the kicks and drifts
// are the integrator's reference, integrators/velocity_verlet_reference.hpp) and the compensated
// float positions (docs/dem.md "Position precision"). The OpenCL simulator is tested against it,
// and the analytic tests (tests/simulators/dem/) test it against exact solutions. It is not a
// fast path: an O(n) uniform grid and per-sphere sorted neighbour lists, one thread.
//
// Real = float follows the device arithmetic: every quantity is float, positions are compensated
// pairs (hi, lo) advanced by TwoSum, relative positions are (hi_i − hi_j) + (lo_i − lo_j).
// Real = double is the "truth": plain double positions (lo stays 0), everything else double.
//
// Neighbour order (docs/dem.md: a gather in a fixed order): the force on sphere i is summed,
// starting from 0, over the spheres j ≠ i it touches in ascending j, then over the walls it
// touches in ascending wall index, then m g + F_ext is added as one term. The torque likewise.
// Every contact is evaluated once per sphere (so twice per pair, with exactly negated results:
// IEEE subtraction and the formulas below are antisymmetric), no atomics.
//
// Operation order follows the OpenCL kernels (kernels/dem/contact_model.h,
// kernels/integrators/velocity_verlet.cl): v += (0.5 Δt/m) F, I = 0.4 m R², half angle
// 0.5 |ω| Δt, so float results differ from the device only through sqrt/sin/cos and the
// summation order inside dot and cross products.
//
// Diagnostics are computed in double from the exact state (hi + lo), whatever Real is.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/particle/moving_boundary.hpp"

namespace viper::dem {

// Contact parameters of one material pair (dem_data.hpp combine), in Real.
template <class Real>
struct ReferencePair {
    Real stiffness = 0;           // k_n
    Real normal_damping = 0;      // c_n
    Real tangential_damping = 0;  // c_t
    Real friction = 0;            // μ
};

// The state of a DEM data set as structure-of-arrays in Real (docs/dem.md "Data layout").
template <class Real>
struct ReferenceSystem {
    using Vec3 = Eigen::Matrix<Real, 3, 1>;
    using Quat = Eigen::Quaternion<Real>;

    // ---- spheres (index i is element i of the sphere group) ----
    std::vector<Vec3> position;      // hi part (double: the whole centre)
    std::vector<Vec3> position_low;  // lo part (double: always 0)
    std::vector<Vec3> velocity;
    std::vector<Vec3> angular_velocity;
    std::vector<Quat> orientation;  // body → world, unit
    std::vector<Vec3> force;        // F of the last force evaluation
    std::vector<Vec3> torque;       // T of the last force evaluation
    std::vector<Real> radius;
    std::vector<Real> mass;
    std::vector<std::uint32_t> material;

    // ---- walls (infinite planes) ----
    std::vector<Vec3> wall_point;
    std::vector<Vec3> wall_normal;  // unit, into the domain
    std::vector<std::uint32_t> wall_material;
    // Every wall displaced by the moving boundary, which moves with its velocity (the same host
    // state and spring as the simulators, moving_boundary.hpp).
    MovingBoundary boundary;
    BoundarySpring spring;

    // ---- materials and parameters ----
    std::size_t material_count = 0;
    std::vector<ReferencePair<Real>> pairs;  // material_count², pairs[a * material_count + b]
    Real dt = 0;
    Vec3 gravity = Vec3::Zero();
    Vec3 external_force = Vec3::Zero();

    std::size_t size() const { return radius.size(); }
    std::size_t wall_count() const { return wall_point.size(); }
    const ReferencePair<Real>& pair(std::uint32_t a, std::uint32_t b) const {
        return pairs[a * material_count + b];
    }
    // Moment of inertia of the solid sphere i, I = 2/5 m R² (as the kernels: 0.4 m R R).
    Real inertia(std::size_t i) const { return Real(0.4) * mass[i] * radius[i] * radius[i]; }
    // x_i − x_j as docs/dem.md computes it: (hi_i − hi_j) + (lo_i − lo_j).
    Vec3 relative_position(std::size_t i, std::size_t j) const {
        return (position[i] - position[j]) + (position_low[i] - position_low[j]);
    }
    // The exact centre hi + lo in double.
    Eigen::Vector3d centre(std::size_t i) const {
        return position[i].template cast<double>() + position_low[i].template cast<double>();
    }
};

// Reads the spheres, walls, materials (pair table) and parameters of a DEM data set
// (dem_data.hpp layout). Throws viper::Error when a group, attribute or material is missing.
template <class Real>
ReferenceSystem<Real> load_reference(const DataSet& data_set, std::string_view spheres = kSpheres,
                                     std::string_view walls = kWalls);

// Writes every sphere and wall attribute back (group sizes must match, else Error). Double
// positions are split into (position, position_low) with split().
template <class Real>
void store_reference(const ReferenceSystem<Real>& system, DataSet& data_set,
                     std::string_view spheres = kSpheres, std::string_view walls = kWalls);

// ---- one contact (the pair evaluator; docs/dem.md "Contact model") ----
template <class Real>
struct ContactForce {
    typename ReferenceSystem<Real>::Vec3 force = ReferenceSystem<Real>::Vec3::Zero();   // on i
    typename ReferenceSystem<Real>::Vec3 torque = ReferenceSystem<Real>::Vec3::Zero();  // on i
    Real overlap = 0;  // ξ; the contact exists when > 0 (force and torque are 0 otherwise)
    // Centres at one point: ξ is measured (the guard sees it) but there is no normal, no force.
    bool coincident = false;
    bool touching() const { return overlap > 0 && !coincident; }
};
// The contact law for one contact, force and torque on i: `n` the unit normal from j to i,
// `overlap` ξ > 0, `v_rel` = v_i − v_j, `spin` = R_i ω_i + R_j ω_j (lever arms are the radii,
// as in LAMMPS). Other object types (LabSphere wedges and boundary) reuse it.
template <class Real>
ContactForce<Real> contact_law(const typename ReferenceSystem<Real>::Vec3& n, Real overlap,
                               const typename ReferenceSystem<Real>::Vec3& v_rel,
                               const typename ReferenceSystem<Real>::Vec3& spin, Real radius_i,
                               const ReferencePair<Real>& pair);
// Contact of sphere i with sphere j (force and torque on i). Coincident centres give no force
// but their full overlap R_i + R_j (coincident = true).
template <class Real>
ContactForce<Real> sphere_contact(const ReferenceSystem<Real>& system, std::size_t i,
                                  std::size_t j);
// Contact of sphere i with wall w.
template <class Real>
ContactForce<Real> wall_contact(const ReferenceSystem<Real>& system, std::size_t i, std::size_t w);

// ---- the integrator (docs/dem.md "Time integration") ----
// Steps 2–5: F = T = 0; sphere contacts (ascending j); wall contacts (ascending w); m g + F_ext.
template <class Real>
void compute_forces(ReferenceSystem<Real>& system);
// The force evaluation before the first step (= compute_forces), so F_0 and T_0 are defined.
template <class Real>
void prime(ReferenceSystem<Real>& system);
// One full step n → n+1 (steps 1–6). Requires forces of the current state (prime or step).
template <class Real>
void step(ReferenceSystem<Real>& system);
// The same with add_forces(system) called after step 5, before the closing half kick: the
// forces of other object types (LabSphere wedges, sinks), in the thesis program's order.
template <class Real>
void step(ReferenceSystem<Real>& system,
          const std::function<void(ReferenceSystem<Real>&)>& add_forces);

// ---- diagnostics (double, from the exact centres) ----
template <class Real>
double kinetic_energy(const ReferenceSystem<Real>& system);  // Σ ½ m v² + ½ I ω²
template <class Real>
double potential_energy(const ReferenceSystem<Real>& system);  // Σ −m g·x
// Σ ½ k_n ξ² over sphere pairs (each once) and sphere–wall contacts.
template <class Real>
double elastic_energy(const ReferenceSystem<Real>& system);
// max ξ / min(R_i, R_j) over all contacts (walls: ξ / R_i); 0 without contacts.
template <class Real>
double max_overlap_ratio(const ReferenceSystem<Real>& system);
template <class Real>
Eigen::Vector3d total_momentum(const ReferenceSystem<Real>& system);  // Σ m v
// Σ (m x × v + I ω) about the origin.
template <class Real>
Eigen::Vector3d total_angular_momentum(const ReferenceSystem<Real>& system);

}  // namespace viper::dem

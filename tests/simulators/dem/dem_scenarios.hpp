// dem_scenarios.hpp — DEM data sets for the verification tests, built through dem_data.hpp.
//
// Each builder takes a small options struct (defaults give the scene the tests use) and returns a
// complete DEM data set: parameters, materials, the sphere group "spheres" and the wall group
// "walls". They do not depend on the CPU reference, so the OpenCL-vs-reference tests reuse them.
// Random scenes are deterministic: std::mt19937_64 (specified by the standard) with our own
// uniform mapping, so every platform builds the same scene for a seed.
//
// Scenes keep walls exactly where the float data set stores them: sphere positions are placed
// relative to the float-rounded wall points, so an offset such as x = 1000 does not shift the
// contact geometry by half a float ulp (3e-5 at 1000, larger than the overlaps).
//
// Units are SI. Analytic scenes use R = 0.5 m, m = 1 kg, k = 1e5 N/m (overlaps ~0.4% of R);
// the large scenes use glass beads, R = 1 cm, ρ = 2500 kg/m³, k = 1e5 N/m (overlaps ~1e-3 R).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"

namespace viper::dem::scenarios {

// ---- analytic scenes (no gravity unless stated) ----

// Two spheres approaching along `axis` (sphere 0 on the +axis side, moving in −axis; sphere 1
// opposite) with relative normal speed `approach_speed` and zero total momentum. One material
// with k and c = 2ζ√(k m_eff). dt = t_f / steps_per_contact, t_f the clamped contact duration
// (dem_analytic.hpp) of the stored (float) k, c, m. The gap is set so that first touch happens
// at t = (steps_before_touch + touch_fraction)·dt exactly (with the stored dt and velocities);
// the contact point is at `offset`.
struct HeadOnOptions {
    Double3 offset{};
    Double3 axis{1, 0, 0};
    double radius_0 = 0.5, radius_1 = 0.5;
    double mass_0 = 1, mass_1 = 1;
    double stiffness = 1e5;
    double zeta = 0.05;
    double approach_speed = 1;
    int steps_per_contact = 50;
    int steps_before_touch = 4;
    double touch_fraction = 0.5;
};
DataSet head_on_collision(const HeadOnOptions& options = {});
// First touch time (steps_before_touch + touch_fraction)·dt with the stored dt.
double touch_time(const DataSet& data_set, int steps_before_touch, double touch_fraction);

// One sphere moving onto a wall through `offset` (the wall point) with unit normal `normal`,
// approach speed `approach_speed` at first touch; m_eff = m. Optional gravity of magnitude
// `gravity` along −normal ("dropped"): the start height accounts for it (velocity Verlet is exact
// for a constant force), so first touch still happens at (steps_before_touch + touch_fraction)·dt.
struct WallImpactOptions {
    Double3 offset{};
    Double3 normal{0, 1, 0};
    double radius = 0.5;
    double mass = 1;
    double stiffness = 1e5;
    double zeta = 0.05;
    double approach_speed = 1;
    double gravity = 0;
    int steps_per_contact = 50;
    int steps_before_touch = 4;
    double touch_fraction = 0.5;
};
DataSet wall_impact(const WallImpactOptions& options = {});

// A sphere resting on a floor (normal +y through `offset`) at its equilibrium overlap m g/k,
// sliding along +x with speed `speed` and no spin, gravity −g y. Coulomb regime: c_t is set so
// the viscous slip decay λ = 7/2 c_t/m gives λΔt = slip_decay_per_step (the explicit half-step
// damper is monotone for λΔt < 1), i.e. the Coulomb phase lasts until the slip is μ m g/c_t.
// dt = (π/ω_0)/steps_per_contact of the normal contact (m_eff = m); c_n for ζ = normal_zeta
// damps the small normal oscillation.
struct SlidingOptions {
    Double3 offset{};
    double radius = 0.5;
    double mass = 1;
    double stiffness = 1e5;
    double normal_zeta = 0.3;
    double friction = 0.3;
    double speed = 1;
    double gravity = 9.81;
    double slip_decay_per_step = 0.5;
    int steps_per_contact = 50;
};
DataSet sliding_sphere(const SlidingOptions& options = {});

// An undamped elastic gas: `count` spheres (c_n = c_t = μ = 0) on a jittered cubic lattice in a
// box of six walls around `offset`, random velocities |v| ≤ speed (fixed seed), gravity −g y.
// dt = (π/ω_0)/steps_per_contact of a sphere pair (m_eff = m/2).
struct ElasticGasOptions {
    std::size_t count = 27;
    Double3 offset{};
    double radius = 0.5;
    double mass = 1;
    double stiffness = 1e5;
    double spacing = 3;  // lattice spacing in radii (box: one spacing per sphere and side)
    double speed = 2;
    double gravity = 2;
    int steps_per_contact = 50;
    std::uint64_t seed = 7;
};
DataSet elastic_gas(const ElasticGasOptions& options = {});

// ---- large scenes (thousands of spheres, every contact branch) ----

// Two sphere materials assigned at random and a wall material (index 2, = material 0), so the
// pair table has distinct entries. Material 0: k, c_n = ζ·2√(k m/2), c_t = ζ_t·2√(k m/2)
// (m the mass of a sphere of `radius`), μ = friction; material 1: 2k, 1.5 c_n, 0.5 c_t, 2/3 μ.
// Spheres get random velocities, angular velocities and orientations.
struct SceneOptions {
    std::size_t count = 2000;
    std::uint64_t seed = 1;
    Double3 offset{};  // centre of the scene
    double radius = 0.01;
    double radius_ratio = 1;  // polydisperse: radii uniform in [radius / ratio, radius]
    double density = 2500;
    double stiffness = 1e5;
    double zeta = 0.2;
    double tangential_zeta = 0.5;
    double friction = 0.5;
    double packing = 0.3;           // volume fraction of the spheres in the box (random scenes)
    double contact_fraction = 0.5;  // random scenes: share of spheres placed touching another
    double max_overlap = 1e-3;      // initial overlaps up to this fraction of R_i + R_j
    double speed = 0.1;             // random velocities |v| ≤ speed
    double spin = 0.1;              // random angular velocities |ω| R ≤ spin
    Double3 gravity{0, -9.81, 0};
    // dt = (π/ω_0)/steps_per_contact for the stiffest, lightest pair: two spheres of
    // radius/radius_ratio of material 1.
    int steps_per_contact = 50;
    bool walls = true;  // random scenes: a box of six walls just around the spheres
};

// Random positions (rejection on a grid) at volume fraction `packing`; a share
// `contact_fraction` of the spheres is placed touching an earlier one with overlap up to
// max_overlap, so the scene starts with many contacts of random geometry. Random orientations.
DataSet random_scene(const SceneOptions& options = {});
// random_scene with radius_ratio 3 (radii in [R/3, R]).
DataSet polydisperse_scene(SceneOptions options = {});
// A face-centred cubic lattice (nearest neighbours at 2R(1 − max_overlap), jittered by
// max_overlap·R/4) of about `count` spheres (4 n³), the box walls pressing on the outer layer
// by max_overlap·R: 12 contacts per inner sphere.
DataSet dense_lattice_scene(const SceneOptions& options = {});
// One layer of spheres (radius R) on the floor of a box (area fraction 0.5), each at an overlap
// in (0, 2 max_overlap R] with the floor; a quarter placed touching a side wall or a tilted wall
// (normal (−1, 0.25, −1)/|·|, cutting the (x max, z max) corner), a share contact_fraction/2
// touching an earlier sphere: sphere–wall contacts of every orientation, plus pair contacts.
// The box top is 7R above the spheres.
DataSet wall_contact_scene(const SceneOptions& options = {});
// wall_contact_scene with the boundary in motion (moving_boundary.hpp): walls moving at
// (0.05, 0.02, -0.03) m/s, pulled by a spring of tau = 5e-4 s toward a target 3e-4 m away, so
// their velocity changes over the first hundred steps; the contacts see it in v_rel.
DataSet moving_walls_scene(const SceneOptions& options = {});

// ---- the verification scenes of the float-vs-double and kernel-vs-reference tests ----
// Random, dense-lattice, polydisperse and wall-contact scenes, near the origin and far from it;
// sizes keep the sanitizer build fast.
struct NamedScene {
    std::string name;
    std::function<DataSet(const SceneOptions&)> build;
    std::size_t count;
    Double3 offset;
};
const std::vector<NamedScene>& verification_scenes();
DataSet build(const NamedScene& scene);  // with count and offset applied

// ---- float-vs-double error model ----

// Bounds on |float − double| of every sphere after `steps` steps of a scene (both started from
// the same data set, forces primed), derived from its own parameters; for comparing a float
// implementation (the float CPU reference, or the OpenCL simulator) with the double reference.
//   F_ε = 2 k_max ε L: the force error of one contact, from the overlap error of compensated
//        positions: three roundings of ≤ ε L/2 ((hi_i − hi_j) + (lo_i − lo_j), its norm,
//        R_i + R_j) and the damper's (ε = 2^-24; L = 2 R_max, or the lever |x − p| of a tilted
//        wall).
//   a_ε = z F_ε / m_min with z = max_contacts: the acceleration error of one sphere.
// Errors grow at most linearly over ≤ 100 steps (≈ 2 contact durations, no new chaos):
//   velocity  δv ≤ 2.5 s Δt a_ε + 2 s ε v_max  (2.5: ωR responds with 2.5 F/m, also bounds |δω| R)
//   position  δx ≤ 2.5 (s Δt)² a_ε / 2 + s ε (Δt v_max + ½ ulp(|x|_max))  (TwoSum rounding)
//   force     δF ≤ z (F_ε + k_max δx + c_max δv),  torque δT ≤ R_max δF.
// v_max is twice the largest initial speed plus |g| s Δt. The measured errors of the scenes here
// are 10–300× below these bounds (dem_reference_precision_test.cpp).
struct FloatErrorBounds {
    double position = 0;  // m
    double velocity = 0;  // m/s, also for |δω| R
    double force = 0;     // N
    double torque = 0;    // N·m
};
FloatErrorBounds float_error_bounds(const DataSet& data_set, int steps, int max_contacts = 12);

}  // namespace viper::dem::scenarios

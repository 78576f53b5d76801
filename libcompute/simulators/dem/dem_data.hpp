// dem_data.hpp — builds DEM data sets with the layout of docs/dem.md.
//
// The one place that knows the DEM attribute names and types: scenes, tests, the CPU reference
// and the OpenCL simulator all create and read spheres, walls, materials and parameters
// through these functions and constants.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "libcompute/runtime/data/data_set.hpp"

namespace viper::dem {

inline constexpr const char* kSpheres = "spheres";  // default sphere group name
inline constexpr const char* kWalls = "walls";      // default wall group name
// The selection of the steering layer (thesis §6.1; libcompute/steering/operations.hpp): a UInt
// attribute, 1 for a selected object, on every group a user can select (spheres, LabSphere
// wedges and sinks, SPH particles), added when the group is built so that it is part of the
// initial state a reset restores. The viewer's halo shows it (viewer/render_settings.hpp).
inline constexpr const char* kSelected = "selected";

using Double3 = std::array<double, 3>;

struct Material {
    float density = 1000.f;          // ρ (kg/m³)
    float stiffness = 1e5f;          // k_n (N/m)
    float normal_damping = 0.f;      // c_n (N·s/m)
    float tangential_damping = 0.f;  // c_t (N·s/m)
    float friction = 0.f;            // μ
};

// Contact parameters of a pair of materials (docs/dem.md, pair rule).
struct PairParameters {
    float stiffness = 0;
    float normal_damping = 0;
    float tangential_damping = 0;
    float friction = 0;
};
PairParameters combine(const Material& a, const Material& b);

struct Sphere {
    Double3 position{};  // split into the compensated (position, position_low) pair
    Double3 velocity{};
    Double3 angular_velocity{};
    Quaternion orientation{};
    double radius = 0.5;
    double mass = 0;  // 0: from the material's density, m = 4/3 π R³ ρ
    std::uint32_t material = 0;
};

struct Wall {
    Double3 point{};
    Double3 normal{0, 1, 0};  // normalised on insertion
    std::uint32_t material = 0;
};

struct StepParameters {
    double dt = 1e-4;
    Double3 gravity{0, -9.81, 0};
    Double3 external_force{};
    Double3 domain_min{-1e30, -1e30, -1e30};
    Double3 domain_max{1e30, 1e30, 1e30};
};

// Adds the DEM parameters and the material attributes to `data_set`, and empty sphere and wall
// groups named kSpheres and kWalls. Returns the data set for chaining.
DataSet& make_dem_data_set(DataSet& data_set, const StepParameters& parameters = {});

ObjectGroup& add_sphere_group(DataSet& data_set, std::string name = kSpheres);
// Adds kSelected (UInt 0, a visualization buffer only) unless the group has it; returns it.
Attribute& add_selection_attribute(ObjectGroup& group);
// The object types that carry kSelected: sphere, wedge, sink, sph_particle (checkpoints written
// before the selection existed get it on loading, checkpoint.cpp).
bool is_selectable(ObjectType type);
ObjectGroup& add_wall_group(DataSet& data_set, std::string name = kWalls);

std::uint32_t add_material(DataSet& data_set, const Material& material);
Material material(const DataSet& data_set, std::uint32_t index);

// Appends a sphere; returns its index. Errors name the group and the invalid field.
std::size_t add_sphere(DataSet& data_set, const Sphere& sphere, std::string_view group = kSpheres);
std::size_t add_wall(DataSet& data_set, const Wall& wall, std::string_view group = kWalls);
// Six inward-facing walls of the box [min, max].
void add_box_walls(DataSet& data_set, const Double3& min, const Double3& max,
                   std::uint32_t material = 0, std::string_view group = kWalls);

// ---- the rules of a DEM data set (docs/dem.md, "Data layout") ----
// add_material, add_sphere and add_wall enforce them for what they add; validate_dem_data_set
// checks a whole data set that was not built through them (a checkpoint): dt > 0, finite
// vectors, domain_min < domain_max, the material rules, radius and mass > 0, finite positions
// (hi + lo), velocities, spins, orientations, forces and torques, non-zero wall normals and
// material indices in range. Error naming the data set, group, attribute, element and reason:
// "data set 'pour', group 'spheres', attribute 'radius', element 3: must be > 0 (got -0.5)".
void validate_dem_data_set(const DataSet& data_set, std::string_view spheres = kSpheres,
                           std::string_view walls = kWalls);
// The reason `value` breaks "> 0 and finite" / ">= 0 and finite" / "finite", or empty.
std::string positive_problem(double value);
std::string non_negative_problem(double value);
std::string finite_problem(std::span<const double> components);
// The reason `index` is no material of `count`, or empty.
std::string material_index_problem(std::uint32_t index, std::size_t count);

// The exact centre of sphere i: position + position_low in double.
Double3 centre(const ObjectGroup& spheres, std::size_t index);
// Splits a double into the compensated float pair (hi, lo) with hi + lo == value to ~2^-48.
std::array<float, 2> split(double value);

}  // namespace viper::dem

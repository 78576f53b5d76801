// labsphere_data.hpp — the LabSphere object groups of a DEM data set (thesis §7.1;
// docs/labsphere.md).
//
// Three additions to the DEM layout of docs/dem.md, each optional; a data set without them is a
// plain DEM data set and runs exactly as before (thesis §3.2: "none of the additional work is
// done if the new object type is not used"):
//
//   double-sphere boundary  parameters double_sphere_centre (Float3), double_sphere_inner_radius,
//                           double_sphere_outer_radius (Float), double_sphere_material (UInt):
//                           spheres stay between the two surfaces (DEM contact on each)
//   wedges                  group "wedges" (type wedge): corner_a, corner_b, corner_c, normal
//                           (Float3, normal = unit (b − a) × (c − a), derived), material (UInt);
//                           immobile two-sided triangles
//   sinks                   group "sinks" (type sink): position (Float3), radius, strength, range
//                           (Float), captured_count (UInt, written by the device); spheres get a
//                           UInt attribute "captured" (0: free, k + 1: captured by sink k)
//
// As dem_data.hpp, the one place that knows these names.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"

namespace viper::labsphere {

using dem::Double3;

inline constexpr const char* kWedges = "wedges";
inline constexpr const char* kSinks = "sinks";
inline constexpr const char* kCaptured = "captured";  // sphere attribute
inline constexpr const char* kBoundaryCentre = "double_sphere_centre";
inline constexpr const char* kBoundaryInner = "double_sphere_inner_radius";
inline constexpr const char* kBoundaryOuter = "double_sphere_outer_radius";
inline constexpr const char* kBoundaryMaterial = "double_sphere_material";

// Spheres are kept in inner_radius + R <= |x − centre| <= outer_radius − R.
struct DoubleSphere {
    Double3 centre{};
    double inner_radius = 0;  // 0: no inner surface
    double outer_radius = 1;
    std::uint32_t material = 0;
};

// A triangle; only its part inside the outer boundary sphere is reachable (thesis §7.1, fig. 27).
struct Wedge {
    Double3 a{}, b{}, c{};
    std::uint32_t material = 0;
};

// Penetrable attractor: force strength / d² towards the centre for radius <= d < range; a sphere
// whose centre comes closer than radius is captured for good.
struct Sink {
    Double3 position{};
    double radius = 1;    // capture radius (> 0)
    double strength = 0;  // N·m²
    double range = 0;     // attraction acts for d < range (>= radius)
};

// Adds (or replaces) the double-sphere boundary parameters. Error unless
// 0 <= inner_radius < outer_radius and the material exists.
void set_double_sphere_boundary(DataSet& data_set, const DoubleSphere& boundary);
bool has_double_sphere_boundary(const DataSet& data_set);
DoubleSphere double_sphere_boundary(const DataSet& data_set);  // Error if absent

// Append one object, creating the group on first use; return its index. Errors name the group,
// the element and the invalid field (degenerate triangle, radius <= 0, range < radius, ...).
std::size_t add_wedge(DataSet& data_set, const Wedge& wedge);
std::size_t add_sink(DataSet& data_set, const Sink& sink, std::string_view spheres = dem::kSpheres);

// The rules above for the objects already in a data set (a loaded checkpoint's), and every
// sphere's "captured" naming an existing sink. Error naming the group, element and field.
void validate_labsphere(const DataSet& data_set, std::string_view spheres = dem::kSpheres);

// True when the data set has any LabSphere object: the simulator then runs their steps.
bool has_labsphere_objects(const DataSet& data_set);
std::size_t wedge_count(const DataSet& data_set);
std::size_t sink_count(const DataSet& data_set);

// From the host attributes (after DemSimulator::copy_to_host): captured spheres per sink, and
// the spheres not yet captured.
std::vector<std::uint32_t> captured_counts(const DataSet& data_set);
std::size_t free_sphere_count(const DataSet& data_set, std::string_view spheres = dem::kSpheres);

}  // namespace viper::labsphere

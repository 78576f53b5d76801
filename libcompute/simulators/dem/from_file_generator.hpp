// from_file_generator.hpp — the "from_file" generator of a DEM scene group (docs/scene-format.md):
// spheres at the positions of a particle file (scene/particle_files.hpp), with the file's radii,
// velocities and angular velocities when it has them.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/scene/generators.hpp"
#include "libcompute/simulators/scene/json_reader.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace viper::dem {

// The keys of the generator besides the common ones: "file" (required; relative paths are
// relative to the scene file's folder) and "format" (default: from the file's extension).
inline const std::vector<std::string> kFromFileKeys = {"file", "format"};

// Reads the generator's file and makes one sphere per particle, in file order, through
// `make_sphere(centre, radius)` (the group's material and the generator's velocities), then
// puts in the file's velocities and angular velocities where it has them. A file without radii
// takes the group's `radius` (sampled from `radius_random`); Error at `group` when there is
// none. Every centre must lie in `domain` when there is one. Errors name the scene path, the
// particle file and its line.
std::vector<Sphere> spheres_from_file(
    const scene::JsonNode& group, const scene::JsonNode& generator,
    const std::optional<scene::Region>& domain,
    const std::optional<scene::RadiusRange>& group_radius, scene::Random& radius_random,
    const std::function<Sphere(const Double3& centre, double radius)>& make_sphere,
    scene::GeneratorReport& report);

}  // namespace viper::dem

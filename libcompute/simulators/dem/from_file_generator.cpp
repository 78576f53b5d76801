// from_file_generator.cpp — see from_file_generator.hpp.
#include "libcompute/simulators/dem/from_file_generator.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "libcompute/simulators/scene/particle_files.hpp"

namespace viper::dem {

namespace {

// The data set stores floats: a larger value would become infinite.
bool fits_float(const Double3& v) {
    constexpr auto kMax = static_cast<double>(std::numeric_limits<float>::max());
    return std::abs(v[0]) <= kMax && std::abs(v[1]) <= kMax && std::abs(v[2]) <= kMax;
}

}  // namespace

std::vector<Sphere> spheres_from_file(
    const scene::JsonNode& group, const scene::JsonNode& generator,
    const std::optional<scene::Region>& domain,
    const std::optional<scene::RadiusRange>& group_radius, scene::Random& radius_random,
    const std::function<Sphere(const Double3& centre, double radius)>& make_sphere,
    scene::GeneratorReport& report) {
    const scene::JsonNode file_node = generator.at("file");
    const std::filesystem::path name = file_node.string();
    if (name.empty()) {
        file_node.fail("must not be empty");
    }
    std::optional<scene::ParticleFileFormat> format;
    if (const auto format_node = generator.find("format")) {
        format = scene::at_node(*format_node, [&] {
            return scene::particle_file_format_from_string(format_node->string());
        });
    }
    // Relative to the scene file, so a scene and its particle file move together.
    const std::filesystem::path path =
        name.is_absolute() ? name : std::filesystem::path(generator.source()).parent_path() / name;
    const scene::ParticleFile file =
        scene::at_node(file_node, [&] { return scene::read_particle_file(path, format); });
    if (file.radii.empty() && !group_radius) {
        group.fail("the particle file '" + path.string() +
                   "' has no radii: give the group a \"radius\"");
    }
    std::vector<Sphere> spheres;
    spheres.reserve(file.positions.size());
    for (std::size_t i = 0; i < file.positions.size(); ++i) {
        const Double3& centre = file.positions[i];
        const auto refuse = [&](const std::string& what, const Double3& value) {
            file_node.fail("'" + path.string() + "': particle " + std::to_string(i + 1) + ": " +
                           what + " " + scene::text(value) + " does not fit a float");
        };
        if (!fits_float(centre)) {
            refuse("the position", centre);
        }
        if (!file.velocities.empty() && !fits_float(file.velocities[i])) {
            refuse("the velocity", file.velocities[i]);
        }
        if (!file.angular_velocities.empty() && !fits_float(file.angular_velocities[i])) {
            refuse("the angular velocity", file.angular_velocities[i]);
        }
        if (domain) {
            for (int axis = 0; axis < 3; ++axis) {
                if (centre[axis] < domain->min[axis] || centre[axis] > domain->max[axis]) {
                    file_node.fail("'" + path.string() + "': particle " + std::to_string(i + 1) +
                                   " at " + scene::text(centre) + " lies outside the domain " +
                                   scene::text(domain->min) + " – " + scene::text(domain->max));
                }
            }
        }
        // Rounded to the float the data set stores, as the other generators' radii, so the
        // overlap checks see the radii the simulation sees.
        const double radius = file.radii.empty()
                                  ? group_radius->sample(radius_random)
                                  : static_cast<double>(static_cast<float>(file.radii[i]));
        Sphere sphere = make_sphere(centre, radius);
        if (!file.velocities.empty()) {
            sphere.velocity = file.velocities[i];
        }
        if (!file.angular_velocities.empty()) {
            sphere.angular_velocity = file.angular_velocities[i];
        }
        spheres.push_back(sphere);
    }
    report.requested = spheres.size();
    return spheres;
}

}  // namespace viper::dem

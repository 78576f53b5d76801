#include "libcompute/simulators/dem/dem_data.hpp"

#include <cmath>
#include <numbers>

#include "libcompute/runtime/error.hpp"

namespace viper::dem {

namespace {

float harmonic_mean(float a, float b) {
    return a + b == 0.f ? 0.f : 2.f * a * b / (a + b);
}

Float3 to_float3(const Double3& v) {
    return Float3{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

constexpr BufferFlags kSim = BufferFlags::Simulation;
constexpr BufferFlags kSimViz = BufferFlags::Simulation | BufferFlags::Visualization;

}  // namespace

PairParameters combine(const Material& a, const Material& b) {
    return {harmonic_mean(a.stiffness, b.stiffness),
            harmonic_mean(a.normal_damping, b.normal_damping),
            harmonic_mean(a.tangential_damping, b.tangential_damping),
            std::min(a.friction, b.friction)};
}

std::array<float, 2> split(double value) {
    // volatile: GCC 12 -O3 was seen to fold value - double(float(value)) to 0 when this is
    // inlined next to its twin (DemData.AddSphereKeepsTheLowPart guards it).
    const volatile float hi = static_cast<float>(value);
    return {hi, static_cast<float>(value - static_cast<double>(hi))};
}

DataSet& make_dem_data_set(DataSet& data_set, const StepParameters& p) {
    auto& parameters = data_set.parameters();
    parameters.add("dt", static_cast<float>(p.dt), kSim);
    parameters.add("gravity", to_float3(p.gravity), kSim);
    parameters.add("external_force", to_float3(p.external_force), kSim);
    parameters.add("domain_min", to_float3(p.domain_min));
    parameters.add("domain_max", to_float3(p.domain_max));
    auto& materials = data_set.materials();
    const Material defaults;
    materials.add_attribute("density", ElementType::Float, defaults.density);
    materials.add_attribute("stiffness", ElementType::Float, defaults.stiffness);
    materials.add_attribute("normal_damping", ElementType::Float, defaults.normal_damping);
    materials.add_attribute("tangential_damping", ElementType::Float, defaults.tangential_damping);
    materials.add_attribute("friction", ElementType::Float, defaults.friction);
    add_sphere_group(data_set);
    add_wall_group(data_set);
    return data_set;
}

ObjectGroup& add_sphere_group(DataSet& data_set, std::string name) {
    auto& spheres = data_set.add_group(std::move(name), ObjectType::Sphere);
    spheres.add_attribute("position", ElementType::Float3, Float3{}, kSimViz);
    spheres.add_attribute("position_low", ElementType::Float3, Float3{}, kSim);
    spheres.add_attribute("velocity", ElementType::Float3, Float3{}, kSimViz);
    spheres.add_attribute("angular_velocity", ElementType::Float3, Float3{}, kSim);
    spheres.add_attribute("orientation", ElementType::Quaternion, Quaternion{}, kSimViz);
    spheres.add_attribute("force", ElementType::Float3, Float3{}, kSim);
    spheres.add_attribute("torque", ElementType::Float3, Float3{}, kSim);
    spheres.add_attribute("radius", ElementType::Float, 0.5f, kSimViz);
    spheres.add_attribute("mass", ElementType::Float, 1.f, kSim);
    spheres.add_attribute("material", ElementType::UInt, 0u, kSimViz);
    spheres.add_attribute("max_overlap", ElementType::Float, 0.f, kSim);
    // position/position_low form one value: lock them together.
    spheres.share_mutex({"position", "position_low"});
    return spheres;
}

ObjectGroup& add_wall_group(DataSet& data_set, std::string name) {
    auto& walls = data_set.add_group(std::move(name), ObjectType::Plane);
    walls.add_attribute("point", ElementType::Float3, Float3{}, kSimViz);
    walls.add_attribute("normal", ElementType::Float3, Float3{0, 1, 0}, kSimViz);
    walls.add_attribute("material", ElementType::UInt, 0u, kSim);
    return walls;
}

std::uint32_t add_material(DataSet& data_set, const Material& m) {
    if (!(m.density > 0) || !(m.stiffness >= 0) || !(m.normal_damping >= 0) ||
        !(m.tangential_damping >= 0) || !(m.friction >= 0))
        throw Error("material: density must be > 0 and stiffness, damping and friction >= 0");
    auto& materials = data_set.materials();
    const auto index = materials.add_objects(1);
    materials.attribute("density").set(index, m.density);
    materials.attribute("stiffness").set(index, m.stiffness);
    materials.attribute("normal_damping").set(index, m.normal_damping);
    materials.attribute("tangential_damping").set(index, m.tangential_damping);
    materials.attribute("friction").set(index, m.friction);
    return static_cast<std::uint32_t>(index);
}

Material material(const DataSet& data_set, std::uint32_t index) {
    const auto& materials = data_set.materials();
    if (index >= materials.size())
        throw Error("material index " + std::to_string(index) + " out of range (" +
                    std::to_string(materials.size()) + " materials)");
    return {materials.attribute("density").at<float>(index),
            materials.attribute("stiffness").at<float>(index),
            materials.attribute("normal_damping").at<float>(index),
            materials.attribute("tangential_damping").at<float>(index),
            materials.attribute("friction").at<float>(index)};
}

std::size_t add_sphere(DataSet& data_set, const Sphere& s, std::string_view group_name) {
    auto& spheres = data_set.group(group_name);
    const auto prefix =
        "group '" + std::string(group_name) + "': sphere " + std::to_string(spheres.size()) + ": ";
    if (!(s.radius > 0))
        throw Error(prefix + "radius must be > 0");
    if (s.material >= data_set.materials().size())
        throw Error(prefix + "material " + std::to_string(s.material) + " does not exist (" +
                    std::to_string(data_set.materials().size()) + " materials)");
    double mass = s.mass;
    if (mass == 0) {
        mass = 4.0 / 3.0 * std::numbers::pi * s.radius * s.radius * s.radius *
               material(data_set, s.material).density;
    }
    if (!(mass > 0))
        throw Error(prefix + "mass must be > 0");
    for (const double v : s.position)
        if (!std::isfinite(v))
            throw Error(prefix + "position must be finite");

    const auto index = spheres.add_objects(1);
    Float3 hi, lo;
    float* hi_parts[3] = {&hi.x, &hi.y, &hi.z};
    float* lo_parts[3] = {&lo.x, &lo.y, &lo.z};
    for (int c = 0; c < 3; ++c) {
        const auto [h, l] = split(s.position[c]);
        *hi_parts[c] = h;
        *lo_parts[c] = l;
    }
    spheres.attribute("position").set(index, hi);
    spheres.attribute("position_low").set(index, lo);
    spheres.attribute("velocity").set(index, to_float3(s.velocity));
    spheres.attribute("angular_velocity").set(index, to_float3(s.angular_velocity));
    spheres.attribute("orientation").set(index, s.orientation);
    spheres.attribute("radius").set(index, static_cast<float>(s.radius));
    spheres.attribute("mass").set(index, static_cast<float>(mass));
    spheres.attribute("material").set(index, s.material);
    return index;
}

std::size_t add_wall(DataSet& data_set, const Wall& w, std::string_view group_name) {
    auto& walls = data_set.group(group_name);
    const double length = std::hypot(w.normal[0], w.normal[1], w.normal[2]);
    if (!(length > 0))
        throw Error("group '" + std::string(group_name) + "': wall " +
                    std::to_string(walls.size()) + ": normal must not be zero");
    if (w.material >= data_set.materials().size())
        throw Error("group '" + std::string(group_name) + "': wall " +
                    std::to_string(walls.size()) + ": material " + std::to_string(w.material) +
                    " does not exist");
    const auto index = walls.add_objects(1);
    walls.attribute("point").set(index, to_float3(w.point));
    walls.attribute("normal").set(
        index, to_float3({w.normal[0] / length, w.normal[1] / length, w.normal[2] / length}));
    walls.attribute("material").set(index, w.material);
    return index;
}

void add_box_walls(DataSet& data_set, const Double3& min, const Double3& max,
                   std::uint32_t material, std::string_view group) {
    for (int axis = 0; axis < 3; ++axis) {
        Double3 normal{};
        normal[axis] = 1;
        add_wall(data_set, {min, normal, material}, group);
        normal[axis] = -1;
        add_wall(data_set, {max, normal, material}, group);
    }
}

Double3 centre(const ObjectGroup& spheres, std::size_t index) {
    const auto& hi = spheres.attribute("position").at<Float3>(index);
    const auto& lo = spheres.attribute("position_low").at<Float3>(index);
    return {double(hi.x) + double(lo.x), double(hi.y) + double(lo.y), double(hi.z) + double(lo.z)};
}

}  // namespace viper::dem

#include "libcompute/simulators/dem/dem_data.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <type_traits>
#include <variant>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/particle/moving_boundary.hpp"

namespace viper::dem {

namespace {

float harmonic_mean(float a, float b) {
    return a + b == 0.f ? 0.f : 2.f * a * b / (a + b);
}

Float3 to_float3(const Double3& v) {
    return Float3{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

std::string text(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

// The material fields with their rule, in the order of the attributes.
struct MaterialRule {
    const char* attribute;
    float Material::*field;
    bool positive;  // else >= 0
};
constexpr MaterialRule kMaterialRules[] = {
    {"density", &Material::density, true},
    {"stiffness", &Material::stiffness, false},
    {"normal_damping", &Material::normal_damping, false},
    {"tangential_damping", &Material::tangential_damping, false},
    {"friction", &Material::friction, false}};

std::string material_problem(const MaterialRule& rule, double value) {
    return rule.positive ? positive_problem(value) : non_negative_problem(value);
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
    add_moving_boundary_parameters(parameters);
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
    add_selection_attribute(spheres);
    // position/position_low form one value: lock them together.
    spheres.share_mutex({"position", "position_low"});
    return spheres;
}

Attribute& add_selection_attribute(ObjectGroup& group) {
    if (group.has_attribute(kSelected))
        return group.attribute(kSelected);
    return group.add_attribute(kSelected, ElementType::UInt, 0u, BufferFlags::Visualization);
}

bool is_selectable(ObjectType type) {
    return type == ObjectType::Sphere || type == ObjectType::Wedge || type == ObjectType::Sink ||
           type == ObjectType::SphParticle;
}

ObjectGroup& add_wall_group(DataSet& data_set, std::string name) {
    auto& walls = data_set.add_group(std::move(name), ObjectType::Plane);
    walls.add_attribute("point", ElementType::Float3, Float3{}, kSimViz);
    walls.add_attribute("normal", ElementType::Float3, Float3{0, 1, 0}, kSimViz);
    walls.add_attribute("material", ElementType::UInt, 0u, kSim);
    return walls;
}

std::string positive_problem(double value) {
    return value > 0 && std::isfinite(value) ? "" : "must be > 0 (got " + text(value) + ")";
}

std::string non_negative_problem(double value) {
    return value >= 0 && std::isfinite(value) ? "" : "must be >= 0 (got " + text(value) + ")";
}

std::string finite_problem(std::span<const double> components) {
    bool finite = true;
    std::string got = "[";
    for (std::size_t c = 0; c < components.size(); ++c) {
        finite = finite && std::isfinite(components[c]);
        got += (c == 0 ? "" : ", ") + text(components[c]);
    }
    return finite ? "" : "must be finite (got " + got + "])";
}

std::string material_index_problem(std::uint32_t index, std::size_t count) {
    return index < count ? ""
                         : "material " + std::to_string(index) + " does not exist (" +
                               std::to_string(count) + " materials)";
}

std::uint32_t add_material(DataSet& data_set, const Material& m) {
    for (const MaterialRule& rule : kMaterialRules)
        if (const auto problem = material_problem(rule, m.*rule.field); !problem.empty())
            throw Error("material: " + std::string(rule.attribute) + " " + problem +
                        " (density must be > 0 and stiffness, damping and friction >= 0)");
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
    if (const auto problem = positive_problem(s.radius); !problem.empty())
        throw Error(prefix + "radius " + problem);
    if (const auto problem = material_index_problem(s.material, data_set.materials().size());
        !problem.empty())
        throw Error(prefix + problem);
    double mass = s.mass;
    if (mass == 0) {
        mass = 4.0 / 3.0 * std::numbers::pi * s.radius * s.radius * s.radius *
               material(data_set, s.material).density;
    }
    if (const auto problem = positive_problem(mass); !problem.empty())
        throw Error(prefix + "mass " + problem);
    if (const auto problem = finite_problem(s.position); !problem.empty())
        throw Error(prefix + "position " + problem);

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
    if (const auto problem = material_index_problem(w.material, data_set.materials().size());
        !problem.empty())
        throw Error("group '" + std::string(group_name) + "': wall " +
                    std::to_string(walls.size()) + ": " + problem);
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

namespace {

std::vector<double> components(const Value& value) {
    return std::visit(
        [](const auto& v) -> std::vector<double> {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, float>)
                return {double(v)};
            else if constexpr (std::is_same_v<T, Float3>)
                return {double(v.x), double(v.y), double(v.z)};
            else if constexpr (std::is_same_v<T, Quaternion>)
                return {double(v.x), double(v.y), double(v.z), double(v.w)};
            else
                return {};
        },
        value);
}

// Throws for the first element of `group` breaking a rule, naming where.
class Validator {
  public:
    explicit Validator(const DataSet& set) : set_(set) {}

    [[noreturn]] void fail(std::string_view group, std::string_view attribute,
                           std::optional<std::size_t> element, const std::string& problem) const {
        std::string where = "data set '" + set_.name() + "', ";
        where += group.empty() ? std::string("parameters") : "group '" + std::string(group) + "'";
        where += ", attribute '" + std::string(attribute) + "'";
        if (element)
            where += ", element " + std::to_string(*element);
        throw Error(where + ": " + problem);
    }
    void finite(const ObjectGroup& group, const char* attribute) const {
        const auto& a = group.attribute(attribute);
        for (std::size_t i = 0; i < a.size(); ++i)
            if (const auto problem = finite_problem(components(a.get(i))); !problem.empty())
                fail(group.name(), attribute, i, problem);
    }
    void positive(const ObjectGroup& group, const char* attribute) const {
        const auto& a = group.attribute(attribute);
        for (std::size_t i = 0; i < a.size(); ++i)
            if (const auto problem = positive_problem(a.at<float>(i)); !problem.empty())
                fail(group.name(), attribute, i, problem);
    }
    void material_indices(const ObjectGroup& group) const {
        const auto& a = group.attribute("material");
        for (std::size_t i = 0; i < a.size(); ++i)
            if (const auto problem =
                    material_index_problem(a.at<std::uint32_t>(i), set_.materials().size());
                !problem.empty())
                fail(group.name(), "material", i, problem);
    }

  private:
    const DataSet& set_;
};

}  // namespace

void validate_dem_data_set(const DataSet& set, std::string_view spheres_name,
                           std::string_view walls_name) {
    const Validator check(set);
    const auto& parameters = set.parameters();
    if (const auto problem = positive_problem(parameters.as<float>("dt")); !problem.empty())
        check.fail("", "dt", std::nullopt, problem);
    for (const char* vector : {"gravity", "external_force", "domain_min", "domain_max"})
        if (const auto problem = finite_problem(components(parameters.value(vector)));
            !problem.empty())
            check.fail("", vector, std::nullopt, problem);
    if (const auto boundary = moving_boundary_problem(parameters); !boundary.problem.empty())
        check.fail("", boundary.parameter, std::nullopt, boundary.problem);
    const auto lower = parameters.as<Float3>("domain_min"),
               upper = parameters.as<Float3>("domain_max");
    if (!(lower.x < upper.x && lower.y < upper.y && lower.z < upper.z))
        check.fail("", "domain_max", std::nullopt,
                   "must be greater than domain_min in every component");

    const auto& materials = set.materials();
    for (const MaterialRule& rule : kMaterialRules)
        for (std::size_t i = 0; i < materials.size(); ++i)
            if (const auto problem =
                    material_problem(rule, materials.attribute(rule.attribute).at<float>(i));
                !problem.empty())
                check.fail("materials", rule.attribute, i, problem);

    const auto& spheres = set.group(spheres_name);
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const Double3 x = centre(spheres, i);
        if (const auto problem = finite_problem(x); !problem.empty())
            check.fail(spheres.name(), "position", i, problem + " (position + position_low)");
    }
    for (const char* attribute :
         {"velocity", "angular_velocity", "orientation", "force", "torque", "max_overlap"})
        check.finite(spheres, attribute);
    check.positive(spheres, "radius");
    check.positive(spheres, "mass");
    check.material_indices(spheres);

    const auto& walls = set.group(walls_name);
    check.finite(walls, "point");
    check.finite(walls, "normal");
    const auto& normal = walls.attribute("normal");
    for (std::size_t i = 0; i < walls.size(); ++i) {
        const auto n = normal.at<Float3>(i);
        if (!(n.x * n.x + n.y * n.y + n.z * n.z > 0))
            check.fail(walls.name(), "normal", i, "must not be zero");
    }
    check.material_indices(walls);
}

}  // namespace viper::dem

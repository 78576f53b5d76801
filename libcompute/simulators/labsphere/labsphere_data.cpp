#include "libcompute/simulators/labsphere/labsphere_data.hpp"

#include <algorithm>
#include <cmath>

#include "libcompute/runtime/error.hpp"

namespace viper::labsphere {

namespace {

constexpr BufferFlags kSim = BufferFlags::Simulation;
constexpr BufferFlags kSimViz = BufferFlags::Simulation | BufferFlags::Visualization;

Float3 to_float3(const Double3& v) {
    return Float3{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

bool finite(const Double3& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

void require_material(const DataSet& data_set, std::uint32_t material, const std::string& prefix) {
    if (material >= data_set.materials().size())
        throw Error(prefix + "material " + std::to_string(material) + " does not exist (" +
                    std::to_string(data_set.materials().size()) + " materials)");
}

ObjectGroup& wedge_group(DataSet& data_set) {
    if (data_set.has_group(kWedges))
        return data_set.group(kWedges);
    auto& wedges = data_set.add_group(kWedges, ObjectType::Wedge);
    wedges.add_attribute("corner_a", ElementType::Float3, Float3{}, kSimViz);
    wedges.add_attribute("corner_b", ElementType::Float3, Float3{}, kSimViz);
    wedges.add_attribute("corner_c", ElementType::Float3, Float3{}, kSimViz);
    wedges.add_attribute("normal", ElementType::Float3, Float3{0, 0, 1}, kSim);
    wedges.add_attribute("material", ElementType::UInt, 0u, kSim);
    dem::add_selection_attribute(wedges);
    return wedges;
}

ObjectGroup& sink_group(DataSet& data_set) {
    if (data_set.has_group(kSinks))
        return data_set.group(kSinks);
    auto& sinks = data_set.add_group(kSinks, ObjectType::Sink);
    sinks.add_attribute("position", ElementType::Float3, Float3{}, kSimViz);
    sinks.add_attribute("radius", ElementType::Float, 1.f, kSimViz);
    sinks.add_attribute("strength", ElementType::Float, 0.f, kSim);
    sinks.add_attribute("range", ElementType::Float, 0.f, kSim);
    sinks.add_attribute("captured_count", ElementType::UInt, 0u, kSim);
    dem::add_selection_attribute(sinks);
    return sinks;
}

std::size_t group_size(const DataSet& data_set, const char* name) {
    return data_set.has_group(name) ? data_set.group(name).size() : 0;
}

// The rules of each object, shared by the functions that add one and by validate_labsphere
// (a checkpoint's objects obey what a scene's had to).
void check_boundary(const DataSet& data_set, const DoubleSphere& b) {
    const std::string prefix = "data set '" + data_set.name() + "': double-sphere boundary: ";
    if (!finite(b.centre))
        throw Error(prefix + "centre must be finite");
    if (!(b.inner_radius >= 0) || !(b.outer_radius > b.inner_radius) ||
        !std::isfinite(b.outer_radius))
        throw Error(prefix + "radii must satisfy 0 <= inner_radius < outer_radius (got " +
                    std::to_string(b.inner_radius) + ", " + std::to_string(b.outer_radius) + ")");
    require_material(data_set, b.material, prefix);
}

// Returns the unit normal the kernels use, from the float corners they see, so host and device
// agree on the plane.
Float3 check_wedge(const DataSet& data_set, const Wedge& w, std::size_t index) {
    const std::string prefix =
        "group '" + std::string(kWedges) + "': wedge " + std::to_string(index) + ": ";
    if (!finite(w.a) || !finite(w.b) || !finite(w.c))
        throw Error(prefix + "corners must be finite");
    require_material(data_set, w.material, prefix);
    const Float3 a = to_float3(w.a), b = to_float3(w.b), c = to_float3(w.c);
    const double ab[3] = {double(b.x) - a.x, double(b.y) - a.y, double(b.z) - a.z};
    const double ac[3] = {double(c.x) - a.x, double(c.y) - a.y, double(c.z) - a.z};
    const double n[3] = {ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
                         ab[0] * ac[1] - ab[1] * ac[0]};
    const double area2 = std::hypot(n[0], n[1], n[2]);
    const double longest =
        std::max({std::hypot(ab[0], ab[1], ab[2]), std::hypot(ac[0], ac[1], ac[2]),
                  std::hypot(ab[0] - ac[0], ab[1] - ac[1], ab[2] - ac[2])});
    if (!(area2 > 1e-6 * longest * longest))
        throw Error(prefix + "corners are collinear (degenerate triangle)");
    return Float3{static_cast<float>(n[0] / area2), static_cast<float>(n[1] / area2),
                  static_cast<float>(n[2] / area2)};
}

void check_sink(const Sink& s, std::size_t index) {
    const std::string prefix =
        "group '" + std::string(kSinks) + "': sink " + std::to_string(index) + ": ";
    if (!finite(s.position))
        throw Error(prefix + "position must be finite");
    if (!(s.radius > 0) || !std::isfinite(s.radius))
        throw Error(prefix + "radius must be > 0");
    if (!(s.strength >= 0) || !std::isfinite(s.strength))
        throw Error(prefix + "strength must be >= 0");
    if (!(s.range >= s.radius) || !std::isfinite(s.range))
        throw Error(prefix + "range must be >= radius (got range " + std::to_string(s.range) +
                    ", radius " + std::to_string(s.radius) + ")");
}

Double3 to_double3(const Float3& v) {
    return {v.x, v.y, v.z};
}

}  // namespace

void set_double_sphere_boundary(DataSet& data_set, const DoubleSphere& b) {
    check_boundary(data_set, b);
    auto& parameters = data_set.parameters();
    const auto set = [&](const char* name, const Value& value) {
        if (parameters.has(name))
            parameters.set(name, value);
        else
            parameters.add(name, value);
    };
    set(kBoundaryCentre, to_float3(b.centre));
    set(kBoundaryInner, static_cast<float>(b.inner_radius));
    set(kBoundaryOuter, static_cast<float>(b.outer_radius));
    set(kBoundaryMaterial, b.material);
}

bool has_double_sphere_boundary(const DataSet& data_set) {
    return data_set.parameters().has(kBoundaryOuter);
}

DoubleSphere double_sphere_boundary(const DataSet& data_set) {
    if (!has_double_sphere_boundary(data_set))
        throw Error("data set '" + data_set.name() + "' has no double-sphere boundary");
    const auto& p = data_set.parameters();
    const auto c = p.as<Float3>(kBoundaryCentre);
    return {{c.x, c.y, c.z},
            p.as<float>(kBoundaryInner),
            p.as<float>(kBoundaryOuter),
            p.as<std::uint32_t>(kBoundaryMaterial)};
}

std::size_t add_wedge(DataSet& data_set, const Wedge& w) {
    const Float3 normal = check_wedge(data_set, w, group_size(data_set, kWedges));
    const Float3 a = to_float3(w.a), b = to_float3(w.b), c = to_float3(w.c);
    auto& wedges = wedge_group(data_set);
    const auto index = wedges.add_objects(1);
    wedges.attribute("corner_a").set(index, a);
    wedges.attribute("corner_b").set(index, b);
    wedges.attribute("corner_c").set(index, c);
    wedges.attribute("normal").set(index, normal);
    wedges.attribute("material").set(index, w.material);
    return index;
}

std::size_t add_sink(DataSet& data_set, const Sink& s, std::string_view spheres) {
    check_sink(s, group_size(data_set, kSinks));
    auto& sphere_group = data_set.group(spheres);
    if (!sphere_group.has_attribute(kCaptured))
        sphere_group.add_attribute(kCaptured, ElementType::UInt, 0u, kSim);
    auto& sinks = sink_group(data_set);
    const auto index = sinks.add_objects(1);
    sinks.attribute("position").set(index, to_float3(s.position));
    sinks.attribute("radius").set(index, static_cast<float>(s.radius));
    sinks.attribute("strength").set(index, static_cast<float>(s.strength));
    sinks.attribute("range").set(index, static_cast<float>(s.range));
    sinks.attribute("captured_count").set(index, 0u);
    return index;
}

bool has_labsphere_objects(const DataSet& data_set) {
    return has_double_sphere_boundary(data_set) || wedge_count(data_set) > 0 ||
           sink_count(data_set) > 0;
}

std::size_t wedge_count(const DataSet& data_set) {
    return group_size(data_set, kWedges);
}

std::size_t sink_count(const DataSet& data_set) {
    return group_size(data_set, kSinks);
}

std::vector<std::uint32_t> captured_counts(const DataSet& data_set) {
    if (!data_set.has_group(kSinks))
        return {};
    const auto counts = data_set.group(kSinks).attribute("captured_count").values<std::uint32_t>();
    return {counts.begin(), counts.end()};
}

std::size_t free_sphere_count(const DataSet& data_set, std::string_view spheres) {
    const auto& group = data_set.group(spheres);
    if (!group.has_attribute(kCaptured))
        return group.size();
    std::size_t free = 0;
    for (const std::uint32_t c : group.attribute(kCaptured).values<std::uint32_t>())
        free += c == 0;
    return free;
}

namespace {

void validate_objects(const DataSet& data_set, std::string_view spheres) {
    if (has_double_sphere_boundary(data_set))
        check_boundary(data_set, double_sphere_boundary(data_set));
    if (data_set.has_group(kWedges)) {
        const ObjectGroup& wedges = data_set.group(kWedges);
        for (std::size_t i = 0; i < wedges.size(); ++i) {
            const Wedge w{to_double3(wedges.attribute("corner_a").at<Float3>(i)),
                          to_double3(wedges.attribute("corner_b").at<Float3>(i)),
                          to_double3(wedges.attribute("corner_c").at<Float3>(i)),
                          wedges.attribute("material").at<std::uint32_t>(i)};
            const Float3 normal = check_wedge(data_set, w, i);
            const Float3 stored = wedges.attribute("normal").at<Float3>(i);
            // The stored normal is derived; one that is not the corners' own is a forgery.
            if (!(std::abs(stored.x - normal.x) <= 1e-6f &&
                  std::abs(stored.y - normal.y) <= 1e-6f && std::abs(stored.z - normal.z) <= 1e-6f))
                throw Error("group '" + std::string(kWedges) + "': wedge " + std::to_string(i) +
                            ": normal is not the unit normal of its corners");
        }
    }
    const std::size_t sinks = sink_count(data_set);
    if (sinks > 0) {
        const ObjectGroup& group = data_set.group(kSinks);
        for (std::size_t i = 0; i < sinks; ++i)
            check_sink(
                {to_double3(group.attribute("position").at<Float3>(i)),
                 group.attribute("radius").at<float>(i), group.attribute("strength").at<float>(i),
                 group.attribute("range").at<float>(i)},
                i);
    }
    if (data_set.has_group(spheres) && data_set.group(spheres).has_attribute(kCaptured)) {
        const auto captured = data_set.group(spheres).attribute(kCaptured).values<std::uint32_t>();
        for (std::size_t i = 0; i < captured.size(); ++i)
            if (captured[i] > sinks)
                throw Error("group '" + std::string(spheres) + "': element " + std::to_string(i) +
                            ": captured " + std::to_string(captured[i]) + " names sink " +
                            std::to_string(captured[i] - 1) + " of " + std::to_string(sinks));
    }
}

}  // namespace

void validate_labsphere(const DataSet& data_set, std::string_view spheres) {
    try {
        validate_objects(data_set, spheres);
    } catch (const Error& error) {
        const std::string what = error.what();
        const std::string set = "data set '" + data_set.name() + "'";
        throw Error(what.starts_with(set) ? what : set + ": " + what);
    }
}

}  // namespace viper::labsphere

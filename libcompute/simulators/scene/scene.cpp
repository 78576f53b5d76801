// scene.cpp — see scene.hpp and docs/scene-format.md.
//
// One pass over the JSON: each data set is checked and built in file order (parameters and
// domain → materials → walls and planes → groups), so a generator sees the spheres placed
// before it and errors point at the first offending value.
#include "libcompute/simulators/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/labsphere/labsphere_scene.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"
#include "libcompute/simulators/scene/contact_estimates.hpp"
#include "libcompute/simulators/scene/generators.hpp"
#include "libcompute/simulators/scene/json_reader.hpp"
#include "libcompute/simulators/sph/sph_scene.hpp"

namespace viper::scene {

namespace {

std::string text(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

std::string text(const Double3& v) {
    return "[" + text(v[0]) + ", " + text(v[1]) + ", " + text(v[2]) + "]";
}

std::uint64_t fnv1a(std::string_view bytes) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (const char c : bytes) {
        hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    }
    return hash;
}

double positive(const JsonNode& node) {
    const double value = node.number();
    if (!(value > 0)) {
        node.fail("must be > 0 (got " + node.describe() + ")");
    }
    return value;
}

double non_negative(const JsonNode& node) {
    const double value = node.number();
    if (!(value >= 0)) {
        node.fail("must be >= 0 (got " + node.describe() + ")");
    }
    return value;
}

float positive_float(const JsonNode& node) {
    positive(node);
    return node.float_value();
}

float non_negative_float(const JsonNode& node) {
    non_negative(node);
    return node.float_value();
}

// Runs `build`, turning errors of the layers below (which know no JSON paths) into errors at
// `node`.
template <class F>
auto at_node(const JsonNode& node, F&& build) {
    try {
        return build();
    } catch (const InputError&) {
        throw;
    } catch (const Error& error) {
        node.fail(error.what());
    }
}

constexpr std::string_view kWallSides[6] = {"-x", "+x", "-y", "+y", "-z", "+z"};

// What the builder knows about a data set besides the DataSet itself.
struct SetState {
    std::string name;
    std::string path;  // "datasets[0]"
    std::vector<std::string> materials;
    std::optional<Region> domain;
    std::vector<Ball> balls;  // every sphere placed so far, for overlap checks
};

struct SphereDefaults {
    std::uint32_t material = 0;
    std::optional<RadiusRange> radius;
    Double3 velocity{};
    double velocity_jitter = 0;
    Double3 angular_velocity{};
};

class Builder {
  public:
    Builder(const std::string& source, Scene& scene) : source_(source), scene_(scene) {}

    void build(const JsonNode& root);

  private:
    DataSet build_data_set(const JsonNode& node, SetState& state);
    void read_parameters(const JsonNode& node, dem::StepParameters& parameters);
    void override_parameters(const JsonNode& node, DataSet& data_set);
    Region read_domain(const JsonNode& node);
    void add_domain_walls(const JsonNode& node, DataSet& data_set, const SetState& state);
    void read_materials(const JsonNode& node, DataSet& data_set, SetState& state);
    void read_planes(const JsonNode& node, DataSet& data_set, const SetState& state);
    void read_group(const JsonNode& node, DataSet& data_set, SetState& state);
    void read_run(const JsonNode& node);
    void read_broadphase(const JsonNode& node, BroadphaseChoice& choice);
    void check_time_step(DataSet& data_set, const SetState& state);

    std::uint32_t material(const JsonNode& node, const SetState& state) const;
    std::uint32_t material_or_default(const JsonNode& owner, std::string_view key,
                                      const SetState& state) const;
    Region read_region(const JsonNode& generator, const SetState& state) const;

    const std::string& source_;
    Scene& scene_;
    std::vector<SetState> states_;
};

// ---- materials ----

std::uint32_t Builder::material(const JsonNode& node, const SetState& state) const {
    const std::string name = node.string();
    const auto found = std::find(state.materials.begin(), state.materials.end(), name);
    if (found == state.materials.end()) {
        if (state.materials.empty()) {
            node.fail("unknown material '" + name + "' (data set '" + state.name +
                      "' defines no materials; add them under " + state.path + ".materials)");
        }
        node.fail("unknown material '" + name + "' (known materials: " + join(state.materials) +
                  ")");
    }
    return static_cast<std::uint32_t>(found - state.materials.begin());
}

std::uint32_t Builder::material_or_default(const JsonNode& owner, std::string_view key,
                                           const SetState& state) const {
    if (const auto node = owner.find(key)) {
        return material(*node, state);
    }
    if (state.materials.empty()) {
        owner.fail("needs a material, but data set '" + state.name +
                   "' defines none (add them under " + state.path + ".materials)");
    }
    return 0;  // the first material
}

void Builder::read_materials(const JsonNode& node, DataSet& data_set, SetState& state) {
    const std::size_t inherited = state.materials.size();
    for (const JsonNode& entry : node.elements()) {
        entry.check_keys(
            {"name", "density", "stiffness", "normal_damping", "tangential_damping", "friction"},
            "a material");
        const JsonNode name_node = entry.at("name");
        const std::string name = name_node.string();
        if (name.empty()) {
            name_node.fail("must not be empty");
        }
        const auto found = std::find(state.materials.begin(), state.materials.end(), name);
        const auto index = static_cast<std::size_t>(found - state.materials.begin());
        if (found != state.materials.end() && index >= inherited) {
            name_node.fail("duplicate material name '" + name + "' (also " + node.path() + "[" +
                           std::to_string(index - inherited) + "])");
        }
        const bool override_inherited = found != state.materials.end();
        dem::Material m = override_inherited
                              ? dem::material(data_set, static_cast<std::uint32_t>(index))
                              : dem::Material{};
        // New materials need their density and stiffness; inherited ones change what is given.
        const auto read = [&](std::string_view key, float& value, bool required, bool strict) {
            std::optional<JsonNode> field = entry.find(key);
            if (!field && required && !override_inherited) {
                field = entry.at(key);  // throws "missing required key"
            }
            if (field) {
                value = strict ? positive_float(*field) : non_negative_float(*field);
            }
        };
        read("density", m.density, true, true);
        read("stiffness", m.stiffness, true, true);
        read("normal_damping", m.normal_damping, false, false);
        read("tangential_damping", m.tangential_damping, false, false);
        read("friction", m.friction, false, false);
        if (!override_inherited) {
            at_node(entry, [&] { return dem::add_material(data_set, m); });
            state.materials.push_back(name);
            continue;
        }
        auto& materials = data_set.materials();
        materials.attribute("density").set(index, Value{m.density});
        materials.attribute("stiffness").set(index, Value{m.stiffness});
        materials.attribute("normal_damping").set(index, Value{m.normal_damping});
        materials.attribute("tangential_damping").set(index, Value{m.tangential_damping});
        materials.attribute("friction").set(index, Value{m.friction});
    }
}

// ---- parameters and domain ----

void Builder::read_parameters(const JsonNode& node, dem::StepParameters& p) {
    node.check_keys({"dt", "gravity", "external_force"}, "parameters");
    if (const auto dt = node.find("dt")) {
        p.dt = positive_float(*dt);
    }
    p.gravity = node.vec3("gravity", p.gravity);
    p.external_force = node.vec3("external_force", p.external_force);
}

void Builder::override_parameters(const JsonNode& node, DataSet& data_set) {
    node.check_keys({"dt", "gravity", "external_force"}, "parameters");
    auto& parameters = data_set.parameters();
    if (const auto dt = node.find("dt")) {
        parameters.set("dt", Value{positive_float(*dt)});
    }
    for (const char* key : {"gravity", "external_force"}) {
        if (const auto field = node.find(key)) {
            const Double3 v = field->vec3();
            parameters.set(key, Value{Float3{static_cast<float>(v[0]), static_cast<float>(v[1]),
                                             static_cast<float>(v[2])}});
        }
    }
}

Region Builder::read_domain(const JsonNode& node) {
    node.check_keys({"min", "max", "walls", "wall_material"}, "domain");
    Region region{node.at("min").vec3(), node.at("max").vec3()};
    for (int axis = 0; axis < 3; ++axis) {
        if (!(region.min[axis] < region.max[axis])) {
            node.at("max").fail("must be greater than min in every component (min " +
                                text(region.min) + ", max " + text(region.max) + ")");
        }
    }
    return region;
}

void Builder::add_domain_walls(const JsonNode& node, DataSet& data_set, const SetState& state) {
    bool sides[6] = {true, true, true, true, true, true};
    if (const auto walls = node.find("walls")) {
        if (walls->json().is_boolean()) {
            std::fill(std::begin(sides), std::end(sides), walls->boolean());
        } else if (walls->is_array()) {
            std::fill(std::begin(sides), std::end(sides), false);
            for (const JsonNode& side : walls->elements()) {
                const std::string name = side.string();
                const auto* found = std::find(std::begin(kWallSides), std::end(kWallSides), name);
                if (found == std::end(kWallSides)) {
                    side.fail("unknown wall '" + name + "' (valid: -x, +x, -y, +y, -z, +z)");
                }
                sides[found - std::begin(kWallSides)] = true;
            }
        } else {
            walls->fail("expected true, false or a list of sides such as [\"-y\", \"+x\"], got " +
                        walls->describe());
        }
    }
    if (std::none_of(std::begin(sides), std::end(sides), [](bool b) { return b; })) {
        return;
    }
    const std::uint32_t wall_material = material_or_default(node, "wall_material", state);
    const Region& box = *state.domain;
    for (std::size_t axis = 0; axis < 3; ++axis) {  // the order of dem::add_box_walls
        Double3 normal{};
        normal[axis] = 1;
        if (sides[2 * axis]) {
            dem::add_wall(data_set, {box.min, normal, wall_material});
        }
        normal[axis] = -1;
        if (sides[2 * axis + 1]) {
            dem::add_wall(data_set, {box.max, normal, wall_material});
        }
    }
}

void Builder::read_planes(const JsonNode& node, DataSet& data_set, const SetState& state) {
    for (const JsonNode& entry : node.elements()) {
        entry.check_keys({"point", "normal", "material"}, "a plane");
        const Double3 point = entry.at("point").vec3();
        const JsonNode normal_node = entry.at("normal");
        const Double3 normal = normal_node.vec3();
        if (normal[0] == 0 && normal[1] == 0 && normal[2] == 0) {
            normal_node.fail("must not be zero");
        }
        const std::uint32_t m = material_or_default(entry, "material", state);
        at_node(entry, [&] { return dem::add_wall(data_set, {point, normal, m}); });
    }
}

// ---- groups ----

RadiusRange read_radius(const JsonNode& node) {
    if (node.is_number()) {
        const double r = positive(node);
        return {r, r};
    }
    if (!node.is_object()) {
        node.fail("expected a number or {\"min\": r0, \"max\": r1}, got " + node.describe());
    }
    node.check_keys({"min", "max"}, "a radius range");
    const double min = positive(node.at("min"));
    const JsonNode max_node = node.at("max");
    const double max = positive(max_node);
    if (max < min) {
        max_node.fail("must be >= min (" + text(min) + "), got " + max_node.describe());
    }
    return {min, max};
}

Region Builder::read_region(const JsonNode& generator, const SetState& state) const {
    Region region;
    for (const char* key : {"min", "max"}) {
        Double3& corner = std::string_view(key) == "min" ? region.min : region.max;
        if (const auto node = generator.find(key)) {
            corner = node->vec3();
        } else if (state.domain) {
            corner = std::string_view(key) == "min" ? state.domain->min : state.domain->max;
        } else {
            generator.fail("missing required key '" + std::string(key) +
                           "' (the data set has no domain to default to)");
        }
    }
    for (int axis = 0; axis < 3; ++axis) {
        if (!(region.min[axis] < region.max[axis])) {
            generator.fail("the region needs min < max in every component (min " +
                           text(region.min) + ", max " + text(region.max) + ")");
        }
        if (state.domain && (region.min[axis] < state.domain->min[axis] ||
                             region.max[axis] > state.domain->max[axis])) {
            generator.fail("the region " + text(region.min) + " – " + text(region.max) +
                           " extends outside the domain " + text(state.domain->min) + " – " +
                           text(state.domain->max));
        }
    }
    return region;
}

// Overlaps of `added` with `existing` and with each other, above a relative tolerance that
// ignores the rounding of spheres that touch exactly (lattices at spacing 2R).
std::pair<std::size_t, double> count_overlaps(const std::vector<Ball>& existing,
                                              const std::vector<Ball>& added) {
    double max_radius = 0;
    for (const auto* list : {&existing, &added}) {
        for (const Ball& b : *list) {
            max_radius = std::max(max_radius, b.radius);
        }
    }
    if (added.empty() || max_radius == 0) {
        return {0, 0.0};
    }
    OverlapGrid grid(max_radius);
    for (const Ball& b : existing) {
        grid.insert(b);
    }
    const double tolerance = 1e-9 * max_radius;
    std::size_t count = 0;
    double worst = 0;
    for (const Ball& b : added) {
        const double overlap = grid.max_overlap(b);
        if (overlap > tolerance) {
            ++count;
            worst = std::max(worst, overlap);
        }
        grid.insert(b);
    }
    return {count, worst};
}

// One explicit sphere ("single" generator, or an element of "spheres" of a "list").
dem::Sphere read_explicit_sphere(const JsonNode& node, const SphereDefaults& defaults,
                                 Random& radius_random, Random& velocity_random,
                                 const std::optional<Region>& domain,
                                 const std::function<std::uint32_t(const JsonNode&)>& material) {
    dem::Sphere s;
    const JsonNode position = node.at("position");
    s.position = position.vec3();
    if (domain) {
        for (int axis = 0; axis < 3; ++axis) {
            if (s.position[axis] < domain->min[axis] || s.position[axis] > domain->max[axis]) {
                position.fail("lies outside the domain " + text(domain->min) + " – " +
                              text(domain->max));
            }
        }
    }
    if (const auto r = node.find("radius")) {
        s.radius = static_cast<double>(positive_float(*r));
    } else if (defaults.radius) {
        s.radius = defaults.radius->sample(radius_random);
    } else {
        node.fail("missing required key 'radius' (no radius given for the group either)");
    }
    s.velocity = node.vec3("velocity", defaults.velocity);
    for (double& v : s.velocity) {
        v += velocity_random.uniform(-defaults.velocity_jitter, defaults.velocity_jitter);
    }
    s.angular_velocity = node.vec3("angular_velocity", defaults.angular_velocity);
    if (const auto q = node.find("orientation")) {
        const auto v = q->vec4();
        const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        if (!(length > 0)) {
            q->fail("must not be zero (a quaternion [x, y, z, w], normalised on loading)");
        }
        s.orientation = {static_cast<float>(v[0] / length), static_cast<float>(v[1] / length),
                         static_cast<float>(v[2] / length), static_cast<float>(v[3] / length)};
    }
    s.material = node.has("material") ? material(node.at("material")) : defaults.material;
    return s;
}

void Builder::read_group(const JsonNode& node, DataSet& data_set, SetState& state) {
    node.check_keys({"name", "material", "radius", "generator"}, "a group");
    const JsonNode name_node = node.find("name").value_or(node);
    const std::string group = node.string("name", dem::kSpheres);
    if (data_set.has_group(group)) {
        if (data_set.group(group).type() != ObjectType::Sphere) {
            name_node.fail("group '" + group + "' holds " +
                           std::string(to_string(data_set.group(group).type())) +
                           "s, not spheres; choose another name");
        }
    } else {
        if (group.find('.') != std::string::npos) {
            name_node.fail("group names must not contain '.'");
        }
        at_node(name_node, [&] { return &dem::add_sphere_group(data_set, group); });
    }

    SphereDefaults defaults;
    defaults.material = material_or_default(node, "material", state);
    if (const auto radius = node.find("radius")) {
        defaults.radius = read_radius(*radius);
    }
    const JsonNode generator = node.at("generator");
    if (!generator.is_object()) {
        generator.fail("expected an object with a \"type\", got " + generator.describe());
    }
    const JsonNode type_node = generator.at("type");
    const std::string type = type_node.string();
    const std::vector<std::string> common = {"type", "seed", "velocity", "velocity_jitter",
                                             "angular_velocity"};
    const auto keys = [&common](std::initializer_list<const char*> more) {
        std::vector<std::string> all = common;
        all.insert(all.end(), more.begin(), more.end());
        return all;
    };
    if (type == "cubic_lattice" || type == "hexagonal_close_packing") {
        generator.check_keys(keys({"min", "max", "spacing", "count", "position_jitter"}), type);
    } else if (type == "random_fill") {
        generator.check_keys(keys({"min", "max", "count", "max_tries"}), type);
    } else if (type == "single") {
        generator.check_keys(keys({"position", "radius", "orientation", "material"}), type);
    } else if (type == "list") {
        generator.check_keys(keys({"spheres"}), type);
    } else {
        type_node.fail("unknown generator type '" + type +
                       "' (valid: cubic_lattice, hexagonal_close_packing, random_fill, single, "
                       "list)");
    }

    const std::uint64_t seed = generator.count("seed", fnv1a(node.path()));
    defaults.velocity = generator.vec3("velocity", {});
    defaults.velocity_jitter =
        generator.has("velocity_jitter") ? non_negative(generator.at("velocity_jitter")) : 0.0;
    defaults.angular_velocity = generator.vec3("angular_velocity", {});
    Random radius_random = Random::stream(seed, 1);
    Random velocity_random = Random::stream(seed, 3);
    Random jitter_random = Random::stream(seed, 4);

    GeneratorReport report;
    report.data_set = state.name;
    report.group = group;
    report.path = node.path();
    report.type = type;

    std::vector<dem::Sphere> spheres;
    bool overlaps_counted = false;
    const auto make_sphere = [&](const Double3& centre, double radius) {
        dem::Sphere s;
        s.position = centre;
        s.radius = radius;
        s.material = defaults.material;
        s.velocity = defaults.velocity;
        for (double& v : s.velocity) {
            v += velocity_random.uniform(-defaults.velocity_jitter, defaults.velocity_jitter);
        }
        s.angular_velocity = defaults.angular_velocity;
        return s;
    };

    if (type == "cubic_lattice" || type == "hexagonal_close_packing") {
        if (!defaults.radius) {
            node.at("radius");  // throws "missing required key 'radius'"
        }
        const bool cubic = type == "cubic_lattice";
        const Region region = read_region(generator, state);
        const double jitter =
            generator.has("position_jitter") ? non_negative(generator.at("position_jitter")) : 0.0;
        // Two neighbours at distance s, each displaced by at most `jitter` per component, come
        // no closer than s − 2·jitter on the cubic lattice (the axis neighbours are nearest) and
        // s − 2√3·jitter in general (hcp).
        const double jitter_reach = (cubic ? 2.0 : 2.0 * std::sqrt(3.0)) * jitter;
        const double needed = 2 * defaults.radius->max + jitter_reach;
        double spacing = needed;
        if (const auto s = generator.find("spacing")) {
            spacing = positive(*s);
            if (spacing < needed * (1 - 1e-12)) {
                s->fail("must be >= " + text(needed) + " (2 × the largest radius" +
                        (jitter > 0
                             ? std::string(" + ") + (cubic ? "2" : "2√3") + " × position_jitter"
                             : std::string()) +
                        ") so that spheres do not overlap (got " + s->describe() + ")");
            }
        }
        std::optional<std::size_t> count;
        if (const auto c = generator.find("count")) {
            count = c->count();
        }
        const double margin = defaults.radius->max + jitter;
        const std::vector<Double3> centres = at_node(generator, [&] {
            const std::size_t cap = count ? *count : kMaxGeneratedSpheres;
            return cubic ? cubic_lattice(region, spacing, margin, cap)
                         : hexagonal_close_packing(region, spacing, margin, cap);
        });
        if (count && centres.size() < *count) {
            generator.at("count").fail("the lattice in the region " + text(region.min) + " – " +
                                       text(region.max) + " holds only " +
                                       std::to_string(centres.size()) + " spheres, fewer than " +
                                       std::to_string(*count));
        }
        report.requested = count ? *count : centres.size();
        for (Double3 centre : centres) {
            for (double& c : centre) {
                c += jitter_random.uniform(-jitter, jitter);
            }
            spheres.push_back(make_sphere(centre, defaults.radius->sample(radius_random)));
        }
    } else if (type == "random_fill") {
        if (!defaults.radius) {
            node.at("radius");
        }
        const Region region = read_region(generator, state);
        const std::size_t count = generator.at("count").count();
        const std::size_t max_tries = generator.count("max_tries", 100);
        if (max_tries == 0) {
            generator.at("max_tries").fail("must be >= 1");
        }
        FillResult fill = at_node(generator, [&] {
            return random_fill(region, count, *defaults.radius, max_tries, seed, state.balls);
        });
        report.requested = count;
        report.placed_with_overlap = fill.placed_with_overlap;
        report.max_overlap = fill.max_overlap;
        report.tries = fill.tries;
        overlaps_counted = true;
        for (const Ball& ball : fill.balls) {
            spheres.push_back(make_sphere(ball.centre, ball.radius));
        }
    } else {
        const auto resolve = [this, &state](const JsonNode& n) { return material(n, state); };
        if (type == "single") {
            spheres.push_back(read_explicit_sphere(generator, defaults, radius_random,
                                                   velocity_random, state.domain, resolve));
        } else {
            const JsonNode list = generator.at("spheres");
            for (const JsonNode& entry : list.elements()) {
                entry.check_keys({"position", "radius", "velocity", "angular_velocity",
                                  "orientation", "material"},
                                 "a sphere");
                spheres.push_back(read_explicit_sphere(entry, defaults, radius_random,
                                                       velocity_random, state.domain, resolve));
            }
        }
        report.requested = spheres.size();
    }

    std::vector<Ball> balls;
    balls.reserve(spheres.size());
    for (const dem::Sphere& s : spheres) {
        balls.push_back({s.position, s.radius});
    }
    if (!overlaps_counted) {
        std::tie(report.placed_with_overlap, report.max_overlap) =
            count_overlaps(state.balls, balls);
    }
    for (const dem::Sphere& s : spheres) {
        at_node(node, [&] { return dem::add_sphere(data_set, s, group); });
    }
    state.balls.insert(state.balls.end(), balls.begin(), balls.end());
    report.placed = spheres.size();
    if (report.placed_with_overlap > 0) {
        scene_.warnings.push_back(
            source_ + ": " + node.path() + ": " + std::to_string(report.placed_with_overlap) +
            " of " + std::to_string(report.placed) + " spheres overlap spheres placed before them" +
            " (largest overlap " + text(report.max_overlap) + ")" +
            (type == "random_fill" ? "; the region is crowded, raise max_tries or enlarge it"
                                   : ""));
    }
    scene_.reports.push_back(std::move(report));
}

// ---- checks after building ----

void Builder::check_time_step(DataSet& data_set, const SetState& state) {
    const double dt = data_set.parameters().as<float>("dt");
    // The lightest sphere of each material: the shortest contacts.
    std::map<std::uint32_t, double> lightest;
    for (ObjectGroup* group : data_set.groups_of_type(ObjectType::Sphere)) {
        const auto masses = group->attribute("mass").values<float>();
        const auto materials = group->attribute("material").values<std::uint32_t>();
        for (std::size_t i = 0; i < group->size(); ++i) {
            auto [entry, inserted] = lightest.try_emplace(materials[i], masses[i]);
            if (!inserted) {
                entry->second = std::min(entry->second, static_cast<double>(masses[i]));
            }
        }
    }
    std::set<std::uint32_t> wall_materials;
    for (ObjectGroup* group : data_set.groups_of_type(ObjectType::Plane)) {
        for (const std::uint32_t m : group->attribute("material").values<std::uint32_t>()) {
            wall_materials.insert(m);
        }
    }
    struct Worst {
        double contact_time = std::numeric_limits<double>::infinity();
        std::string pair;
        double mass = 0;
    } worst;
    const auto consider = [&](std::uint32_t a, std::uint32_t b, double m_eff, double mass,
                              bool wall) {
        const auto pair = dem::combine(dem::material(data_set, a), dem::material(data_set, b));
        if (!(pair.stiffness > 0)) {
            return;
        }
        const double t_c = contact_time(pair.stiffness, pair.normal_damping, m_eff);
        if (t_c < worst.contact_time) {
            worst = {t_c, state.materials[a] + "–" + state.materials[b] + (wall ? " (wall)" : ""),
                     mass};
        }
    };
    for (auto i = lightest.begin(); i != lightest.end(); ++i) {
        for (auto j = i; j != lightest.end(); ++j) {
            const double m_eff = i->second * j->second / (i->second + j->second);
            consider(i->first, j->first, m_eff, std::min(i->second, j->second), false);
        }
        for (const std::uint32_t w : wall_materials) {
            consider(i->first, w, i->second, i->second, true);
        }
    }
    const double limit = worst.contact_time / kStepsPerContact;
    if (dt > limit) {
        scene_.warnings.push_back(
            source_ + ": " + state.path + " ('" + state.name + "'): dt = " + text(dt) +
            " s is above t_c/20 = " + text(limit) + " s for " + worst.pair +
            " contacts (contact time t_c = " + text(worst.contact_time) +
            " s for the lightest sphere, m = " + text(worst.mass) +
            " kg); contacts are under-resolved and the run may blow up: use dt <= " + text(limit) +
            " or softer springs");
    }
}

// ---- data sets and the scene ----

DataSet Builder::build_data_set(const JsonNode& node, SetState& state) {
    node.check_keys(
        {"name", "base", "parameters", "domain", "planes", "materials", "groups", "labsphere"},
        "a data set");
    const JsonNode name_node = node.at("name");
    state.name = name_node.string();
    state.path = node.path();
    if (state.name.empty()) {
        name_node.fail("must not be empty");
    }
    for (const SetState& other : states_) {
        if (other.name == state.name) {
            name_node.fail("duplicate data set name '" + state.name + "' (also " + other.path +
                           ")");
        }
    }

    std::optional<DataSet> built;
    if (const auto base = node.find("base")) {
        const std::string base_name = base->string();
        const auto found = std::find_if(states_.begin(), states_.end(),
                                        [&](const SetState& s) { return s.name == base_name; });
        if (found == states_.end()) {
            std::vector<std::string> earlier;
            for (const SetState& s : states_) {
                earlier.push_back(s.name);
            }
            base->fail("unknown data set '" + base_name +
                       "' (a base must be defined earlier in the file; earlier data sets: " +
                       join(earlier) + ")");
        }
        if (const auto domain = node.find("domain")) {
            domain->fail(
                "a data set with a base inherits the base's domain and walls; add "
                "planes instead");
        }
        built.emplace(scene_.data_sets.get(base_name).deep_copy(state.name));
        state.materials = found->materials;
        state.domain = found->domain;
        state.balls = found->balls;
        if (const auto parameters = node.find("parameters")) {
            override_parameters(*parameters, *built);
        }
    } else {
        dem::StepParameters parameters;
        if (const auto p = node.find("parameters")) {
            read_parameters(*p, parameters);
        }
        if (const auto domain = node.find("domain")) {
            state.domain = read_domain(*domain);
            parameters.domain_min = state.domain->min;
            parameters.domain_max = state.domain->max;
        }
        built.emplace(state.name);
        dem::make_dem_data_set(*built, parameters);
    }
    DataSet& data_set = *built;
    if (const auto materials = node.find("materials")) {
        read_materials(*materials, data_set, state);
    }
    if (const auto domain = node.find("domain")) {
        add_domain_walls(*domain, data_set, state);
    }
    if (const auto planes = node.find("planes")) {
        read_planes(*planes, data_set, state);
    }
    if (const auto groups = node.find("groups")) {
        for (const JsonNode& group : groups->elements()) {
            read_group(group, data_set, state);
        }
    }
    if (const auto labsphere = node.find("labsphere")) {  // docs/labsphere.md
        labsphere::read_labsphere_section(*labsphere, data_set,
                                          [&](const JsonNode& owner, std::string_view key) {
                                              return material_or_default(owner, key, state);
                                          });
    }
    check_time_step(data_set, state);
    return std::move(*built);
}

void Builder::read_broadphase(const JsonNode& node, BroadphaseChoice& choice) {
    node.check_keys({"method", "rebuild", "offset", "max_speed"}, "run.broadphase");
    if (const auto method = node.find("method")) {
        choice.method = method->string();
        const auto names = broadphase_names();
        if (std::find(names.begin(), names.end(), *choice.method) == names.end()) {
            method->fail("unknown method '" + *choice.method +
                         "' (known: " + broadphase_name_list() + ")");
        }
    }
    if (const auto rule = node.find("rebuild")) {
        choice.rebuild.rule = at_node(*rule, [&] { return parse_rebuild_rule(rule->string()); });
    }
    if (const auto offset = node.find("offset")) {
        choice.rebuild.offset_fraction = offset->float_value();
        if (!(*choice.rebuild.offset_fraction >= 0)) {
            offset->fail("must be >= 0 (a fraction of the largest radius)");
        }
    }
    if (const auto speed = node.find("max_speed")) {
        choice.rebuild.max_speed = speed->float_value();
        if (!(*choice.rebuild.max_speed > 0)) {
            speed->fail("must be > 0 (m/s)");
        }
    }
    if (choice.rebuild.rule == RebuildRule::fixed_skip && !choice.rebuild.max_speed) {
        node.fail("rebuild 'fixed_skip' needs 'max_speed' (the thesis's v_max, m/s)");
    }
}

void Builder::read_run(const JsonNode& node) {
    node.check_keys({"steps", "output", "checkpoint", "broadphase", "program"}, "run");
    RunSettings& run = scene_.run;
    if (const auto steps = node.find("steps")) {
        run.steps = steps->count();
    }
    if (const auto broadphase = node.find("broadphase")) {
        read_broadphase(*broadphase, run.broadphase);
    }
    if (const auto program = node.find("program")) {
        run.program = program->string();
        if (scene_.simulator == "sph") {
            if (*run.program != "readable" && *run.program != "fast") {
                program->fail("unknown SPH program '" + *run.program + "' (readable, fast)");
            }
        } else if (*run.program != "thesis" && *run.program != "fused" && *run.program != "fast") {
            program->fail("unknown program '" + *run.program + "' (thesis, fused, fast)");
        }
    }
    if (const auto output = node.find("output")) {
        output->check_keys({"format", "every", "directory", "binary"}, "run.output");
        OutputSettings settings;
        if (const auto format = output->find("format")) {
            settings.format = format->string();
            at_node(*format, [&] { return output::format_from_string(settings.format); });
        }
        settings.every = output->count("every", settings.every);
        settings.directory = output->string("directory", settings.directory);
        if (const auto binary = output->find("binary")) {
            settings.binary = binary->boolean();
        }
        run.output = settings;
    }
    if (const auto checkpoint = node.find("checkpoint")) {
        checkpoint->check_keys({"every", "path"}, "run.checkpoint");
        CheckpointSettings settings;
        settings.every = checkpoint->count("every", 0);
        const JsonNode path = checkpoint->at("path");
        settings.path = path.string();
        if (settings.path.empty()) {
            path.fail("must not be empty");
        }
        run.checkpoint = settings;
    }
}

void Builder::build(const JsonNode& root) {
    if (!root.is_object()) {
        root.fail("a scene is a JSON object {\"version\": 1, \"datasets\": [...]}, got " +
                  root.describe());
    }
    root.check_keys(
        {"version", "simulator", "name", "description", "active", "datasets", "sph", "run"},
        "a scene");
    const JsonNode version = root.at("version");
    const std::uint64_t v = version.count();
    if (v > static_cast<std::uint64_t>(kSceneFormatVersion)) {
        version.fail("version " + std::to_string(v) + " is newer than this viper supports (" +
                     std::to_string(kSceneFormatVersion) + ")");
    }
    if (v != static_cast<std::uint64_t>(kSceneFormatVersion)) {
        version.fail("must be " + std::to_string(kSceneFormatVersion) + " (got " +
                     version.describe() + ")");
    }
    scene_.name = root.string("name", std::filesystem::path(source_).stem().string());
    if (scene_.name.empty()) {
        scene_.name = "scene";
    }
    scene_.description = root.string("description", "");
    if (const auto simulator = root.find("simulator")) {
        scene_.simulator = simulator->string();
        if (scene_.simulator != "dem" && scene_.simulator != "sph") {
            simulator->fail("unknown simulator '" + scene_.simulator + "' (dem, sph)");
        }
    }
    if (scene_.simulator == "sph") {  // one fluid data set from a generator (docs/sph.md)
        if (root.has("datasets") || root.has("active")) {
            root.fail("an SPH scene has an 'sph' section instead of 'datasets' and 'active'");
        }
        scene_.data_sets.add(sph::read_sph_section(root.at("sph")));
        if (const auto run = root.find("run")) {
            read_run(*run);
        }
        scene_.data_sets.active().capture_initial();
        return;
    }
    if (root.has("sph")) {
        root.fail("an 'sph' section needs \"simulator\": \"sph\"");
    }
    const JsonNode datasets = root.at("datasets");
    if (datasets.size() == 0) {
        datasets.fail("needs at least one data set");
    }
    for (const JsonNode& entry : datasets.elements()) {
        SetState state;
        DataSet data_set = build_data_set(entry, state);
        scene_.material_names[state.name] = state.materials;
        scene_.data_sets.add(std::move(data_set));
        states_.push_back(std::move(state));
    }
    if (const auto active = root.find("active")) {
        const std::string name = active->string();
        if (!scene_.data_sets.has(name)) {
            active->fail("unknown data set '" + name +
                         "' (data sets: " + join(scene_.data_sets.names()) + ")");
        }
        scene_.data_sets.switch_to(name);
    }
    if (const auto run = root.find("run")) {
        read_run(*run);
    }
    for (DataSet& data_set : scene_.data_sets.all()) {
        data_set.capture_initial();
    }
}

}  // namespace

std::uint32_t Scene::material_index(std::string_view data_set, std::string_view material) const {
    const auto set = material_names.find(data_set);
    if (set == material_names.end()) {
        throw Error("scene '" + name + "': no data set '" + std::string(data_set) +
                    "' (data sets: " + join(data_sets.names()) + ")");
    }
    const auto found = std::find(set->second.begin(), set->second.end(), material);
    if (found == set->second.end()) {
        throw Error("scene '" + name + "': data set '" + std::string(data_set) +
                    "' has no material '" + std::string(material) +
                    "' (known materials: " + join(set->second) + ")");
    }
    return static_cast<std::uint32_t>(found - set->second.begin());
}

std::string summary(const Scene& scene) {
    std::string out = "scene '" + scene.name + "' (" + scene.source + ")";
    if (!scene.description.empty()) {
        out += ": " + scene.description;
    }
    out += "\n";
    const std::size_t active = scene.data_sets.size() > 0 ? scene.data_sets.active_index() : 0;
    std::size_t index = 0;
    for (const DataSet& set : scene.data_sets.all()) {
        out += "  data set '" + set.name() + "'" + (index++ == active ? " (active)" : "") +
               ": dt = " + text(set.parameters().as<float>("dt")) + " s";
        for (const ObjectGroup& group : set.groups()) {
            out += ", " + std::to_string(group.size()) + " " + group.name();
        }
        const auto names = scene.material_names.find(set.name());
        out += "; materials: " +
               (names == scene.material_names.end() ? std::string("none") : join(names->second)) +
               "\n";
    }
    for (const GeneratorReport& r : scene.reports) {
        out += "  " + r.path + " (" + r.data_set + "/" + r.group + "): " + r.type + " placed " +
               std::to_string(r.placed) + " of " + std::to_string(r.requested);
        if (r.type == "random_fill") {
            out += " in " + std::to_string(r.tries) + " tries";
        }
        if (r.placed_with_overlap > 0) {
            out += ", " + std::to_string(r.placed_with_overlap) + " overlapping (largest " +
                   text(r.max_overlap) + ")";
        }
        out += "\n";
    }
    for (const std::string& warning : scene.warnings) {
        out += "  warning: " + warning + "\n";
    }
    return out;
}

Scene parse_scene(std::string_view json, std::string_view source_name) {
    const std::string source(source_name);
    const Json document = parse_json(json, source);
    Scene scene;
    scene.source = source;
    Builder(source, scene).build(JsonNode(document, "", source));
    return scene;
}

Scene load_scene(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        throw Error(
            "cannot read scene file '" + path.string() + "': " +
            (std::filesystem::exists(path) ? "permission denied or not a file" : "no such file"));
    }
    std::ostringstream content;
    content << file.rdbuf();
    if (file.bad()) {
        throw Error("cannot read scene file '" + path.string() + "': read error");
    }
    return parse_scene(content.str(), path.string());
}

Scene load_default_scene() {
    return parse_scene(default_scene_json(), "default scene");
}

}  // namespace viper::scene

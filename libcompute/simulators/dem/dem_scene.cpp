// dem_scene.cpp — see dem_scene.hpp and docs/scene-format.md.
//
// The group reader is driven by one table of generators (kGenerators): each entry names its
// type, its keys besides the common ones and the function that places its spheres, so the key
// checks and the "valid: ..." message of an unknown type come from the same list.
#include "libcompute/simulators/dem/dem_scene.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <string_view>
#include <tuple>
#include <utility>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/dem/dem_fast_step.hpp"
#include "libcompute/simulators/dem/from_file_generator.hpp"
#include "libcompute/simulators/labsphere/labsphere_scene.hpp"
#include "libcompute/simulators/scene/contact_estimates.hpp"
#include "libcompute/simulators/scene/progress.hpp"
#include "libcompute/simulators/scene/scene_memory.hpp"

namespace viper::dem {

namespace {

using scene::at_node;
using scene::Ball;
using scene::join;
using scene::JsonNode;
using scene::non_negative;
using scene::non_negative_float;
using scene::positive;
using scene::positive_float;
using scene::Random;
using scene::Region;
using scene::text;

std::uint64_t fnv1a(std::string_view bytes) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (const char c : bytes) {
        hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    }
    return hash;
}

// ---- parameters and domain ----

// "parameters": the time step and the vectors of StepParameters.
struct VectorParameter {
    const char* key;  // also the data-model parameter name
    Double3 StepParameters::*member;
};
const VectorParameter kVectorParameters[] = {{"gravity", &StepParameters::gravity},
                                             {"external_force", &StepParameters::external_force}};

void check_parameter_keys(const JsonNode& node) {
    std::vector<std::string> keys = {"dt"};
    for (const VectorParameter& vector : kVectorParameters) {
        keys.emplace_back(vector.key);
    }
    node.check_keys(keys, "parameters");
}

void read_parameters(const JsonNode& node, StepParameters& p) {
    check_parameter_keys(node);
    if (const auto dt = node.find("dt")) {
        p.dt = positive_float(*dt);
    }
    for (const VectorParameter& vector : kVectorParameters) {
        p.*vector.member = node.vec3(vector.key, p.*vector.member);
    }
}

// The device keeps the domain and the broad-phase grid in 32-bit floats: corners and extents
// beyond ±FLT_MAX would become infinite (and the grid's cell keys meaningless).
void check_domain_range(const JsonNode& node, const Region& region) {
    constexpr double kLargest = FLT_MAX;
    for (const char* key : {"min", "max"}) {
        const Double3& corner = std::string_view(key) == "min" ? region.min : region.max;
        for (const double c : corner) {
            if (std::abs(c) > kLargest) {
                node.at(key).fail("coordinate " + text(c) +
                                  " does not fit a 32-bit float, in which the device keeps the "
                                  "domain and the broad-phase grid (coordinates must lie within "
                                  "±3.40282e+38)");
            }
        }
    }
    for (int axis = 0; axis < 3; ++axis) {
        const double extent = region.max[axis] - region.min[axis];
        if (!(static_cast<float>(extent) <= FLT_MAX)) {
            node.at("max").fail("the domain's extent " + text(extent) + " along " +
                                std::string(1, "xyz"[axis]) +
                                " does not fit a 32-bit float, in which the broad-phase grid "
                                "measures it (max − min must be at most 3.40282e+38)");
        }
    }
}

Region read_domain(const JsonNode& node) {
    node.check_keys({"min", "max", "walls", "wall_material"}, "domain");
    Region region{node.at("min").vec3(), node.at("max").vec3()};
    for (int axis = 0; axis < 3; ++axis) {
        if (!(region.min[axis] < region.max[axis])) {
            node.at("max").fail("must be greater than min in every component (min " +
                                text(region.min) + ", max " + text(region.max) + ")");
        }
    }
    check_domain_range(node, region);
    return region;
}

// ---- materials ----

std::uint32_t material_named(const JsonNode& node, const SceneDataSet& state) {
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

std::uint32_t material_or_default(const JsonNode& owner, std::string_view key,
                                  const SceneDataSet& state) {
    if (const auto node = owner.find(key)) {
        return material_named(*node, state);
    }
    if (state.materials.empty()) {
        owner.fail("needs a material, but data set '" + state.name +
                   "' defines none (add them under " + state.path + ".materials)");
    }
    return 0;  // the first material
}

// The keys of a material besides "name"; each is also the data-model attribute name.
struct MaterialField {
    const char* key;
    float Material::*member;
    bool required;  // a new material needs it, and it must be > 0 (else >= 0)
};
const MaterialField kMaterialFields[] = {
    {"density", &Material::density, true},
    {"stiffness", &Material::stiffness, true},
    {"normal_damping", &Material::normal_damping, false},
    {"tangential_damping", &Material::tangential_damping, false},
    {"friction", &Material::friction, false},
};

void read_materials(const JsonNode& node, DataSet& data_set, SceneDataSet& state) {
    std::vector<std::string> keys = {"name"};
    for (const MaterialField& field : kMaterialFields) {
        keys.emplace_back(field.key);
    }
    const std::size_t inherited = state.materials.size();
    for (const JsonNode& entry : node.elements()) {
        entry.check_keys(keys, "a material");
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
        Material m = override_inherited ? dem::material(data_set, static_cast<std::uint32_t>(index))
                                        : Material{};
        // New materials need their density and stiffness; inherited ones change what is given.
        for (const MaterialField& field : kMaterialFields) {
            std::optional<JsonNode> value = entry.find(field.key);
            if (!value && field.required && !override_inherited) {
                value = entry.at(field.key);  // throws "missing required key"
            }
            if (value) {
                m.*field.member =
                    field.required ? positive_float(*value) : non_negative_float(*value);
            }
        }
        if (!override_inherited) {
            at_node(entry, [&] { return add_material(data_set, m); });
            state.materials.push_back(name);
            continue;
        }
        auto& materials = data_set.materials();
        for (const MaterialField& field : kMaterialFields) {
            materials.attribute(field.key).set(index, Value{m.*field.member});
        }
    }
}

// ---- walls and planes ----

// The sides of "domain.walls", in the order of dem::add_box_walls.
constexpr std::string_view kWallSides[6] = {"-x", "+x", "-y", "+y", "-z", "+z"};

void add_domain_walls(const JsonNode& node, DataSet& data_set, const SceneDataSet& state) {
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
                    side.fail("unknown wall '" + name + "' (valid: " + join(kWallSides) + ")");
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
            add_wall(data_set, {box.min, normal, wall_material});
        }
        normal[axis] = -1;
        if (sides[2 * axis + 1]) {
            add_wall(data_set, {box.max, normal, wall_material});
        }
    }
}

void read_planes(const JsonNode& node, DataSet& data_set, const SceneDataSet& state) {
    for (const JsonNode& entry : node.elements()) {
        entry.check_keys({"point", "normal", "material"}, "a plane");
        const Double3 point = entry.at("point").vec3();
        const JsonNode normal_node = entry.at("normal");
        const Double3 normal = normal_node.vec3();
        if (normal[0] == 0 && normal[1] == 0 && normal[2] == 0) {
            normal_node.fail("must not be zero");
        }
        const std::uint32_t m = material_or_default(entry, "material", state);
        at_node(entry, [&] { return add_wall(data_set, {point, normal, m}); });
    }
}

// ---- groups: what every generator reads ----

struct SphereDefaults {
    std::uint32_t material = 0;
    std::optional<scene::RadiusRange> radius;
    Double3 velocity{};
    double velocity_jitter = 0;
    Double3 angular_velocity{};
};

scene::RadiusRange read_radius(const JsonNode& node) {
    if (node.is_number()) {
        const double r = positive_float(node);
        return {r, r};
    }
    if (!node.is_object()) {
        node.fail("expected a number or {\"min\": r0, \"max\": r1}, got " + node.describe());
    }
    node.check_keys({"min", "max"}, "a radius range");
    const double min = positive_float(node.at("min"));
    const JsonNode max_node = node.at("max");
    const double max = positive_float(max_node);
    if (max < min) {
        max_node.fail("must be >= min (" + text(min) + "), got " + max_node.describe());
    }
    return {min, max};
}

// What a generator works with: its entry, the group's defaults and the data set so far.
struct GeneratorInput {
    const JsonNode& group;
    const JsonNode& generator;
    const SphereDefaults& defaults;
    const SceneDataSet& state;
    const DataSet& data_set;
    const std::string& group_name;  // the sphere ObjectGroup being filled
    const scene::LoadOptions& options;
    std::uint64_t earlier_host_bytes;  // the data sets loaded before this one
    scene::ProgressThrottle& progress;
    std::uint64_t seed;
    // Independent streams of the seed (generators.hpp): radii, velocities, position jitter.
    Random& radius_random;
    Random& velocity_random;
    Random& jitter_random;
};

// ---- checks before placing: memory and masses ----

// What the loader holds per sphere besides the data set while it builds a group: the Sphere,
// the generator's centre, its copies for the overlap checks (read_group's list, state.balls and
// the OverlapGrid's ball with its cell index).
constexpr std::uint64_t kLoaderBytesPerSphere =
    sizeof(Sphere) + sizeof(Double3) + 3 * sizeof(Ball) + sizeof(std::uint32_t);

std::string count_text(double count) {
    return count < 1e15 ? std::to_string(static_cast<std::uint64_t>(count)) : text(count);
}

// Refuses (at `blame`) `count` more spheres when they and those placed before would not fit the
// host memory: checked before anything is allocated.
void check_sphere_memory(const JsonNode& blame, double count, const GeneratorInput& in) {
    const double total = count + static_cast<double>(in.state.balls.size());
    const scene::ParticleCost cost = scene::particle_cost(in.data_set.group(in.group_name));
    scene::MemoryEstimate estimate = scene::estimate_particles(cost, total, kLoaderBytesPerSphere);
    const double per_sphere = static_cast<double>(estimate.host_bytes) / total;
    estimate.host_bytes += in.earlier_host_bytes;
    const scene::HostLimit host = scene::host_memory_limit(in.options.host_memory_limit);
    const std::uint64_t limit = host.bytes;
    const std::string reason = scene::host_shortfall(estimate, limit, host.what);
    if (reason.empty()) {
        return;
    }
    const double room = static_cast<double>(limit) - static_cast<double>(in.earlier_host_bytes);
    blame.fail(count_text(count) + (count == 1 ? " sphere" : " spheres") +
               (in.state.balls.empty()
                    ? std::string()
                    : " (and the " + std::to_string(in.state.balls.size()) + " placed before)") +
               (in.earlier_host_bytes == 0
                    ? std::string()
                    : " (with " + scene::text_bytes(static_cast<double>(in.earlier_host_bytes)) +
                          " for the data sets before)") +
               " need " + reason + " (about " + scene::text_bytes(per_sphere) +
               " per sphere); about " + count_text(std::floor(std::max(room, 0.0) / per_sphere)) +
               " fit in all");
}

// The data model stores masses as float and the kernels compute the moment of inertia
// 2/5 m R² in float: both must be normal floats, or contacts divide by zero (or infinity).
void check_sphere_mass(const JsonNode& blame, double radius, std::uint32_t material,
                       const GeneratorInput& in) {
    const double density = dem::material(in.data_set, material).density;
    const double volume_factor = 4.0 / 3.0 * std::numbers::pi * density;  // m = factor R³
    const double mass = volume_factor * radius * radius * radius;
    const double inertia = 0.4 * mass * radius * radius;
    constexpr double kSmallest = FLT_MIN;  // smallest normal float
    constexpr double kLargest = FLT_MAX;
    if (mass >= kSmallest && inertia >= kSmallest && mass <= kLargest && inertia <= kLargest) {
        return;
    }
    const double r_low = std::max(std::cbrt(kSmallest / volume_factor),
                                  std::pow(kSmallest / (0.4 * volume_factor), 0.2));
    const double r_high = std::min(std::cbrt(kLargest / volume_factor),
                                   std::pow(kLargest / (0.4 * volume_factor), 0.2));
    blame.fail("radius " + text(radius) + " with material '" + in.state.materials[material] +
               "' (density " + text(density) + ") gives a mass of " + text(mass) +
               " kg and a moment of inertia of " + text(inertia) +
               " kg·m², outside the range of a 32-bit float (masses are stored and inertias "
               "computed in float); radii from " +
               text(r_low) + " to " + text(r_high) + " work with this material");
}

Region read_region(const GeneratorInput& in) {
    const std::optional<Region>& domain = in.state.domain;
    Region region;
    for (const char* key : {"min", "max"}) {
        Double3& corner = std::string_view(key) == "min" ? region.min : region.max;
        if (const auto node = in.generator.find(key)) {
            corner = node->vec3();
        } else if (domain) {
            corner = std::string_view(key) == "min" ? domain->min : domain->max;
        } else {
            in.generator.fail("missing required key '" + std::string(key) +
                              "' (the data set has no domain to default to)");
        }
    }
    for (int axis = 0; axis < 3; ++axis) {
        if (!(region.min[axis] < region.max[axis])) {
            in.generator.fail("the region needs min < max in every component (min " +
                              text(region.min) + ", max " + text(region.max) + ")");
        }
        if (domain &&
            (region.min[axis] < domain->min[axis] || region.max[axis] > domain->max[axis])) {
            in.generator.fail("the region " + text(region.min) + " – " + text(region.max) +
                              " extends outside the domain " + text(domain->min) + " – " +
                              text(domain->max));
        }
    }
    return region;
}

// A generated sphere: the group's material and (jittered) velocities.
Sphere generated_sphere(const GeneratorInput& in, const Double3& centre, double radius) {
    Sphere s;
    s.position = centre;
    s.radius = radius;
    s.material = in.defaults.material;
    s.velocity = in.defaults.velocity;
    for (double& v : s.velocity) {
        v += in.velocity_random.uniform(-in.defaults.velocity_jitter, in.defaults.velocity_jitter);
    }
    s.angular_velocity = in.defaults.angular_velocity;
    return s;
}

// One explicit sphere ("single" generator, or an element of "spheres" of a "list").
Sphere read_explicit_sphere(const JsonNode& node, const GeneratorInput& in) {
    const SphereDefaults& defaults = in.defaults;
    const std::optional<Region>& domain = in.state.domain;
    Sphere s;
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
        s.radius = defaults.radius->sample(in.radius_random);
    } else {
        node.fail("missing required key 'radius' (no radius given for the group either)");
    }
    s.velocity = node.vec3("velocity", defaults.velocity);
    for (double& v : s.velocity) {
        v += in.velocity_random.uniform(-defaults.velocity_jitter, defaults.velocity_jitter);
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
    s.material =
        node.has("material") ? material_named(node.at("material"), in.state) : defaults.material;
    check_sphere_mass(node.find("radius").value_or(in.group.find("radius").value_or(node)),
                      s.radius, s.material, in);
    return s;
}

// ---- groups: the generators ----

// The lattices differ in how close jittered neighbours come and in where the centres lie.
struct Lattice {
    // Two neighbours at distance s, each displaced by at most `jitter` per component, come no
    // closer than s − 2·jitter on the cubic lattice (the axis neighbours are nearest) and
    // s − 2√3·jitter in general (hcp).
    double jitter_factor;
    const char* jitter_factor_text;
    std::vector<Double3> (*centres)(const Region&, double spacing, double margin,
                                    std::size_t max_count);
    double (*size)(const Region&, double spacing, double margin);  // without a max_count
};

std::vector<Sphere> place_lattice(const GeneratorInput& in, scene::GeneratorReport& report,
                                  const Lattice& lattice) {
    const JsonNode& generator = in.generator;
    const scene::RadiusRange& radius = *in.defaults.radius;
    const Region region = read_region(in);
    const double jitter =
        generator.has("position_jitter") ? non_negative(generator.at("position_jitter")) : 0.0;
    const double jitter_reach = lattice.jitter_factor * jitter;
    const double needed = 2 * radius.max + jitter_reach;
    double spacing = needed;
    if (const auto s = generator.find("spacing")) {
        spacing = positive(*s);
        if (spacing < needed * (1 - 1e-12)) {
            s->fail("must be >= " + text(needed) + " (2 × the largest radius" +
                    (jitter > 0
                         ? std::string(" + ") + lattice.jitter_factor_text + " × position_jitter"
                         : std::string()) +
                    ") so that spheres do not overlap (got " + s->describe() + ")");
        }
    }
    std::optional<std::size_t> count;
    if (const auto c = generator.find("count")) {
        count = c->count();
    }
    const double margin = radius.max + jitter;
    // The memory check, before anything is allocated: the spheres the lattice will make (the
    // generator's own limit of kMaxGeneratedSpheres refuses larger lattices first).
    const double size = lattice.size(region, spacing, margin);
    const bool over_limit = size > static_cast<double>(scene::kMaxGeneratedSpheres) &&
                            (!count || *count >= scene::kMaxGeneratedSpheres);
    if (!over_limit) {
        const auto spacing_node = generator.find("spacing");
        check_sphere_memory(count ? generator.at("count") : spacing_node.value_or(generator),
                            count ? std::min(static_cast<double>(*count), size) : size, in);
    }
    const std::vector<Double3> centres = at_node(generator, [&] {
        return lattice.centres(region, spacing, margin,
                               count ? *count : scene::kMaxGeneratedSpheres);
    });
    if (count && centres.size() < *count) {
        generator.at("count").fail("the lattice in the region " + text(region.min) + " – " +
                                   text(region.max) + " holds only " +
                                   std::to_string(centres.size()) + " spheres, fewer than " +
                                   std::to_string(*count));
    }
    report.requested = count ? *count : centres.size();
    std::vector<Sphere> spheres;
    for (Double3 centre : centres) {
        for (double& c : centre) {
            c += in.jitter_random.uniform(-jitter, jitter);
        }
        spheres.push_back(generated_sphere(in, centre, radius.sample(in.radius_random)));
    }
    return spheres;
}

std::vector<Sphere> place_cubic_lattice(const GeneratorInput& in, scene::GeneratorReport& report) {
    return place_lattice(in, report, {2.0, "2", scene::cubic_lattice, scene::cubic_lattice_size});
}

std::vector<Sphere> place_hexagonal_close_packing(const GeneratorInput& in,
                                                  scene::GeneratorReport& report) {
    return place_lattice(in, report,
                         {2.0 * std::sqrt(3.0), "2√3", scene::hexagonal_close_packing,
                          scene::hexagonal_close_packing_size});
}

// Random insertion around every sphere placed before (thesis §6.6); counts its own overlaps.
std::vector<Sphere> place_random_fill(const GeneratorInput& in, scene::GeneratorReport& report) {
    const JsonNode& generator = in.generator;
    const Region region = read_region(in);
    const std::size_t count = generator.at("count").count();
    const std::size_t max_tries = generator.count("max_tries", 100);
    if (max_tries == 0) {
        generator.at("max_tries").fail("must be >= 1");
    }
    if (count <= scene::kMaxGeneratedSpheres) {  // else random_fill refuses it
        check_sphere_memory(generator.at("count"), static_cast<double>(count), in);
    }
    // Never deeper than the DEM's guard allows, never coincident (generators.hpp).
    in.progress.set_requested(count);
    scene::FillOptions options;
    options.max_overlap_ratio = overlap_limit();
    options.on_placed = [&](std::size_t placed) { in.progress.update(placed); };
    scene::FillResult fill = at_node(generator, [&] {
        return scene::random_fill(region, count, *in.defaults.radius, max_tries, in.seed,
                                  in.state.balls, options);
    });
    report.requested = count;
    report.placed_with_overlap = fill.placed_with_overlap;
    report.max_overlap = fill.max_overlap;
    report.tries = fill.tries;
    std::vector<Sphere> spheres;
    for (const Ball& ball : fill.balls) {
        spheres.push_back(generated_sphere(in, ball.centre, ball.radius));
    }
    return spheres;
}

std::vector<Sphere> place_single(const GeneratorInput& in, scene::GeneratorReport& report) {
    std::vector<Sphere> spheres{read_explicit_sphere(in.generator, in)};
    report.requested = spheres.size();
    return spheres;
}

// The keys of one explicit sphere (an element of a list's "spheres").
const std::vector<std::string> kSphereKeys = {"position",         "radius",      "velocity",
                                              "angular_velocity", "orientation", "material"};

std::vector<Sphere> place_list(const GeneratorInput& in, scene::GeneratorReport& report) {
    const JsonNode list = in.generator.at("spheres");
    check_sphere_memory(list, static_cast<double>(list.size()), in);
    std::vector<Sphere> spheres;
    for (const JsonNode& entry : list.elements()) {
        entry.check_keys(kSphereKeys, "a sphere");
        spheres.push_back(read_explicit_sphere(entry, in));
    }
    report.requested = spheres.size();
    return spheres;
}

// The keys every generator has.
const std::vector<std::string> kCommonGeneratorKeys = {"type", "seed", "velocity",
                                                       "velocity_jitter", "angular_velocity"};
const std::vector<std::string> kLatticeKeys = {"min", "max", "spacing", "count", "position_jitter"};

struct Generator {
    std::string_view type;
    std::vector<std::string> keys = {};  // besides kCommonGeneratorKeys
    bool needs_group_radius = false;     // its spheres take the group's "radius"
    // random_fill draws around the spheres placed before and counts its overlaps itself; the
    // others' are counted afterwards, against everything placed before.
    bool counts_own_overlaps = false;
    // The user gives the positions ("separate": true may push deep overlaps apart); the other
    // generators never make deep overlaps among their own spheres.
    bool explicit_positions = false;
    std::string_view overlap_advice = {};  // appended to the overlap warning
    std::vector<Sphere> (*place)(const GeneratorInput&, scene::GeneratorReport&) = nullptr;
};

// The generators, in the order of docs/scene-format.md and of the "valid: ..." message.
const Generator kGenerators[] = {
    {.type = "cubic_lattice",
     .keys = kLatticeKeys,
     .needs_group_radius = true,
     .place = place_cubic_lattice},
    {.type = "hexagonal_close_packing",
     .keys = kLatticeKeys,
     .needs_group_radius = true,
     .place = place_hexagonal_close_packing},
    {.type = "random_fill",
     .keys = {"min", "max", "count", "max_tries"},
     .needs_group_radius = true,
     .counts_own_overlaps = true,
     .overlap_advice = "; the region is crowded, raise max_tries or enlarge it",
     .place = place_random_fill},
    // A sphere's keys at the top level (velocity and angular_velocity are common keys).
    {.type = "single",
     .keys = {"position", "radius", "orientation", "material", "separate"},
     .explicit_positions = true,
     .place = place_single},
    {.type = "list",
     .keys = {"spheres", "separate"},
     .explicit_positions = true,
     .place = place_list},
    {.type = "from_file",
     .keys = kFromFileKeys,
     .place =
         [](const GeneratorInput& in, scene::GeneratorReport& report) {
             return spheres_from_file(
                 in.group, in.generator, in.state.domain, in.defaults.radius, in.radius_random,
                 [&in](const Double3& centre, double radius) {
                     return generated_sphere(in, centre, radius);
                 },
                 report);
         }},
};

// The generator `type_node` names; else an error listing the valid types.
const Generator& generator_named(const JsonNode& type_node) {
    const std::string type = type_node.string();
    std::vector<std::string> types;
    for (const Generator& generator : kGenerators) {
        if (generator.type == type) {
            return generator;
        }
        types.emplace_back(generator.type);
    }
    type_node.fail("unknown generator type '" + type + "' (valid: " + join(types) + ")");
}

// ---- overlaps of the new spheres ----

// "datasets[0].groups[1].generator.spheres[3]", "datasets[0].groups[0] (sphere 12)": the sphere
// `index` of state.balls (or of the group being placed, whose source is already listed).
std::string sphere_label(const SceneDataSet& state, std::size_t index) {
    const auto after = std::upper_bound(
        state.ball_sources.begin(), state.ball_sources.end(), index,
        [](std::size_t i, const SceneDataSet::BallSource& source) { return i < source.first; });
    if (after == state.ball_sources.begin()) {
        return "sphere " + std::to_string(index);
    }
    const SceneDataSet::BallSource& source = *(after - 1);
    const std::string k = std::to_string(index - source.first);
    if (source.type == "list") {
        return source.path + ".generator.spheres[" + k + "]";
    }
    if (source.type == "single") {
        return source.path + ".generator";
    }
    return source.path + " (sphere " + k + ")";
}

bool within_overlap_limit(const scene::OverlapGrid::Contact& contact) {
    return !contact.coincident && contact.ratio <= overlap_limit();
}

bool inside(const std::optional<Region>& domain, const Ball& b) {
    if (!domain) {
        return true;
    }
    for (int axis = 0; axis < 3; ++axis) {
        if (b.centre[axis] - b.radius < domain->min[axis] ||
            b.centre[axis] + b.radius > domain->max[axis]) {
            return false;
        }
    }
    return true;
}

// "separate": true — pushes `b` radially away from the sphere it overlaps most until they
// touch (a coincident pair along a random direction of the group's seed), again while it
// overlaps another beyond the limit.
Ball separated(const scene::OverlapGrid& grid, Ball b, const GeneratorInput& in,
               const std::string& label) {
    constexpr int kMaxMoves = 64;
    for (int move = 0; move < kMaxMoves; ++move) {
        const scene::OverlapGrid::Contact contact = grid.deepest(b);
        if (within_overlap_limit(contact)) {
            if (!inside(in.state.domain, b)) {
                break;
            }
            return b;
        }
        const Ball& other = grid.ball(contact.index);
        Double3 d{b.centre[0] - other.centre[0], b.centre[1] - other.centre[1],
                  b.centre[2] - other.centre[2]};
        double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        while (contact.coincident || !(length > 1e-9 * b.radius)) {
            for (double& c : d) {
                c = in.jitter_random.uniform(-1, 1);
            }
            length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            if (length > 0.1 && length <= 1) {
                break;
            }
        }
        for (int axis = 0; axis < 3; ++axis) {
            b.centre[axis] = other.centre[axis] + d[axis] / length * (b.radius + other.radius);
        }
    }
    throw scene::InputError(
        in.group.source() + ": " + label + ": could not be separated from its neighbours" +
        (in.state.domain ? " inside the domain" : "") + " (\"separate\" moves a sphere at most " +
        std::to_string(kMaxMoves) + " times); give it another position");
}

struct OverlapCount {
    std::size_t count = 0;  // spheres overlapping one placed before them
    double worst = 0;       // the largest overlap (length units)
};

// The new spheres against those placed before and each other. Coincident spheres and overlaps
// deeper than overlap_limit() are refused naming both spheres, or — explicit positions with
// "separate": true — pushed apart. Shallower overlaps are counted for the warning when
// `count_them`, above a relative tolerance that ignores the rounding of spheres that touch
// exactly (lattices at spacing 2R). O(n) with the hash grid.
OverlapCount check_overlaps(const GeneratorInput& in, const Generator& kind, bool separate,
                            std::vector<Sphere>& spheres) {
    double max_radius = 0;
    for (const Ball& b : in.state.balls) {
        max_radius = std::max(max_radius, b.radius);
    }
    for (const Sphere& s : spheres) {
        max_radius = std::max(max_radius, s.radius);
    }
    OverlapCount result;
    if (spheres.empty() || max_radius == 0) {
        return result;
    }
    scene::OverlapGrid grid(max_radius);
    for (const Ball& b : in.state.balls) {
        grid.insert(b);
    }
    const double tolerance = 1e-9 * max_radius;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        Ball b{spheres[i].position, spheres[i].radius};
        const scene::OverlapGrid::Contact contact = grid.deepest(b);
        if (!within_overlap_limit(contact)) {
            const std::string label = sphere_label(in.state, in.state.balls.size() + i);
            if (!separate) {
                const std::string other = sphere_label(in.state, contact.index);
                const std::string advice =
                    kind.explicit_positions
                        ? "; move it, or set \"separate\": true in " + in.group.path() +
                              ".generator to push such spheres apart"
                    : kind.type == "from_file"
                        ? "; fix the positions in the file, or move the spheres placed before"
                        : "; move the generator's region away from the spheres placed before";
                std::string message = in.group.source() + ": " + label + ": ";
                if (contact.coincident) {
                    message += "coincides with " + other + " (both at " + text(b.centre) + ")";
                } else {
                    message += "overlaps " + other + " by " + text(contact.ratio) +
                               " of the smaller radius, more than the limit of " +
                               text(overlap_limit()) +
                               " (the DEM's overlap guard would stop the first step)";
                }
                throw scene::InputError(message + advice);
            }
            b = separated(grid, b, in, label);
            spheres[i].position = b.centre;
        }
        if (!kind.counts_own_overlaps) {
            const double overlap = grid.max_overlap(b);
            if (overlap > tolerance) {
                ++result.count;
                result.worst = std::max(result.worst, overlap);
            }
        }
        grid.insert(b);
    }
    return result;
}

// ---- groups ----

// The sphere group a group entry fills: made when new, refused when another kind's.
std::string sphere_group(const JsonNode& node, DataSet& data_set) {
    const JsonNode name_node = node.find("name").value_or(node);
    std::string group = node.string("name", kSpheres);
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
        at_node(name_node, [&] { return &add_sphere_group(data_set, group); });
    }
    return group;
}

void read_group(const JsonNode& node, DataSet& data_set, SceneDataSet& state, scene::Scene& scene,
                const scene::LoadOptions& options) {
    node.check_keys({"name", "material", "radius", "generator"}, "a group");
    const std::string group = sphere_group(node, data_set);

    SphereDefaults defaults;
    defaults.material = material_or_default(node, "material", state);
    if (const auto radius = node.find("radius")) {
        defaults.radius = read_radius(*radius);
    }
    const JsonNode generator = node.at("generator");
    if (!generator.is_object()) {
        generator.fail("expected an object with a \"type\", got " + generator.describe());
    }
    const Generator& kind = generator_named(generator.at("type"));
    std::vector<std::string> keys = kCommonGeneratorKeys;
    keys.insert(keys.end(), kind.keys.begin(), kind.keys.end());
    generator.check_keys(keys, kind.type);

    const std::uint64_t seed = generator.count("seed", fnv1a(node.path()));
    defaults.velocity = generator.vec3("velocity", {});
    defaults.velocity_jitter =
        generator.has("velocity_jitter") ? non_negative(generator.at("velocity_jitter")) : 0.0;
    defaults.angular_velocity = generator.vec3("angular_velocity", {});
    Random radius_random = Random::stream(seed, 1);
    Random velocity_random = Random::stream(seed, 3);
    Random jitter_random = Random::stream(seed, 4);

    scene::GeneratorReport report;
    report.data_set = state.name;
    report.group = group;
    report.path = node.path();
    report.type = std::string(kind.type);

    if (kind.needs_group_radius && !defaults.radius) {
        node.at("radius");  // throws "missing required key 'radius'"
    }
    const bool separate = generator.has("separate") && generator.at("separate").boolean();
    scene::ProgressThrottle progress(options.progress, node.path(), 0);
    const std::uint64_t earlier = scene::estimate_scene_memory(scene).host_bytes;
    const GeneratorInput input{node,          generator,       defaults,     state,    data_set,
                               group,         options,         earlier,      progress, seed,
                               radius_random, velocity_random, jitter_random};
    if (defaults.radius) {  // the extremes of the group's radii with its material
        const JsonNode radius = node.at("radius");
        for (const double r : {defaults.radius->min, defaults.radius->largest()}) {
            check_sphere_mass(radius, r, defaults.material, input);
        }
    }
    std::vector<Sphere> spheres = kind.place(input, report);

    state.ball_sources.push_back({state.balls.size(), node.path(), std::string(kind.type)});
    const OverlapCount overlaps = check_overlaps(input, kind, separate, spheres);
    if (!kind.counts_own_overlaps) {
        report.placed_with_overlap = overlaps.count;
        report.max_overlap = overlaps.worst;
    }
    state.balls.reserve(state.balls.size() + spheres.size());
    if (!kind.counts_own_overlaps) {  // random_fill reported while it placed its spheres
        progress.set_requested(spheres.size());
    }
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const Sphere& s = spheres[i];
        at_node(node, [&] { return add_sphere(data_set, s, group); });
        state.balls.push_back({s.position, s.radius});
        if (!kind.counts_own_overlaps) {
            progress.update(i + 1);
        }
    }
    progress.finish(spheres.size());
    report.placed = spheres.size();
    if (report.placed_with_overlap > 0) {
        scene.warnings.push_back(
            scene.source + ": " + node.path() + ": " + std::to_string(report.placed_with_overlap) +
            " of " + std::to_string(report.placed) + " spheres overlap spheres placed before them" +
            " (largest overlap " + text(report.max_overlap) + ")" +
            std::string(kind.overlap_advice));
    }
    scene.reports.push_back(std::move(report));
}

// ---- checks after building ----

void check_time_step(DataSet& data_set, const SceneDataSet& state, scene::Scene& scene) {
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
        const auto pair = combine(dem::material(data_set, a), dem::material(data_set, b));
        if (!(pair.stiffness > 0)) {
            return;
        }
        double t_c = 0;
        try {
            t_c = scene::contact_time(pair.stiffness, pair.normal_damping, m_eff);
        } catch (const Error& error) {
            throw scene::InputError(scene.source + ": " + state.path + " ('" + state.name +
                                    "'): the contact of materials '" + state.materials[a] +
                                    "' and '" + state.materials[b] + "'" + (wall ? " (wall)" : "") +
                                    " for the lightest sphere (m = " + text(mass) +
                                    " kg) cannot be estimated: " + error.what());
        }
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
    const double limit = worst.contact_time / scene::kStepsPerContact;
    if (dt > limit) {
        scene.warnings.push_back(
            scene.source + ": " + state.path + " ('" + state.name + "'): dt = " + text(dt) +
            " s is above t_c/20 = " + text(limit) + " s for " + worst.pair +
            " contacts (contact time t_c = " + text(worst.contact_time) +
            " s for the lightest sphere, m = " + text(worst.mass) +
            " kg); contacts are under-resolved and the run may blow up: use dt <= " + text(limit) +
            " or softer springs");
    }
}

}  // namespace

double overlap_limit() {
    return DemFastLimits{}.max_overlap_ratio;
}

DataSet read_new_data_set(const JsonNode& entry, SceneDataSet& state) {
    StepParameters parameters;
    if (const auto p = entry.find("parameters")) {
        read_parameters(*p, parameters);
    }
    if (const auto domain = entry.find("domain")) {
        state.domain = read_domain(*domain);
        parameters.domain_min = state.domain->min;
        parameters.domain_max = state.domain->max;
    }
    DataSet data_set(state.name);
    make_dem_data_set(data_set, parameters);
    return data_set;
}

void override_parameters(const JsonNode& node, DataSet& data_set) {
    check_parameter_keys(node);
    auto& parameters = data_set.parameters();
    if (const auto dt = node.find("dt")) {
        parameters.set("dt", Value{positive_float(*dt)});
    }
    for (const VectorParameter& vector : kVectorParameters) {
        if (const auto field = node.find(vector.key)) {
            const Double3 v = field->vec3();
            parameters.set(vector.key,
                           Value{Float3{static_cast<float>(v[0]), static_cast<float>(v[1]),
                                        static_cast<float>(v[2])}});
        }
    }
}

void read_data_set_sections(const JsonNode& entry, DataSet& data_set, SceneDataSet& state,
                            scene::Scene& scene, const scene::LoadOptions& options) {
    if (const auto materials = entry.find("materials")) {
        read_materials(*materials, data_set, state);
    }
    if (const auto domain = entry.find("domain")) {
        add_domain_walls(*domain, data_set, state);
    }
    if (const auto planes = entry.find("planes")) {
        read_planes(*planes, data_set, state);
    }
    if (const auto groups = entry.find("groups")) {
        for (const JsonNode& group : groups->elements()) {
            at_node(group, [&] { read_group(group, data_set, state, scene, options); });
        }
    }
    if (const auto labsphere = entry.find("labsphere")) {  // docs/labsphere.md
        at_node(*labsphere, [&] {
            labsphere::read_labsphere_section(*labsphere, data_set,
                                              [&](const JsonNode& owner, std::string_view key) {
                                                  return material_or_default(owner, key, state);
                                              });
        });
    }
    check_time_step(data_set, state, scene);
}

}  // namespace viper::dem

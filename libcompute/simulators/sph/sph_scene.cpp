#include "libcompute/simulators/sph/sph_scene.hpp"

#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "libcompute/simulators/scene/scene_memory.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"
#include "libcompute/simulators/sph/sph_scenes.hpp"

namespace viper::sph {

namespace {

using scene::JsonNode;

double positive(const JsonNode& node, std::string_view key, double fallback) {
    const auto found = node.find(key);
    return found ? scene::positive(*found) : fallback;
}

EquationOfState read_eos(const JsonNode& node, EquationOfState fallback) {
    const auto found = node.find("equation_of_state");
    if (!found)
        return fallback;
    const std::string name = found->string();
    if (name == "tait")
        return EquationOfState::Tait;
    if (name == "ideal_gas")
        return EquationOfState::IdealGas;
    found->fail("unknown equation of state '" + name + "' (tait, ideal_gas)");
}

// Parameters a scene may override, by data-model name (docs/sph.md): floats, then flags.
const std::vector<std::string> kFloatParameters = {"dt",
                                                   "particle_mass",
                                                   "smoothing_length",
                                                   "rest_density",
                                                   "gas_constant",
                                                   "tait_stiffness",
                                                   "tait_exponent",
                                                   "viscosity",
                                                   "surface_tension",
                                                   "surface_threshold",
                                                   "wall_distance",
                                                   "wall_stiffness",
                                                   "wall_damping",
                                                   "pressure_gradient_scale"};

void override_parameters(const JsonNode& node, DataSet& set) {
    std::vector<std::string> valid = kFloatParameters;
    valid.insert(valid.end(), {"gravity", "external_force", "clamp_negative_pressure"});
    node.check_keys(valid, "sph.parameters");
    auto& parameters = set.parameters();
    for (const auto& name : kFloatParameters) {
        if (const auto field = node.find(name)) {
            const float value = field->float_value();
            if (!(value >= 0))
                field->fail("must be >= 0 (got " + field->describe() + ")");
            parameters.set(name, Value{value});
        }
    }
    for (const char* name : {"gravity", "external_force"})
        if (const auto vector = node.find(name)) {
            const auto v = vector->vec3();
            parameters.set(name, Value{Float3{float(v[0]), float(v[1]), float(v[2])}});
        }
    if (const auto clamp = node.find("clamp_negative_pressure"))
        parameters.set("clamp_negative_pressure", Value{std::uint32_t{clamp->boolean() ? 1u : 0u}});
    // Recheck the whole set (a parameter may now contradict another, e.g. h vs the tank).
    try {
        DataSet check("check");
        make_sph_data_set(check, fluid_parameters(set));
    } catch (const Error& error) {
        // "SPH parameter 'h' …": at that key when the user set it.
        const std::string what = error.what();
        const auto open = what.find('\'');
        const auto close = open == std::string::npos ? open : what.find('\'', open + 1);
        const std::string name =
            close == std::string::npos ? std::string() : what.substr(open + 1, close - open - 1);
        if (const auto field = name.empty() ? std::nullopt : node.find(name))
            field->fail(what);
        node.fail(what);
    }
}

// The keys every generator has, on top of its own geometry keys (`specific`).
template <class Spec>
void read_fluid_keys(const JsonNode& node, std::vector<std::string> specific,
                     const std::string& generator, Spec& spec) {
    specific.insert(specific.end(), {"generator", "name", "parameters", "spacing", "speed_of_sound",
                                     "equation_of_state"});
    node.check_keys(specific, "sph (" + generator + ")");
    spec.spacing = positive(node, "spacing", spec.spacing);
    spec.speed_of_sound = node.number("speed_of_sound", spec.speed_of_sound);
    spec.equation_of_state = read_eos(node, spec.equation_of_state);
}

// The first of `keys` the user set ("spacing" first: the usual culprit), else the section.
JsonNode blamed_key(const JsonNode& node, std::initializer_list<std::string_view> keys) {
    for (const std::string_view key : keys)
        if (const auto found = node.find(key))
            return *found;
    return node;
}

// "spacing 1e-05, column_width 0.1" — the values of those keys the user set.
std::string given_values(const JsonNode& node, std::initializer_list<std::string_view> keys) {
    std::string out;
    for (const std::string_view key : keys)
        if (const auto found = node.find(key))
            out += (out.empty() ? "" : ", ") + std::string(key) + " " + found->describe();
    return out;
}

// Refuses `particles` (computed from `keys`, spacing first) when they would not fit the host
// memory, before the generator allocates anything.
void check_particle_memory(const JsonNode& node, double particles,
                           std::initializer_list<std::string_view> keys,
                           const scene::LoadOptions& options) {
    DataSet layout("layout");
    const scene::ParticleCost cost = scene::particle_cost(add_fluid_group(layout));
    const scene::MemoryEstimate estimate = scene::estimate_particles(cost, particles);
    const scene::HostLimit host = scene::host_memory_limit(options.host_memory_limit);
    const std::uint64_t limit = host.bytes;
    const std::string reason = scene::host_shortfall(estimate, limit, host.what);
    if (reason.empty())
        return;
    const std::string count = std::isfinite(particles) ? scene::text(particles) : "more than 1e308";
    const std::string values = given_values(node, keys);
    const bool several = values.find(',') != std::string::npos;
    const double per_particle = 3.0 * static_cast<double>(cost.attribute_bytes);
    blamed_key(node, keys)
        .fail((values.empty() ? std::string("the generator's defaults give")
                              : values + (several ? " give" : " gives")) +
              " about " + count + " particles, which need " + reason + " (about " +
              scene::text_bytes(per_particle) + " per particle); at most about " +
              scene::text(std::floor(static_cast<double>(limit) / per_particle)) + " fit");
}

// Runs a generator, blaming a derived parameter a float cannot hold on the key that set it
// (inside at_node, which names the section for the generator's other errors).
template <class Build>
void build_blaming_keys(const JsonNode& node, Build build) {
    try {
        build();
    } catch (const DerivedParameterError& error) {
        // The tank comes from the geometry keys, everything else from the spacing and c0.
        const JsonNode key = error.parameter == "domain_max"
                                 ? blamed_key(node, {"tank_length", "tank_height", "tank_width",
                                                     "depth", "width", "height"})
                                 : blamed_key(node, {"spacing", "speed_of_sound"});
        const bool defaults = key.path() == node.path();
        const std::string name = key.path().substr(key.path().rfind('.') + 1);
        key.fail((defaults ? std::string("the generator's defaults give ")
                           : name + " " + key.describe() + " gives ") +
                 error.what() + "; the data model stores SPH parameters as float");
    }
}

}  // namespace

DataSet read_sph_section(const JsonNode& node, const scene::LoadOptions& options) {
    const auto generator_node = node.at("generator");
    const std::string generator = generator_node.string();
    DataSet set(node.string("name", generator));
    if (generator == "dam_break") {
        DamBreakSpec spec;
        read_fluid_keys(node,
                        {"column_width", "height_ratio", "depth", "tank_length", "tank_height",
                         "artificial_viscosity"},
                        generator, spec);
        spec.column_width = positive(node, "column_width", spec.column_width);
        spec.height_ratio = positive(node, "height_ratio", spec.height_ratio);
        spec.depth = positive(node, "depth", spec.depth);
        spec.tank_length = positive(node, "tank_length", spec.tank_length);
        spec.tank_height = positive(node, "tank_height", spec.tank_height);
        spec.artificial_viscosity = node.number("artificial_viscosity", spec.artificial_viscosity);
        check_particle_memory(node, dam_break_particles(spec),
                              {"spacing", "column_width", "height_ratio", "depth"}, options);
        scene::at_node(node,
                       [&] { build_blaming_keys(node, [&] { build_dam_break(set, spec); }); });
    } else if (generator == "hydrostatic_column") {
        HydrostaticSpec spec;
        read_fluid_keys(node, {"width", "height"}, generator, spec);
        spec.width = positive(node, "width", spec.width);
        spec.height = positive(node, "height", spec.height);
        check_particle_memory(node, hydrostatic_column_particles(spec),
                              {"spacing", "width", "height"}, options);
        scene::at_node(
            node, [&] { build_blaming_keys(node, [&] { build_hydrostatic_column(set, spec); }); });
    } else if (generator == "drop_into_tank") {
        DropSpec spec;
        read_fluid_keys(node,
                        {"tank_width", "tank_height", "pool_depth", "drop_size", "drop_height"},
                        generator, spec);
        spec.tank_width = positive(node, "tank_width", spec.tank_width);
        spec.tank_height = positive(node, "tank_height", spec.tank_height);
        spec.pool_depth = positive(node, "pool_depth", spec.pool_depth);
        spec.drop_size = positive(node, "drop_size", spec.drop_size);
        spec.drop_height = positive(node, "drop_height", spec.drop_height);
        check_particle_memory(node, drop_into_tank_particles(spec),
                              {"spacing", "tank_width", "pool_depth", "drop_size"}, options);
        scene::at_node(node,
                       [&] { build_blaming_keys(node, [&] { build_drop_into_tank(set, spec); }); });
    } else {
        generator_node.fail("unknown SPH generator '" + generator +
                            "' (dam_break, hydrostatic_column, drop_into_tank)");
    }
    if (const auto parameters = node.find("parameters"))
        override_parameters(*parameters, set);
    return set;
}

}  // namespace viper::sph

#include "libcompute/cli/simulation.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>

#include "libcompute/cli/option_checks.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/simulators/scene/scene_memory.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"

namespace viper::cli {

namespace {

// What the command line knows of each particle simulator a scene can name.
struct SimulatorKind {
    const char* name;       // the scene's "simulator"
    const char* label;      // for messages
    const char* particles;  // the group it moves
    const std::vector<NamedProgram>& (*programs)();
    std::unique_ptr<ParticleSimulator> (*make)(ComputeContext&, DataSets, const ParticleOptions&);
};

template <class AnySimulator, class Options>
std::unique_ptr<ParticleSimulator> make(ComputeContext& context, DataSets data_sets,
                                        const ParticleOptions& chosen) {
    Options options;
    static_cast<ParticleOptions&>(options) = chosen;
    return std::make_unique<AnySimulator>(context, std::move(data_sets), std::move(options));
}

constexpr SimulatorKind kSimulators[] = {
    {"dem", "DEM", dem::kSpheres, &dem::DemSimulator::named_programs,
     &make<dem::DemSimulator, dem::DemOptions>},
    {"sph", "SPH", sph::kFluid, &sph::SphSimulator::named_programs,
     &make<sph::SphSimulator, sph::SphOptions>},
};

const SimulatorKind& simulator_kind(const std::string& name) {
    for (const SimulatorKind& kind : kSimulators)
        if (name == kind.name)
            return kind;
    // The scene reader refuses other names; this is for plans built by hand.
    throw Error("unknown simulator '" + name + "' (dem, sph)");
}

ChosenBroadphase choose_broadphase(const SimulationChoices& choices, const scene::Scene& scene) {
    const auto& chosen = scene.run.broadphase;
    ChosenBroadphase result;
    result.method =
        choices.broadphase.value_or(chosen.method.value_or(ParticleOptions{}.broadphase));
    RebuildOverrides rebuild = chosen.rebuild;
    if (choices.rebuild)
        rebuild.rule = parse_rebuild_rule(*choices.rebuild);
    if (choices.offset)
        rebuild.offset_fraction = choices.offset;
    if (choices.max_speed)
        rebuild.max_speed = choices.max_speed;
    result.rebuild = with_overrides(default_rebuild_policy(result.method), rebuild);
    return result;
}

bool has_labsphere_objects(const DataSets& data_sets) {
    for (const DataSet& set : data_sets.all())
        if (labsphere::has_labsphere_objects(set))
            return true;
    return false;
}

std::string choose_program(const SimulationChoices& choices, const scene::Scene& scene,
                           const SimulatorKind& kind, const SimulationPlan& plan) {
    std::string program = choices.program.value_or(scene.run.program.value_or("fast"));
    const auto& programs = kind.programs();
    if (!find_program(programs, program))
        throw Error("--program " + program + ": " + kind.label + " scenes run the programs " +
                    program_names(programs));
    if (plan.simulator != "dem")
        return program;
    // The fast program has no LabSphere steps (docs/labsphere.md): such scenes default to the
    // thesis program; asking for fast explicitly gets the simulator's refusal.
    if (!choices.program && !scene.run.program && has_labsphere_objects(plan.data_sets)) {
        program = "thesis";
        std::cerr << "the scene has LabSphere objects (wedges, sinks, double-sphere boundary): "
                     "running the thesis program (the fast one has no such steps)\n";
    }
    if (program == "fast" && plan.broadphase.rebuild.rule == RebuildRule::fixed_skip)
        std::cerr << "warning: the fast program rebuilds its lists by displacement, never later "
                     "than fixed_skip would; use --program thesis for the thesis's fixed skip\n";
    return program;
}

}  // namespace

void add_simulation_options(CLI::App& command, SimulationChoices& choices) {
    command.add_option("--broadphase", choices.broadphase,
                       "Neighbour search method: " + broadphase_name_list());
    command.add_option("--rebuild", choices.rebuild,
                       "When to rebuild it: every_step, displacement, fixed_skip");
    command
        .add_option("--offset", choices.offset,
                    "Offset (Verlet skin) as a fraction of the largest radius")
        ->check(finite_number_at_least(0));
    command.add_option("--max-speed", choices.max_speed, "v_max for fixed_skip rebuilds [m/s]")
        ->check(finite_number_above(0));
    command
        .add_option("--program", choices.program,
                    "Step program: DEM fast (default; thesis for LabSphere scenes), thesis (the "
                    "reference), fused (docs/dem.md); SPH readable, fast (default, docs/sph.md)")
        ->check(CLI::IsMember({"thesis", "fused", "fast", "readable"}));
}

SimulationPlan plan_simulation(scene::Scene& scene, const SimulationChoices& choices) {
    const SimulatorKind& kind = simulator_kind(scene.simulator);
    SimulationPlan plan;
    plan.simulator = kind.name;
    plan.label = kind.label;
    plan.particles = kind.particles;
    plan.scene_name = scene.name;
    plan.scene_source = scene.source;
    plan.scene_hash = output::scene_content_hash(scene.data_sets);
    plan.data_sets = std::move(scene.data_sets);
    plan.broadphase = choose_broadphase(choices, scene);
    plan.program = choose_program(choices, scene, kind, plan);
    return plan;
}

namespace {

std::string meta_value(const output::CheckpointMeta& meta, const char* key) {
    const auto record = meta.values.find(key);
    return record == meta.values.end() ? "" : record->second;
}

// "scene 'pour' (pour.json, content 0x…)".
std::string describe_scene(const std::string& name, const std::string& source,
                           const std::string& hash) {
    return "scene '" + name + "' (" + (source.empty() ? "no file" : source) + ", content " + hash +
           ")";
}

}  // namespace

void restart_from(const std::string& path, SimulationPlan& plan, bool allow_other_scene) {
    auto checkpoint = output::load_checkpoint(path);
    const auto& meta = checkpoint.meta;
    const std::string recorded = meta_value(meta, output::kMetaSimulator);
    const std::string written_by = recorded.empty() ? "dem" : recorded;
    if (written_by != plan.simulator)
        throw Error("--restart " + path + ": a checkpoint of a '" + written_by +
                    "' run, not of this '" + plan.simulator + "' scene");
    output::validate_checkpoint(checkpoint, "--restart " + path);
    // The checkpoint's state under this scene's options (dt is the checkpoint's, but the program,
    // outputs and steps are the scene's): only meant for the scene that wrote it.
    const std::string name = meta_value(meta, output::kMetaScene);
    const std::string hash = meta_value(meta, output::kMetaSceneHash);
    if (hash.empty()) {
        std::cerr << "warning: --restart " << path
                  << ": the checkpoint does not record its scene (written by an older viper); "
                     "it cannot be checked to belong to this scene\n";
    } else if (name != plan.scene_name || hash != plan.scene_hash) {
        const std::string mismatch =
            "--restart " + path + ": the checkpoint is of " +
            describe_scene(name, meta_value(meta, output::kMetaSceneSource), hash) +
            ", not of this " + describe_scene(plan.scene_name, plan.scene_source, plan.scene_hash);
        if (!allow_other_scene)
            throw Error(mismatch +
                        "; restart it with its own scene, or pass --allow-other-scene to run its "
                        "state under this scene's options");
        std::cerr << "warning: " << mismatch << " (--allow-other-scene)\n";
    }
    plan.data_sets = std::move(checkpoint.data_sets);
    plan.resumed = checkpoint.meta;
    plan.restarted = true;
    std::cerr << "restarting from " << path << " at step " << checkpoint.meta.step << "\n";
}

std::map<std::string, std::string> checkpoint_values(const SimulationPlan& plan) {
    return {{output::kMetaSimulator, plan.simulator},
            {output::kMetaScene, plan.scene_name},
            {output::kMetaSceneSource, plan.scene_source},
            {output::kMetaSceneHash, plan.scene_hash}};
}

scene::Scene load_scene_for_simulation(const std::string& path, bool quiet) {
    // The loader calls at most every kProgressInterval and once at the end; the end is printed
    // only to finish a line already shown.
    scene::LoadOptions options;
    bool reported = false;
    if (!quiet)
        options.progress = [&reported](const scene::GenerationProgress& p) {
            if (p.fraction >= 1 && !reported)
                return;
            std::cerr << "\r" << p.path << ": " << p.placed << " of " << p.requested << " placed"
                      << (p.fraction >= 1 ? "\n" : "") << std::flush;
            reported = p.fraction < 1;
        };
    return path.empty() ? scene::load_default_scene(options) : scene::load_scene(path, options);
}

std::unique_ptr<ParticleSimulator> start_simulation(ComputeContext& context, SimulationPlan plan) {
    scene::check_device_memory(scene::estimate_data_set_memory(plan.data_sets.active()),
                               context.device().global_memory_bytes,
                               context.device().max_allocation_bytes, plan.scene_source);
    ParticleOptions options;
    options.broadphase = plan.broadphase.method;
    options.rebuild = plan.broadphase.rebuild;
    options.program = plan.program;
    options.prime_forces = !plan.restarted;  // the checkpoint holds the forces (docs/dem.md)
    auto simulator =
        simulator_kind(plan.simulator).make(context, std::move(plan.data_sets), options);
    simulator->set_clock(plan.resumed.step, plan.resumed.time);
    return simulator;
}

std::string describe(const SimulationPlan& plan) {
    std::ostringstream text;
    text << plan.label << ", program " << plan.program << ", neighbour search "
         << plan.broadphase.method << " (rebuild "
         << rebuild_rule_name(plan.broadphase.rebuild.rule) << ", offset "
         << plan.broadphase.rebuild.offset_fraction << " r_max)";
    return text.str();
}

}  // namespace viper::cli

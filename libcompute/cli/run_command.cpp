// `viper run`: a DEM scene (a JSON file, or the embedded default) on an OpenCL device, with
// progress, frames for ParaView/OVITO, checkpoints, and a closing summary.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "libcompute/cli/commands.hpp"
#include "libcompute/cli/run_support.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/simulators/output/checkpoint.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace viper::cli {

namespace {

// Closing summary: energies, largest overlap and speed, from the host copy of the state.
void print_summary(const DataSet& set, const dem::DemSimulator& simulator, double seconds,
                   std::uint64_t steps_run) {
    const auto& spheres = set.group(dem::kSpheres);
    const auto& velocity = spheres.attribute("velocity");
    const auto& angular = spheres.attribute("angular_velocity");
    const auto& mass = spheres.attribute("mass");
    const auto& radius = spheres.attribute("radius");
    const auto& overlap = spheres.attribute("max_overlap");
    const auto gravity = set.parameters().as<Float3>("gravity");
    double kinetic = 0, rotational = 0, potential = 0, max_overlap = 0, max_speed = 0;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const auto& v = velocity.at<Float3>(i);
        const auto& w = angular.at<Float3>(i);
        const double m = mass.at<float>(i);
        const double r = radius.at<float>(i);
        const double v2 = double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z;
        kinetic += 0.5 * m * v2;
        rotational +=
            0.5 * 0.4 * m * r * r * (double(w.x) * w.x + double(w.y) * w.y + double(w.z) * w.z);
        const auto x = dem::centre(spheres, i);
        potential -= m * (gravity.x * x[0] + gravity.y * x[1] + gravity.z * x[2]);
        max_overlap = std::max(max_overlap, double(overlap.at<float>(i)));
        max_speed = std::max(max_speed, std::sqrt(v2));
    }
    std::printf("summary after step %llu (t = %.6g s):\n",
                static_cast<unsigned long long>(simulator.steps()), simulator.time());
    std::printf("  spheres              %zu\n", spheres.size());
    std::printf("  kinetic energy       %.6g J (translational %.6g, rotational %.6g)\n",
                kinetic + rotational, kinetic, rotational);
    std::printf("  potential energy     %.6g J (gravity, relative to the origin)\n", potential);
    std::printf("  max overlap          %.4g %% of a radius\n", 100 * max_overlap);
    std::printf("  max velocity         %.6g m/s\n", max_speed);
    std::printf("  outside the domain   %u spheres\n", simulator.spheres_outside_domain());
    if (labsphere::sink_count(set) > 0) {
        std::printf("  captured in sinks   ");
        for (const auto count : labsphere::captured_counts(set))
            std::printf(" %u", count);
        std::printf(" (of %zu spheres)\n", spheres.size());
    }
    const auto& policy = simulator.rebuild_schedule().policy();
    std::printf("  neighbour search     %s, rebuild %s, offset %.3g r_max: %llu builds",
                std::string(simulator.broadphase().name()).c_str(),
                std::string(rebuild_rule_name(policy.rule)).c_str(), policy.offset_fraction,
                static_cast<unsigned long long>(simulator.neighbour_builds()));
    if (policy.rule == RebuildRule::fixed_skip)
        std::printf(", %llu late (v_max %.3g m/s exceeded)",
                    static_cast<unsigned long long>(simulator.rebuild_schedule().late_rebuilds()),
                    policy.max_speed);
    std::printf("\n");
    if (seconds > 0 && steps_run > 0)
        std::printf("  throughput           %.0f steps/s, %.3g particle-steps/s (%.2f s)\n",
                    double(steps_run) / seconds,
                    double(steps_run) * double(spheres.size()) / seconds, seconds);
}

void run(const RunOptions& options) {
    scene::Scene loaded =
        options.scene.empty() ? scene::load_default_scene() : scene::load_scene(options.scene);
    if (loaded.simulator == "sph") {
        run_sph(options, std::move(loaded));
        return;
    }
    if (!options.quiet)
        std::cerr << scene::summary(loaded);
    for (const auto& warning : loaded.warnings)
        std::cerr << "warning: " << warning << "\n";

    DataSets data_sets = std::move(loaded.data_sets);
    dem::DemOptions dem_options;
    // The command line overrides the scene's "run.broadphase", which overrides the defaults.
    const auto broadphase = choose_broadphase(options, loaded, dem_options.broadphase);
    dem_options.broadphase = broadphase.method;
    dem_options.rebuild = broadphase.rebuild;
    dem_options.program = choose_dem_program(options, loaded, data_sets, broadphase.rebuild);
    const output::CheckpointMeta resumed = restart_from_checkpoint(options, data_sets, "dem");
    if (!options.restart.empty())
        dem_options.prime_forces = false;  // the checkpoint holds the forces (docs/dem.md)

    ComputeContext context({.device = options.device, .profiling = false});
    std::cerr << "device: " << context.device().name << " (" << context.device().platform_name
              << ")\n";
    dem::DemSimulator simulator(context, std::move(data_sets), dem_options);
    simulator.set_clock(resumed.step, resumed.time);

    const std::uint64_t steps = options.steps.value_or(loaded.run.steps.value_or(1000));
    const auto chosen_outputs = choose_outputs(options, loaded, dem::kSpheres, "dem");
    const RunOutputs& outputs = chosen_outputs.outputs;
    auto& set = simulator.data_sets().active();
    const double seconds =
        run_with_outputs(simulator, steps, outputs, set.group(dem::kSpheres).size(), options.quiet);
    print_summary(set, simulator, seconds, steps);
}

}  // namespace

ChosenBroadphase choose_broadphase(const SimulationChoices& options, const scene::Scene& scene,
                                   const std::string& fallback) {
    const auto& chosen = scene.run.broadphase;
    ChosenBroadphase result;
    result.method = options.broadphase.value_or(chosen.method.value_or(fallback));
    RebuildOverrides rebuild = chosen.rebuild;
    if (options.rebuild)
        rebuild.rule = parse_rebuild_rule(*options.rebuild);
    if (options.offset)
        rebuild.offset_fraction = options.offset;
    if (options.max_speed)
        rebuild.max_speed = options.max_speed;
    result.rebuild = with_overrides(default_rebuild_policy(result.method), rebuild);
    return result;
}

std::string choose_dem_program(const SimulationChoices& options, const scene::Scene& scene,
                               const DataSets& data_sets, const RebuildPolicy& rebuild) {
    std::string program = options.program.value_or(scene.run.program.value_or("fast"));
    // The fast program has no LabSphere steps (docs/labsphere.md): such scenes default to the
    // thesis program; asking for fast explicitly gets the simulator's refusal.
    if (!options.program && !scene.run.program) {
        bool labsphere_objects = false;
        for (const DataSet& set : data_sets.all())
            labsphere_objects = labsphere_objects || labsphere::has_labsphere_objects(set);
        if (labsphere_objects) {
            program = "thesis";
            std::cerr << "the scene has LabSphere objects (wedges, sinks, double-sphere "
                         "boundary): running the thesis program (the fast one has no such "
                         "steps)\n";
        }
    }
    if (program == "fast" && rebuild.rule == RebuildRule::fixed_skip)
        std::cerr << "warning: the fast program rebuilds its lists by displacement, never later "
                     "than fixed_skip would; use --program thesis for the thesis's fixed skip\n";
    return program;
}

std::string choose_sph_program(const SimulationChoices& options, const scene::Scene& scene) {
    std::string program = options.program.value_or(scene.run.program.value_or("fast"));
    if (program != "readable" && program != "fast")
        throw Error("--program " + program +
                    ": an SPH scene runs the 'readable' or the 'fast' program");
    return program;
}

output::CheckpointMeta restart_from_checkpoint(const RunOptions& options, DataSets& data_sets,
                                               const std::string& simulator) {
    if (options.restart.empty())
        return {};
    auto checkpoint = output::load_checkpoint(options.restart);
    const auto record = checkpoint.meta.values.find("simulator");
    const std::string written_by = record == checkpoint.meta.values.end() ? "dem" : record->second;
    if (written_by != simulator)
        throw Error("--restart " + options.restart + ": a checkpoint of a '" + written_by +
                    "' run, not of this '" + simulator + "' scene");
    data_sets = std::move(checkpoint.data_sets);
    std::cerr << "restarting from " << options.restart << " at step " << checkpoint.meta.step
              << "\n";
    return checkpoint.meta;
}

void add_simulation_options(CLI::App& command, SimulationChoices& choices) {
    command.add_option("--broadphase", choices.broadphase,
                       "Neighbour search method: " + broadphase_name_list());
    command.add_option("--rebuild", choices.rebuild,
                       "When to rebuild it: every_step, displacement, fixed_skip");
    command
        .add_option("--offset", choices.offset,
                    "Offset (Verlet skin) as a fraction of the largest radius")
        ->check(CLI::NonNegativeNumber);
    command.add_option("--max-speed", choices.max_speed, "v_max for fixed_skip rebuilds [m/s]")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--program", choices.program,
                    "Step program: DEM fast (default; thesis for LabSphere scenes), thesis (the "
                    "reference), fused (docs/dem.md); SPH readable, fast (default, docs/sph.md)")
        ->check(CLI::IsMember({"thesis", "fused", "fast", "readable"}));
}

ChosenOutputs choose_outputs(const RunOptions& options, const scene::Scene& scene,
                             const std::string& group, const std::string& simulator) {
    ChosenOutputs chosen;
    RunOutputs& outputs = chosen.outputs;
    outputs.simulator = simulator;
    const auto scene_output = scene.run.output;
    outputs.every = options.every.value_or(scene_output ? scene_output->every : 0);
    if (options.out || (scene_output && outputs.every > 0)) {
        const auto format = output::format_from_string(
            options.format.value_or(scene_output ? scene_output->format : "vtp"));
        const auto directory =
            options.out.value_or(scene_output ? scene_output->directory : "output");
        chosen.writer = output::make_writer(
            format, directory, scene.name,
            {.group = group, .binary = scene_output ? scene_output->binary : true});
        outputs.writer = chosen.writer.get();
    }
    outputs.checkpoint_path = options.checkpoint;
    outputs.checkpoint_every = options.checkpoint_every;
    if (outputs.checkpoint_path.empty() && scene.run.checkpoint) {
        outputs.checkpoint_path = scene.run.checkpoint->path;
        if (outputs.checkpoint_every == 0)
            outputs.checkpoint_every = scene.run.checkpoint->every;
    }
    return chosen;
}

void add_run_command(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    auto* command = app.add_subcommand("run", "Run a DEM scene (default: the embedded scene)");
    command->add_option("scene", options->scene, "Scene file (JSON, docs/scene-format.md)")
        ->check(CLI::ExistingFile);
    command->add_option("-n,--steps", options->steps, "Steps to run (default: the scene's)");
    command->add_option("-d,--device", options->device,
                        "Device: index, platform:device, gpu, cpu or a name substring");
    command->add_option("-o,--out", options->out, "Directory for frames");
    command->add_option("-f,--format", options->format, "Frame format: vtk|vtp, lammps, xyz, csv");
    command->add_option("-e,--every", options->every, "Write a frame every K steps");
    add_simulation_options(*command, *options);
    command->add_option("--checkpoint", options->checkpoint, "Checkpoint file to write");
    command->add_option("--checkpoint-every", options->checkpoint_every,
                        "Write the checkpoint every K steps (and at the end)");
    command->add_option("--restart", options->restart, "Continue from a checkpoint file")
        ->check(CLI::ExistingFile);
    command->add_flag("-q,--quiet", options->quiet, "No progress output");
    command->callback([options] { run(*options); });
}

}  // namespace viper::cli

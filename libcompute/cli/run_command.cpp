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
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/output/checkpoint.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace viper::cli {

namespace {

struct RunOptions {
    std::string scene;  // empty: the embedded default scene
    std::optional<std::uint64_t> steps;
    std::string device;
    std::optional<std::string> out;
    std::optional<std::string> format;
    std::optional<std::uint64_t> every;
    std::optional<std::string> broadphase;  // else the scene's, else DemOptions' default
    std::optional<std::string> rebuild;
    std::optional<float> offset;
    std::optional<float> max_speed;
    // Else the scene's "run.program", else "fast": bit-identical to the thesis program (the
    // library's reference default) and several times faster (docs/dem.md).
    std::optional<std::string> program;
    std::string checkpoint;  // file to write
    std::uint64_t checkpoint_every = 0;
    std::string restart;  // checkpoint to continue from
    bool quiet = false;
};

using Clock = std::chrono::steady_clock;

// One progress line: steps/s, particle-steps/s, ETA. Rewritten in place on a terminal, a line
// per ~10% otherwise (logs, CI).
class Progress {
  public:
    Progress(std::uint64_t first, std::uint64_t last, std::size_t particles, bool quiet)
        : first_(first),
          last_(last),
          particles_(particles),
          quiet_(quiet),
          terminal_(isatty(fileno(stderr)) != 0),
          start_(Clock::now()),
          shown_(start_) {}

    void update(std::uint64_t step, bool force = false) {
        if (quiet_)
            return;
        const auto now = Clock::now();
        const double done = double(step - first_);
        const double total = double(std::max<std::uint64_t>(last_ - first_, 1));
        const int decile = int(10 * done / total);
        if (!force &&
            (terminal_ ? now - shown_ < std::chrono::milliseconds(250) : decile == last_decile_))
            return;
        shown_ = now;
        shown_step_ = step;
        last_decile_ = decile;
        const double seconds = std::chrono::duration<double>(now - start_).count();
        const double rate = seconds > 0 ? done / seconds : 0;
        const double eta = rate > 0 ? (total - done) / rate : 0;
        std::fprintf(
            stderr, "%sstep %llu/%llu (%3.0f%%)  %.0f steps/s  %.3g particle-steps/s  ETA %.1f s%s",
            terminal_ ? "\r" : "", static_cast<unsigned long long>(step),
            static_cast<unsigned long long>(last_), 100 * done / total, rate,
            rate * double(particles_), eta, terminal_ ? "   " : "\n");
        std::fflush(stderr);
    }
    void finish(std::uint64_t step) {
        update(step, true);
        if (!quiet_ && terminal_)
            std::fputc('\n', stderr);
    }
    double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  private:
    std::uint64_t first_, last_;
    std::size_t particles_;
    bool quiet_, terminal_;
    Clock::time_point start_, shown_;
    int last_decile_ = -1;
    std::uint64_t shown_step_ = UINT64_MAX;
};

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
    if (!options.quiet)
        std::cerr << scene::summary(loaded);
    for (const auto& warning : loaded.warnings)
        std::cerr << "warning: " << warning << "\n";

    DataSets data_sets = std::move(loaded.data_sets);
    dem::DemOptions dem_options;
    // The command line overrides the scene's "run.broadphase", which overrides the defaults.
    const auto& chosen = loaded.run.broadphase;
    dem_options.broadphase =
        options.broadphase.value_or(chosen.method.value_or(dem_options.broadphase));
    RebuildOverrides rebuild = chosen.rebuild;
    if (options.rebuild)
        rebuild.rule = parse_rebuild_rule(*options.rebuild);
    if (options.offset)
        rebuild.offset_fraction = options.offset;
    if (options.max_speed)
        rebuild.max_speed = options.max_speed;
    dem_options.rebuild = with_overrides(default_rebuild_policy(dem_options.broadphase), rebuild);
    dem_options.program = options.program.value_or(loaded.run.program.value_or("fast"));
    if (dem_options.program == "fast" && dem_options.rebuild->rule == RebuildRule::fixed_skip)
        std::cerr << "warning: the fast program rebuilds its lists by displacement, never later "
                     "than fixed_skip would; use --program thesis for the thesis's fixed skip\n";
    output::CheckpointMeta resumed;
    if (!options.restart.empty()) {
        auto checkpoint = output::load_checkpoint(options.restart);
        data_sets = std::move(checkpoint.data_sets);
        resumed = checkpoint.meta;
        dem_options.prime_forces = false;  // the checkpoint holds the forces (docs/dem.md)
        std::cerr << "restarting from " << options.restart << " at step " << resumed.step << "\n";
    }

    ComputeContext context({.device = options.device, .profiling = false});
    std::cerr << "device: " << context.device().name << " (" << context.device().platform_name
              << ")\n";
    dem::DemSimulator simulator(context, std::move(data_sets), dem_options);
    simulator.set_clock(resumed.step, resumed.time);

    const std::uint64_t steps = options.steps.value_or(loaded.run.steps.value_or(1000));
    const auto scene_output = loaded.run.output;
    const std::uint64_t every = options.every.value_or(scene_output ? scene_output->every : 0);
    std::unique_ptr<output::FrameWriter> writer;
    if (options.out || (scene_output && every > 0)) {
        const auto format = output::format_from_string(
            options.format.value_or(scene_output ? scene_output->format : "vtp"));
        const auto directory =
            options.out.value_or(scene_output ? scene_output->directory : "output");
        writer = output::make_writer(
            format, directory, loaded.name,
            {.group = dem::kSpheres, .binary = scene_output ? scene_output->binary : true});
    }
    std::string checkpoint_path = options.checkpoint;
    std::uint64_t checkpoint_every = options.checkpoint_every;
    if (checkpoint_path.empty() && loaded.run.checkpoint) {
        checkpoint_path = loaded.run.checkpoint->path;
        checkpoint_every = checkpoint_every ? checkpoint_every : loaded.run.checkpoint->every;
    }

    auto& set = simulator.data_sets().active();
    const auto write_frame = [&] {
        simulator.copy_to_host();
        writer->write(set, {simulator.steps(), simulator.time()});
    };
    const auto write_checkpoint = [&] {
        simulator.copy_to_host();
        output::save_checkpoint(checkpoint_path, simulator.data_sets(),
                                {simulator.steps(), simulator.time(), {{"simulator", "dem"}}});
    };

    const auto first = simulator.steps();
    const auto last = first + steps;
    Progress progress(first, last, set.group(dem::kSpheres).size(), options.quiet);
    if (writer && every > 0 && first == 0)
        write_frame();
    try {
        while (simulator.steps() < last) {
            // Run to the next frame, checkpoint or progress report, whichever comes first.
            std::uint64_t next = std::min<std::uint64_t>(last, simulator.steps() + 100);
            if (writer && every > 0)
                next = std::min(next, (simulator.steps() / every + 1) * every);
            if (!checkpoint_path.empty() && checkpoint_every > 0)
                next =
                    std::min(next, (simulator.steps() / checkpoint_every + 1) * checkpoint_every);
            simulator.run_iterations(next - simulator.steps());
            progress.update(simulator.steps());
            if (writer && every > 0 && simulator.steps() % every == 0)
                write_frame();
            if (!checkpoint_path.empty() && checkpoint_every > 0 &&
                simulator.steps() % checkpoint_every == 0)
                write_checkpoint();
        }
    } catch (const Error&) {
        progress.finish(simulator.steps());
        // Keep what was computed: the last state goes to the checkpoint file if one was asked
        // for, under a name that does not overwrite the last good one.
        if (!checkpoint_path.empty()) {
            checkpoint_path += ".failed";
            try {
                write_checkpoint();
                std::cerr << "state at the failure saved to " << checkpoint_path << "\n";
            } catch (const Error& error) {
                std::cerr << "could not save the state at the failure: " << error.what() << "\n";
            }
        }
        throw;
    }
    progress.finish(simulator.steps());
    if (!checkpoint_path.empty())
        write_checkpoint();
    simulator.copy_to_host();
    print_summary(set, simulator, progress.seconds(), steps);
}

}  // namespace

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
    command->add_option("--broadphase", options->broadphase,
                        "Neighbour search method: " + broadphase_name_list());
    command->add_option("--rebuild", options->rebuild,
                        "When to rebuild it: every_step, displacement, fixed_skip");
    command
        ->add_option("--offset", options->offset,
                     "Offset (Verlet skin) as a fraction of the largest radius")
        ->check(CLI::NonNegativeNumber);
    command->add_option("--max-speed", options->max_speed, "v_max for fixed_skip rebuilds [m/s]")
        ->check(CLI::PositiveNumber);
    command
        ->add_option("--program", options->program,
                     "Step program: fast (default), thesis (the reference), fused (docs/dem.md)")
        ->check(CLI::IsMember({"thesis", "fused", "fast"}));
    command->add_option("--checkpoint", options->checkpoint, "Checkpoint file to write");
    command->add_option("--checkpoint-every", options->checkpoint_every,
                        "Write the checkpoint every K steps (and at the end)");
    command->add_option("--restart", options->restart, "Continue from a checkpoint file")
        ->check(CLI::ExistingFile);
    command->add_flag("-q,--quiet", options->quiet, "No progress output");
    command->callback([options] { run(*options); });
}

}  // namespace viper::cli

// `viper run`: a DEM or SPH scene (a JSON file, or the embedded default) on an OpenCL device,
// with progress, frames for ParaView/OVITO, checkpoints, and a closing summary.
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "libcompute/cli/batch_steering.hpp"
#include "libcompute/cli/option_checks.hpp"
#include "libcompute/cli/simulation.hpp"
#include "libcompute/cli/subcommands.hpp"
#include "libcompute/cli/summaries.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/output/atomic_file.hpp"
#include "libcompute/simulators/output/checkpoint.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace viper::cli {

namespace {

struct RunOptions : SimulationChoices, SteeringChoices {
    std::string scene;  // empty: the embedded default scene
    std::optional<std::uint64_t> steps;
    std::string device;
    std::optional<std::string> out;
    std::optional<std::string> format;
    std::optional<std::uint64_t> every;
    std::string checkpoint;  // file to write
    std::optional<std::uint64_t> checkpoint_every;
    std::string restart;             // checkpoint to continue from
    bool allow_other_scene = false;  // restart a checkpoint another scene wrote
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
        if (step != shown_step_)  // the last update may have shown it already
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

// Where a run writes: frames every `every` steps and of the last step (no writer: none), the
// checkpoint file every `checkpoint_every` steps and at the end (empty path: none).
struct RunOutputs {
    std::unique_ptr<output::FrameWriter> writer;
    std::uint64_t every = 0;
    std::string checkpoint_path;
    std::uint64_t checkpoint_every = 0;
    std::string simulator;                                 // "dem", "sph"
    std::map<std::string, std::string> checkpoint_values;  // simulator and scene, for restarts
};

// Refuses frame options that would write nothing, before anything is computed or created: the
// user asked for output, so silence is not an answer (docs/cli.md, "Output").
void check_frame_request(const RunOptions& options, const scene::Scene& scene,
                         std::uint64_t every) {
    const auto& scene_output = scene.run.output;
    const bool has_folder = options.out || scene_output;
    if (options.out && every == 0) {
        if (options.every)
            throw Error("--every 0 with --out " + *options.out +
                        ": --every 0 writes no frames; give --every K (K >= 1) for a frame every "
                        "K steps, or leave out --out");
        throw Error("--out " + *options.out + ": how often? add --every K for a frame every K " +
                    "steps (the scene sets no run.output.every)");
    }
    if (every > 0 && options.every && !has_folder)
        throw Error("--every " + std::to_string(every) +
                    ": frames need a folder: add --out DIR (the scene has no run.output)");
    if (options.format && !(has_folder && every > 0))
        throw Error("--format " + *options.format + ": no frames are written, so no format is " +
                    "used: add " + (has_folder ? "--every K" : "--out DIR --every K"));
}

// The outputs the command line and the scene's "run" section ask for (the command line wins);
// frames of `group`. Everything is checked here, at the start: a folder in use, an unwritable
// checkpoint path or a request that writes nothing is refused before the first step.
RunOutputs choose_outputs(const RunOptions& options, const scene::Scene& scene,
                          const std::string& group, const std::string& simulator) {
    RunOutputs outputs;
    outputs.simulator = simulator;
    const auto& scene_output = scene.run.output;
    outputs.every = options.every.value_or(scene_output ? scene_output->every : 0);
    check_frame_request(options, scene, outputs.every);
    if (outputs.every > 0 && (options.out || scene_output)) {
        const auto format = output::format_from_string(
            options.format.value_or(scene_output ? scene_output->format : "vtp"));
        if (simulator == "sph" && format != output::Format::Vtp && format != output::Format::Csv)
            throw Error("frame format '" + std::string(output::to_string(format)) +
                        "': SPH frames are written as vtp or csv (the lammps and xyz columns "
                        "are those of DEM spheres)");
        const auto directory = options.out ? *options.out : scene_output->directory;
        outputs.writer = output::make_writer(format, directory, scene.name,
                                             {.group = group,
                                              .binary = scene_output ? scene_output->binary : true,
                                              .species = scene::frame_species(scene)});
    }
    outputs.checkpoint_path = options.checkpoint;
    outputs.checkpoint_every = options.checkpoint_every.value_or(0);
    std::string origin = "--checkpoint " + options.checkpoint;
    if (outputs.checkpoint_path.empty() && scene.run.checkpoint) {
        outputs.checkpoint_path = scene.run.checkpoint->path;
        origin = "the scene's run.checkpoint.path '" + outputs.checkpoint_path + "'";
        if (!options.checkpoint_every)
            outputs.checkpoint_every = scene.run.checkpoint->every;
    }
    if (outputs.checkpoint_path.empty() && outputs.checkpoint_every > 0)
        throw Error("--checkpoint-every " + std::to_string(outputs.checkpoint_every) +
                    ": no checkpoint file to write: add --checkpoint FILE");
    if (!outputs.checkpoint_path.empty()) {
        try {
            output::check_writable(outputs.checkpoint_path);
        } catch (const Error& error) {
            throw Error(origin + ": " + error.what() + " (checked before the first step; " +
                        "viper creates no folder for a checkpoint)");
        }
    }
    return outputs;
}

bool writes_frames(const RunOutputs& outputs) {
    return outputs.writer && outputs.every > 0;
}

// The first line of a run: where its frames and checkpoints go, or that none are written.
std::string describe_outputs(const RunOutputs& outputs) {
    std::string text = "output: ";
    if (writes_frames(outputs)) {
        const auto& writer = *outputs.writer;
        text += "frames every " + std::to_string(outputs.every) + " steps in " +
                writer.directory().string() + "/ as " + std::string(to_string(writer.format()));
        if (!writer.series_path().empty())
            text += " (ParaView: " + writer.series_path().string() + ")";
    } else {
        text += "no frames (--out DIR --every K writes them)";
    }
    if (!outputs.checkpoint_path.empty()) {
        text += "; checkpoint " + outputs.checkpoint_path;
        if (outputs.checkpoint_every > 0)
            text += " every " + std::to_string(outputs.checkpoint_every) + " steps and";
        text += " at the end";
    }
    return text;
}

// The frames a run has written, for the summary.
struct FramesWritten {
    std::uint64_t count = 0;
    std::uint64_t first_step = 0, last_step = 0;
};

// What the run left behind, for the summary: "3 frames in out/ (ParaView: out/s.pvd), steps 0
// to 20; checkpoint run.ckp at step 20".
std::string describe_written(const RunOutputs& outputs, const FramesWritten& frames,
                             std::uint64_t last_step) {
    std::string text;
    if (frames.count > 0) {
        const auto& writer = *outputs.writer;
        text = std::to_string(frames.count) + " frame" + (frames.count == 1 ? "" : "s") + " in " +
               writer.directory().string() + "/";
        if (!writer.series_path().empty())
            text += " (ParaView: " + writer.series_path().string() + ")";
        text += frames.count == 1 ? ", step " + std::to_string(frames.last_step)
                                  : ", steps " + std::to_string(frames.first_step) + " to " +
                                        std::to_string(frames.last_step);
    } else {
        text = "no frames";
    }
    if (!outputs.checkpoint_path.empty())
        text += "; checkpoint " + outputs.checkpoint_path + " at step " + std::to_string(last_step);
    return text;
}

// Runs `steps` steps with the outputs and the progress line: a frame of step 0 (unless the run
// continues a restart), of every multiple of `every` and of the last step, so the final state
// is always written. On a failure it keeps what was computed: the state goes to
// "<checkpoint>.failed" (never over the last good checkpoint) before the error propagates.
// With `steering`, the loop stops where it asks and applies its commands there; an `exit`
// ends the run early (its state is written as the last).
// Returns the seconds the steps took and what was written.
RunReport run_with_outputs(ParticleSimulator& simulator, std::uint64_t steps,
                           const RunOutputs& outputs, std::size_t particles, bool quiet,
                           BatchSteering* steering) {
    auto& set = simulator.data_sets().active();
    std::string checkpoint_path = outputs.checkpoint_path;
    FramesWritten frames_written;
    const auto write_frame = [&] {
        simulator.copy_to_host();
        outputs.writer->write(set, {simulator.steps(), simulator.time()});
        if (frames_written.count++ == 0)
            frames_written.first_step = simulator.steps();
        frames_written.last_step = simulator.steps();
    };
    const auto write_checkpoint = [&] {
        simulator.copy_to_host();
        output::save_checkpoint(checkpoint_path, simulator.data_sets(),
                                {simulator.steps(), simulator.time(), outputs.checkpoint_values});
    };
    const bool frames = writes_frames(outputs);
    const bool checkpoints = !checkpoint_path.empty() && outputs.checkpoint_every > 0;
    const auto first = simulator.steps();
    auto last = first + steps;
    Progress progress(first, last, particles, quiet);
    if (frames && first == 0)
        write_frame();
    try {
        while (simulator.steps() < last) {
            // Run to the next frame, checkpoint or progress report, whichever comes first.
            std::uint64_t next = std::min<std::uint64_t>(last, simulator.steps() + 100);
            if (frames)
                next = std::min(next, (simulator.steps() / outputs.every + 1) * outputs.every);
            if (checkpoints)
                next = std::min(next, (simulator.steps() / outputs.checkpoint_every + 1) *
                                          outputs.checkpoint_every);
            if (steering) {
                next = steering->next_stop(simulator.steps(), next);
                if (!steering->at_step(simulator.steps())) {
                    last = simulator.steps();  // exit: this is the run's last step
                    break;
                }
            }
            simulator.run_iterations(next - simulator.steps());
            progress.update(simulator.steps());
            if (frames && simulator.steps() % outputs.every == 0)
                write_frame();
            if (checkpoints && simulator.steps() % outputs.checkpoint_every == 0)
                write_checkpoint();
        }
        if (steering && simulator.steps() == last)
            steering->at_step(last);  // what is due at the last step applies before it is written
        if (frames && (frames_written.count == 0 || frames_written.last_step != last))
            write_frame();
    } catch (...) {  // whatever failed, the state computed so far is kept
        progress.finish(simulator.steps());
        if (!checkpoint_path.empty()) {
            checkpoint_path += ".failed";
            try {
                write_checkpoint();
                std::fprintf(stderr, "state at the failure saved to %s\n", checkpoint_path.c_str());
            } catch (const std::exception& error) {
                std::fprintf(stderr, "could not save the state at the failure: %s\n", error.what());
            }
        }
        throw;
    }
    progress.finish(simulator.steps());
    simulator.check_final_state();  // the last steps' measurement, before the summary
    if (!checkpoint_path.empty())
        write_checkpoint();
    simulator.copy_to_host();
    return {progress.seconds(), last - first, describe_written(outputs, frames_written, last)};
}

// Removes what runs killed mid-write left beside the checkpoint (the frame writer cleared its
// folder already); returns everything removed from either.
std::vector<std::filesystem::path> remove_leftovers(const RunOutputs& outputs) {
    std::vector<std::filesystem::path> removed;
    if (outputs.writer)
        removed = outputs.writer->removed_leftovers();
    if (!outputs.checkpoint_path.empty()) {
        const std::filesystem::path path = outputs.checkpoint_path;
        const auto folder =
            path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
        for (auto& leftover :
             output::remove_abandoned_temporaries(folder, path.filename().string()))
            removed.push_back(std::move(leftover));
    }
    return removed;
}

// Says, before the run, what the user may not expect from the outputs chosen.
void note_outputs(const RunOutputs& outputs, const std::vector<std::filesystem::path>& removed,
                  std::uint64_t first, std::uint64_t steps) {
    for (const auto& leftover : removed)
        std::cerr << "removed " << leftover.string()
                  << " (left by a run that ended while writing it)\n";
    if (writes_frames(outputs) && steps > 0 &&
        (first + steps) / outputs.every == first / outputs.every)
        std::cerr << "note: the run (steps " << first << " to " << first + steps
                  << ") reaches no multiple of the frame interval, " << outputs.every
                  << " steps: frames of "
                  << (first == 0 ? "its first and last step" : "its last step") << " only\n";
}

void run(const RunOptions& options) {
    // Long generations (a random fill of 10^7 spheres) report on one stderr line.
    scene::Scene loaded = load_scene_for_simulation(options.scene, options.quiet);
    const std::string scene_summary = scene::summary(loaded);  // before the plan takes the data
    SimulationPlan plan = plan_simulation(loaded, options);
    RunOutputs outputs = choose_outputs(options, loaded, plan.particles, plan.simulator);
    outputs.checkpoint_values = checkpoint_values(plan);
    if (!options.quiet)
        std::cerr << describe_outputs(outputs) << "\n" << scene_summary;
    for (const auto& warning : loaded.warnings)
        std::cerr << "warning: " << warning << "\n";
    if (!options.restart.empty())
        restart_from(options.restart, plan, options.allow_other_scene);
    const std::uint64_t steps = options.steps.value_or(loaded.run.steps.value_or(1000));
    if (steps > kMaxCount - std::min(plan.resumed.step, kMaxCount))
        throw Error(std::to_string(steps) + " steps from step " +
                    std::to_string(plan.resumed.step) + " would pass step " +
                    std::to_string(kMaxCount) + ", the last the clock counts exactly");
    const auto removed = remove_leftovers(outputs);
    if (outputs.writer && !outputs.writer->lock_unavailable().empty())
        std::cerr << "warning: " << outputs.writer->lock_unavailable() << "\n";
    if (!options.quiet) {
        note_outputs(outputs, removed, plan.resumed.step, steps);
        print_preamble(plan.data_sets.active(), plan.simulator);
    }

    ComputeContext context({.device = options.device, .profiling = false});
    std::cerr << "device: " << context.device().name << " (" << context.device().platform_name
              << ")\n";
    const std::string particles = plan.particles;
    const std::string scene_hash = plan.scene_hash;
    auto simulator = start_simulation(context, std::move(plan));
    std::unique_ptr<BatchSteering> steering;
    if (options.steer || !options.record.empty() || !options.replay.empty()) {
        const std::string default_record =
            outputs.writer ? (outputs.writer->directory() / "commands.jsonl").string() : "";
        steering = std::make_unique<BatchSteering>(*simulator, options, scene_hash, default_record);
        std::cerr << steering->describe() << "\n";
    }
    const std::size_t count = simulator->data_sets().active().group(particles).size();
    const RunReport report =
        run_with_outputs(*simulator, steps, outputs, count, options.quiet, steering.get());
    print_summary(*simulator, report);
    // A run whose checks found a limit exceeded kept its outputs but must not pass for a good one.
    if (const std::string failed = simulator->failed_checks(); !failed.empty())
        throw Error(failed);
}

void add_run_command(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    auto* command =
        app.add_subcommand("run", "Run a DEM or SPH scene (default: the embedded DEM scene)");
    command->add_option("scene", options->scene, "Scene file (JSON, docs/scene-format.md)")
        ->check(CLI::ExistingFile);
    command->add_option("-n,--steps", options->steps, "Steps to run (default: the scene's)")
        ->check(count_in(0, kMaxCount));
    command->add_option("-d,--device", options->device,
                        "Device: index, platform:device, gpu, cpu or a name substring");
    command->add_option("-o,--out", options->out, "Directory for frames (needs an interval)");
    command->add_option("-f,--format", options->format, "Frame format: vtk|vtp, lammps, xyz, csv");
    command
        ->add_option("-e,--every", options->every,
                     "Write a frame every K steps, and of the last step (0: no frames)")
        ->check(count_in(0, kMaxCount));
    add_simulation_options(*command, *options);
    command->add_option("--checkpoint", options->checkpoint, "Checkpoint file to write");
    command
        ->add_option("--checkpoint-every", options->checkpoint_every,
                     "Write the checkpoint every K steps (and at the end; 0: only at the end)")
        ->check(count_in(0, kMaxCount));
    auto* restart =
        command->add_option("--restart", options->restart, "Continue from a checkpoint file")
            ->check(CLI::ExistingFile);
    command
        ->add_flag("--allow-other-scene", options->allow_other_scene,
                   "With --restart: accept a checkpoint another scene wrote (its state then "
                   "runs under this scene's options)")
        ->needs(restart);
    command->add_flag("--steer", options->steer,
                      "Read steering phrases from stdin (docs/steering.md; 'help' lists them)");
    command->add_option("--record", options->record,
                        "Log every applied steering command to FILE (JSON lines)");
    command
        ->add_option("--replay", options->replay,
                     "Apply the commands of a log at their steps: the steered run again")
        ->check(CLI::ExistingFile);
    command->add_flag("-q,--quiet", options->quiet, "No progress output");
    command->callback([options] { run(*options); });
}

const Subcommand registered{20, add_run_command};

}  // namespace

}  // namespace viper::cli

// run_support.hpp — what `viper run` shares between its DEM and SPH runs (the options and the
// progress line), and with `viper view` (the neighbour search and program choices).
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "broadphase/rebuild_policy.hpp"
#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/output/checkpoint.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace CLI {
class App;
}

namespace viper::cli {

// The neighbour search and the step program, as `viper run` and `viper view` take them.
struct SimulationChoices {
    std::optional<std::string> broadphase;  // else the scene's, else the simulator's default
    std::optional<std::string> rebuild;
    std::optional<float> offset;
    std::optional<float> max_speed;
    // Else the scene's "run.program", else "fast": for DEM bit-identical to the thesis program
    // (the library's reference default) and several times faster (docs/dem.md).
    std::optional<std::string> program;
};

// --broadphase, --rebuild, --offset, --max-speed, --program (run_command.cpp).
void add_simulation_options(CLI::App& command, SimulationChoices& choices);

struct RunOptions : SimulationChoices {
    std::string scene;  // empty: the embedded default scene
    std::optional<std::uint64_t> steps;
    std::string device;
    std::optional<std::string> out;
    std::optional<std::string> format;
    std::optional<std::uint64_t> every;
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

// Where a run writes: frames every `every` steps (writer may be null), the checkpoint file every
// `checkpoint_every` steps and at the end (path may be empty).
struct RunOutputs {
    output::FrameWriter* writer = nullptr;
    std::uint64_t every = 0;
    std::string checkpoint_path;
    std::uint64_t checkpoint_every = 0;
    std::string simulator;  // recorded in the checkpoint ("dem", "sph")
};

// The neighbour search: method and rebuild policy from the command line over the scene's
// "run.broadphase" over the method's defaults; `fallback` is the simulator's default method.
struct ChosenBroadphase {
    std::string method;
    RebuildPolicy rebuild;
};
ChosenBroadphase choose_broadphase(const SimulationChoices& options, const scene::Scene& scene,
                                   const std::string& fallback);

// The DEM step program: the command line's, else the scene's "run.program", else "fast" — but
// "thesis" for data sets with LabSphere objects (the fast program has no such steps; asking for
// fast explicitly gets the simulator's refusal). Says so on stderr, and warns that the fast
// program rebuilds by displacement when `rebuild` asks for fixed_skip.
std::string choose_dem_program(const SimulationChoices& options, const scene::Scene& scene,
                               const DataSets& data_sets, const RebuildPolicy& rebuild);
// The SPH step program: the command line's, else the scene's, else "fast"; Error for a name
// that is not an SPH program.
std::string choose_sph_program(const SimulationChoices& options, const scene::Scene& scene);

// With --restart: replaces `data_sets` by the checkpoint's and returns its step, time and
// records; Error when the checkpoint was written by another simulator's run ("dem", "sph";
// checkpoints from before the record count as DEM). Without: the data sets stay, step 0.
output::CheckpointMeta restart_from_checkpoint(const RunOptions& options, DataSets& data_sets,
                                               const std::string& simulator);

// The outputs the command line and the scene's "run" section ask for (the command line wins);
// frames of `group`. `writer` owns the frame writer that outputs.writer points to.
struct ChosenOutputs {
    std::unique_ptr<output::FrameWriter> writer;
    RunOutputs outputs;
};
ChosenOutputs choose_outputs(const RunOptions& options, const scene::Scene& scene,
                             const std::string& group, const std::string& simulator);

// Runs `steps` steps of `simulator` (DemSimulator, SphSimulator) with the outputs and the
// progress line. On a failure it keeps what was computed: the state goes to
// "<checkpoint>.failed" (never over the last good checkpoint) before the error propagates.
// Returns the seconds the steps took.
template <class AnySimulator>
double run_with_outputs(AnySimulator& simulator, std::uint64_t steps, const RunOutputs& outputs,
                        std::size_t particles, bool quiet) {
    auto& set = simulator.data_sets().active();
    std::string checkpoint_path = outputs.checkpoint_path;
    const auto write_frame = [&] {
        simulator.copy_to_host();
        outputs.writer->write(set, {simulator.steps(), simulator.time()});
    };
    const auto write_checkpoint = [&] {
        simulator.copy_to_host();
        output::save_checkpoint(
            checkpoint_path, simulator.data_sets(),
            {simulator.steps(), simulator.time(), {{"simulator", outputs.simulator}}});
    };
    const bool frames = outputs.writer && outputs.every > 0;
    const bool checkpoints = !checkpoint_path.empty() && outputs.checkpoint_every > 0;
    const auto first = simulator.steps();
    const auto last = first + steps;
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
            simulator.run_iterations(next - simulator.steps());
            progress.update(simulator.steps());
            if (frames && simulator.steps() % outputs.every == 0)
                write_frame();
            if (checkpoints && simulator.steps() % outputs.checkpoint_every == 0)
                write_checkpoint();
        }
    } catch (const Error&) {
        progress.finish(simulator.steps());
        if (!checkpoint_path.empty()) {
            checkpoint_path += ".failed";
            try {
                write_checkpoint();
                std::fprintf(stderr, "state at the failure saved to %s\n", checkpoint_path.c_str());
            } catch (const Error& error) {
                std::fprintf(stderr, "could not save the state at the failure: %s\n", error.what());
            }
        }
        throw;
    }
    progress.finish(simulator.steps());
    if (!checkpoint_path.empty())
        write_checkpoint();
    simulator.copy_to_host();
    return progress.seconds();
}

// `viper run` on a scene with "simulator": "sph" (run_sph.cpp).
void run_sph(const RunOptions& options, scene::Scene scene);

}  // namespace viper::cli

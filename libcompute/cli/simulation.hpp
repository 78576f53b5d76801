// simulation.hpp — the one path by which the `viper` subcommands (run, view; later play, serve)
// turn a scene and the command line into a running particle simulator.
//
//   SimulationPlan plan = plan_simulation(scene, choices);  // choices, no device yet
//   restart_from(checkpoint, plan);                         // optional: same scene only
//   ComputeContext context(...);
//   auto simulator = start_simulation(context, std::move(plan));     // DEM or SPH, clock set
//
// The neighbour search and the step program come from the command line, else the scene's "run"
// section, else the simulator's defaults; a restart replaces the scene's data sets by a
// checkpoint's (docs/scene-format.md, docs/dem.md).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "broadphase/rebuild_policy.hpp"
#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/runtime/opencl/context.hpp"
#include "libcompute/simulators/output/checkpoint.hpp"
#include "libcompute/simulators/particle/particle_simulator.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace CLI {
class App;
}

namespace viper::cli {

// The neighbour search and the step program, as the subcommands take them.
struct SimulationChoices {
    std::optional<std::string> broadphase;  // else the scene's, else the simulator's default
    std::optional<std::string> rebuild;
    std::optional<float> offset;
    std::optional<float> max_speed;
    // Else the scene's "run.program", else "fast": for DEM bit-identical to the thesis program
    // (the library's reference default) and several times faster (docs/dem.md).
    std::optional<std::string> program;
};

// --broadphase, --rebuild, --offset, --max-speed, --program.
void add_simulation_options(CLI::App& command, SimulationChoices& choices);

// The neighbour search: method and rebuild policy from the command line over the scene's
// "run.broadphase" over the method's defaults.
struct ChosenBroadphase {
    std::string method;
    RebuildPolicy rebuild;
};

// Everything chosen before a device is needed.
struct SimulationPlan {
    std::string simulator;  // "dem" or "sph" (the scene's "simulator"; checkpoints record it)
    std::string label;      // "DEM", "SPH"
    std::string particles;  // the group the simulator moves (frames, progress, summaries)
    DataSets data_sets;     // the scene's, or the checkpoint's on a restart
    output::CheckpointMeta resumed;  // step and time to continue from (0 without a restart)
    ChosenBroadphase broadphase;
    std::string program;
    bool restarted = false;
    // The scene the plan was made from, recorded in its checkpoints (checkpoint_values()) and
    // checked on a restart: name, source file, output::scene_content_hash of its data sets.
    std::string scene_name, scene_source, scene_hash;
};

// The scene file (the embedded default scene when `path` is empty). Unless quiet, a generation
// that takes longer than scene::kProgressInterval reports on one stderr line.
scene::Scene load_scene_for_simulation(const std::string& path, bool quiet);

// Takes the scene's data sets. The program is the command line's, else the scene's
// "run.program", else "fast" — but "thesis" for DEM data sets with LabSphere objects (the fast
// program has no such steps; asking for fast explicitly gets the simulator's refusal), said on
// stderr. Error for a program the scene's simulator does not have.
SimulationPlan plan_simulation(scene::Scene& scene, const SimulationChoices& choices);
// The checkpoint's data sets, step and time replace the plan's. Error when another simulator's
// run wrote it (checkpoints from before the record count as DEM), when its values break the
// scene rules (output::validate_checkpoint), or when a run of another scene wrote it (name or
// content differ; both are named) unless allow_other_scene, which says so on stderr instead.
void restart_from(const std::string& checkpoint, SimulationPlan& plan,
                  bool allow_other_scene = false);
// The meta values a run of the plan records in its checkpoints: simulator and scene.
std::map<std::string, std::string> checkpoint_values(const SimulationPlan& plan);

// The plan's simulator on `context`, its clock at the plan's step and time. A restart does not
// evaluate forces before the first step: the checkpoint holds them. Error, before anything is
// allocated on the device, when the active data set's estimate (scene/scene_memory.hpp) exceeds
// the device's global memory or its largest allocation.
std::unique_ptr<ParticleSimulator> start_simulation(ComputeContext& context, SimulationPlan plan);

// "DEM, program fast, neighbour search hash_grid (rebuild displacement, offset 0.3 r_max)".
std::string describe(const SimulationPlan& plan);

}  // namespace viper::cli

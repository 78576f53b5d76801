// scene.hpp — DEM scenes from JSON files (docs/scene-format.md).
//
// A scene file describes one or more DEM data sets (docs/dem.md): parameters, a domain with
// optional box walls, planes, named materials and groups of spheres placed by generators
// (cubic lattice, hexagonal close packing, random non-overlapping fill, single spheres, lists).
// Loading validates everything and reports each mistake with the file, the JSON path and the
// reason ("scene.json: datasets[0].groups[1].radius: must be > 0 (got -0.5)"); nothing is built
// from a file with an error. Generation is deterministic for given seeds.
//
//   viper::scene::Scene scene = viper::scene::load_scene("pour.json");
//   for (const auto& warning : scene.warnings) std::cerr << warning << '\n';
//   DataSet& active = scene.data_sets.active();
//
// Every data set is made by dem::make_dem_data_set (groups "spheres" and "walls" always exist)
// and has its initial state captured, so DataSets::reset_active() returns to the loaded state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "broadphase/rebuild_policy.hpp"
#include "libcompute/runtime/data/data_set.hpp"

namespace viper::scene {

inline constexpr int kSceneFormatVersion = 1;

// What one group entry's generator did.
struct GeneratorReport {
    std::string data_set;
    std::string group;  // the sphere ObjectGroup the spheres went into
    std::string path;   // JSON path of the entry, "datasets[0].groups[1]"
    std::string
        type;  // "cubic_lattice", "hexagonal_close_packing", "random_fill", "single", "list"
    std::size_t requested = 0;  // spheres asked for (lattices without count: the lattice size)
    std::size_t placed = 0;
    std::size_t placed_with_overlap = 0;  // overlapping a sphere placed before (random_fill: after
                                          // max_tries; other generators: existing spheres)
    double max_overlap = 0;               // largest overlap among those (length units)
    std::size_t tries = 0;                // random_fill: positions drawn in total
};

// The optional "run" section: how the scene wants to be run (the simulator or the command line
// decides what to honour).
struct OutputSettings {
    std::string format = "vtp";  // vtp, lammps, xyz, csv (output::format_from_string)
    std::uint64_t every = 0;     // write a frame every n steps (0: never)
    std::string directory = "output";
    bool binary = true;  // vtp only: appended raw binary (else ASCII)
    // xyz only: material name → species label (a chemical symbol for ASE); the others are
    // labelled with their name.
    std::map<std::string, std::string, std::less<>> species;
};
struct CheckpointSettings {
    std::uint64_t every = 0;  // steps between checkpoints (0: only when asked)
    std::string path;         // file written (atomically replaced)
};
// "run.broadphase": the neighbour search and when it is rebuilt (docs/scene-format.md).
struct BroadphaseChoice {
    std::optional<std::string> method;  // a name of broadphase_names()
    RebuildOverrides rebuild;           // over the method's default_rebuild_policy
};
struct RunSettings {
    std::optional<std::uint64_t> steps;
    BroadphaseChoice broadphase;
    std::optional<std::string> program;  // DEM: "thesis", "fused", "fast"; SPH: "readable", "fast"
    std::optional<OutputSettings> output;
    std::optional<CheckpointSettings> checkpoint;
};

struct Scene {
    std::string simulator = "dem";  // "simulator": "dem" (DEM data sets) or "sph" (docs/sph.md)
    std::string name;               // "name", else the file's stem
    std::string description;        // "description" or empty
    std::string source;             // the file (or source name) it was read from
    DataSets data_sets;  // in file order; the "active" one (default: the first) is active
    // Per data set name: material names in index order (index = the spheres' "material").
    std::map<std::string, std::vector<std::string>, std::less<>> material_names;
    std::vector<GeneratorReport> reports;  // one per group entry, in file order
    // Things that load but are probably wrong: dt above t_c/20, spheres placed with overlap.
    std::vector<std::string> warnings;
    RunSettings run;

    // Index of a material of a data set by name; Error listing the known ones.
    std::uint32_t material_index(std::string_view data_set, std::string_view material) const;
};

// The species of the extended XYZ frames (output::WriterOptions::species): per data set, per
// material index, run.output.species's label for the material, else its name.
std::map<std::string, std::vector<std::string>, std::less<>> frame_species(const Scene& scene);

// How a long generation reports itself (a random fill of 10^7 spheres takes minutes).
struct GenerationProgress {
    std::string_view path;  // the group entry, "datasets[0].groups[1]"; valid during the call
    double fraction = 0;    // of its particles placed, 0 … 1
    std::size_t placed = 0;
    std::size_t requested = 0;
};
using ProgressCallback = std::function<void(const GenerationProgress&)>;

struct LoadOptions {
    // Called while a generator runs, at most every kProgressInterval, and once with fraction 1
    // when it is done (generators that finish within the interval report only that).
    ProgressCallback progress;
    // Host memory a scene may need, in bytes; 0: the physical memory (physical_memory_bytes()).
    // A scene whose estimate (scene_memory.hpp) is larger is refused before allocating.
    std::uint64_t host_memory_limit = 0;
};
inline constexpr double kProgressInterval = 0.25;  // seconds

// A few lines for a log: the scene, each data set with its groups and materials, each
// generator's report, then the warnings.
std::string summary(const Scene& scene);

// Reads and builds a scene file. Errors name the file, the JSON path and the reason.
// Every failure is a viper::Error (InputError for bad input), never another exception.
Scene load_scene(const std::filesystem::path& path, const LoadOptions& options = {});
// The same from text; `source_name` names it in messages (and gives the default scene name).
Scene parse_scene(std::string_view json, std::string_view source_name,
                  const LoadOptions& options = {});

// The built-in scene: ~25 000 glass spheres (R = 0.5 ± 5 %) poured into a 30 × 70 × 30 box under
// gravity (docs/scene-format.md explains its parameters).
std::string_view default_scene_json();
inline constexpr std::size_t kDefaultSceneSpheres = 25'000;
Scene load_default_scene(const LoadOptions& options = {});

}  // namespace viper::scene

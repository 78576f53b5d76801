// dem_scene.hpp — the DEM data sets of a scene file (docs/scene-format.md, "datasets[i]").
//
// scene.cpp reads the file: the version, the simulator, each data set's name and "base", the
// run section. For each DEM data set entry it calls the readers here in file order: parameters
// and domain (or a base's copy with new parameters), then materials → domain walls → planes →
// groups → labsphere, so a generator sees the spheres placed before it and errors point at the
// first offending value; last the time step is checked against the contacts (warning only).
//
//   dem::SceneDataSet state{.name = "pour", .path = "datasets[0]"};
//   DataSet data_set = dem::read_new_data_set(entry, state);
//   dem::read_data_set_sections(entry, data_set, state, scene);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/simulators/scene/generators.hpp"
#include "libcompute/simulators/scene/json_reader.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace viper::dem {

// What the reader knows about a data set besides the DataSet itself. A data set with a base
// starts from a copy of its base's materials, domain and spheres.
struct SceneDataSet {
    std::string name;
    std::string path;                    // "datasets[0]"
    std::vector<std::string> materials;  // names in index order
    std::optional<scene::Region> domain;
    std::vector<scene::Ball> balls;  // every sphere placed so far, for overlap checks
    // Which group entry placed balls[first …]: for messages naming the spheres at fault.
    struct BallSource {
        std::size_t first = 0;
        std::string path;  // "datasets[0].groups[1]"
        std::string type;  // the generator type ("list": its spheres are "…spheres[k]")
    };
    std::vector<BallSource> ball_sources;
};

// The deepest overlap a scene may place two spheres with, ξ / min(R_i, R_j): the DEM's overlap
// guard (DemFastLimits::max_overlap_ratio, docs/dem.md), which would stop the first step.
double overlap_limit();

// A data set without a base: made by make_dem_data_set from the entry's "parameters" and
// "domain" (both optional); sets state.domain.
DataSet read_new_data_set(const scene::JsonNode& entry, SceneDataSet& state);

// A base's copy: the keys given in "parameters" replace the copy's values.
void override_parameters(const scene::JsonNode& parameters, DataSet& data_set);

// The entry's "materials", the walls of its "domain", "planes", "groups" and "labsphere", then
// the time-step check. Adds a GeneratorReport per group entry and any warnings to `scene`.
void read_data_set_sections(const scene::JsonNode& entry, DataSet& data_set, SceneDataSet& state,
                            scene::Scene& scene, const scene::LoadOptions& options = {});

}  // namespace viper::dem

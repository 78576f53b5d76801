// sph_scene.hpp — the "sph" section of a scene file (docs/scene-format.md, "SPH scenes").
//
// A scene with "simulator": "sph" describes one fluid data set made by a generator of
// sph_scenes.hpp, with optional parameter overrides:
//
//   {"version": 1, "simulator": "sph", "name": "dam break",
//    "sph": {"generator": "dam_break", "column_width": 0.1, "spacing": 0.005,
//            "parameters": {"surface_tension": 0.0728}},
//    "run": {"steps": 3000, "program": "fast", "output": {"format": "vtp", "every": 100}}}
//
// Errors name the file and the JSON path like every scene error.
#pragma once

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/simulators/scene/json_reader.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace viper::sph {

// Builds the data set of the "sph" section `node` (generator keys, "name", "parameters").
// The particle count is checked against the host memory before anything is allocated, and a
// derived parameter a float cannot hold is blamed on the key the user set (spacing, …).
DataSet read_sph_section(const scene::JsonNode& node, const scene::LoadOptions& options = {});

}  // namespace viper::sph

// default_scene.cpp — the scene viper runs when given none (docs/scene-format.md, "The default
// scene", derives the numbers).
//
// 25 000 glass spheres, R uniform in [0.475, 0.525] (ρ = 2500 kg/m³, m ≈ 1120–1520 kg), placed
// at random without overlap (thesis §6.6) in a 30 × 56 × 30 region and poured into a closed
// 30 × 60 × 30 steel box under gravity.
//   k_n = 1e9 N/m, c_n = 1.8e5 N·s/m: for two R = 0.5 spheres m_eff = 654 kg, ω_0 = 1236 /s,
//   ζ = 0.113, e = 0.70, t_c = π/ω_d = 2.56 ms; for the lightest pair (R = 0.475) t_c = 2.37 ms,
//   so dt = 1e-4 s is t_c/23.7 (≤ t_c/20). Sphere–wall contacts (m_eff = m) have e ≈ 0.78.
//   μ = 0.4 (glass), 0.5 (steel; pairs take the minimum). The second data set is the same pour
//   without friction, to compare the settled beds by switching data sets.
#include "libcompute/simulators/scene/scene.hpp"

namespace viper::scene {

namespace {

constexpr std::string_view kDefaultScene = R"json({
  "version": 1,
  "name": "pour",
  "description": "25 000 glass spheres (R = 0.5 ± 5 %) poured into a closed steel box",
  "datasets": [
    {
      "name": "pour",
      "parameters": { "dt": 1e-4, "gravity": [0, -9.81, 0], "external_force": [0, 0, 0] },
      "materials": [
        { "name": "glass", "density": 2500, "stiffness": 1e9,
          "normal_damping": 1.8e5, "tangential_damping": 1.8e5, "friction": 0.4 },
        { "name": "steel", "density": 7850, "stiffness": 1e9,
          "normal_damping": 1.8e5, "tangential_damping": 1.8e5, "friction": 0.5 }
      ],
      "domain": { "min": [0, 0, 0], "max": [30, 60, 30], "walls": true, "wall_material": "steel" },
      "groups": [
        { "name": "spheres", "material": "glass", "radius": { "min": 0.475, "max": 0.525 },
          "generator": { "type": "random_fill", "min": [0, 2, 0], "max": [30, 58, 30],
                         "count": 25000, "max_tries": 1000, "seed": 1,
                         "velocity": [0, -1, 0], "velocity_jitter": 0.1 } }
      ]
    },
    {
      "name": "pour_frictionless",
      "base": "pour",
      "materials": [ { "name": "glass", "friction": 0 }, { "name": "steel", "friction": 0 } ]
    }
  ],
  "run": { "steps": 50000, "output": { "format": "vtp", "every": 1000, "directory": "output" } }
}
)json";

}  // namespace

std::string_view default_scene_json() {
    return kDefaultScene;
}

}  // namespace viper::scene

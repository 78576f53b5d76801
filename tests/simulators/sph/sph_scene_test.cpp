// Specification: SPH scene files ("simulator": "sph", docs/scene-format.md) build the fluid of
// their generator, apply parameter overrides, and refuse mistakes naming the file, the JSON path
// and the reason.
#include <gtest/gtest.h>

#include <string>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/scene/scene.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"

namespace viper::sph {
namespace {

std::string error_of(const std::string& json) {
    try {
        scene::parse_scene(json, "s.json");
    } catch (const Error& error) {
        return error.what();
    }
    return "(no error)";
}

TEST(SphScene, TheExampleScenesLoad) {
    for (const auto& [file, particles] :
         {std::pair{"sph_dam_break.json", 4800u}, std::pair{"sph_hydrostatic.json", 8000u},
          std::pair{"sph_drop.json", 20200u}}) {
        const auto scene =
            scene::load_scene(std::string(VIPER_TEST_DATA_DIR) + "/../../docs/examples/" + file);
        EXPECT_EQ(scene.simulator, "sph") << file;
        EXPECT_EQ(scene.data_sets.active().group(kFluid).size(), particles) << file;
    }
}

TEST(SphScene, GeneratorKeysAndParameterOverridesApply) {
    const auto scene = scene::parse_scene(R"({
        "version": 1, "simulator": "sph", "name": "narrow",
        "sph": {"generator": "dam_break", "column_width": 0.04, "tank_length": 0.12,
                "tank_height": 0.1, "equation_of_state": "ideal_gas",
                "parameters": {"surface_tension": 0.07, "gravity": [0, -1, 0],
                               "clamp_negative_pressure": false}},
        "run": {"steps": 5, "program": "readable"}})",
                                          "s.json");
    const auto& set = scene.data_sets.active();
    EXPECT_EQ(set.group(kFluid).size(), 8u * 16u * 6u);
    const auto fluid = fluid_parameters(set);
    EXPECT_EQ(fluid.equation_of_state, EquationOfState::IdealGas);
    EXPECT_FLOAT_EQ(float(fluid.surface_tension), 0.07f);
    EXPECT_FLOAT_EQ(float(fluid.gravity[1]), -1.f);
    EXPECT_FALSE(fluid.clamp_negative_pressure);
    EXPECT_EQ(scene.run.steps, 5u);
}

TEST(SphScene, MistakesNameTheFileThePathAndTheReason) {
    const std::string head = R"({"version": 1, "simulator": "sph", )";
    EXPECT_NE(error_of(head + R"("sph": {"generator": "tsunami"}})")
                  .find("s.json: sph.generator: unknown SPH generator 'tsunami'"),
              std::string::npos);
    EXPECT_NE(error_of(head + R"("sph": {"generator": "dam_break", "spacing": -1}})")
                  .find("s.json: sph.spacing: must be > 0"),
              std::string::npos);
    EXPECT_NE(error_of(head + R"("sph": {"generator": "dam_break", "colum_width": 1}})")
                  .find("unknown key 'colum_width'"),
              std::string::npos);
    EXPECT_NE(error_of(head + R"("sph": {"generator": "dam_break",
                                         "parameters": {"viscosity": -2}}})")
                  .find("s.json: sph.parameters.viscosity: must be >= 0"),
              std::string::npos);
    // h larger than half the tank's depth: the mirrored walls need 2h.
    EXPECT_NE(error_of(head + R"("sph": {"generator": "dam_break",
                                         "parameters": {"smoothing_length": 0.02}}})")
                  .find("s.json: sph.parameters: SPH parameters 'domain_min'/'domain_max'"),
              std::string::npos);
    EXPECT_NE(error_of(head + R"("sph": {"generator": "dam_break"}, "run": {"program": "thesis"}})")
                  .find("s.json: run.program: unknown SPH program 'thesis' (readable, fast)"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"version": 1, "simulator": "lbm", "datasets": []})")
                  .find("s.json: simulator: unknown simulator 'lbm' (dem, sph)"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"version": 1, "sph": {"generator": "dam_break"}, "datasets": []})")
                  .find("an 'sph' section needs \"simulator\": \"sph\""),
              std::string::npos);
}

}  // namespace
}  // namespace viper::sph

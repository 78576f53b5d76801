// Specification: SPH scene files ("simulator": "sph", docs/scene-format.md) build the fluid of
// their generator, apply parameter overrides, and refuse mistakes naming the file, the JSON path
// and the reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/scene/scene.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"
#include "libcompute/simulators/sph/sph_scenes.hpp"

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
                               "external_force": [0.5, 0, -0.25],
                               "clamp_negative_pressure": false}},
        "run": {"steps": 5, "program": "readable"}})",
                                          "s.json");
    const auto& set = scene.data_sets.active();
    EXPECT_EQ(set.group(kFluid).size(), 8u * 16u * 6u);
    const auto fluid = fluid_parameters(set);
    EXPECT_EQ(fluid.equation_of_state, EquationOfState::IdealGas);
    EXPECT_FLOAT_EQ(float(fluid.surface_tension), 0.07f);
    EXPECT_FLOAT_EQ(float(fluid.gravity[1]), -1.f);
    EXPECT_EQ(set.parameters().as<Float3>("external_force"), (Float3{0.5f, 0, -0.25f}));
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
    // A push a float cannot hold.
    EXPECT_NE(error_of(head + R"("sph": {"generator": "dam_break",
                                         "parameters": {"external_force": [0, 1e300, 0]}}})")
                  .find("s.json: sph.parameters.external_force: SPH parameter 'external_force' "
                        "must be finite"),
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

// ---- bad input: particle counts, float ranges ----

TEST(SphScene, ParticleCountsAreCheckedAgainstMemoryBeforeGenerating) {
    const std::string head = R"({"version": 1, "simulator": "sph", )";
    // 1e4 × 2e4 × 3e3 = 6e11 particles from the dam break's default column: refused at once.
    // 252 bytes per particle: 3 × the 84 bytes of the fluid group's attributes (sph_data.hpp).
    EXPECT_THAT(
        error_of(head + R"("sph": {"generator": "dam_break", "spacing": 1e-5}})"),
        testing::MatchesRegex(
            "s\\.json: sph\\.spacing: spacing 1e-05 gives about 6e\\+11 particles, which "
            "need about [0-9.]+ [kMGTP]B of host memory, more than the [0-9.]+ [kMGT]B "
            "of physical memory \\(about 252 bytes per particle\\); at most about [0-9.e+]+ "
            "fit"));
    // A height the user set is blamed, not the spacing the user never gave.
    EXPECT_THAT(error_of(head + R"("sph": {"generator": "hydrostatic_column", "height": 1e39}})"),
                testing::StartsWith("s.json: sph.height: height 1e+39 gives about 2e+43 particles, "
                                    "which need more than 18.4 EB of host memory"));
    // So many that the count itself overflows.
    EXPECT_THAT(error_of(head + R"("sph": {"generator": "dam_break", "spacing": 1e-300,
                                           "depth": 0.03}})"),
                testing::StartsWith("s.json: sph.spacing: spacing 1e-300, depth 0.03 give about "
                                    "more than 1e308 particles"));
    // The same check with a limit of our own choosing, for an exact message.
    EXPECT_THAT(
        [&] {
            scene::parse_scene(head + R"("sph": {"generator": "drop_into_tank"}})", "s.json",
                               {.progress = {}, .host_memory_limit = 1'000'000});
        },
        testing::ThrowsMessage<Error>(
            "s.json: sph: the generator's defaults give about 20200 particles, which need about "
            "5.09 MB of host memory, "
            "more than the 1 MB of the memory limit (LoadOptions::host_memory_limit) (about 252 "
            "bytes per particle); at most about 3968 fit"));
}

TEST(SphScene, ADerivedParameterAFloatCannotHoldIsBlamedOnTheSpacing) {
    // A tiny but valid tank of 10 × 20 × 10 particles: the particle mass ρ s³ / Σ W underflows.
    const std::string json = R"({"version": 1, "simulator": "sph",
        "sph": {"generator": "dam_break", "spacing": 1e-15, "column_width": 1e-14, "depth": 1e-14,
                "tank_length": 3e-14, "tank_height": 3e-14}})";
    EXPECT_THAT(error_of(json),
                testing::MatchesRegex(
                    "s\\.json: sph\\.spacing: spacing 1e-15 gives the SPH parameter particle_mass "
                    "= [0-9.e-]+, outside the range of a 32-bit float \\(1\\.17549e-38 to "
                    "3\\.40282e\\+38\\); the data model stores SPH parameters as float"));
    // A tank a float cannot hold is blamed on the tank's key.
    EXPECT_EQ(error_of(R"({"version": 1, "simulator": "sph",
        "sph": {"generator": "dam_break", "tank_length": 1e39}})"),
              "s.json: sph.tank_length: tank_length 1e+39 gives the SPH parameter domain_max = "
              "1e+39, outside the range of a 32-bit float (1.17549e-38 to 3.40282e+38); the data "
              "model stores SPH parameters as float");
    // An override that rounds to 0 as a float is refused at the key the user set.
    EXPECT_EQ(error_of(R"({"version": 1, "simulator": "sph",
        "sph": {"generator": "dam_break", "parameters": {"dt": 1e-300}}})"),
              "s.json: sph.parameters.dt: does not fit a 32-bit float (got 1e-300; nonzero values "
              "need a magnitude of at least 1.17549e-38)");
}

TEST(SphScene, TheParticleEstimatesAreTheGeneratorsCounts) {
    {
        DataSet set("d");
        const DamBreakSpec spec;
        EXPECT_EQ(dam_break_particles(spec), double(build_dam_break(set, spec)));
    }
    {
        DataSet set("d");
        const DropSpec spec;
        EXPECT_EQ(drop_into_tank_particles(spec), double(build_drop_into_tank(set, spec)));
    }
    {
        // The layers are compressed to the hydrostatic density: under 1 % more of them.
        DataSet set("d");
        const HydrostaticSpec spec;
        const double made = double(build_hydrostatic_column(set, spec));
        EXPECT_GE(made, hydrostatic_column_particles(spec));
        EXPECT_LE(made, 1.01 * hydrostatic_column_particles(spec));
    }
}

}  // namespace
}  // namespace viper::sph

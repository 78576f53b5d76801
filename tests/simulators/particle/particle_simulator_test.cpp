// Specification: DEM and SPH offer one surface through the particle simulators' shell
// (libcompute/simulators/particle/particle_simulator.hpp) — the surface steering, the viewer and
// the command line use without knowing which simulator runs: named programs, the clock,
// copy_to_host, and commands that resize groups. Each check runs on both simulators through a
// ParticleSimulator reference.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/scene/scene.hpp"
#include "libcompute/simulators/sph/sph_scenes.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"
#include "support/test_context.hpp"

namespace viper {
namespace {

// 60 spheres falling into a box, 1e-4 s steps.
DataSets falling_spheres() {
    return scene::parse_scene(R"({ "version": 1, "name": "falling", "datasets": [ {
        "name": "box", "parameters": { "dt": 1e-4, "gravity": [0, -9.81, 0] },
        "materials": [ { "name": "glass", "density": 2500, "stiffness": 1e7,
                         "normal_damping": 100, "tangential_damping": 100, "friction": 0.4 } ],
        "domain": { "min": [0, 0, 0], "max": [4, 6, 4], "walls": true, "wall_material": "glass" },
        "groups": [ { "name": "spheres", "material": "glass", "radius": 0.25,
            "generator": { "type": "random_fill", "min": [0, 0, 0], "max": [4, 6, 4],
                           "count": 60, "seed": 5 } } ] } ] })",
                              "falling.json")
        .data_sets;
}

// A dam break of 8 × 16 × 6 particles.
DataSets small_dam_break() {
    DataSets sets;
    auto& set = sets.add("dam");
    sph::DamBreakSpec spec;
    spec.column_width = 0.04;
    spec.tank_length = 0.12;
    spec.tank_height = 0.1;
    sph::build_dam_break(set, spec);
    set.capture_initial();
    return sets;
}

struct Case {
    std::string name;
    std::string particles;  // the group the simulator moves
    std::vector<std::string> programs;
    std::function<std::unique_ptr<ParticleSimulator>(const std::string& program)> make;
};

std::vector<Case> cases() {
    return {{"dem",
             dem::kSpheres,
             {"thesis", "fused", "fast"},
             [](const std::string& program) -> std::unique_ptr<ParticleSimulator> {
                 dem::DemOptions options;
                 options.program = program;
                 return std::make_unique<dem::DemSimulator>(testing::test_context(),
                                                            falling_spheres(), options);
             }},
            {"sph",
             sph::kFluid,
             {"readable", "fast"},
             [](const std::string& program) -> std::unique_ptr<ParticleSimulator> {
                 sph::SphOptions options;
                 options.program = program;
                 return std::make_unique<sph::SphSimulator>(testing::test_context(),
                                                            small_dam_break(), options);
             }}};
}

void PrintTo(const Case& c, std::ostream* out) {
    *out << c.name;
}

class EveryParticleSimulator : public ::testing::TestWithParam<Case> {};

TEST_P(EveryParticleSimulator, OffersItsProgramsByNameTheDefaultFirst) {
    const auto simulator = GetParam().make("");
    std::vector<std::string> names;
    for (const NamedProgram& program : simulator->programs())
        names.push_back(program.name);
    EXPECT_EQ(names, GetParam().programs);
    // No program asked for: the first one runs.
    EXPECT_EQ(simulator->control_sequence().steps(), simulator->programs().front().steps);
    for (const NamedProgram& program : simulator->programs())
        EXPECT_EQ(GetParam().make(program.name)->control_sequence().steps(), program.steps)
            << program.name;
}

TEST_P(EveryParticleSimulator, RefusesAnUnknownProgramNamingTheKnownOnes) {
    try {
        GetParam().make("warp");
        FAIL() << "expected an error";
    } catch (const Error& error) {
        std::string known;
        for (const auto& name : GetParam().programs)
            known += (known.empty() ? "" : ", ") + name;
        EXPECT_THAT(error.what(),
                    ::testing::HasSubstr("program 'warp' is unknown (" + known + ")"));
    }
}

// Each step adds the data set's dt (a float) to the clock, in double; a restart sets it.
TEST_P(EveryParticleSimulator, KeepsTheClockOfItsSteps) {
    for (const std::string& program : GetParam().programs) {
        const auto simulator = GetParam().make(program);
        Simulator& any = *simulator;
        any.set_clock(1000, 0.5);
        any.run_iterations(7);
        const double dt = any.data_sets().active().parameters().as<float>("dt");
        EXPECT_EQ(any.steps(), 1007u) << program;
        double expected = 0.5;
        for (int step = 0; step < 7; ++step)
            expected += dt;
        EXPECT_EQ(any.time(), expected) << program;
    }
}

// copy_to_host through the base brings the device state to the host attributes, whichever
// program holds it (the fast programs keep their own layout between steps).
TEST_P(EveryParticleSimulator, CopiesTheDeviceStateToTheHost) {
    for (const std::string& program : GetParam().programs) {
        const auto simulator = GetParam().make(program);
        const auto& group = simulator->data_sets().active().group(GetParam().particles);
        const Float3 start = group.attribute("position").at<Float3>(0);
        simulator->run_iterations(20);
        EXPECT_EQ(group.attribute("position").at<Float3>(0).y, start.y)
            << program << ": the host copy is stale until copied";
        simulator->copy_to_host();
        EXPECT_LT(group.attribute("position").at<Float3>(0).y, start.y)
            << program << ": falls under gravity";
    }
}

// Removing particles between iterations binds the buffers again: the run goes on with fewer.
TEST_P(EveryParticleSimulator, GoesOnAfterRemovedObjects) {
    for (const std::string& program : GetParam().programs) {
        const auto simulator = GetParam().make(program);
        simulator->run_iterations(5);
        const auto& group = simulator->data_sets().active().group(GetParam().particles);
        const std::size_t before = group.size();
        simulator->submit(commands::RemoveObjects{GetParam().particles, {0, 1, 2}});
        simulator->run_iterations(5);
        ASSERT_TRUE(simulator->command_errors().empty()) << simulator->command_errors()[0].message;
        EXPECT_EQ(group.size(), before - 3) << program;
        EXPECT_EQ(simulator->steps(), 10u) << program;
    }
}

INSTANTIATE_TEST_SUITE_P(DemAndSph, EveryParticleSimulator, ::testing::ValuesIn(cases()),
                         [](const auto& test) { return test.param.name; });

}  // namespace
}  // namespace viper

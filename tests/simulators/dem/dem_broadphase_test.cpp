// Specification: the DEM trajectory does not depend on the neighbour search. Every method
// (broadphase_names()), each with its own default rebuild policy (binning every step without
// offset, the list methods with an offset of 0.2 r_max and displacement rebuilds), gives
// bit-for-bit the trajectory binning gives: the lists are canonical (ascending j), and list
// entries beyond contact add nothing to a sphere's force sum (the contact model skips them).
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "simulators/dem/dem_scenarios.hpp"
#include "support/test_context.hpp"

namespace viper::dem {
namespace {

constexpr const char* kCompared[] = {"position",    "position_low", "velocity", "angular_velocity",
                                     "orientation", "force",        "torque"};

struct Run {
    DataSets sets;
    std::uint64_t builds = 0;
};

// The verification scenes, with speeds of up to 5 m/s so that the fastest spheres cross half the
// offset (0.1 R = 1 mm) several times in 300 steps (dt = 2e-6 s for the polydisperse scene,
// 1e-5 s for the others): the list methods must rebuild on the way.
DataSet fast_scene(const scenarios::NamedScene& scene) {
    scenarios::SceneOptions options;
    options.count = scene.count;
    options.offset = scene.offset;
    options.speed = 5.0;
    return scene.build(options);
}

// The spheres' state after `steps` steps of `scene` with `method`.
Run run(const scenarios::NamedScene& scene, const std::string& method, int steps) {
    DataSets sets;
    sets.add(fast_scene(scene));
    DemOptions options;
    options.broadphase = method;  // with its default rebuild policy
    DemSimulator simulator(testing::test_context(), std::move(sets), options);
    simulator.run_iterations(steps);
    simulator.copy_to_host();
    return {std::move(simulator.data_sets()), simulator.neighbour_builds()};
}

bool same_bits(const Attribute& a, const Attribute& b, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i)
        if (std::memcmp(a.bytes() + i * a.stride(), b.bytes() + i * b.stride(), a.element_size()) !=
            0)
            return false;
    return true;
}

class EveryMethodOnDem : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryMethodOnDem, GivesBitForBitTheTrajectoryOfBinning) {
    // 300 steps: several contact durations' worth of collisions, list rebuilds included.
    for (const auto& scene : scenarios::verification_scenes()) {
        if (scene.name != "RandomAtOrigin" && scene.name != "PolydisperseAt1000" &&
            scene.name != "WallsAt1000")
            continue;
        SCOPED_TRACE(scene.name);
        const auto expected = run(scene, "binning", 300);
        const auto actual = run(scene, GetParam(), 300);
        const auto& a = expected.sets.active().group(kSpheres);
        const auto& b = actual.sets.active().group(kSpheres);
        EXPECT_GE(actual.builds, 3u) << "the run must exercise rebuilds";
        ASSERT_EQ(a.size(), b.size());
        for (const char* name : kCompared)
            EXPECT_TRUE(same_bits(a.attribute(name), b.attribute(name), a.size())) << name;
    }
}

INSTANTIATE_TEST_SUITE_P(Broadphase, EveryMethodOnDem, ::testing::ValuesIn(broadphase_names()),
                         [](const auto& test) { return test.param; });

}  // namespace
}  // namespace viper::dem

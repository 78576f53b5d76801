// Specification: PoCL runs of the SPH simulator (readable program) reproduce the SPH golden
// trajectories (sph_golden_cases.hpp, double CPU reference) within the float bounds that the
// kernel-vs-reference test states and justifies (tests/simulators/sph/sph_simulator_test.cpp:
// after 100 steps 2e-3 s in position, 5e-3 of the largest |v| and 1e-2 of the largest |F|),
// and the files are the generated ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "golden/sph_golden_cases.hpp"
#include "libcompute/simulators/sph/sph_scenes.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"
#include "support/test_context.hpp"

namespace viper::golden {
namespace {

const std::filesystem::path kDirectory = VIPER_GOLDEN_DIR;

TEST(SphGoldenFiles, AreTheGeneratedOnes) {
    const auto checksums = recorded_checksums(kDirectory);
    for (const auto& c : sph_cases()) {
        const auto name = c.name + ".golden";
        ASSERT_TRUE(checksums.contains(name)) << name << " is not in checksums.txt";
        EXPECT_EQ(checksum(read_file(kDirectory / name)), checksums.at(name))
            << name << " differs from what make_golden wrote (regenerate deliberately)";
    }
}

class SphGoldenTrajectory : public ::testing::TestWithParam<Case> {};

TEST_P(SphGoldenTrajectory, PoclRunStaysWithinTheFloatBounds) {
    const auto& c = GetParam();
    const auto golden =
        parse_trajectory(read_file(kDirectory / (c.name + ".golden")), c.name + ".golden");
    DataSets sets;
    sets.add(c.build());
    const double spacing = sph::DamBreakSpec{}.spacing;
    sph::SphSimulator simulator(testing::test_context(), std::move(sets));
    const auto& fluid = simulator.data_sets().active().group(sph::kFluid);
    ASSERT_EQ(fluid.size(), golden.spheres);
    for (const auto& frame : golden.frames) {
        simulator.run_iterations(static_cast<std::uint64_t>(frame.step) - simulator.steps());
        simulator.copy_to_host();
        double max_v = 1e-30, max_a = 1e-30, position = 0, velocity = 0, acceleration = 0;
        for (std::size_t i = 0; i < golden.spheres; ++i) {
            const double* g = &frame.values[i * kValuesPerSphere];
            max_v = std::max(max_v, std::hypot(g[3], g[4], g[5]));
            max_a = std::max(max_a, std::hypot(g[6], g[7], g[8]));
        }
        for (std::size_t i = 0; i < golden.spheres; ++i) {
            const double* g = &frame.values[i * kValuesPerSphere];
            const auto x = dem::centre(fluid, i);
            const auto v = fluid.attribute("velocity").at<Float3>(i);
            const auto f = fluid.attribute("force").at<Float3>(i);
            const double m = fluid.attribute("mass").at<float>(i);
            position = std::max(position, std::hypot(x[0] - g[0], x[1] - g[1], x[2] - g[2]));
            velocity = std::max(velocity, std::hypot(v.x - g[3], v.y - g[4], v.z - g[5]));
            acceleration =
                std::max(acceleration, std::hypot(f.x / m - g[6], f.y / m - g[7], f.z / m - g[8]));
        }
        SCOPED_TRACE(c.name + " at step " + std::to_string(frame.step));
        if (frame.step == 0) {
            EXPECT_EQ(position, 0.0);  // the same scene was built
            continue;
        }
        EXPECT_LT(position / spacing, 2e-3);
        EXPECT_LT(velocity / max_v, 5e-3);
        EXPECT_LT(acceleration / max_a, 1e-2);
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, SphGoldenTrajectory, ::testing::ValuesIn(sph_cases()),
                         [](const auto& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace viper::golden

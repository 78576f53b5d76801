// Specification: PoCL runs of the OpenCL DEM reproduce the golden trajectories of
// tests/golden/ (double CPU reference, tools/make_golden.cpp) within the derived float32 error
// bounds (scenarios::float_error_bounds, the same budget as dem_kernel_vs_reference_test), and
// the golden files are the ones that were generated (checksums.txt).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "golden/golden_cases.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "simulators/dem/dem_scenarios.hpp"
#include "support/test_context.hpp"

#ifndef VIPER_GOLDEN_DIR
#error "VIPER_GOLDEN_DIR must name tests/golden"
#endif

namespace viper::golden {
namespace {

const std::filesystem::path kDirectory = VIPER_GOLDEN_DIR;

TEST(GoldenFiles, AreTheGeneratedOnesAndSmall) {
    const auto checksums = recorded_checksums(kDirectory);
    std::size_t total = 0;
    for (const auto& c : cases()) {
        const auto file = c.name + ".golden";
        const auto text = read_file(kDirectory / file);
        ASSERT_TRUE(checksums.contains(file)) << file << " is not in checksums.txt";
        EXPECT_EQ(checksum(text), checksums.at(file))
            << file << " differs from what make_golden wrote (regenerate deliberately)";
        total += text.size();
    }
    EXPECT_LT(total, 2u << 20) << "golden files must stay below 2 MB in total";
}

class GoldenTrajectory : public ::testing::TestWithParam<Case> {};

TEST_P(GoldenTrajectory, PoclRunStaysWithinTheFloatBounds) {
    const auto& c = GetParam();
    const auto golden =
        parse_trajectory(read_file(kDirectory / (c.name + ".golden")), c.name + ".golden");
    DataSets sets;
    sets.add(c.build());
    const auto bounds_scene = c.build();
    dem::DemSimulator simulator(testing::test_context(), std::move(sets));
    ASSERT_EQ(simulator.data_sets().active().group(dem::kSpheres).size(), golden.spheres);
    for (const auto& frame : golden.frames) {
        simulator.run_iterations(static_cast<std::uint64_t>(frame.step) - simulator.steps());
        simulator.copy_to_host();
        const auto& spheres = simulator.data_sets().active().group(dem::kSpheres);
        const auto bound = dem::scenarios::float_error_bounds(bounds_scene, frame.step);
        double position = 0, velocity = 0, spin = 0;
        for (std::size_t i = 0; i < golden.spheres; ++i) {
            const double* g = &frame.values[i * kValuesPerSphere];
            const auto x = dem::centre(spheres, i);
            const auto& v = spheres.attribute("velocity").at<Float3>(i);
            const auto& w = spheres.attribute("angular_velocity").at<Float3>(i);
            const double r = spheres.attribute("radius").at<float>(i);
            position = std::max(position, std::hypot(x[0] - g[0], x[1] - g[1], x[2] - g[2]));
            velocity = std::max(velocity, std::hypot(v.x - g[3], v.y - g[4], v.z - g[5]));
            spin = std::max(spin, r * std::hypot(w.x - g[6], w.y - g[7], w.z - g[8]));
        }
        SCOPED_TRACE(c.name + " at step " + std::to_string(frame.step));
        if (frame.step == 0) {
            EXPECT_EQ(position, 0.0);  // the same scene was built
            continue;
        }
        EXPECT_LT(position, bound.position);
        EXPECT_LT(velocity, bound.velocity);
        EXPECT_LT(spin, bound.velocity);
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenTrajectory, ::testing::ValuesIn(cases()),
                         [](const auto& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace viper::golden

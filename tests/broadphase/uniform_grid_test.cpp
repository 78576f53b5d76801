// Specification: the uniform grid's fixed-capacity cells grow instead of dropping particles.
// (What every method must do — exact lists on every kind of input — is in
// broadphase_methods_test.cpp.)
#include "broadphase/uniform_grid.hpp"

#include <gtest/gtest.h>

#include "broadphase_fixtures.hpp"

namespace viper {
namespace {

using namespace viper::testing;

TEST(UniformGrid, CrowdedCellsAndLongListsGrowInsteadOfDropping) {
    // 300 small spheres in one cell of a grid sized for radius 0.5: cells hold 8 at first and
    // lists 32, so both must grow.
    UniformGrid grid(test_context());
    auto cloud = random_cloud(300, 0.9, 0.05, 0.05, 19);
    cloud.radii[0] = 0.5;  // sets the cell size
    DeviceCloud device(cloud);
    grid.build(device.particles(), settings_for(cloud, 0.f, {0, 0, 0}, {10, 10, 10}));
    EXPECT_GT(expect_same_lists(cloud, 0.0, read_lists(grid, cloud.size())), 0u);
    EXPECT_GE(grid.stats().overflow_rebuilds, 2u);
    EXPECT_GT(grid.grid().cell_capacity, 8u);
    EXPECT_GT(grid.lists().capacity, 32u);
}

}  // namespace
}  // namespace viper

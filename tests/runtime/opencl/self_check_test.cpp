// Specification: the self-check `viper info` runs passes on a working device and counts every
// element it checks.
#include "libcompute/runtime/opencl/self_check.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_context.hpp"

namespace viper {
namespace {

TEST(SelfCheck, PassesOnTheTestDevice) {
    const auto result = run_self_check(testing::test_context(), 4099);
    EXPECT_TRUE(result.passed) << result.summary;
    EXPECT_EQ(result.elements, 4099u);
    EXPECT_EQ(result.mismatches, 0u);
    EXPECT_TRUE(result.layout_matches);
    EXPECT_THAT(result.summary, ::testing::StartsWith("PASSED"));
}

}  // namespace
}  // namespace viper

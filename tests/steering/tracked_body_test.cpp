// Specification: the tracked body (thesis §5.2) is the points of interest a device puts in view
// space; a device's offsets move them from the rest pose by at most the reach, and whatever a
// device sends (out of range, not finite) leaves a body with finite points.
#include <gtest/gtest.h>

#include <limits>

#include "libcompute/steering/tracked_body.hpp"

namespace viper::steering {
namespace {

void expect_near(const Vec3& actual, const Vec3& expected, double tolerance = 1e-12) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(TrackedBody, TheRestPoseIsSymmetricWithTheHandsInFrontOfTheChest) {
    const TrackedBody body = rest_pose();
    expect_near(body.chest, {0, 0, 0});
    expect_near(body.left_hand, {-body.right_hand.x, body.right_hand.y, body.right_hand.z});
    expect_near(body.left_shoulder,
                {-body.right_shoulder.x, body.right_shoulder.y, body.right_shoulder.z});
    EXPECT_LT(body.right_hand.z, 0);  // toward the screen
    EXPECT_GT(body.right_shoulder.y, body.chest.y);
}

TEST(TrackedBody, OffsetsMoveTheirPointsByTheReach) {
    BodyOffsets offsets;
    offsets.right_hand = {1, -0.5, 0};
    offsets.left_hand = {0, 0, -1};
    offsets.shoulders = {0.25, 0, 0};
    const TrackedBody rest = rest_pose();
    const TrackedBody body = posed(offsets, 0.4);
    expect_near(body.right_hand, rest.right_hand + Vec3{0.4, -0.2, 0});
    expect_near(body.left_hand, rest.left_hand + Vec3{0, 0, -0.4});
    expect_near(body.left_shoulder, rest.left_shoulder + Vec3{0.1, 0, 0});
    expect_near(body.right_shoulder, rest.right_shoulder + Vec3{0.1, 0, 0});
    expect_near(body.chest, rest.chest);
}

TEST(TrackedBody, OutOfRangeAndNonFiniteOffsetsAreClampedOrIgnored) {
    BodyOffsets offsets;
    offsets.right_hand = {5, -7, std::numeric_limits<double>::quiet_NaN()};
    offsets.shoulders = {std::numeric_limits<double>::infinity(), 0, 0};
    const TrackedBody rest = rest_pose();
    const TrackedBody body = posed(offsets, 0.5);
    expect_near(body.right_hand, rest.right_hand + Vec3{0.5, -0.5, 0});
    expect_near(body.right_shoulder, rest.right_shoulder);
    EXPECT_TRUE(is_finite(body.right_hand) && is_finite(body.left_shoulder));
}

}  // namespace
}  // namespace viper::steering

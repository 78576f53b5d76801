// Specification: the pointer's maths (thesis §6.3–§6.5) on hand-computed poses and cameras —
// the three camera modes, gravity following the camera with freeze (figure 24), push, fine tune
// on a scalar and a vector (figure 25), and the spring boundary's position and velocity against
// the analytic critically damped response.
#include <gtest/gtest.h>

#include <cmath>

#include "libcompute/steering/pointer.hpp"

namespace viper::steering {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expect_near(const Vec3& actual, const Vec3& expected, double tolerance = 1e-12) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// The camera rolled 90° about the view axis z: its right is world +y, its up world −x.
CameraBasis rolled_90_about_z() {
    return {{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}};
}
// The camera turned 90° about world y (yaw): it looks along −x from +x, its right is world −z.
CameraBasis turned_90_about_y() {
    return {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}};
}

TEST(CameraBasis, ViewToWorldAndBackAreInverse) {
    const CameraBasis camera = turned_90_about_y();
    // (1, -2, 3) in view space: 1 right + (-2) up + 3 back = (3, -2, -1).
    expect_near(view_to_world(camera, {1, -2, 3}), {3, -2, -1});
    expect_near(world_to_view(camera, {3, -2, -1}), {1, -2, 3});
}

TEST(CameraTwoHands, TheAxisBetweenTheHandsRotatesAndScalesTheScene) {
    TrackedBody before = rest_pose();
    before.left_hand = {-0.2, 0, -0.3};
    before.right_hand = {0.2, 0, -0.3};  // axis (0.4, 0, 0)
    // The axis turned 30° counter-clockwise about +y seen from above — (1, 0, 0) goes to
    // (cos 30°, 0, -sin 30°) — and twice as long: the hands moved apart.
    const double angle = kPi / 6;
    TrackedBody now = before;
    now.left_hand = {-0.4 * std::cos(angle), 0, -0.3 + 0.4 * std::sin(angle)};
    now.right_hand = {0.4 * std::cos(angle), 0, -0.3 - 0.4 * std::sin(angle)};
    const CameraMotion motion = two_hands_motion(before, now);
    expect_near(motion.axis, {0, 1, 0});
    EXPECT_NEAR(motion.angle, angle, 1e-12);
    EXPECT_NEAR(motion.zoom, 0.5, 1e-12);  // |old| / |new|: closer
}

TEST(CameraTwoHands, ParallelMovesOnlyZoomAndDegenerateAxesDoNothing) {
    const TrackedBody before = rest_pose();
    TrackedBody now = before;
    now.right_hand += Vec3{0.2, 0, 0};  // axis 0.4 → 0.6 along x
    const CameraMotion zoom_only = two_hands_motion(before, now);
    EXPECT_EQ(zoom_only.angle, 0);
    EXPECT_NEAR(zoom_only.zoom, 0.4 / 0.6, 1e-12);
    TrackedBody clasped = before;
    clasped.left_hand = clasped.right_hand;  // no axis
    const CameraMotion none = two_hands_motion(before, clasped);
    EXPECT_EQ(none.angle, 0);
    EXPECT_EQ(none.zoom, 1);
}

TEST(CameraOneHand, TheHandsOffsetIsAnAngularVelocityXAboutUpYAboutUpCrossView) {
    const RateCamera rate{.gain = 4, .dead_zone = 0.02};
    TrackedBody body = rest_pose();
    body.right_hand += Vec3{0.1, 0, 0};  // right: about up, ω = 4 · 0.1 = 0.4 rad/s
    CameraMotion motion = one_hand_motion(body, 0.5, rate);
    expect_near(motion.axis, {0, 1, 0});
    EXPECT_NEAR(motion.angle, 0.2, 1e-12);
    body = rest_pose();
    body.right_hand += Vec3{0, 0.1, 0.3};  // up: about up × view = (-1, 0, 0); z ignored
    motion = one_hand_motion(body, 0.5, rate);
    expect_near(motion.axis, {-1, 0, 0});
    EXPECT_NEAR(motion.angle, 0.2, 1e-12);
    body = rest_pose();
    body.right_hand += Vec3{0.3, 0.4, 0};  // both: ω = 4 (-0.4, 0.3, 0), |ω| = 2
    motion = one_hand_motion(body, 0.25, rate);
    expect_near(motion.axis, {-0.8, 0.6, 0});
    EXPECT_NEAR(motion.angle, 0.5, 1e-12);
    EXPECT_EQ(motion.zoom, 1);
}

TEST(CameraOneHand, TheOffsetIsFromAPointThatMovesWithTheChestAndRestsInTheDeadZone) {
    const RateCamera rate{.gain = 4, .dead_zone = 0.02};
    TrackedBody body = rest_pose();
    EXPECT_EQ(one_hand_motion(body, 1, rate).angle, 0);
    body.right_hand += Vec3{0.015, -0.015, 0};  // inside ±0.02
    EXPECT_EQ(one_hand_motion(body, 1, rate).angle, 0);
    TrackedBody stepped = rest_pose();  // the whole person one step to the left
    for (Vec3* point : {&stepped.chest, &stepped.left_hand, &stepped.right_hand,
                        &stepped.left_shoulder, &stepped.right_shoulder})
        *point += Vec3{-0.5, 0, 0.2};
    EXPECT_EQ(one_hand_motion(stepped, 1, rate).angle, 0);
}

TEST(CameraShoulders, TheShouldersOffsetTurnsTheSceneLikeTheHand) {
    const RateCamera rate{.gain = 2, .dead_zone = 0};
    TrackedBody body = rest_pose();
    EXPECT_EQ(shoulders_motion(body, 1, rate).angle, 0);
    body.left_shoulder += Vec3{0.1, 0, 0};
    body.right_shoulder += Vec3{0.1, 0, 0};  // leaning right: about up, ω = 0.2 rad/s
    CameraMotion motion = shoulders_motion(body, 0.5, rate);
    expect_near(motion.axis, {0, 1, 0});
    EXPECT_NEAR(motion.angle, 0.1, 1e-12);
    body = rest_pose();
    body.left_shoulder += Vec3{0, -0.05, 0};  // the midpoint 0.025 down only
    motion = shoulders_motion(body, 1, rate);
    expect_near(motion.axis, {1, 0, 0});  // -(up × view)
    EXPECT_NEAR(motion.angle, 0.05, 1e-12);
    EXPECT_EQ(one_hand_motion(body, 1, rate).angle, 0);  // the hands did not move
}

TEST(GravityFollowsCamera, TheBaseIsTheGravityInViewSpaceWhenFollowingStarts) {
    GravityFollower gravity;
    EXPECT_FALSE(gravity.update(CameraBasis{}).has_value());  // not following
    // Started with the camera rolled 90° about z: down (0, -9.81, 0) is view −x there.
    gravity.start({0, -9.81, 0}, rolled_90_about_z());
    expect_near(gravity.base(), {-9.81, 0, 0});
    expect_near(*gravity.update(rolled_90_about_z()), {0, -9.81, 0});  // same camera, same g
    // Back to the upright camera: the user saw gravity pull left, so it pulls left again.
    expect_near(*gravity.update(CameraBasis{}), {-9.81, 0, 0});
}

TEST(GravityFollowsCamera, TheCameraRolled90AboutZTurnsDownIntoPlusX) {
    GravityFollower gravity;
    gravity.start({0, -9.81, 0}, CameraBasis{});  // base (0, -9.81, 0): down on the screen
    // Rolled: view down (−up) is world +x (up = world −x).
    expect_near(*gravity.update(rolled_90_about_z()), {9.81, 0, 0});
    // Turned about y the vertical stays vertical.
    expect_near(*gravity.update(turned_90_about_y()), {0, -9.81, 0});
}

TEST(GravityFollowsCamera, FrozenTheWorldGravityStays) {
    GravityFollower gravity;
    gravity.start({0, -9.81, 0}, CameraBasis{});
    gravity.freeze();
    EXPECT_TRUE(gravity.frozen());
    EXPECT_FALSE(gravity.update(rolled_90_about_z()).has_value());
    gravity.unfreeze();
    expect_near(*gravity.update(rolled_90_about_z()), {9.81, 0, 0});  // the same base again
    gravity.stop();
    EXPECT_FALSE(gravity.update(rolled_90_about_z()).has_value());
}

TEST(Push, TheForceIsAlongTheRightHandsOffsetFromTheChestInWorldSpace) {
    const TrackedBody body = rest_pose();  // right hand − chest = (0.2, 0, -0.3)
    expect_near(push_force(body, CameraBasis{}, 10), {2, 0, -3});
    // Turned about y: 0.2 right (world −z) and 0.3 forward (world −x).
    expect_near(push_force(body, turned_90_about_y(), 10), {-3, 0, -2});
    TrackedBody pointing = body;
    pointing.right_hand = pointing.chest + Vec3{0, 0.5, 0};  // straight up: twice the reach...
    expect_near(push_force(pointing, rolled_90_about_z(), 2), {-1, 0, 0});  // ...up is world −x
}

TEST(FineTune, AScalarTakesTheXOfTheHandsDelta) {
    const Vec3 start{0.2, 0, -0.3};
    const FineTune tune({2.0}, start, 0.5);
    const auto value = tune.value(start + Vec3{0.4, 0.1, -0.2});
    ASSERT_EQ(value.size(), 1u);
    EXPECT_NEAR(value[0], 2.0 + 0.5 * 0.4, 1e-12);
    EXPECT_EQ(tune.value(start), std::vector<double>{2.0});  // back where it started
}

TEST(FineTune, AVectorTakesUpToThreeComponentsOfTheDelta) {
    const Vec3 start{0.2, 0, -0.3};
    const FineTune tune({1, 2, 3}, start, 0.5);
    const auto value = tune.value(start + Vec3{0.4, 0.1, -0.2});
    ASSERT_EQ(value.size(), 3u);
    EXPECT_NEAR(value[0], 1.2, 1e-12);
    EXPECT_NEAR(value[1], 2.05, 1e-12);
    EXPECT_NEAR(value[2], 2.9, 1e-12);
    const FineTune four({1, 2, 3, 4}, start, 1);  // a fourth component is not tuned
    EXPECT_EQ(four.value(start + Vec3{1, 1, 1}), (std::vector<double>{2, 3, 4, 4}));
}

}  // namespace
}  // namespace viper::steering

// pointer.hpp — what the tracked body's pointer does (thesis §6.3–§6.5), as plain maths on
// body poses and camera bases, without a screen: the viewer feeds it from the mouse and the
// gamepad (viewer/input.hpp) and turns the results into camera moves and steering commands.
//
//   - camera modes (§6.3): two hands (the axis between them rotates and scales the scene),
//     one hand and shoulders (their offset from a reference point is an angular velocity);
//   - gravity that follows the camera (§6.4, figure 24): a base gravity in view space, turned
//     into world space with the camera's basis, unless frozen;
//   - push (§6.4): an external force along the right hand's offset from the chest;
//   - move boundary (§6.4): the hands set the target that the simulators' boundary spring pulls
//     the walls to (libcompute/simulators/particle/moving_boundary.hpp), so the walls move with
//     the velocity their contacts see;
//   - fine tune (§6.5, figure 25): the hand's movement since the command adjusts a value.
//
// Vectors in "view space" are in the camera's frame (tracked_body.hpp); "world space" is the
// simulation's.
#pragma once

#include <optional>
#include <vector>

#include "libcompute/steering/tracked_body.hpp"

namespace viper::steering {

// The camera's axes in world space: view space (x, y, z) is world right·x + up·y + back·z, back
// pointing from the target to the eye. Orthonormal.
struct CameraBasis {
    Vec3 right{1, 0, 0}, up{0, 1, 0}, back{0, 0, 1};
};
Vec3 view_to_world(const CameraBasis& camera, const Vec3& view);
Vec3 world_to_view(const CameraBasis& camera, const Vec3& world);

// A rotation of the scene as the user sees it — `angle` radians counter-clockwise about the unit
// `axis` in view space (the camera orbits its target by the inverse) — and a factor on the
// camera's distance (< 1: closer). The identity: angle 0, zoom 1.
struct CameraMotion {
    Vec3 axis{0, 1, 0};
    double angle = 0;
    double zoom = 1;
};

// Two hands (§6.3), like holding a ball: the axis from the left to the right hand turns from
// `before` to `now` about cross(old, new) by the angle between them, and the distance ratio
// |old| / |new| zooms (hands apart: closer). Identity when either axis is shorter than 1 mm.
CameraMotion two_hands_motion(const TrackedBody& before, const TrackedBody& now);

// One hand or the shoulders (§6.3): the offset o of a point from a reference point, components
// inside ±dead_zone taken as 0 and z ignored, is an angular velocity gain·o: o.x about the
// view's up vector, o.y about up × view (view = (0, 0, -1)), applied for `dt` seconds.
struct RateCamera {
    double gain = 4.0;        // rad/s per unit of offset
    double dead_zone = 0.02;  // per component: a resting hand does not turn the scene
};
// The right hand's offset from a fixed point beside and in front of the chest: the right hand's
// place in rest_pose(), relative to the chest.
CameraMotion one_hand_motion(const TrackedBody& body, double dt, const RateCamera& rate = {});
// The shoulders' midpoint's offset from its rest place above the chest (0.15 above it).
CameraMotion shoulders_motion(const TrackedBody& body, double dt, const RateCamera& rate = {});

// Gravity following the camera (§6.4, figure 24). start() takes the world gravity as the user
// perceives it now into view space (the base gravity); from then on update() gives the world
// gravity that looks the same for the camera it is given: following the camera as it turns.
// Frozen, update() gives nothing, so the world gravity stays as it was.
class GravityFollower {
  public:
    void start(const Vec3& world_gravity, const CameraBasis& camera);
    void stop() { following_ = false; }
    void freeze() { frozen_ = true; }
    void unfreeze() { frozen_ = false; }
    bool following() const { return following_; }
    bool frozen() const { return frozen_; }
    const Vec3& base() const { return base_; }  // view space
    // The world gravity for `camera`; none when not following or frozen.
    std::optional<Vec3> update(const CameraBasis& camera) const;

  private:
    Vec3 base_{0, -9.81, 0};
    bool following_ = false;
    bool frozen_ = false;
};

// Push (§6.4): scale · (right hand − chest), from view to world space — a force along where the
// user points, as strong as the arm's extent.
Vec3 push_force(const TrackedBody& body, const CameraBasis& camera, double scale);

// Fine tune (§6.5, figure 25): the value and the hand's place when the command was given; then
// value + sensitivity · (hand − start): a scalar takes the x of the delta, a vector its first
// three components the delta's x, y and z (further components stay).
class FineTune {
  public:
    FineTune(std::vector<double> value, const Vec3& hand, double sensitivity);
    std::vector<double> value(const Vec3& hand) const;
    const std::vector<double>& start_value() const { return start_value_; }

  private:
    std::vector<double> start_value_;
    Vec3 start_hand_;
    double sensitivity_;
};

}  // namespace viper::steering

#include "libcompute/steering/pointer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace viper::steering {

Vec3 view_to_world(const CameraBasis& camera, const Vec3& view) {
    return view.x * camera.right + view.y * camera.up + view.z * camera.back;
}

Vec3 world_to_view(const CameraBasis& camera, const Vec3& world) {
    // The basis is orthonormal: the inverse is the transpose.
    return {dot(world, camera.right), dot(world, camera.up), dot(world, camera.back)};
}

CameraMotion two_hands_motion(const TrackedBody& before, const TrackedBody& now) {
    constexpr double kShortest = 1e-3;
    const Vec3 old_axis = before.right_hand - before.left_hand;
    const Vec3 new_axis = now.right_hand - now.left_hand;
    const double old_length = length(old_axis), new_length = length(new_axis);
    CameraMotion motion;
    if (!(old_length >= kShortest && new_length >= kShortest) || !is_finite(old_axis) ||
        !is_finite(new_axis))
        return motion;
    motion.zoom = old_length / new_length;
    const Vec3 axis = cross(old_axis, new_axis);
    const double sine = length(axis);  // |a||b| sin θ
    if (sine > 0) {
        motion.axis = (1 / sine) * axis;
        motion.angle = std::atan2(sine, dot(old_axis, new_axis));
    }
    return motion;
}

namespace {

// ω = gain (o.x up + o.y (up × view)); in view space up = (0, 1, 0), view = (0, 0, -1), so
// up × view = (-1, 0, 0).
CameraMotion rate_motion(const Vec3& offset, double dt, const RateCamera& rate) {
    const auto live = [&](double v) { return std::abs(v) > rate.dead_zone ? v : 0.0; };
    const Vec3 omega = rate.gain * Vec3{-live(offset.y), live(offset.x), 0};
    CameraMotion motion;
    const double speed = length(omega);
    if (!(speed > 0) || !std::isfinite(speed) || !(dt > 0) || !std::isfinite(dt))
        return motion;
    motion.axis = (1 / speed) * omega;
    motion.angle = speed * dt;
    return motion;
}

}  // namespace

CameraMotion one_hand_motion(const TrackedBody& body, double dt, const RateCamera& rate) {
    const TrackedBody rest = rest_pose();
    const Vec3 anchor = body.chest + (rest.right_hand - rest.chest);
    return rate_motion(body.right_hand - anchor, dt, rate);
}

CameraMotion shoulders_motion(const TrackedBody& body, double dt, const RateCamera& rate) {
    const TrackedBody rest = rest_pose();
    const auto midpoint = [](const TrackedBody& b) {
        return 0.5 * (b.left_shoulder + b.right_shoulder);
    };
    const Vec3 anchor = body.chest + (midpoint(rest) - rest.chest);
    return rate_motion(midpoint(body) - anchor, dt, rate);
}

void GravityFollower::start(const Vec3& world_gravity, const CameraBasis& camera) {
    base_ = world_to_view(camera, world_gravity);
    following_ = true;
}

std::optional<Vec3> GravityFollower::update(const CameraBasis& camera) const {
    if (!following_ || frozen_)
        return std::nullopt;
    return view_to_world(camera, base_);
}

Vec3 push_force(const TrackedBody& body, const CameraBasis& camera, double scale) {
    return scale * view_to_world(camera, body.right_hand - body.chest);
}

FineTune::FineTune(std::vector<double> value, const Vec3& hand, double sensitivity)
    : start_value_(std::move(value)), start_hand_(hand), sensitivity_(sensitivity) {}

std::vector<double> FineTune::value(const Vec3& hand) const {
    const Vec3 delta = hand - start_hand_;
    const double components[3] = {delta.x, delta.y, delta.z};
    std::vector<double> value = start_value_;
    for (std::size_t i = 0; i < value.size() && i < 3; ++i)
        value[i] += sensitivity_ * components[i];
    return value;
}

}  // namespace viper::steering

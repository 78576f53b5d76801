// tracked_body.hpp — the user as the steering layer sees them: a few points of interest of the
// body (thesis §5.2: hands, shoulders, chest centre), in view space, so that the camera modes,
// push, move boundary and fine tune (pointer.hpp) work with whatever feeds the body — a Kinect
// in the thesis, here the mouse and the gamepad (viewer/input.hpp).
//
// View space, units like metres: x to the right of the screen, y up, z out of the screen toward
// the user; the user stands facing the screen, so their hands reach forward to negative z.
//
//   TrackedBody body = rest_pose();
//   body.right_hand += Vec3{0.1, 0, 0};   // the hand moved 10 cm to the right
#pragma once

#include <cmath>

namespace viper::steering {

struct Vec3 {
    double x = 0, y = 0, z = 0;
    friend bool operator==(const Vec3&, const Vec3&) = default;
    Vec3& operator+=(const Vec3& o) {
        x += o.x, y += o.y, z += o.z;
        return *this;
    }
    Vec3& operator-=(const Vec3& o) {
        x -= o.x, y -= o.y, z -= o.z;
        return *this;
    }
    friend Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
    friend Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
    friend Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
    friend Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
};
inline double dot(const Vec3& a, const Vec3& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(const Vec3& a) {
    return std::sqrt(dot(a, a));
}
bool is_finite(const Vec3& a);

// The points of interest (§5.2), in view space.
struct TrackedBody {
    Vec3 left_hand, right_hand;
    Vec3 left_shoulder, right_shoulder;
    Vec3 chest;  // the centre of the chest
    friend bool operator==(const TrackedBody&, const TrackedBody&) = default;
};

// A person standing at rest: chest at the origin, shoulders 0.2 to either side and 0.15 above
// it, hands 0.2 to either side of the chest and 0.3 in front of it (the arms bent).
TrackedBody rest_pose();

// Where a device puts the body (viewer/input.hpp): offsets from the rest pose, each component in
// [-1, 1] scaled by `reach` (a stick at full deflection: the hand `reach` from its rest place).
struct BodyOffsets {
    Vec3 left_hand, right_hand;  // [-1, 1] per component
    Vec3 shoulders;              // both shoulders, [-1, 1] per component
};
inline constexpr double kDefaultReach = 0.4;
TrackedBody posed(const BodyOffsets& offsets, double reach = kDefaultReach);

}  // namespace viper::steering

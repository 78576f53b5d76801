#include "libcompute/steering/tracked_body.hpp"

#include <algorithm>

namespace viper::steering {

bool is_finite(const Vec3& a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

TrackedBody rest_pose() {
    TrackedBody body;
    body.chest = {0, 0, 0};
    body.left_shoulder = {-0.2, 0.15, 0};
    body.right_shoulder = {0.2, 0.15, 0};
    body.left_hand = {-0.2, 0, -0.3};
    body.right_hand = {0.2, 0, -0.3};
    return body;
}

namespace {
// A device may send anything: non-finite components count as 0, the rest is clamped to [-1, 1].
Vec3 clamped(const Vec3& a) {
    const auto one = [](double v) { return std::isfinite(v) ? std::clamp(v, -1.0, 1.0) : 0.0; };
    return {one(a.x), one(a.y), one(a.z)};
}
}  // namespace

TrackedBody posed(const BodyOffsets& offsets, double reach) {
    TrackedBody body = rest_pose();
    body.left_hand += reach * clamped(offsets.left_hand);
    body.right_hand += reach * clamped(offsets.right_hand);
    const Vec3 shoulders = reach * clamped(offsets.shoulders);
    body.left_shoulder += shoulders;
    body.right_shoulder += shoulders;
    return body;
}

}  // namespace viper::steering

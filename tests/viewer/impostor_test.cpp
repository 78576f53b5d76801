// Specification: ray-cast sphere impostors (thesis §4.3.1) cover exactly the sphere's projected
// silhouette — also with the camera close, which needs the quad offset o = r²/e and radius
// r' = r·sqrt(1 − r²/e²) — and write the depth of the ray-cast surface, so that intersecting
// spheres occlude each other correctly per pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "viewer_fixture.hpp"

namespace viper {
namespace {

using namespace viper::testing;
using viewer::Camera;

constexpr int kSize = 256;

// Focal length in pixels of a square image with vertical field of view fov_y.
float focal_pixels(float fov_y) {
    return 0.5f * float(kSize) / std::tan(0.5f * fov_y);
}

std::size_t rendered_area(const DataSet& set, const Camera& camera) {
    auto& renderer = test_renderer();
    renderer.upload(set, default_settings());
    renderer.render(camera, plain_settings(), kSize, kSize);
    return covered_pixels(renderer.read_depth());
}

// The silhouette of a sphere seen under the angle α = asin(r/e) whose centre lies θ off the
// optical axis is an ellipse on the image plane with semi-axes
//   a = f sin α cos α / (cos²θ − sin²α)  (radial),  b = f sin α / sqrt(cos²θ − sin²α),
// a = b = f tan α on the axis.
double analytic_area(float r, float e, float theta, float fov_y) {
    const double f = focal_pixels(fov_y);
    const double s = r / e, c = std::sqrt(1 - s * s), k = std::cos(theta) * std::cos(theta) - s * s;
    return M_PI * (f * s * c / k) * (f * s / std::sqrt(k));
}

// Camera at the origin looking down −z; a sphere at distance e, θ off the axis (in x).
DataSet sphere_seen_from_origin(float r, float e, float theta) {
    return make_scene({{{e * std::sin(theta), 0.f, -e * std::cos(theta)}, r}});
}

Camera camera_at_origin(float fov_y) {
    return viewer::camera_looking_at({0.f, 0.f, 0.f}, {0.f, 0.f, -1.f}, fov_y);
}

// Tolerance 2% (the issue's): the rasterised disk differs from the analytic area only by the
// pixels its rim cuts, about ±perimeter/4 pixels, 0.5–1% for the disks below (R ≥ 40 px).
TEST(SphereImpostor, CoversTheAnalyticDiskAreaFromFarAway) {
    const float fov = glm::radians(45.f);
    const auto area =
        double(rendered_area(sphere_seen_from_origin(1.f, 6.f, 0.f), camera_at_origin(fov)));
    EXPECT_NEAR(area / analytic_area(1.f, 6.f, 0.f, fov), 1.0, 0.02) << area << " pixels";
}

TEST(SphereImpostor, CoversTheAnalyticDiskAreaWithTheCameraVeryClose) {
    // e = 1.5 r: a quad of half-width r at the centre would show only (0.667/0.894)² = 56% of
    // the silhouette; the offset quad shows all of it.
    const float fov = glm::radians(90.f);
    const auto area =
        double(rendered_area(sphere_seen_from_origin(1.f, 1.5f, 0.f), camera_at_origin(fov)));
    EXPECT_NEAR(area / analytic_area(1.f, 1.5f, 0.f, fov), 1.0, 0.02) << area << " pixels";
}

TEST(SphereImpostor, CoversTheAnalyticEllipseOffAxisWithTheCameraClose) {
    // e = 2 r, 25° off the axis: the silhouette is an ellipse 15% longer radially than wide.
    const float fov = glm::radians(120.f), theta = glm::radians(25.f);
    const auto area =
        double(rendered_area(sphere_seen_from_origin(1.f, 2.f, theta), camera_at_origin(fov)));
    EXPECT_NEAR(area / analytic_area(1.f, 2.f, theta, fov), 1.0, 0.02) << area << " pixels";
}

TEST(SphereImpostor, DrawsNothingWhenTheCameraIsInside) {
    EXPECT_EQ(rendered_area(sphere_seen_from_origin(2.f, 1.f, 0.f), camera_at_origin(1.f)), 0u);
}

// The nearer of the two hits of a ray with a sphere, if any in front of the origin.
std::optional<float> hit_distance(const Ray& ray, const glm::vec3& centre, float r) {
    const glm::vec3 o = ray.origin - centre;
    const float b = glm::dot(o, ray.direction);
    const float c = glm::dot(o, o) - r * r;
    const float discriminant = b * b - c;
    if (discriminant < 0)
        return std::nullopt;
    const float t = -b - std::sqrt(discriminant);
    if (t < 0)
        return std::nullopt;
    return t;
}

TEST(SphereImpostor, IntersectingSpheresOccludeEachOtherByTheirRayCastDepth) {
    // Two spheres that interpenetrate: along their intersection circle the visible sphere
    // changes within each one's quad, which only per-pixel ray-cast depth gets right.
    const TestSphere a{{-0.45f, 0.f, 0.f}, 1.f, {}, 0.f};
    const TestSphere b{{0.45f, 0.1f, 0.3f}, 0.8f, {}, 1.f};
    DataSet set = make_scene({a, b});
    const Camera camera = viewer::camera_looking_at({0.8f, 1.5f, 5.f}, {0.f, 0.f, 0.f});
    auto settings = plain_settings();
    settings.colouring = {"id", 0.f, 1.f};  // a blue (hue 240°), b red (hue 0°)
    auto& renderer = test_renderer();
    renderer.upload(set, settings);
    renderer.render(camera, settings, kSize, kSize);
    const auto image = renderer.read_image();
    const auto depth = renderer.read_depth();
    const glm::mat4 clip = viewer::projection_matrix(camera, 1.f) * viewer::view_matrix(camera);

    std::size_t covered = 0, wrong_sphere = 0, wrong_depth = 0, a_visible = 0, b_visible = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const Ray ray = pixel_ray(camera, kSize, kSize, x, y);
            const auto ta = hit_distance(ray, a.centre, a.radius);
            const auto tb = hit_distance(ray, b.centre, b.radius);
            if (!ta && !tb)
                continue;
            const bool expect_a = ta && (!tb || *ta < *tb);
            const float t = expect_a ? *ta : *tb;
            // Pixels within half a pixel's worth of the silhouettes or the intersection curve
            // may go either way; 1.5% of the covered pixels allows for them.
            ++covered;
            const auto p = image.pixel(x, y);
            const auto hsv = viewer::rgb_to_hsv(p[0], p[1], p[2]);
            const bool shows_a = std::abs(hsv.hue - 240.f) < 10.f;
            const bool shows_b = hsv.hue < 10.f || hsv.hue > 350.f;
            if (expect_a ? !shows_a : !shows_b)
                ++wrong_sphere;
            a_visible += shows_a;
            b_visible += shows_b;
            const glm::vec4 c = clip * glm::vec4(ray.origin + t * ray.direction, 1.f);
            const float expected_depth = c.z / c.w * 0.5f + 0.5f;
            // 1e-4 in window depth is ~2 mm at this distance (near plane 0.05 m): float rounding
            // of the two ray casts is far below it, a quad-depth bug (~r) far above.
            if (std::abs(depth[std::size_t(y) * kSize + x] - expected_depth) > 1e-4f)
                ++wrong_depth;
        }
    }
    ASSERT_GT(covered, 10000u);
    EXPECT_GT(a_visible, 2000u);
    EXPECT_GT(b_visible, 2000u);
    EXPECT_LT(double(wrong_sphere), 0.015 * double(covered)) << wrong_sphere << " of " << covered;
    EXPECT_LT(double(wrong_depth), 0.015 * double(covered)) << wrong_depth << " of " << covered;
}

}  // namespace
}  // namespace viper

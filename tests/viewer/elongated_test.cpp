// Specification: capsule and cylinder impostors (thesis §4.3.3) match their analytic
// silhouettes: per pixel, what the renderer covers agrees with an independent CPU test — a
// capsule is every point within r of its axis segment, a cylinder the overlap of the infinite
// cylinder and the slab |height| ≤ h — seen from far, close and along the axis; and a cylinder's
// depth is that of its ray-cast surface.
// Boxes (§4.3.2, ordinary geometry from the geometry shader) cover their projected front face.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "viewer/body_groups.hpp"
#include "viewer_fixture.hpp"

namespace viper {
namespace {

using namespace viper::testing;
using viewer::Camera;

constexpr int kSize = 200;

struct Body {
    glm::vec3 centre, axis;  // axis: unit
    float radius, half_length;
};

// Distance from the ray (t ≥ 0) to the segment centre ± h·axis: minimise over both parameters.
float ray_segment_distance(const Ray& ray, const Body& body) {
    const glm::vec3 a = body.centre - body.half_length * body.axis;
    const glm::vec3 d = 2.f * body.half_length * body.axis;
    const glm::vec3 w = ray.origin - a;
    const float b = glm::dot(ray.direction, d), c = glm::dot(d, d);
    const float dd = glm::dot(ray.direction, w), e = glm::dot(d, w);
    const float denominator = c - b * b;                                // |D| = 1
    float s = denominator > 1e-12f ? (e - b * dd) / denominator : 0.f;  // on the segment
    float t = 0.f;
    for (int pass = 0; pass < 3; ++pass) {  // alternate clamped minimisations (convex)
        s = std::clamp(s, 0.f, 1.f);
        t = std::max(0.f, glm::dot(a + s * d - ray.origin, ray.direction));
        s = c > 0.f ? glm::dot(ray.origin + t * ray.direction - a, d) / c : 0.f;
    }
    s = std::clamp(s, 0.f, 1.f);
    t = std::max(0.f, glm::dot(a + s * d - ray.origin, ray.direction));
    return glm::length(ray.origin + t * ray.direction - (a + s * d));
}

// The ray enters the finite cylinder where the infinite cylinder's interval overlaps the slab's.
std::optional<float> cylinder_entry(const Ray& ray, const Body& body) {
    const glm::vec3 o = ray.origin - body.centre;
    const glm::vec3 op = o - glm::dot(o, body.axis) * body.axis;
    const glm::vec3 dp = ray.direction - glm::dot(ray.direction, body.axis) * body.axis;
    float enter = 0.f, leave = 1e30f;
    const float a = glm::dot(dp, dp);
    if (a > 1e-12f) {
        const float b = glm::dot(op, dp), c = glm::dot(op, op) - body.radius * body.radius;
        const float discriminant = b * b - a * c;
        if (discriminant < 0)
            return std::nullopt;
        enter = std::max(enter, (-b - std::sqrt(discriminant)) / a);
        leave = std::min(leave, (-b + std::sqrt(discriminant)) / a);
    } else if (glm::dot(op, op) > body.radius * body.radius) {
        return std::nullopt;
    }
    const float height = glm::dot(o, body.axis), rate = glm::dot(ray.direction, body.axis);
    if (std::abs(rate) > 1e-12f) {
        float t0 = (-body.half_length - height) / rate, t1 = (body.half_length - height) / rate;
        if (t0 > t1)
            std::swap(t0, t1);
        enter = std::max(enter, t0);
        leave = std::min(leave, t1);
    } else if (std::abs(height) > body.half_length) {
        return std::nullopt;
    }
    if (enter > leave)
        return std::nullopt;
    return enter;
}

struct Comparison {
    std::size_t expected = 0, rendered = 0, mismatched = 0, wrong_depth = 0;
};

Comparison compare(ObjectType type, const Body& body, const Camera& camera) {
    DataSet set("elongated");
    auto& group = viewer::add_elongated_group(set, "bodies", type);
    viewer::add_elongated_body(group, body.centre, body.axis, body.radius, body.half_length);
    auto& renderer = test_renderer();
    renderer.upload(set, default_settings());
    renderer.render(camera, plain_settings(), kSize, kSize);
    const auto depth = renderer.read_depth();
    const glm::mat4 clip = viewer::projection_matrix(camera, 1.f) * viewer::view_matrix(camera);
    Comparison result;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const Ray ray = pixel_ray(camera, kSize, kSize, x, y);
            const auto entry = cylinder_entry(ray, body);
            const bool inside = type == ObjectType::Capsule
                                    ? ray_segment_distance(ray, body) <= body.radius
                                    : entry.has_value();
            const float rendered_depth = depth[std::size_t(y) * kSize + x];
            const bool covered = rendered_depth < 1.f;
            if (type == ObjectType::Cylinder && inside && covered) {
                // 1e-4 in window depth: as for the spheres (impostor_test.cpp).
                const glm::vec4 c = clip * glm::vec4(ray.origin + *entry * ray.direction, 1.f);
                result.wrong_depth += std::abs(rendered_depth - (c.z / c.w * 0.5f + 0.5f)) > 1e-4f;
            }
            result.expected += inside;
            result.rendered += covered;
            result.mismatched += inside != covered;
        }
    return result;
}

// Only pixels whose centre lies within a fraction of a pixel of the silhouette can differ
// between the rasteriser and the analytic test: the perimeter's pixels, ≤ 3% of the area for
// these shapes (≥ 2000 pixels). The area itself within 2% (the tolerance for disks).
void expect_silhouette(ObjectType type, const Body& body, const Camera& camera) {
    const auto c = compare(type, body, camera);
    ASSERT_GT(c.expected, 2000u);
    EXPECT_NEAR(double(c.rendered) / double(c.expected), 1.0, 0.02)
        << c.rendered << " rendered, " << c.expected << " expected";
    EXPECT_LT(double(c.mismatched), 0.03 * double(c.expected)) << c.mismatched << " mismatched";
    EXPECT_LT(double(c.wrong_depth), 0.03 * double(c.expected)) << c.wrong_depth << " wrong depth";
}

const Body kTilted{{0.f, 0.f, 0.f}, glm::normalize(glm::vec3(1.f, 0.6f, 0.3f)), 0.5f, 1.2f};

TEST(CapsuleImpostor, MatchesTheAnalyticSilhouetteFromAfar) {
    expect_silhouette(ObjectType::Capsule, kTilted,
                      viewer::camera_looking_at({1.f, 2.f, 7.f}, {0.f, 0.f, 0.f}));
}

TEST(CapsuleImpostor, MatchesTheAnalyticSilhouetteWithTheCameraClose) {
    // The near end sphere's centre 1.3 r from the eye: the quad must come from both end
    // spheres' silhouettes projected through the eye, or the near end would be cut off.
    expect_silhouette(
        ObjectType::Capsule, kTilted,
        viewer::camera_looking_at({0.9f, 1.1f, 0.7f}, {0.f, 0.f, 0.f}, glm::radians(100.f)));
}

TEST(CylinderImpostor, MatchesTheAnalyticSilhouetteFromAfar) {
    expect_silhouette(ObjectType::Cylinder, kTilted,
                      viewer::camera_looking_at({1.f, 2.f, 7.f}, {0.f, 0.f, 0.f}));
}

TEST(CylinderImpostor, MatchesTheAnalyticSilhouetteWithTheCameraClose) {
    expect_silhouette(
        ObjectType::Cylinder, kTilted,
        viewer::camera_looking_at({0.9f, 1.1f, 0.7f}, {0.f, 0.f, 0.f}, glm::radians(100.f)));
}

TEST(CylinderImpostor, SeenAlongItsAxisIsItsCapDisk) {
    // Straight down the axis the silhouette is the cap: a disk, by the intersecting-lines rule.
    const Body upright{{0.f, 0.f, 0.f}, {0.f, 1.f, 0.f}, 0.8f, 1.f};
    expect_silhouette(ObjectType::Cylinder, upright,
                      viewer::camera_looking_at({0.f, 6.f, 0.001f}, {0.f, 0.f, 0.f}));
}

}  // namespace
}  // namespace viper

namespace viper {
namespace {

using namespace viper::testing;

// A cube of half edge 1, 6 in front of the camera, face on: its front face (distance 5) hides the
// rest and projects to a square of side 2f/5; turned 45° about the view axis the same square
// stands on a corner. Area within 2% (the rim pixels: ~4·96 of ~9300), and the centre pixel has
// the depth of the front face.
TEST(BoxImpostor, FaceOnCubeCoversItsFrontFaceAndItsDepth) {
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 0.f}, {0.f, 0.f, -1.f});
    const double f = 100.0 / std::tan(0.5 * double(camera.fov_y));
    const double expected = (2 * f / 5) * (2 * f / 5);
    const float s = std::sin(glm::radians(22.5f)), c = std::cos(glm::radians(22.5f));
    for (const glm::vec4 q : {glm::vec4(0.f, 0.f, 0.f, 1.f), glm::vec4(0.f, 0.f, s, c)}) {
        DataSet set("box");
        auto& boxes = viewer::add_box_group(set, "boxes");
        viewer::add_box(boxes, {0.f, 0.f, -6.f}, {1.f, 1.f, 1.f}, q);
        auto& renderer = test_renderer();
        renderer.upload(set, default_settings());
        renderer.render(camera, plain_settings(), 200, 200);
        const auto depth = renderer.read_depth();
        EXPECT_NEAR(double(covered_pixels(depth)) / expected, 1.0, 0.02);
        const glm::vec4 clip = viewer::projection_matrix(camera, 1.f) *
                               viewer::view_matrix(camera) * glm::vec4(0.f, 0.f, -5.f, 1.f);
        EXPECT_NEAR(depth[100 * 200 + 100], clip.z / clip.w * 0.5f + 0.5f, 1e-5f);
    }
}

}  // namespace
}  // namespace viper

namespace viper {
namespace {

using namespace viper::testing;

// A LabSphere wedge (thesis §7.1) is its triangle clipped by the outer boundary sphere: per
// pixel, the renderer covers what an independent CPU test says (the ray's point on the
// triangle's plane inside the triangle and within the sphere), area within 2%.
TEST(WedgeImpostor, IsItsTriangleClippedByTheBoundarySphere) {
    const glm::vec3 a{-2.f, -1.f, 0.f}, b{2.f, -1.f, 0.f}, c{0.f, 2.f, 0.f};
    const float boundary = 1.5f;
    DataSet set("wedges");
    set.parameters().add("double_sphere_centre", Float3{0.f, 0.f, 0.f});
    set.parameters().add("double_sphere_outer_radius", boundary);
    auto& wedges = set.add_group("wedges", ObjectType::Wedge, 1);
    wedges.add_attribute("corner_a", ElementType::Float3, Float3{a.x, a.y, a.z});
    wedges.add_attribute("corner_b", ElementType::Float3, Float3{b.x, b.y, b.z});
    wedges.add_attribute("corner_c", ElementType::Float3, Float3{c.x, c.y, c.z});
    const auto camera = viewer::camera_looking_at({0.5f, 0.8f, 6.f}, {0.f, 0.f, 0.f});
    auto& renderer = test_renderer();
    renderer.upload(set, default_settings());
    renderer.render(camera, plain_settings(), 200, 200);
    const auto depth = renderer.read_depth();
    const auto inside_triangle = [&](const glm::vec3& p) {
        const auto edge = [&](const glm::vec3& u, const glm::vec3& v) {
            return glm::cross(v - u, p - u).z >= 0.f;  // the triangle is counter-clockwise in z
        };
        return edge(a, b) && edge(b, c) && edge(c, a);
    };
    std::size_t expected = 0, rendered = 0, mismatched = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x) {
            const Ray ray = pixel_ray(camera, 200, 200, x, y);
            const glm::vec3 p = ray.origin + (-ray.origin.z / ray.direction.z) * ray.direction;
            const bool inside = inside_triangle(p) && glm::length(p) <= boundary;
            const bool covered = depth[std::size_t(y) * 200 + x] < 1.f;
            expected += inside;
            rendered += covered;
            mismatched += inside != covered;
        }
    ASSERT_GT(expected, 2000u);
    EXPECT_NEAR(double(rendered) / double(expected), 1.0, 0.02);
    EXPECT_LT(double(mismatched), 0.03 * double(expected));
}

}  // namespace
}  // namespace viper

// Specification: attribute colouring (thesis §6.2) maps [min, max] of an attribute — the
// magnitude of a vector — to the hue 240° … 0°; shadow maps (thesis §4.2) darken the floor
// under a sphere and nowhere else; planes are clipped to the domain box (§4.3.4).
#include <gtest/gtest.h>

#include <cmath>

#include "libcompute/runtime/error.hpp"
#include "viewer/image.hpp"
#include "viewer_fixture.hpp"

namespace viper {
namespace {

using namespace viper::testing;

TEST(AttributeColouring, PutsTheHueOfTheVelocityMagnitudeOnEachBody) {
    // |v| = 5 of [0, 10] → t = 0.5 → 120° (green); |v| = 0 → 240° (blue); |v| = 20 is clamped
    // to the maximum → 0° (red). Lighting scales the colour and the specular highlight adds
    // white, neither changes the hue: exact up to 8-bit rounding (< 2° at the brightness of a
    // sphere's centre); 3° tolerance. The highlight lowers the saturation, not below 0.6 here.
    DataSet set = make_scene({{{-2.2f, 0.f, 0.f}, 1.f, {0.f, 0.f, 0.f}},
                              {{0.f, 0.f, 0.f}, 1.f, {3.f, 4.f, 0.f}},
                              {{2.2f, 0.f, 0.f}, 1.f, {0.f, 0.f, 20.f}}});
    auto settings = plain_settings();
    settings.colouring = {"velocity", 0.f, 10.f};
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 9.f}, {0.f, 0.f, 0.f});
    auto& renderer = test_renderer();
    renderer.upload(set, settings);
    renderer.render(camera, settings, 320, 160);
    const auto image = renderer.read_image();
    const float expected[3] = {240.f, 120.f, 0.f};
    for (int i = 0; i < 3; ++i) {
        const auto pixel = project_to_pixel(camera, 320, 160, {-2.2f + 2.2f * float(i), 0.f, 0.f});
        const auto p = image.pixel(pixel.x, pixel.y);
        const auto hsv = viewer::rgb_to_hsv(p[0], p[1], p[2]);
        const float difference = std::abs(std::remainder(hsv.hue - expected[i], 360.f));
        EXPECT_LT(difference, 3.f) << "sphere " << i << ": hue " << hsv.hue;
        EXPECT_GT(hsv.saturation, 0.6f) << "sphere " << i;
    }
}

TEST(AttributeColouring, AComponentViewColoursBySignedComponent) {
    // "velocity.y" is a strided view of the Float3 attribute; v_y = 2.5 of [0, 10] → 180°.
    DataSet set = make_scene({{{0.f, 0.f, 0.f}, 1.f, {9.f, 2.5f, 0.f}}});
    auto settings = plain_settings();
    settings.colouring = {"velocity.y", 0.f, 10.f};
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 5.f}, {0.f, 0.f, 0.f});
    auto& renderer = test_renderer();
    renderer.upload(set, settings);
    renderer.render(camera, settings, 64, 64);
    const auto p = renderer.read_image().pixel(32, 32);
    EXPECT_NEAR(viewer::rgb_to_hsv(p[0], p[1], p[2]).hue, 180.f, 3.f);
}

// The floor y = 0 of the domain [-4, 4] × [0, 4] × [-4, 4], a sphere above its centre and one
// light straight down: the floor's brightness at sample points.
struct FloorSamples {
    float under_sphere;
    float elsewhere[3];
};

FloorSamples floor_brightness(bool shadows) {
    DataSet set = make_scene({{{0.f, 1.5f, 0.f}, 0.6f}});
    add_domain(set, {-4.f, 0.f, -4.f}, {4.f, 4.f, 4.f});
    add_wall(set, {0.f, 0.f, 0.f}, {0.f, 1.f, 0.f});
    auto settings = plain_settings();
    settings.effects.planes = true;
    settings.effects.shadows = shadows;
    settings.lights = {{{0.f, -1.f, 0.f}, {0.8f, 0.8f, 0.8f}}};
    settings.plane_opacity = 0.6f;
    const auto camera = viewer::camera_looking_at({0.f, 6.f, 7.f}, {0.f, 0.f, 0.f});
    auto& renderer = test_renderer();
    renderer.set_scene_box({{-4.f, 0.f, -4.f}, {4.f, 4.f, 4.f}});
    renderer.upload(set, default_settings());
    renderer.render(camera, settings, 256, 256);
    const auto image = renderer.read_image();
    const auto brightness = [&](const glm::vec3& world) {
        const auto pixel = project_to_pixel(camera, 256, 256, world);
        const auto p = image.pixel(pixel.x, pixel.y);
        return (float(p[0]) + float(p[1]) + float(p[2])) / 3.f;
    };
    return {brightness({0.f, 0.f, 0.f}),
            {brightness({2.5f, 0.f, 0.f}), brightness({-2.5f, 0.f, 1.f}),
             brightness({0.f, 0.f, 2.5f})}};
}

TEST(ShadowMaps, DarkenTheFloorUnderASphereAndNowhereElse) {
    const auto lit = floor_brightness(true);
    // Under the sphere only the ambient term remains: 0.22 of 0.22 + 0.8 → about a quarter.
    for (float elsewhere : lit.elsewhere) {
        EXPECT_GT(elsewhere, 40.f);
        EXPECT_LT(lit.under_sphere, 0.5f * elsewhere);
        // A directional light on a flat floor is uniform: the lit samples agree within 3%
        // (8-bit rounding and PCF at ~1 texel noise).
        EXPECT_NEAR(elsewhere / lit.elsewhere[0], 1.f, 0.03f);
    }
    // Without shadows the point under the sphere is as bright as the rest.
    const auto unshadowed = floor_brightness(false);
    EXPECT_NEAR(unshadowed.under_sphere / unshadowed.elsewhere[0], 1.f, 0.03f);
}

TEST(Planes, AreClippedToTheDomainBox) {
    // A wall x = 0 seen from the side: inside the box [-1, 1]³ it is drawn, outside it is not.
    DataSet set = make_scene({});
    add_domain(set, {-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f});
    add_wall(set, {0.f, 0.f, 0.f}, {1.f, 0.f, 0.f});
    auto settings = plain_settings();
    settings.effects.planes = true;
    settings.plane_opacity = 1.f;
    settings.lights = {{{-1.f, 0.f, 0.f}, {0.8f, 0.8f, 0.8f}}};
    const auto camera = viewer::camera_looking_at({6.f, 0.f, 0.f}, {0.f, 0.f, 0.f});
    auto& renderer = test_renderer();
    renderer.set_scene_box({{-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f}});
    renderer.upload(set, default_settings());
    renderer.render(camera, settings, 128, 128);
    const auto image = renderer.read_image();
    const auto at = [&](const glm::vec3& world) {
        const auto pixel = project_to_pixel(camera, 128, 128, world);
        return image.pixel(pixel.x, pixel.y)[1];
    };
    EXPECT_GT(at({0.f, 0.3f, 0.4f}), 100);  // inside the box: the lit wall
    EXPECT_EQ(at({0.f, 1.6f, 0.f}), 0);     // above the box: background
    EXPECT_EQ(at({0.f, 0.f, -1.7f}), 0);    // beside it
}

}  // namespace
}  // namespace viper

namespace viper {
namespace {

using namespace viper::testing;

TEST(AmbientOcclusion, DarkensTheCreaseBetweenTouchingSpheresOnly) {
    // Two unit spheres touching at the origin, seen from the front: just above the contact, in
    // the crease, SSAO removes light; on the free front of each sphere it does not (a convex
    // surface occludes nothing). Brightness ratios SSAO on / off.
    DataSet set = make_scene({{{-1.f, 0.f, 0.f}, 1.f}, {{1.f, 0.f, 0.f}, 1.f}});
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 6.f}, {0.f, 0.f, 0.f});
    auto& renderer = test_renderer();
    renderer.upload(set, default_settings());
    const auto brightness = [&](bool ssao, const glm::vec3& world) {
        auto settings = plain_settings();
        settings.effects.ssao = ssao;
        settings.ssao_radius = 0.5f;
        renderer.render(camera, settings, 256, 128);
        const auto pixel = project_to_pixel(camera, 256, 128, world);
        const auto p = renderer.read_image().pixel(pixel.x, pixel.y);
        return (float(p[0]) + float(p[1]) + float(p[2])) / 3.f;
    };
    // A point on the left sphere close to its contact with the right one, and its front pole.
    const glm::vec3 crease =
        glm::vec3(-1.f, 0.f, 0.f) + glm::normalize(glm::vec3(0.9f, 0.2f, 0.4f));
    const glm::vec3 front{-1.f, 0.f, 1.f};
    EXPECT_LT(brightness(true, crease) / brightness(false, crease), 0.9f);
    // The blur mixes in ~2 pixels of neighbours: the free front keeps 97% or more.
    EXPECT_GT(brightness(true, front) / brightness(false, front), 0.97f);
}

}  // namespace
}  // namespace viper

namespace viper {
namespace {

using namespace viper::testing;

TEST(SelectionHalo, SurroundsSelectedObjectsOnly) {
    // Two spheres, the left one selected ("selected" = 1): a few pixels outside its silhouette
    // the background takes the halo colour (orange: red well above blue); as far outside the
    // unselected one it stays the black background. With the halo off both stay black.
    DataSet set = make_scene({{{-1.5f, 0.f, 0.f}, 1.f}, {{1.5f, 0.f, 0.f}, 1.f}});
    auto& selected = set.group("spheres").add_attribute("selected", ElementType::UInt, 0u);
    selected.set(0, 1u);
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 8.f}, {0.f, 0.f, 0.f});
    auto settings = plain_settings();
    settings.effects.halo = true;
    settings.halo_radius = 12;
    auto& renderer = test_renderer();
    renderer.upload(set, settings);
    renderer.render(camera, settings, 256, 128);
    auto image = renderer.read_image();
    // The silhouette radius is ~f·r/√(e² − r²) ≈ 19 px here; 4 px beyond the top of each sphere.
    const auto above = [&](float x) {
        auto top = project_to_pixel(camera, 256, 128, {x, 0.f, 0.f});
        const auto rim = project_to_pixel(camera, 256, 128, {x, 1.f, 0.f});
        top.y = rim.y - 4 - (top.y - rim.y) / 10;
        return image.pixel(top.x, top.y);
    };
    const auto left = above(-1.5f), right = above(1.5f);
    EXPECT_GT(int(left[0]), int(left[2]) + 40) << "halo around the selected sphere";
    EXPECT_LT(int(right[0]) + int(right[1]) + int(right[2]), 10) << "no halo elsewhere";
    settings.effects.halo = false;
    renderer.render(camera, settings, 256, 128);
    image = renderer.read_image();
    const auto off = above(-1.5f);
    EXPECT_LT(int(off[0]) + int(off[1]) + int(off[2]), 10);
}

}  // namespace
}  // namespace viper

namespace viper {
namespace {

using namespace viper::testing;

// Mean x of the pixels whose channel c exceeds a threshold.
double centroid_x(const viewer::Image& image, int channel, int x_begin, int x_end) {
    double sum = 0, count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = x_begin; x < x_end; ++x)
            if (image.pixel(x, y)[std::size_t(channel)] > 20) {
                sum += x + 0.5;
                count += 1;
            }
    return count > 0 ? sum / count : -1;
}

TEST(Stereo, AnaglyphShowsEachEyeWithTheParallaxOfItsCamera) {
    // Parallel cameras s = 0.3 apart see a sphere at Z = 6 shifted by f·s/Z pixels between the
    // eyes (f = 64 / tan 22.5° = 154.5 px: 7.7 px); red is the left eye, green the right one.
    // Centroids of ~1000 pixels are good to ~0.1 px; 0.5 px tolerance.
    DataSet set = make_scene({{{0.f, 0.f, 0.f}, 0.5f}});
    auto settings = plain_settings();
    settings.stereo = viewer::StereoMode::Anaglyph;
    settings.eye_separation = 0.3f;
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 6.f}, {0.f, 0.f, 0.f});
    auto& renderer = test_renderer();
    renderer.upload(set, settings);
    renderer.render(camera, settings, 128, 128);
    const auto image = renderer.read_image();
    const double f = 64.0 / std::tan(0.5 * camera.fov_y);
    EXPECT_NEAR(centroid_x(image, 0, 0, 128) - centroid_x(image, 1, 0, 128), f * 0.3 / 6.0, 0.5);
}

TEST(Stereo, SideBySideSqueezesEachEyeIntoHalfTheImage) {
    DataSet set = make_scene({{{0.f, 0.f, 0.f}, 0.5f}});
    auto settings = plain_settings();
    settings.stereo = viewer::StereoMode::SideBySide;
    settings.eye_separation = 0.3f;
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 6.f}, {0.f, 0.f, 0.f});
    auto& renderer = test_renderer();
    renderer.upload(set, settings);
    renderer.render(camera, settings, 256, 128);
    const auto image = renderer.read_image();
    // Each eye's full image (256 wide) shows the sphere f·(s/2)/Z off centre, toward the other
    // eye's side; squeezed into its half that is a quarter of the full parallax f·s/Z.
    const double f = 64.0 / std::tan(0.5 * camera.fov_y), parallax = f * 0.3 / 6.0;
    EXPECT_NEAR(centroid_x(image, 1, 0, 128), 64.0 + 0.25 * parallax, 0.5);
    EXPECT_NEAR(centroid_x(image, 1, 128, 256), 192.0 - 0.25 * parallax, 0.5);
    EXPECT_THROW(viewer::parse_stereo_mode("3d"), Error);
}

}  // namespace
}  // namespace viper

namespace viper {
namespace {

using namespace viper::testing;

TEST(Sinks, AreDrawnInTheirOwnMaterial) {
    // A sink group (LabSphere goal) beside a sphere group: the sink shows the sink colour (green
    // by default, hue ~140°), the sphere the material colour (grey-blue, low saturation).
    DataSet set = make_scene({{{-1.2f, 0.f, 0.f}, 1.f}});
    auto& sinks = set.add_group("sinks", ObjectType::Sink, 1);
    sinks.add_attribute("position", ElementType::Float3, Float3{1.2f, 0.f, 0.f});
    sinks.add_attribute("radius", ElementType::Float, 1.f);
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 8.f}, {0.f, 0.f, 0.f});
    auto settings = plain_settings();
    auto& renderer = test_renderer();
    renderer.upload(set, settings);
    renderer.render(camera, settings, 256, 128);
    const auto image = renderer.read_image();
    const auto at = [&](float x) {
        const auto pixel = project_to_pixel(camera, 256, 128, {x, 0.f, 0.f});
        const auto p = image.pixel(pixel.x, pixel.y);
        return viewer::rgb_to_hsv(p[0], p[1], p[2]);
    };
    const auto expected = viewer::rgb_to_hsv(26, 191, 89);  // settings.sink_colour
    EXPECT_NEAR(at(1.2f).hue, expected.hue, 4.f);
    EXPECT_GT(at(1.2f).saturation, 0.5f);
    EXPECT_LT(at(-1.2f).saturation, 0.3f);
}

}  // namespace
}  // namespace viper

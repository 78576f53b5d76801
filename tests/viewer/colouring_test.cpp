// Specification: `visualize <material attribute>` (issue 15, thesis §6.5) colours each object by
// the value of its material — looked up through its "material" id — on the same colour map as a
// per-object attribute: the lowest value blue (hue 240°), the highest red (hue 0°).
#include <gtest/gtest.h>

#include <cmath>

#include "viewer/renderer.hpp"
#include "viewer_fixture.hpp"

namespace viper {
namespace {

using namespace viper::testing;

// Two spheres side by side, of materials 1 and 0; densities 1000 (material 0) and 3000 (1).
DataSet two_materials() {
    DataSet set = make_scene({{{-1.f, 0.f, 0.f}, 0.8f}, {{1.f, 0.f, 0.f}, 0.8f}});
    auto& material = set.group("spheres").add_attribute("material", ElementType::UInt, 0u);
    material.set(0, 1u);
    material.set(1, 0u);
    auto& materials = set.materials();
    materials.add_attribute("density", ElementType::Float, 1000.f);
    materials.add_objects(2);
    materials.attribute("density").set(1, 3000.f);
    return set;
}

TEST(MaterialValues, AreEachObjectsMaterialsValue) {
    const DataSet set = two_materials();
    const auto values = viewer::material_values(set.group("spheres"), set.materials(), "density");
    ASSERT_TRUE(values);
    EXPECT_EQ(*values, (std::vector<float>{3000.f, 1000.f}));
    EXPECT_FALSE(viewer::material_values(set.group("spheres"), set.materials(), "stiffness"))
        << "no such material attribute";
}

TEST(MaterialColouring, ColoursEachSphereByItsMaterial) {
    const DataSet set = two_materials();
    auto settings = plain_settings();
    settings.colouring = {"density", 1000.f, 3000.f, true};
    auto& renderer = test_renderer();
    renderer.upload(set, settings);
    constexpr int kSize = 128;
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 6.f}, {0.f, 0.f, 0.f});
    renderer.render(camera, settings, kSize, kSize);
    const auto image = renderer.read_image();
    const auto hue_at = [&](const glm::vec3& centre) {
        const glm::ivec2 pixel = project_to_pixel(camera, kSize, kSize, centre);
        const auto p = image.pixel(pixel.x, pixel.y);
        return viewer::rgb_to_hsv(p[0], p[1], p[2]).hue;
    };
    // Tolerance 10°: shading changes value and saturation, not hue, at the disk centres.
    const float dense = hue_at({-1.f, 0.f, 0.f}), light = hue_at({1.f, 0.f, 0.f});
    EXPECT_TRUE(dense < 10.f || dense > 350.f) << "material 1 (3000): red, got hue " << dense;
    EXPECT_NEAR(light, 240.f, 10.f) << "material 0 (1000): blue";
}

}  // namespace
}  // namespace viper

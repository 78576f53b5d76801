// Specification: the SPH fluid renderer (thesis §7.2). SPH particles are splatted into a
// view-frustum grid (the SPH density sum at the cell centres), each pixel's ray is marched from
// the fluid's front to its back depth, stopping at opaque bodies; the accumulated thickness
// ∫ρ/ρ0 ds gives the opacity (Beer–Lambert), the first crossing of the iso density the surface,
// and the density gradient there its normal, which the specular and environment terms use.
//
// The fluids are lattice blocks of spacing s = 1 cm made by the SPH data functions (docs/sph.md):
// h = 1.9 s and m = ρ0 s³/0.9983, so the lattice is at ρ0 and a column of n layers holds
// n s/0.9983 of ∫ρ/ρ0 dz, and a block's faces lie s/2 beyond its outer particles.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "libcompute/simulators/sph/sph_data.hpp"
#include "viewer_fixture.hpp"

namespace viper {
namespace {

using namespace viper::testing;

constexpr double kSpacing = 0.01;
constexpr float kS = float(kSpacing);
constexpr float kH = float(sph::kSmoothingRatio * kSpacing);
constexpr int kSize = 256;
constexpr float kLatticeDensity = 0.9983f;  // sph::lattice_density_sum(1.9)

DataSet empty_fluid() {
    DataSet set("fluid");
    auto fluid = sph::fluid_for_spacing(kSpacing, 20.0);
    fluid.domain_min = {-1, -1, -1};
    fluid.domain_max = {1, 1, 1};
    sph::make_sph_data_set(set, fluid);
    return set;
}

DataSet fluid_block(const sph::Double3& lo, const sph::Double3& hi) {
    DataSet set = empty_fluid();
    sph::add_lattice_block(set, lo, hi, kSpacing);
    return set;
}

// A ball of radius R in concentric shells s apart, each covered by a Fibonacci spiral of points
// about s apart (4π r²/s² of them): unlike a ball cut from the lattice, its surface is smooth at
// the scale of s, so its normals are radial.
DataSet fluid_ball(double radius) {
    DataSet set = empty_fluid();
    const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
    for (int shell = 0; radius - (shell + 0.5) * kSpacing > 0.0; ++shell) {
        const double r = radius - (shell + 0.5) * kSpacing;
        const int n = std::max(1, int(std::lround(4.0 * M_PI * r * r / (kSpacing * kSpacing))));
        for (int i = 0; i < n; ++i) {
            const double z = n == 1 ? 0.0 : 1.0 - 2.0 * (i + 0.5) / n;
            const double ring = std::sqrt(1.0 - z * z), phi = golden_angle * i;
            sph::add_particle(set, {r * ring * std::cos(phi), r * ring * std::sin(phi), r * z});
        }
    }
    return set;
}

// An opaque DEM sphere next to the fluid.
void add_sphere(DataSet& set, const glm::vec3& centre, float radius) {
    if (!set.has_group("spheres")) {
        auto& group = set.add_group("spheres", ObjectType::Sphere);
        group.add_attribute("position", ElementType::Float3, Float3{});
        group.add_attribute("radius", ElementType::Float, 0.f);
    }
    auto& group = set.group("spheres");
    const auto index = group.add_objects(1);
    group.attribute("position").set(index, Float3{centre.x, centre.y, centre.z});
    group.attribute("radius").set(index, radius);
}

viewer::RenderSettings fluid_settings() {
    auto settings = plain_settings();
    settings.effects.fluid = true;
    settings.fluid_kernel_scale = 1.f;  // the simulation's kernel: ρ/ρ0 is the SPH density
    return settings;
}

struct FluidFrame {
    std::vector<glm::vec4> surface;  // normal, thickness
    std::vector<float> depth;
    viewer::Image image;
    viewer::RenderStats stats;
    const glm::vec4& at(int x, int y) const { return surface[std::size_t(y) * kSize + x]; }
    float depth_at(int x, int y) const { return depth[std::size_t(y) * kSize + x]; }
};

FluidFrame render_fluid(const DataSet& set, const viewer::Camera& camera,
                        const viewer::RenderSettings& settings) {
    auto& renderer = test_renderer();
    renderer.set_scene_box({{-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f}});
    renderer.upload(set, settings);
    renderer.render(camera, settings, kSize, kSize);
    return {renderer.read_fluid_surface(), renderer.read_depth(), renderer.read_image(),
            renderer.stats()};
}

// The world point of a pixel at the window depth the G-buffer holds there.
glm::vec3 surface_point(const viewer::Camera& camera, int x, int y, float window_depth) {
    const glm::mat4 inverse =
        glm::inverse(viewer::projection_matrix(camera, 1.f) * viewer::view_matrix(camera));
    const glm::vec4 ndc{(float(x) + 0.5f) / kSize * 2.f - 1.f,
                        1.f - (float(y) + 0.5f) / kSize * 2.f, 2.f * window_depth - 1.f, 1.f};
    const glm::vec4 world = inverse * ndc;
    return glm::vec3(world) / world.w;
}

float degrees_between(const glm::vec3& a, const glm::vec3& b) {
    return glm::degrees(
        std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.f, 1.f)));
}

// The camera on +z, 1 m from the origin, looking at it: a block centred there is seen face-on.
const viewer::Camera kFaceOn = viewer::camera_looking_at({0.f, 0.f, 1.f}, {0.f, 0.f, 0.f});
const float kFocalPixels = 0.5f * kSize / std::tan(0.5f * kFaceOn.fov_y);

// Pixels whose rays cross the block [-a, a]² × [z0, z1] at least `margin` inside its sides.
template <class F>
void for_inner_pixels(const viewer::Camera& camera, float a, float z1, float margin, F&& visit) {
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const auto ray = pixel_ray(camera, kSize, kSize, x, y);
            const glm::vec3 p =
                ray.origin + ray.direction * ((ray.origin.z - z1) / -ray.direction.z);
            if (std::abs(p.x) < a - margin && std::abs(p.y) < a - margin)
                visit(x, y, ray);
        }
}

TEST(FluidRenderer, AccumulatesTheBlocksMassPerAreaAlongEachRay) {
    // 6 layers: ∫ρ/ρ0 dz = 6 s/0.9983 through the block, /cos θ along a ray θ off the axis.
    // The splat evaluates the density sum exactly at the cell centres; the error comes from the
    // trilinear interpolation across the front and back density ramps and the midpoint rule over
    // slices of h/2 (measured: ≤ 0.4%). Tolerance 2%. Rays that miss the support: exactly 0.
    DataSet set = fluid_block({-0.2, -0.2, -0.03}, {0.2, 0.2, 0.03});
    const auto frame = render_fluid(set, kFaceOn, fluid_settings());
    int checked = 0;
    for_inner_pixels(kFaceOn, 0.2f, 0.03f, 2.f * kH, [&](int x, int y, const Ray& ray) {
        const float expected = 6.f * kS / kLatticeDensity / -ray.direction.z;
        ASSERT_NEAR(frame.at(x, y).w / expected, 1.f, 0.02f) << "pixel " << x << ", " << y;
        ++checked;
    });
    EXPECT_GT(checked, 10000);
    // The supports reach 0.2 + h sideways at view depths from 0.95: beyond that (and two grid
    // tiles of 4 pixels) no ray meets fluid.
    const float reach = kFocalPixels * (0.2f + kH) / 0.95f + 2.f * 4.f;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            if (std::max(std::abs(float(x) + 0.5f - 128.f), std::abs(float(y) + 0.5f - 128.f)) >
                reach) {
                ASSERT_EQ(frame.at(x, y).w, 0.f) << "pixel " << x << ", " << y;
            }
        }
    }
}

TEST(FluidRenderer, FindsTheSurfaceAtTheBlocksFaceWithItsNormal) {
    // The iso density ρ0/2 of a flat face lies on the face (the kernel is symmetric, so the
    // continuum density there is half the interior's): measured 0.014 s off, tolerance 0.1 s.
    // The normal of a flat face is the face's: tolerance 1° (nothing but rounding tilts it).
    DataSet set = fluid_block({-0.2, -0.2, -0.03}, {0.2, 0.2, 0.03});
    const auto frame = render_fluid(set, kFaceOn, fluid_settings());
    for_inner_pixels(kFaceOn, 0.2f, 0.03f, 2.f * kH, [&](int x, int y, const Ray&) {
        const glm::vec3 p = surface_point(kFaceOn, x, y, frame.depth_at(x, y));
        ASSERT_NEAR(p.z, 0.03f, 0.1f * kS) << "pixel " << x << ", " << y;
        ASSERT_LT(degrees_between(glm::vec3(frame.at(x, y)), {0.f, 0.f, 1.f}), 1.f)
            << "pixel " << x << ", " << y;
    });
    // The silhouette is the front face's projection, (2 f a / 0.97)² pixels. The iso surface
    // retreats a little at the block's edges and corners, where less than half of the kernel
    // sees fluid (measured −2.3%); tolerance 4%.
    std::size_t area = 0;
    for (const auto& v : frame.surface)
        area += v.z != 0.f;
    const float half = kFocalPixels * 0.2f / 0.97f;
    EXPECT_NEAR(float(area) / (4.f * half * half), 1.f, 0.04f);
}

TEST(FluidRenderer, NormalsOfATiltedBlockSeenObliquelyAreItsFacesInWorldSpace) {
    // The block's lattice turned by 30° about y and 20° about x and seen from off the axis:
    // the front face's normal is R ẑ in world space and its points lie on n·p = 0.03. The face
    // cuts the sheared grid's cells at an angle and the density ramps across ±h over only ~4
    // cells, so the central differences are less exact than face-on (measured: mean 1.2°, worst
    // 2.1°, plane within 0.04 s); tolerances 2°, 4° and 0.15 s.
    DataSet set = empty_fluid();
    const glm::mat4 turn = glm::rotate(glm::rotate(glm::mat4(1.f), glm::radians(30.f), {0, 1, 0}),
                                       glm::radians(20.f), {1, 0, 0});
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j)
            for (int k = 0; k < 6; ++k) {
                const glm::vec4 p =
                    turn * glm::vec4((float(i) - 19.5f) * kS, (float(j) - 19.5f) * kS,
                                     (float(k) - 2.5f) * kS, 1.f);
                sph::add_particle(set, {p.x, p.y, p.z});
            }
    const glm::vec3 normal = glm::vec3(turn * glm::vec4(0.f, 0.f, 1.f, 0.f));
    const auto camera = viewer::camera_looking_at({0.25f, 0.15f, 0.95f}, {0.f, 0.f, 0.f});
    const auto frame = render_fluid(set, camera, fluid_settings());
    const glm::mat4 untilt = glm::inverse(turn);
    float worst = 0.f, sum = 0.f, worst_plane = 0.f;
    int count = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (frame.at(x, y).w == 0.f || frame.depth_at(x, y) >= 1.f)
                continue;
            const glm::vec3 p = surface_point(camera, x, y, frame.depth_at(x, y));
            const glm::vec3 local = glm::vec3(untilt * glm::vec4(p, 1.f));
            if (std::abs(local.x) > 0.2f - 2.f * kH || std::abs(local.y) > 0.2f - 2.f * kH)
                continue;  // the front face only, away from its edges
            const float angle = degrees_between(glm::vec3(frame.at(x, y)), normal);
            worst = std::max(worst, angle);
            sum += angle;
            worst_plane = std::max(worst_plane, std::abs(glm::dot(p, normal) - 0.03f));
            ++count;
        }
    ASSERT_GT(count, 5000);
    EXPECT_LT(sum / float(count), 2.f);
    EXPECT_LT(worst, 4.f);
    EXPECT_LT(worst_plane, 0.15f * kS);
}

TEST(FluidRenderer, NormalsOfABallPointAwayFromItsCentre) {
    // A ball of radius R = 10 s in shells: inside 0.8 R of the silhouette the normals are radial
    // (measured: mean 0.8°, worst 4.2° where the spiral's points leave small dimples; tolerances
    // 2° and 8°) and the surface lies at R (mean radius measured 0.995 R: the outer shell sits
    // s/2 inside R; tolerance 1%).
    const float radius = 0.1f;
    DataSet set = fluid_ball(radius);
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 0.5f}, {0.f, 0.f, 0.f});
    const auto frame = render_fluid(set, camera, fluid_settings());
    float worst = 0.f, sum = 0.f, radius_sum = 0.f;
    int count = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (frame.at(x, y).z == 0.f)
                continue;
            const glm::vec3 p = surface_point(camera, x, y, frame.depth_at(x, y));
            if (glm::length(glm::vec2(p)) > 0.8f * radius)
                continue;
            const float angle = degrees_between(glm::vec3(frame.at(x, y)), p);
            worst = std::max(worst, angle);
            sum += angle;
            radius_sum += glm::length(p);
            ++count;
        }
    ASSERT_GT(count, 5000);
    EXPECT_LT(sum / float(count), 2.f);
    EXPECT_LT(worst, 8.f);
    EXPECT_NEAR(radius_sum / float(count) / radius, 1.f, 0.01f);
}

// The centroid of the pixels within 90% of the brightest one.
glm::vec2 highlight_centre(const viewer::Image& image) {
    int brightest = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const auto p = image.pixel(x, y);
            brightest = std::max(brightest, int(p[0]) + p[1] + p[2]);
        }
    glm::vec2 sum{0.f};
    int count = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const auto p = image.pixel(x, y);
            if (float(int(p[0]) + p[1] + p[2]) >= 0.9f * float(brightest)) {
                sum += glm::vec2(float(x) + 0.5f, float(y) + 0.5f);
                ++count;
            }
        }
    return sum / float(count);
}

TEST(FluidRenderer, PutsTheSpecularHighlightWhereTheNormalBisectsLightAndView) {
    // On a ball the highlight lies where the normal is the half vector of the directions to the
    // light and to the eye. With the light behind the camera that is the ball's centre; with the
    // light from the upper left, up and left of it. Measured within 1.1 pixels (the normals'
    // error above moves it by about R·0.8° = 0.4 pixels, the highlight's 90% contour is ragged
    // on 8-bit pixels); tolerance 3 pixels.
    const float radius = 0.1f;
    DataSet set = fluid_ball(radius);
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 0.5f}, {0.f, 0.f, 0.f});
    for (const glm::vec3 light : {glm::vec3(0.f, 0.f, -1.f), glm::vec3(0.6f, -0.5f, -1.f)}) {
        auto settings = fluid_settings();
        settings.lights = {{light, {1.f, 1.f, 1.f}}};
        const auto frame = render_fluid(set, camera, settings);
        const glm::vec3 to_light = -glm::normalize(light);
        // The mirror point c + R n with n the half vector of light and eye (eye: nearly +z).
        glm::vec3 n = glm::normalize(to_light + glm::vec3(0.f, 0.f, 1.f));
        for (int i = 0; i < 4; ++i)  // refine the eye direction from the mirror point itself
            n = glm::normalize(to_light + glm::normalize(viewer::camera_eye(camera) - radius * n));
        const auto expected = project_to_pixel(camera, kSize, kSize, radius * n);
        const glm::vec2 found = highlight_centre(frame.image);
        EXPECT_LT(glm::length(found - (glm::vec2(expected) + 0.5f)), 3.f)
            << "light " << light.x << ", " << light.y << ", " << light.z << ": highlight at "
            << found.x << ", " << found.y << ", expected " << expected.x << ", " << expected.y;
    }
}

TEST(FluidRenderer, LetsTheBackgroundThroughByBeerLambert) {
    // Without lights the colour is C = F a + (1 − F)(1 − T) body + (1 − F) T B with the
    // transmittance T = exp(−κ ∫ρ/ρ0 ds), κ = fluid_absorption / h, and F = 0.02 at normal
    // incidence: between a white and a black background the image differs by 0.98 T. 8-bit
    // images: tolerance 2/255.
    DataSet set = fluid_block({-0.2, -0.2, -0.03}, {0.2, 0.2, 0.03});
    for (const float absorption : {0.15f, 0.5f}) {
        auto settings = fluid_settings();
        settings.lights.clear();
        settings.fluid_absorption = absorption;
        settings.background = {1.f, 1.f, 1.f};
        const auto white = render_fluid(set, kFaceOn, settings);
        settings.background = {0.f, 0.f, 0.f};
        const auto black = render_fluid(set, kFaceOn, settings);
        const float thickness = white.at(128, 128).w;
        const float expected = 0.98f * std::exp(-absorption / kH * thickness);
        for (int c = 0; c < 3; ++c) {
            const float difference =
                float(white.image.pixel(128, 128)[c] - black.image.pixel(128, 128)[c]) / 255.f;
            EXPECT_NEAR(difference, expected, 2.f / 255.f)
                << "absorption " << absorption << ", channel " << c;
        }
    }
}

TEST(FluidRenderer, StopsAtOpaqueBodiesInsideAndInFrontOfTheFluid) {
    // A block 20 layers thick (z in [−0.1, 0.1]) with an opaque sphere of radius 0.05 at its
    // centre and one in front of it. Through the inner sphere's centre the ray holds the fluid
    // between the face and the sphere: 0.05/0.9983 (the face's density ramp is symmetric about
    // the face; measured 0.3% off, tolerance 3%). Beside it the whole column, 0.2/0.9983.
    // The sphere in front hides the fluid: no thickness, the sphere's depth.
    DataSet set = fluid_block({-0.2, -0.2, -0.1}, {0.2, 0.2, 0.1});
    add_sphere(set, {0.f, 0.f, 0.f}, 0.05f);
    add_sphere(set, {0.12f, 0.12f, 0.4f}, 0.03f);
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 1.2f}, {0.f, 0.f, 0.f});
    const auto frame = render_fluid(set, camera, fluid_settings());
    const auto centre = project_to_pixel(camera, kSize, kSize, {0.f, 0.f, 0.f});
    EXPECT_NEAR(frame.at(centre.x, centre.y).w / (0.05f / kLatticeDensity), 1.f, 0.03f);
    const auto beside = project_to_pixel(camera, kSize, kSize, {-0.12f, 0.f, 0.f});
    const auto ray = pixel_ray(camera, kSize, kSize, beside.x, beside.y);
    EXPECT_NEAR(frame.at(beside.x, beside.y).w / (0.2f / kLatticeDensity / -ray.direction.z), 1.f,
                0.02f);
    const auto front = project_to_pixel(camera, kSize, kSize, {0.12f, 0.12f, 0.4f});
    EXPECT_EQ(frame.at(front.x, front.y).w, 0.f);
    const glm::vec3 hit = surface_point(camera, front.x, front.y, frame.depth_at(front.x, front.y));
    EXPECT_NEAR(glm::length(hit - glm::vec3(0.12f, 0.12f, 0.4f)), 0.03f, 1e-3f);
}

TEST(FluidRenderer, WritesItsSurfaceDepthSoPlanesInFrontCoverItAndPlanesBehindAreHidden) {
    // An opaque wall (opacity 1) at z = 0.2 in front of the block covers it: the pixel is the
    // wall's, as without fluid. One at z = −0.2 behind it is hidden where the block is (nearly
    // opaque: κ τ = 10) and shows beside it, as without fluid. Same pixels, 8-bit: 1/255.
    const auto render_centre_and_beside = [](bool with_fluid, float wall_z) {
        DataSet set = with_fluid ? fluid_block({-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1}) : empty_fluid();
        add_wall(set, {0.f, 0.f, wall_z}, {0.f, 0.f, wall_z > 0.f ? -1.f : 1.f});
        auto settings = fluid_settings();
        settings.effects.planes = true;
        settings.plane_opacity = 1.f;
        settings.fluid_absorption = 10.f * kH / 0.2f;
        auto& renderer = test_renderer();
        renderer.set_scene_box({{-0.3f, -0.3f, -0.3f}, {0.3f, 0.3f, 0.3f}});
        renderer.upload(set, settings);
        renderer.render(kFaceOn, settings, kSize, kSize);
        const auto image = renderer.read_image();
        const auto beside = project_to_pixel(kFaceOn, kSize, kSize, {0.22f, 0.f, wall_z});
        return std::array<std::array<std::uint8_t, 4>, 2>{image.pixel(128, 128),
                                                          image.pixel(beside.x, beside.y)};
    };
    const auto near = [](const std::array<std::uint8_t, 4>& a,
                         const std::array<std::uint8_t, 4>& b) {
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(a[c]) - int(b[c])) > 1)
                return false;
        return true;
    };
    const auto front_wall = render_centre_and_beside(false, 0.2f);
    const auto fluid_behind_front_wall = render_centre_and_beside(true, 0.2f);
    EXPECT_TRUE(near(fluid_behind_front_wall[0], front_wall[0]));
    const auto back_wall = render_centre_and_beside(false, -0.2f);
    const auto fluid_before_back_wall = render_centre_and_beside(true, -0.2f);
    EXPECT_FALSE(near(fluid_before_back_wall[0], back_wall[0]));
    EXPECT_TRUE(near(fluid_before_back_wall[1], back_wall[1]));
}

TEST(FluidRenderer, SplatsIntoAGridOfScreenTilesBySlicesOfHalfTheSmoothingLength) {
    // Face-on, the particle centres span view depths 1 ± 0.025, the supports 1 ± (0.025 + h):
    // ⌈(0.05 + 2h)/(h/2)⌉ = 10 slices; tiles of 4 (then 8) pixels: 64 × 64 (32 × 32).
    DataSet set = fluid_block({-0.2, -0.2, -0.03}, {0.2, 0.2, 0.03});
    auto settings = fluid_settings();
    const int slices = int(std::ceil((0.05f + 2.f * kH) / (0.5f * kH)));
    EXPECT_EQ(render_fluid(set, kFaceOn, settings).stats.fluid_grid, glm::ivec3(64, 64, slices));
    settings.fluid_grid_tile = 8;
    EXPECT_EQ(render_fluid(set, kFaceOn, settings).stats.fluid_grid, glm::ivec3(32, 32, slices));
}

TEST(FluidRenderer, TheFluidEffectSwitchesBetweenFluidAndSpheres) {
    DataSet set = fluid_block({-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05});
    auto settings = fluid_settings();
    auto frame = render_fluid(set, kFaceOn, settings);
    EXPECT_EQ(frame.stats.fluid_particles, 1000u);
    EXPECT_EQ(frame.stats.spheres, 0u);
    settings.effects.fluid = false;
    frame = render_fluid(set, kFaceOn, settings);
    EXPECT_EQ(frame.stats.fluid_particles, 0u);
    EXPECT_EQ(frame.stats.spheres, 1000u);
    for (const auto& v : frame.surface)
        ASSERT_EQ(v, glm::vec4(0.f));
}

}  // namespace
}  // namespace viper

// Specification: the sky box (thesis §4.2, viewer/sky_box.hpp) is a cube map. Looking along each
// world axis shows the face named for it — "front" (pz) ahead of the default camera (-z), "back"
// (nz) behind it — upright and unmirrored; the bodies reflect it (18% environment mapping); the
// built-in sky is the gradient from the ground through the horizon to the zenith with the sun of
// light 0; a missing, undecodable or ill-sized face is named in the error.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "libcompute/runtime/error.hpp"
#include "viewer/image.hpp"
#include "viewer/sky_box.hpp"
#include "viewer_fixture.hpp"

namespace viper {
namespace {

using namespace viper::testing;
namespace fs = std::filesystem;
using Rgb = std::array<int, 3>;

// Face colours in the order +x, -x, +y, -y, +z, -z, all far apart, and the marker colour of
// the top left corner of every face (a quarter of its rows and columns).
constexpr Rgb kFaceColours[6] = {{200, 40, 40},  {40, 200, 40},  {40, 40, 200},
                                 {200, 200, 40}, {200, 40, 200}, {40, 200, 200}};
constexpr Rgb kMarker = {250, 250, 250};
constexpr const char* kFaceFiles[6] = {"px", "nx", "py", "ny", "pz", "nz"};

// A directory of its own per test (the tests may run in parallel processes), removed at the end.
struct TempDirectory {
    fs::path path;
    explicit TempDirectory(const std::string& name)
        : path(fs::temp_directory_path() /
               ("viper_sky_box_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDirectory() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
    std::string str() const { return path.string(); }
};

// A face of size × size texels in `colour`, its top left quarter × quarter in the marker colour.
void write_face(const fs::path& file, int size, const Rgb& colour, bool marker = true,
                int height = 0) {
    viewer::Image image{size, height > 0 ? height : size, {}};
    image.rgba.resize(std::size_t(image.width) * std::size_t(image.height) * 4);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const bool corner = marker && x < size / 4 && y < size / 4;
            const Rgb& c = corner ? kMarker : colour;
            auto* p = &image.rgba[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 4];
            p[0] = std::uint8_t(c[0]);
            p[1] = std::uint8_t(c[1]);
            p[2] = std::uint8_t(c[2]);
            p[3] = 255;
        }
    viewer::save_png(file.string(), image);
}

void write_sky_box(const fs::path& directory, const Rgb* colours = kFaceColours) {
    for (int face = 0; face < 6; ++face)
        write_face(directory / (std::string(kFaceFiles[face]) + ".png"), 32, colours[face]);
}

// Only the sky: no bodies, environment on (the sky box is drawn on uncovered pixels).
viewer::RenderSettings sky_settings(const std::string& sky_box) {
    viewer::RenderSettings settings;
    settings.effects = viewer::parse_effects("environment");
    settings.lights.clear();  // no sun
    settings.sky_box = sky_box;
    return settings;
}

// A camera at the origin's side looking along `direction` with a 90° field of view, so the
// square image maps linearly onto the face it looks at. ±y: pitch at the camera's limit (1.15°
// short of the pole).
viewer::Camera looking_along(int axis) {
    viewer::Camera camera;
    camera.distance = 5.f;
    camera.fov_y = 1.5707964f;
    camera.pitch = 0.f;
    camera.yaw = 0.f;
    constexpr float half_pi = 1.5707964f;
    switch (axis) {
        case 0:  // +x: the eye on the -x side
            camera.yaw = -half_pi;
            break;
        case 1:
            camera.yaw = half_pi;
            break;
        case 2:  // +y: the eye below, screen up = +z (the view up of a camera tilted up)
            camera.pitch = -1.55f;
            break;
        case 3:
            camera.pitch = 1.55f;
            break;
        case 4:  // +z: the eye on the -z side
            camera.yaw = 2.f * half_pi;
            break;
        default:  // -z: the default camera's direction
            camera.yaw = 0.f;
    }
    return camera;
}

Rgb rgb(const viewer::Image& image, int x, int y) {
    const auto p = image.pixel(x, y);
    return {p[0], p[1], p[2]};
}

// 8-bit texels sampled near texel centres and written to an 8-bit image: exact up to rounding.
void expect_colour(const Rgb& actual, const Rgb& expected, int tolerance, const std::string& what) {
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(actual[std::size_t(c)], expected[std::size_t(c)], tolerance)
            << what << ", channel " << c;
}

TEST(SkyBox, EachAxisShowsItsFaceUprightAndUnmirrored) {
    // World axis → face: +x px, -x nx, +y py, -y ny, +z nz (back), -z pz (front): the sample
    // direction is (x, y, -z) (sky_box.hpp). Tolerance 2 of 255: linear filtering of equal
    // texels and 8-bit rounding. The marker of each face (its top left quarter) appears in the
    // top left of the image, nowhere else: the face is neither flipped nor mirrored nor turned.
    const TempDirectory directory("axes");
    write_sky_box(directory.path);
    auto settings = sky_settings(directory.str());
    // A light whose sun would be at +x: a loaded sky box has its own sun, none is added.
    settings.lights = {{{-1.f, 0.f, 0.f}, {0.6f, 0.6f, 0.6f}}};
    const int expected_face[6] = {0, 1, 2, 3, 5, 4};
    const char* axes[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    auto& renderer = test_renderer();
    renderer.upload(DataSet("empty"), settings);
    for (int axis = 0; axis < 6; ++axis) {
        renderer.render(looking_along(axis), settings, 64, 64);
        const auto image = renderer.read_image();
        const int face = expected_face[axis];
        const std::string what = std::string("looking along ") + axes[axis];
        expect_colour(rgb(image, 32, 32), kFaceColours[face], 2, what + ", image centre");
        // (8, 8) lies at 13% of the face from its top left corner, inside the marker (25%).
        expect_colour(rgb(image, 8, 8), kMarker, 2, what + ", top left");
        expect_colour(rgb(image, 55, 8), kFaceColours[face], 2, what + ", top right");
        expect_colour(rgb(image, 8, 55), kFaceColours[face], 2, what + ", bottom left");
        expect_colour(rgb(image, 55, 55), kFaceColours[face], 2, what + ", bottom right");
    }
}

TEST(SkyBox, ABodyReflectsTheFaceBehindTheCamera) {
    // A sphere straight ahead (the camera looks along -z): at its centre pixel the normal
    // points at the camera, so the reflected direction is +z, the face behind the camera (nz,
    // "back"). Two sky boxes that differ in that face only (black, white): the centre pixels
    // differ by the environment share, 18% of 255 = 45.9, and only through the reflection. 2 of
    // 255 for the rounding of the two images.
    const TempDirectory black("reflection_black"), white("reflection_white");
    Rgb colours[6];
    for (int face = 0; face < 6; ++face)
        colours[face] = kFaceColours[face];
    colours[5] = {0, 0, 0};
    write_sky_box(black.path, colours);
    colours[5] = {255, 255, 255};
    write_sky_box(white.path, colours);

    const DataSet set = make_scene({{{0.f, 0.f, 0.f}, 1.f}});
    const auto camera = viewer::camera_looking_at({0.f, 0.f, 5.f}, {0.f, 0.f, 0.f});
    auto& renderer = test_renderer();
    Rgb centre[2];
    for (int k = 0; k < 2; ++k) {
        auto settings = sky_settings(k == 0 ? black.str() : white.str());
        settings.lights = {{{0.f, -1.f, 0.f}, {0.7f, 0.7f, 0.7f}}};
        renderer.upload(set, settings);
        renderer.render(camera, settings, 64, 64);
        centre[k] = rgb(renderer.read_image(), 32, 32);
    }
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(centre[1][std::size_t(c)] - centre[0][std::size_t(c)], 0.18 * 255, 2.)
            << "channel " << c;
}

TEST(SkyBox, TheBuiltInSkyRunsFromTheGroundToTheZenithWithTheSun) {
    // No sky_box: the gradient of builtin_sky() in a half-float cube map of 256² per face.
    // Straight up, straight down and 30° above the horizon the centre pixel shows the gradient
    // at its ray's direction within 3 of 255 (8-bit output, linear filtering of the gradient
    // between texel centres). With a light travelling straight down, its sun is at the zenith.
    auto settings = sky_settings("");
    auto& renderer = test_renderer();
    renderer.upload(DataSet("empty"), settings);
    const auto check = [&](const viewer::Camera& camera, const char* what) {
        renderer.render(camera, settings, 64, 64);
        const Ray ray = pixel_ray(camera, 64, 64, 32, 32);
        const glm::vec3 expected = viewer::builtin_sky(ray.direction) * 255.f;
        expect_colour(rgb(renderer.read_image(), 32, 32),
                      {int(std::lround(expected.r)), int(std::lround(expected.g)),
                       int(std::lround(expected.b))},
                      3, what);
    };
    check(looking_along(3), "nadir");
    auto camera = looking_along(2);
    camera.pitch = -0.5235988f;  // the eye below the target: looking 30° up
    check(camera, "30 degrees above the horizon");
    check(looking_along(2), "zenith");
    // The zenith is blue, (56, 107, 204); a light shining along the centre ray puts its sun
    // there, adding its colour (0.5: +127).
    const Rgb zenith = rgb(renderer.read_image(), 32, 32);
    EXPECT_GT(zenith[2], zenith[0] + 100);
    const Ray ray = pixel_ray(looking_along(2), 64, 64, 32, 32);
    settings.lights = {{-ray.direction, {0.5f, 0.5f, 0.5f}}};
    renderer.render(looking_along(2), settings, 64, 64);
    const Rgb sun = rgb(renderer.read_image(), 32, 32);
    EXPECT_NEAR(sun[0], zenith[0] + 127, 3) << "the sun of light 0";
}

TEST(SkyBox, AMissingFaceIsNamed) {
    const TempDirectory directory("missing");
    write_sky_box(directory.path);
    fs::remove(directory.path / "nz.png");
    try {
        viewer::load_sky_box(directory.str());
        FAIL() << "expected an Error";
    } catch (const Error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find(directory.str()), std::string::npos) << message;
        EXPECT_NE(message.find("-z face"), std::string::npos) << message;
        EXPECT_NE(message.find("nz.png"), std::string::npos) << message;
        EXPECT_NE(message.find("back.jpg"), std::string::npos) << message;
    }
    // Through the renderer: the render fails naming the face; the sky shown stays usable, and
    // the other names of the faces are accepted.
    auto& renderer = test_renderer();
    renderer.upload(DataSet("empty"), sky_settings(""));
    EXPECT_THROW(renderer.render(looking_along(4), sky_settings(directory.str()), 16, 16), Error);
    write_face(directory.path / "back.jpg", 32, kFaceColours[5]);  // a PNG under a .jpg name:
    // stb_image decodes by content, so this is what a mislabelled file gives too.
    renderer.render(looking_along(4), sky_settings(directory.str()), 64, 64);
    expect_colour(rgb(renderer.read_image(), 32, 32), kFaceColours[5], 2, "back.jpg as nz");
}

TEST(SkyBox, UndecodableAndIllSizedFacesAreNamed) {
    const TempDirectory directory("sizes");
    write_sky_box(directory.path);
    const auto expect_error = [&](const char* file, const char* face, const char* what) {
        try {
            viewer::load_sky_box(directory.str());
            FAIL() << "expected an Error for " << file;
        } catch (const Error& error) {
            const std::string message = error.what();
            EXPECT_NE(message.find(file), std::string::npos) << message;
            EXPECT_NE(message.find(face), std::string::npos) << message;
            EXPECT_NE(message.find(what), std::string::npos) << message;
        }
    };
    write_face(directory.path / "py.png", 32, kFaceColours[2], true, 16);
    expect_error("py.png", "+y face", "32×16; faces must be square");
    write_face(directory.path / "py.png", 16, kFaceColours[2]);
    expect_error("py.png", "+y face", "all faces must have one size");
    write_face(directory.path / "py.png", 32, kFaceColours[2]);
    std::ofstream(directory.path / "ny.png") << "not an image";
    expect_error("ny.png", "-y face", "cannot decode");
    fs::remove(directory.path / "ny.png");
    fs::remove_all(directory.path);
    expect_error("", "", "not a directory");
}

TEST(SkyBox, CubeFaceDirectionsFollowTheGlTable) {
    // OpenGL 3.3 table 3.21: the centre of each face lies on its axis; the first row of a side
    // face is its top (+y), the first column of +x lies toward +z, of +z toward -x.
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int face = 0; face < 6; ++face) {
        const glm::vec3 centre = viewer::cube_face_direction(face, 0, 0, 1);
        EXPECT_NEAR(glm::distance(centre, axes[face]), 0.f, 1e-6f) << "face " << face;
    }
    EXPECT_GT(viewer::cube_face_direction(0, 0, 0, 4).y, 0.f);
    EXPECT_GT(viewer::cube_face_direction(0, 0, 0, 4).z, 0.f);
    EXPECT_LT(viewer::cube_face_direction(4, 0, 0, 4).x, 0.f);
    EXPECT_THROW(viewer::cube_face_direction(6, 0, 0, 4), Error);
}

}  // namespace
}  // namespace viper

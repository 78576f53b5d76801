// Specification: a steered viewer session as a user runs it (issue 15 §3, "a scripted headless
// session"): `viper view` on a small DEM scene (300 spheres in a box, paused so only steering
// changes it) driven by a script that selects, recolours, lets gravity follow the camera while
// it orbits, and removes objects; its screenshots are checked by their pixels, its replies by
// the log.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "viewer/camera.hpp"
#include "viewer/image.hpp"

namespace viper {
namespace {

namespace fs = std::filesystem;

struct PixelCounts {
    std::size_t halo = 0;      // the halo's orange (hue 20°–50°, saturated)
    std::size_t coloured = 0;  // saturated, of another hue: attribute colouring
    std::size_t bodies = 0;    // brighter than the background (0.11)
};

PixelCounts count(const viewer::Image& image) {
    PixelCounts counts;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const auto p = image.pixel(x, y);
            const viewer::Hsv hsv = viewer::rgb_to_hsv(p[0], p[1], p[2]);
            if (hsv.value > 0.25f)
                ++counts.bodies;
            if (hsv.saturation < 0.5f || hsv.value < 0.25f)
                continue;
            if (hsv.hue >= 20.f && hsv.hue <= 50.f)
                ++counts.halo;
            else
                ++counts.coloured;
        }
    return counts;
}

std::string read_text(const fs::path& path) {
    std::ifstream file(path);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

TEST(ScriptedSession, SelectsRecoloursTurnsGravityWithTheCameraAndRemoves) {
    const fs::path dir = fs::temp_directory_path() / "viper_scripted_session";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const auto shot = [&](const char* name) { return (dir / name).string(); };
    {
        std::ofstream script(dir / "session.jsonl");
        script << "{\"frame\": 1, \"screenshot\": \"" << shot("initial.png") << "\"}\n"
               << "{\"frame\": 2, \"say\": \"select 100 spheres\"}\n"
               << "{\"frame\": 4, \"screenshot\": \"" << shot("selected.png") << "\"}\n"
               << "{\"frame\": 5, \"say\": \"visualize velocity\"}\n"
               << "{\"frame\": 7, \"screenshot\": \"" << shot("visualized.png") << "\"}\n"
               << "{\"frame\": 8, \"say\": \"gravity follows camera on\"}\n"
               << "{\"frame\": 9, \"orbit\": [0.8, 0.5]}\n"
               << "{\"frame\": 10, \"say\": \"print gravity\"}\n"
               << "{\"frame\": 11, \"screenshot\": \"" << shot("orbited.png") << "\"}\n"
               << "{\"frame\": 12, \"say\": \"remove selected\"}\n"
               << "{\"frame\": 14, \"screenshot\": \"" << shot("removed.png") << "\"}\n"
               << "{\"frame\": 13, \"say\": \"help\"}\n"
               << "{\"frame\": 15, \"say\": \"select 5 spherez\"}\n"
               << "{\"frame\": 16, \"say\": \"exit\"}\n";
    }
    const fs::path log = dir / "log.txt";
    const std::string command = std::string(VIPER_BINARY) + " view " + VIPER_SOURCE_DIR +
                                "/tests/cli/data/small_scene.json --frames 18 --size 320x240 "
                                "--paused --effects halo --script " +
                                (dir / "session.jsonl").string() + " --record " +
                                (dir / "commands.jsonl").string() + " > " + log.string() + " 2>&1";
    const int status = std::system(command.c_str());
    const std::string output = read_text(log);
    ASSERT_EQ(status, 0) << output;

    // The replies: the selection and the removal were applied, the typo named.
    EXPECT_NE(output.find("selected 100 of 300 spheres"), std::string::npos) << output;
    EXPECT_NE(output.find("removed 100 spheres"), std::string::npos) << output;
    EXPECT_NE(output.find("no object type 'spherez'; did you mean spheres?"), std::string::npos);
    EXPECT_NE(output.find("viewer: Commands (typed or said"), std::string::npos);  // help
    // "exit" at frame 16 ends the run before the 18 frames asked for.
    EXPECT_NE(output.find("viewer: 17 frames"), std::string::npos) << output;

    // The applied commands were recorded for `viper run --replay`, each at step 0 (paused):
    // the selection, the gravity the camera turned, the removal, in that order.
    const std::string recorded = read_text(dir / "commands.jsonl");
    EXPECT_LT(recorded.find("\"viper_command_log\":1"), recorded.find('\n')) << recorded;
    const auto select = recorded.find("\"select\"");
    const auto gravity = recorded.find("\"gravity\"");
    const auto remove = recorded.find("\"remove_selected\"");
    EXPECT_NE(select, std::string::npos) << recorded;
    EXPECT_NE(remove, std::string::npos) << recorded;
    EXPECT_LT(select, gravity);
    EXPECT_LT(gravity, remove);

    // Gravity followed the camera (§6.4): the base gravity (0, -9.81, 0) taken into view space
    // with the fitted camera (yaw 0.6, pitch 0.4), turned back to world space with the orbited
    // one (yaw 1.4, pitch 0.9). Within 1e-3 m/s²: the printed float and the float camera maths
    // agree to about 1e-5.
    std::smatch match;
    const std::regex printed(R"(gravity = \(([-0-9.e]+), ([-0-9.e]+), ([-0-9.e]+)\))");
    ASSERT_TRUE(std::regex_search(output, match, printed)) << output;
    viewer::Camera before, after;
    before.yaw = 0.6f, before.pitch = 0.4f;
    after.yaw = 1.4f, after.pitch = 0.9f;
    const viewer::CameraAxes a = viewer::camera_axes(before), b = viewer::camera_axes(after);
    const glm::vec3 g{0.f, -9.81f, 0.f};
    const glm::vec3 view{glm::dot(g, a.right), glm::dot(g, a.up), glm::dot(g, a.back)};
    const glm::vec3 expected = view.x * b.right + view.y * b.up + view.z * b.back;
    EXPECT_NEAR(std::stod(match[1]), expected.x, 1e-3);
    EXPECT_NEAR(std::stod(match[2]), expected.y, 1e-3);
    EXPECT_NEAR(std::stod(match[3]), expected.z, 1e-3);
    EXPECT_GT(std::abs(expected.x), 1.f);  // it did turn

    const PixelCounts initial = count(viewer::load_png(shot("initial.png")));
    const PixelCounts selected = count(viewer::load_png(shot("selected.png")));
    const PixelCounts visualized = count(viewer::load_png(shot("visualized.png")));
    const PixelCounts orbited = count(viewer::load_png(shot("orbited.png")));
    const PixelCounts removed = count(viewer::load_png(shot("removed.png")));
    // Material-coloured spheres are grey-blue (saturation < 0.1): no halo, no hues.
    EXPECT_LT(initial.halo, 20u);
    EXPECT_LT(initial.coloured, 20u);
    // The selection's halo (a third of the spheres) shows.
    EXPECT_GT(selected.halo, 2000u) << selected.halo;
    // Visualize velocity: hues of |v| over the spheres.
    EXPECT_LT(selected.coloured, 200u) << selected.coloured;
    EXPECT_GT(visualized.coloured, 4000u) << visualized.coloured;
    // Removed: fewer sphere pixels than from the same camera before, and the halo went with the
    // selected spheres (the orange left is the hue of the fastest spheres: about a fifth).
    EXPECT_LT(removed.bodies, orbited.bodies * 9 / 10) << removed.bodies << " " << orbited.bodies;
    EXPECT_LT(removed.halo, orbited.halo / 2) << removed.halo << " " << orbited.halo;
    std::cerr << "pixels: halo " << initial.halo << " → " << selected.halo << ", coloured "
              << selected.coloured << " → " << visualized.coloured << ", bodies " << orbited.bodies
              << " → " << removed.bodies << "\n";
    fs::remove_all(dir);
}

}  // namespace
}  // namespace viper

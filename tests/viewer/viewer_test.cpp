// Specification: the live viewer (thesis §4.1) runs the simulation in the simulator's own thread,
// sees its data only through snapshots of the data model, applies input and render commands once
// per frame, and writes the last frame of a headless run; and the pieces it is built from —
// embedded shaders, effect names, the orbit camera — behave as documented.
#include <gtest/gtest.h>

#include <filesystem>

#include "libcompute/runtime/error.hpp"
#include "viewer/shader_sources.hpp"
#include "viewer/viewer.hpp"
#include "viewer_fixture.hpp"

namespace viper {
namespace {

using namespace viper::testing;

// A simulator without a device: each iteration moves every sphere by +0.01 in x.
class DriftSimulator final : public Simulator {
  public:
    explicit DriftSimulator(DataSet set) : Simulator("drift") {
        data_sets().add(std::move(set));
        control_sequence().register_step("drift", [this] {
            auto& position = data_sets().active().group("spheres").attribute("position.x");
            const auto lock = position.lock();
            position.apply(Op::Add, 0.01f, 0, position.size());
        });
        control_sequence().program({"drift"});
    }
    ~DriftSimulator() override { shutdown(); }
};

TEST(Viewer, RunsTheSimulationInItsOwnThreadAndWritesTheLastFrame) {
    DataSet set = make_scene({{{0.f, 0.f, 0.f}, 0.5f, {1.f, 0.f, 0.f}}});
    add_domain(set, {-2.f, -2.f, -2.f}, {2.f, 2.f, 2.f});
    DriftSimulator simulator(std::move(set));
    simulator.start_thread();
    viewer::DummyInput input;
    const auto path = std::filesystem::temp_directory_path() / "viper_viewer_test_last_frame.png";
    std::filesystem::remove(path);
    viewer::ViewerOptions options;
    options.frames = 4;
    options.screenshot = path.string();
    options.present = false;
    options.width = 96;
    options.height = 64;
    options.min_snapshot_interval = std::chrono::milliseconds(0);
    viewer::Viewer live(test_window(), simulator, input, options);
    // A render command from another thread is applied at the next frame.
    std::thread([&] {
        live.submit(viewer::render_commands::SetColouring{{"velocity", 0, 2}});
    }).join();
    live.run();
    simulator.stop();
    EXPECT_EQ(live.stats().frames, 4u);
    EXPECT_GE(live.stats().uploads, 2u);  // the initial state and at least the last snapshot
    EXPECT_GT(simulator.iteration(), 0u);
    EXPECT_EQ(live.settings().colouring.attribute, "velocity");
    ASSERT_TRUE(std::filesystem::exists(path));
    EXPECT_GT(std::filesystem::file_size(path), 100u);
    std::filesystem::remove(path);
}

TEST(Viewer, InputPausesAndStepsTheSimulator) {
    DataSet set = make_scene({{{0.f, 0.f, 0.f}, 0.5f}});
    DriftSimulator simulator(std::move(set));
    simulator.start_thread();
    viewer::DummyInput input;
    viewer::InputActions pause;
    pause.toggle_pause = true;  // the simulation was started: this pauses it
    input.push(pause);
    viewer::ViewerOptions options;
    options.frames = 2;
    options.present = false;
    options.width = options.height = 32;
    viewer::Viewer live(test_window(), simulator, input, options);
    live.run();
    ASSERT_TRUE(simulator.wait_until_idle(std::chrono::seconds(10)));
    const auto paused_at = simulator.iteration();
    simulator.submit(commands::Step{3});
    ASSERT_TRUE(simulator.wait_until_iteration(paused_at + 3, std::chrono::seconds(10)));
    simulator.stop();
    EXPECT_EQ(simulator.iteration(), paused_at + 3);
}

TEST(Viewer, InputTogglesEffectsAndScalesTheColouringRange) {
    DriftSimulator simulator(make_scene({{{0.f, 0.f, 0.f}, 0.5f}}));
    simulator.start_thread();
    viewer::DummyInput input;
    viewer::InputActions actions;
    actions.toggle_effects = {"shadows", "ssao"};
    actions.colour_range = 0.5f;
    actions.next_stereo = true;
    input.push(actions);
    viewer::ViewerOptions options;
    options.frames = 2;
    options.present = false;
    options.width = options.height = 32;
    options.start_simulation = false;
    options.settings.colouring = {"velocity", 0.f, 2.f};
    viewer::Viewer live(test_window(), simulator, input, options);
    live.run();
    simulator.stop();
    EXPECT_FALSE(live.settings().effects.shadows);  // on by default
    EXPECT_TRUE(live.settings().effects.ssao);      // off by default
    EXPECT_FLOAT_EQ(live.settings().colouring.max, 1.f);
    EXPECT_EQ(live.settings().stereo, viewer::StereoMode::SideBySide);
    EXPECT_EQ(simulator.iteration(), 0u);  // start_simulation = false
}

TEST(Viewer, RefusesASimulatorWithoutItsThread) {
    DriftSimulator simulator(make_scene({}));
    viewer::DummyInput input;
    const viewer::ViewerOptions options;
    viewer::Viewer live(test_window(), simulator, input, options);
    EXPECT_THROW(live.run(), Error);
}

TEST(ShaderSources, ResolveIncludesOnceAndNameUnknownFiles) {
    const std::string text = viewer::assemble_shader("lighting.frag", "#define X");
    EXPECT_EQ(text.rfind("#version 330 core\n#define X\n", 0), 0u);
    EXPECT_EQ(text.find("#include"), std::string::npos);
    // shading.glsl is included once although lighting.frag pulls it in directly only.
    const auto first = text.find("vec3 sky(");
    ASSERT_NE(first, std::string::npos);
    EXPECT_EQ(text.find("vec3 sky(", first + 1), std::string::npos);
    try {
        viewer::shader_source("no_such.frag");
        FAIL() << "expected an Error";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("no_such.frag"), std::string::npos);
        EXPECT_NE(std::string(error.what()).find("sphere.geom"), std::string::npos);
    }
}

TEST(Effects, ParseNamesAndRefuseUnknownOnes) {
    const auto some = viewer::parse_effects("shadows,overlay");
    EXPECT_TRUE(some.shadows && some.overlay);
    EXPECT_FALSE(some.environment || some.texture || some.planes);
    const auto none = viewer::parse_effects("none");
    EXPECT_FALSE(none.shadows || none.environment || none.texture || none.planes || none.overlay);
    try {
        viewer::parse_effects("shadows,bloom");
        FAIL() << "expected an Error";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("unknown effect 'bloom'"), std::string::npos);
    }
}

TEST(Camera, OrbitsZoomsAndPansAroundItsTarget) {
    viewer::Camera camera = viewer::camera_looking_at({0.f, 3.f, 4.f}, {0.f, 0.f, 0.f});
    EXPECT_NEAR(glm::distance(viewer::camera_eye(camera), glm::vec3(0.f, 3.f, 4.f)), 0.f, 1e-5f);
    viewer::orbit(camera, 1.f, 0.2f);
    EXPECT_NEAR(glm::length(viewer::camera_eye(camera)), 5.f, 1e-5f);  // distance kept
    viewer::zoom(camera, 0.5f);
    EXPECT_NEAR(glm::length(viewer::camera_eye(camera)), 2.5f, 1e-5f);
    const glm::vec3 forward = viewer::camera_forward(camera);
    viewer::pan(camera, 0.25f, 0.f);
    EXPECT_NEAR(glm::dot(camera.target, forward), 0.f, 1e-5f);  // moved in the view plane
    EXPECT_GT(glm::length(camera.target), 0.1f);
    // Fitting a box puts its bounding sphere inside the view.
    const viewer::SceneBox box{{0.f, 0.f, 0.f}, {30.f, 60.f, 30.f}};
    const auto fitted = viewer::fit_camera(box, 1.f);
    EXPECT_GT(fitted.distance * std::sin(0.5f * fitted.fov_y), box.radius());
}

}  // namespace
}  // namespace viper

// Specification: the viewer carries out the steering commands only a front end can (issue 15
// §2–§3, thesis §6.3–§6.5) with the tracked body its input feeds: push sets the external force
// along the right hand's offset in world space, fine tune follows the hand, gravity follows the
// camera unless frozen, and a camera mode turns the camera. Phrases come from a dummy input;
// the simulator is a still one whose data the steering session changes.
#include <gtest/gtest.h>

#include <cmath>

#include "libcompute/steering/operations.hpp"
#include "libcompute/steering/pointer.hpp"
#include "viewer/viewer.hpp"
#include "viewer_fixture.hpp"

namespace viper {
namespace {

using namespace viper::testing;

// A simulator whose step changes nothing: only steering commands change its data.
class StillSimulator final : public Simulator {
  public:
    explicit StillSimulator(bool movable_boundary = true, bool labsphere = false)
        : Simulator("still") {
        DataSet set = make_scene({{{0.f, 0.f, 0.f}, 0.5f}, {{2.f, 0.f, 0.f}, 0.5f}});
        add_domain(set, {-3.f, -3.f, -3.f}, {3.f, 3.f, 3.f});
        add_wall(set, {-3.f, 0.f, 0.f}, {1.f, 0.f, 0.f});
        add_wall(set, {0.f, -3.f, 0.f}, {0.f, 1.f, 0.f});
        steering::add_selection_attributes(set);
        set.parameters().add("dt", 1e-3f);
        set.parameters().add("gravity", Float3{0.f, -9.81f, 0.f});
        set.parameters().add("external_force", Float3{});
        if (movable_boundary)
            set.parameters().add("boundary_target", Float3{0.5f, 0.f, 0.f});
        if (labsphere)
            set.parameters().add("double_sphere_outer_radius", 3.f);
        data_sets().add(std::move(set));
        control_sequence().register_step("nothing", [] {});
        control_sequence().program({"nothing"});
    }
    ~StillSimulator() override { shutdown(); }

    float radius(std::size_t i) {
        return data_sets().active().group("spheres").attribute("radius").at<float>(i);
    }
    Float3 velocity(std::size_t i) {
        return data_sets().active().group("spheres").attribute("velocity").at<Float3>(i);
    }
    Float3 wall_point(std::size_t i) {
        return data_sets().active().group("walls").attribute("point").at<Float3>(i);
    }

    std::vector<float> parameter(const std::string& name) {
        const Value value = data_sets().active().parameters().value(name);
        if (const auto* v = std::get_if<Float3>(&value))
            return {v->x, v->y, v->z};
        return {std::get<float>(value)};
    }
};

using viewer::InputActions;

InputActions saying(std::string phrase) {
    InputActions actions;
    actions.phrases.push_back(std::move(phrase));
    return actions;
}

// The run: one entry of `script` per frame, then two more frames; the camera looks along −z
// from +z (its basis is the world's) unless one is given.
void run(StillSimulator& simulator, std::vector<viewer::InputActions> script,
         std::optional<viewer::Camera> camera = std::nullopt) {
    simulator.start_thread();
    viewer::DummyInput input;
    for (auto& actions : script)
        input.push(std::move(actions));
    viewer::ViewerOptions options;
    options.frames = script.size() + 2;
    options.present = false;
    options.width = options.height = 32;
    options.start_simulation = false;
    options.echo_messages = true;  // replies in the test log
    options.camera =
        camera ? *camera : viewer::camera_looking_at({0.f, 0.f, 10.f}, {0.f, 0.f, 0.f});
    viewer::Viewer live(test_window(), simulator, input, options);
    live.run();
    simulator.stop();
}

TEST(SteeringViewer, PushSetsTheExternalForceAlongTheRightHandInWorldSpace) {
    StillSimulator simulator;
    InputActions point_up;
    point_up.body = steering::rest_pose();
    point_up.body->right_hand = point_up.body->chest + steering::Vec3{0, 0.5, 0};
    run(simulator, {saying("push"), point_up});
    // Scale: 3 weights of the mean body (mass 1 without a mass attribute) under |g| = 9.81.
    const double scale = 3 * 9.81;
    const auto force = simulator.parameter("external_force");
    EXPECT_NEAR(force[0], 0, 1e-4);
    EXPECT_NEAR(force[1], scale * 0.5, 1e-4);
    EXPECT_NEAR(force[2], 0, 1e-4);
}

TEST(SteeringViewer, PushIsTurnedWithTheCameraAndStopTakesTheForceAway) {
    StillSimulator simulator;
    // Looking along −x from +x: view right is world −z, view forward (−z) world −x.
    const auto camera = viewer::camera_looking_at({10.f, 0.f, 0.f}, {0.f, 0.f, 0.f});
    {
        run(simulator, {saying("push")}, camera);
        const double scale = 3 * 9.81;  // rest pose: right hand − chest = (0.2, 0, -0.3)
        const auto force = simulator.parameter("external_force");
        EXPECT_NEAR(force[0], scale * -0.3, 1e-3);
        EXPECT_NEAR(force[1], 0, 1e-3);
        EXPECT_NEAR(force[2], scale * -0.2, 1e-3);
    }
    StillSimulator again;
    run(again, {saying("push"), saying("stop")}, camera);
    EXPECT_EQ(again.parameter("external_force"), (std::vector<float>{0, 0, 0}));
}

TEST(SteeringViewer, FineTuneFollowsTheHandFromWhereTheCommandWasGiven) {
    StillSimulator simulator;
    InputActions moved;
    moved.body = steering::rest_pose();
    moved.body->right_hand += steering::Vec3{0.1, 0.2, 0};
    // A scalar takes the delta's x: dt (1 + 1 · 0.1), the sensitivity being |dt| per unit.
    run(simulator, {saying("fine tune the time step"), moved});
    EXPECT_NEAR(simulator.parameter("dt")[0], 1.1e-3, 1e-8);
}

TEST(SteeringViewer, FineTuneOnAVectorTakesThreeComponents) {
    StillSimulator simulator;
    InputActions moved;
    moved.body = steering::rest_pose();
    moved.body->right_hand += steering::Vec3{0.1, 0.2, -0.1};
    run(simulator, {saying("fine tune gravity"), moved});
    // Sensitivity |g| = 9.81 per unit of hand movement.
    const auto g = simulator.parameter("gravity");
    EXPECT_NEAR(g[0], 0.981, 1e-4);
    EXPECT_NEAR(g[1], -9.81 + 1.962, 1e-4);
    EXPECT_NEAR(g[2], -0.981, 1e-4);
}

TEST(SteeringViewer, FineTuneOnAttributesAddsTheChangeToTheSelectedObjects) {
    StillSimulator simulator;
    InputActions moved;
    moved.body = steering::rest_pose();
    moved.body->right_hand += steering::Vec3{0.1, 0.2, -0.1};
    InputActions further = moved;
    further.body->right_hand += steering::Vec3{0.1, 0, 0};
    // One unit per unit of hand movement; the second sphere is not selected.
    run(simulator, {saying("select 1 sphere"), saying("fine tune radius"), moved, further,
                    saying("fine tune velocity"), moved});
    EXPECT_NEAR(simulator.radius(0), 0.5 + 0.2, 1e-6);  // the x of both moves: 0.1 + 0.1
    EXPECT_EQ(simulator.radius(1), 0.5f);
    // The velocity's tuning started with the hand where `further` left it: `moved` is
    // (-0.1, 0, 0) from there.
    EXPECT_NEAR(simulator.velocity(0).x, -0.1, 1e-6);
    EXPECT_NEAR(simulator.velocity(0).y, 0, 1e-6);
    EXPECT_EQ(simulator.velocity(1), Float3{});
}

// Move boundary sets the target of the simulator's boundary spring: where it was when the
// command came, plus the hands' mean movement times the scene's radius, turned to world space.
TEST(SteeringViewer, MoveBoundarySetsTheSpringsTargetFromTheHands) {
    StillSimulator simulator;
    InputActions moved;
    moved.body = steering::rest_pose();
    moved.body->left_hand += steering::Vec3{0.1, 0, 0};
    moved.body->right_hand += steering::Vec3{0.1, 0.2, 0};
    // Seen from +x looking at the origin: view x is world -z, view y is world y.
    const auto camera = viewer::camera_looking_at({10.f, 0.f, 0.f}, {0.f, 0.f, 0.f});
    run(simulator, {saying("move boundary"), moved, {}}, camera);
    const double radius = std::sqrt(3.0) * 3;  // the domain [-3, 3]^3's bounding sphere
    const auto target = simulator.parameter("boundary_target");
    EXPECT_NEAR(target[0], 0.5, 1e-5);
    EXPECT_NEAR(target[1], radius * 0.1, 1e-5);  // the mean of 0 and 0.2
    EXPECT_NEAR(target[2], radius * -0.1, 1e-5);
    EXPECT_EQ(simulator.wall_point(0), (Float3{-3.f, 0.f, 0.f})) << "walls move in the simulator";
}

TEST(SteeringViewer, MoveBoundaryNamesWhyADataSetsWallsCannotMove) {
    StillSimulator simulator(false);
    InputActions moved;
    moved.body = steering::rest_pose();
    moved.body->right_hand += steering::Vec3{0.1, 0, 0};
    ::testing::internal::CaptureStderr();
    run(simulator, {saying("move boundary"), moved, {}, {}});
    const std::string log = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(log.find("move boundary: this data set has no parameter 'boundary_target'"),
              std::string::npos)
        << log;

    StillSimulator game(true, true);
    ::testing::internal::CaptureStderr();
    run(game, {saying("move boundary"), moved, {}, {}});
    const std::string game_log = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(game_log.find("move boundary: a LabSphere data set's double-sphere boundary and "
                            "its maze stay in place"),
              std::string::npos)
        << game_log;
    EXPECT_EQ(game.parameter("boundary_target"), (std::vector<float>{0.5f, 0, 0}));
}

// The world gravity that looks like `g` looked from `from`, seen from `to` (§6.4, figure 24).
glm::vec3 followed(const glm::vec3& g, const viewer::Camera& from, const viewer::Camera& to) {
    const viewer::CameraAxes a = viewer::camera_axes(from), b = viewer::camera_axes(to);
    const glm::vec3 view{glm::dot(g, a.right), glm::dot(g, a.up), glm::dot(g, a.back)};
    return view.x * b.right + view.y * b.up + view.z * b.back;
}

InputActions orbiting(float yaw, float pitch) {
    InputActions actions;
    actions.orbit_yaw = yaw;
    actions.orbit_pitch = pitch;
    return actions;
}

TEST(SteeringViewer, GravityFollowsTheCameraUntilFrozen) {
    StillSimulator simulator;
    const auto start = viewer::camera_looking_at({0.f, 0.f, 10.f}, {0.f, 0.f, 0.f});
    run(simulator, {saying("gravity follows camera on"), orbiting(0.f, 0.6f),
                    saying("freeze gravity"), orbiting(0.f, 0.4f)});
    viewer::Camera first = start;
    viewer::orbit(first, 0.f, 0.6f);
    const glm::vec3 expected = followed({0.f, -9.81f, 0.f}, start, first);
    const auto g = simulator.parameter("gravity");
    EXPECT_GT(std::abs(expected.z), 5.f);  // pitched by 0.6 rad: it turned
    EXPECT_NEAR(g[0], expected.x, 1e-4);
    EXPECT_NEAR(g[1], expected.y, 1e-4);
    EXPECT_NEAR(g[2], expected.z, 1e-4);
}

TEST(SteeringViewer, UnfrozenGravityFollowsTheCameraAgain) {
    StillSimulator simulator;
    const auto start = viewer::camera_looking_at({0.f, 0.f, 10.f}, {0.f, 0.f, 0.f});
    run(simulator, {saying("gravity follows camera on"), saying("freeze gravity"),
                    orbiting(0.7f, 0.3f), saying("unfreeze gravity")});
    viewer::Camera last = start;
    viewer::orbit(last, 0.7f, 0.3f);
    const glm::vec3 expected = followed({0.f, -9.81f, 0.f}, start, last);
    const auto g = simulator.parameter("gravity");
    EXPECT_NEAR(g[0], expected.x, 1e-4);
    EXPECT_NEAR(g[1], expected.y, 1e-4);
    EXPECT_NEAR(g[2], expected.z, 1e-4);
}

TEST(SteeringViewer, TheOneHandCameraTurnsTheSceneTheWayTheHandPoints) {
    StillSimulator simulator;
    simulator.start_thread();
    viewer::DummyInput input;
    input.push(saying("camera one hand"));
    InputActions right;
    right.body = steering::rest_pose();
    right.body->right_hand += steering::Vec3{0.2, 0, 0};  // to the right: about up
    input.push(right);
    viewer::ViewerOptions options;
    options.frames = 6;
    options.present = false;
    options.width = options.height = 32;
    options.start_simulation = false;
    options.camera = viewer::camera_looking_at({0.f, 0.f, 10.f}, {0.f, 0.f, 0.f});
    viewer::Viewer live(test_window(), simulator, input, options);
    live.run();
    simulator.stop();
    // The scene turns counter-clockwise about up seen from above, so the camera clockwise:
    // its yaw falls; the pitch stays (the hand did not move up or down).
    EXPECT_LT(live.camera().yaw, -1e-3f);
    EXPECT_NEAR(live.camera().pitch, 0.f, 1e-5f);
}

}  // namespace
}  // namespace viper

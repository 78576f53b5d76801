// Specification: the input systems (issue 15 §3, thesis §5.1): each source is read in its own
// thread at a bounded rate and an update is taken by a frame before the next is read, so none
// is lost; the console line; the scripted input file, read as from a hostile sender; the
// gamepad's mapping onto the tracked body; the camera's turn used by the pointer camera modes.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include <GLFW/glfw3.h>
#include <glm/gtc/matrix_transform.hpp>

#include "libcompute/runtime/error.hpp"
#include "viewer/camera.hpp"
#include "viewer/console.hpp"
#include "viewer/input.hpp"
#include "viewer/phrase_source.hpp"
#include "viewer/script_input.hpp"
#include "viewer_fixture.hpp"

namespace viper {
namespace {

using namespace std::chrono_literals;
using viewer::InputActions;

InputActions saying(std::string phrase) {
    InputActions actions;
    actions.phrases.push_back(std::move(phrase));
    return actions;
}

TEST(PolledInput, EveryUpdateReachesAFrameInOrderOnePerFrameAndSource) {
    auto source = std::make_unique<viewer::DummySource>();
    constexpr int kUpdates = 300;
    for (int i = 0; i < kUpdates; ++i)
        source->push(saying(std::to_string(i)));
    std::vector<std::unique_ptr<viewer::InputSource>> sources;
    sources.push_back(std::move(source));
    viewer::PolledInput input(std::move(sources), 10000);
    std::vector<std::string> seen;
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (seen.size() < kUpdates && std::chrono::steady_clock::now() < deadline) {
        const InputActions actions = input.poll();
        // The slot holds one update: a frame takes at most one per source.
        ASSERT_LE(actions.phrases.size(), 1u);
        seen.insert(seen.end(), actions.phrases.begin(), actions.phrases.end());
        std::this_thread::sleep_for(100us);
    }
    ASSERT_EQ(seen.size(), std::size_t(kUpdates));
    for (int i = 0; i < kUpdates; ++i)
        EXPECT_EQ(seen[i], std::to_string(i));
    EXPECT_EQ(input.updates_taken(), std::vector<std::uint64_t>{kUpdates});
}

// Counts its reads and always has something new.
class CountingSource final : public viewer::InputSource {
  public:
    explicit CountingSource(std::atomic<int>& reads) : reads_(reads) {}
    std::string name() const override { return "counting"; }
    std::optional<Update> read(std::uint64_t) override {
        ++reads_;
        Update update;
        update.actions.single_step = true;
        return update;
    }

  private:
    std::atomic<int>& reads_;
};

TEST(PolledInput, ASourceIsReadAtMostAtItsRateAndOnlyAfterItsUpdateWasTaken) {
    std::atomic<int> reads{0};
    std::vector<std::unique_ptr<viewer::InputSource>> sources;
    sources.push_back(std::make_unique<CountingSource>(reads));
    viewer::PolledInput input(std::move(sources), 1000);
    // Nobody takes the first update: the source is not read again.
    std::this_thread::sleep_for(100ms);
    EXPECT_EQ(reads.load(), 1);
    {
        std::vector<std::unique_ptr<viewer::InputSource>> slow;
        std::atomic<int> slow_reads{0};
        slow.push_back(std::make_unique<CountingSource>(slow_reads));
        viewer::PolledInput rate_bound(std::move(slow), 20);  // every 50 ms at most
        const auto start = std::chrono::steady_clock::now();
        while (std::chrono::steady_clock::now() - start < 300ms) {
            rate_bound.poll();
            std::this_thread::sleep_for(1ms);
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        // At most one read per 50 ms period, and the first one at once.
        EXPECT_LE(slow_reads.load(), int(seconds * 20) + 1);
    }
}

TEST(PolledInput, AnUpdateWaitsForItsFrame) {
    auto source = std::make_unique<viewer::DummySource>();
    source->push(saying("at five"), 5);
    std::vector<std::unique_ptr<viewer::InputSource>> sources;
    sources.push_back(std::move(source));
    viewer::PolledInput input(std::move(sources));
    std::this_thread::sleep_for(50ms);  // the source's thread has read it
    int frame = 0;
    for (; frame < 1000; ++frame) {
        if (!input.poll().phrases.empty())
            break;
        if (frame >= 5)
            std::this_thread::sleep_for(1ms);
    }
    EXPECT_EQ(frame, 5);
}

class FailingSource final : public viewer::InputSource {
  public:
    std::string name() const override { return "failing"; }
    std::optional<Update> read(std::uint64_t) override { throw Error("device unplugged"); }
};

TEST(PolledInput, ASourceThatFailsStopsWithItsErrorAsAMessage) {
    std::vector<std::unique_ptr<viewer::InputSource>> sources;
    sources.push_back(std::make_unique<FailingSource>());
    viewer::PolledInput input(std::move(sources));
    std::vector<std::string> messages;
    for (int i = 0; i < 2000 && messages.empty(); ++i) {
        messages = input.poll().messages;
        std::this_thread::sleep_for(1ms);
    }
    ASSERT_EQ(messages.size(), 1u);
    EXPECT_EQ(messages[0], "failing: device unplugged");
}

TEST(InputActions, MergingAddsMovesMultipliesZoomsAndKeepsTheLatestBody) {
    InputActions a, b;
    a.orbit_yaw = 0.1f;
    a.zoom = 0.5f;
    a.toggle_pause = true;
    a.phrases = {"one"};
    b.orbit_yaw = 0.2f;
    b.zoom = 0.5f;
    b.toggle_pause = true;  // pressed twice: back where it was
    b.phrases = {"two"};
    b.body = steering::rest_pose();
    viewer::merge(a, std::move(b));
    EXPECT_FLOAT_EQ(a.orbit_yaw, 0.3f);
    EXPECT_FLOAT_EQ(a.zoom, 0.25f);
    EXPECT_FALSE(a.toggle_pause);
    EXPECT_EQ(a.phrases, (std::vector<std::string>{"one", "two"}));
    EXPECT_TRUE(a.body.has_value());
}

TEST(ConsoleLine, TypesSubmitsOnEnterAndCancelsOnEscape) {
    using Key = viewer::ConsoleLine::Key;
    viewer::ConsoleLine console;
    console.type(U'x');  // closed: nothing typed
    EXPECT_FALSE(console.press(Key::Enter).has_value());
    console.press(Key::Open);
    for (const char c : std::string("select all spheress"))
        console.type(char32_t(c));
    console.type(U'\n');      // not printable
    console.type(U'\u00e9');  // outside ASCII
    console.press(Key::Backspace);
    EXPECT_EQ(console.text(), "select all spheres");
    EXPECT_EQ(console.press(Key::Enter), std::optional<std::string>("select all spheres"));
    EXPECT_FALSE(console.is_open());
    console.press(Key::Open);
    console.type(U'p');
    console.press(Key::Escape);
    EXPECT_FALSE(console.is_open());
    EXPECT_EQ(console.text(), "");
    console.press(Key::Open);
    console.type(U' ');
    EXPECT_FALSE(console.press(Key::Enter).has_value());  // a blank line submits nothing
    console.press(Key::Open);
    for (int i = 0; i < 500; ++i)
        console.type(U'a');
    EXPECT_EQ(console.text().size(), viewer::ConsoleLine::kMaxLength);
}

TEST(Script, EventsAreReadSortedByFrameWithTheirActions) {
    const auto events = viewer::parse_script(
        "# a comment, then a blank line\n"
        "\n"
        "{\"frame\": 30, \"hand\": [0.3, 0.1, -0.4]}\n"
        "{\"frame\": 10, \"say\": \"select all spheres\"}\r\n"
        "{\"frame\": 20, \"key\": \"space\"}\n"
        "{\"frame\": 20, \"orbit\": [0.5, -0.1]}\n"
        "{\"frame\": 40, \"screenshot\": \"a.png\"}\n"
        "{\"frame\": 50, \"zoom\": 0.8}\n"
        "{\"frame\": 60, \"quit\": true}\n",
        "test.jsonl");
    ASSERT_EQ(events.size(), 7u);
    EXPECT_EQ(events[0].frame, 10u);
    EXPECT_EQ(events[0].line, 4u);
    EXPECT_EQ(events[0].actions.phrases, std::vector<std::string>{"select all spheres"});
    EXPECT_TRUE(events[1].actions.toggle_pause);
    EXPECT_FLOAT_EQ(events[2].actions.orbit_yaw, 0.5f);  // same frame: file order kept
    ASSERT_TRUE(events[3].right_hand.has_value());
    EXPECT_DOUBLE_EQ(events[3].right_hand->z, -0.4);
    EXPECT_EQ(events[4].actions.screenshots, std::vector<std::string>{"a.png"});
    EXPECT_FLOAT_EQ(events[5].actions.zoom, 0.8f);
    EXPECT_TRUE(events[6].actions.quit);
}

TEST(Script, TheInputHandsOverOneFrameAtATimeWithTheBodyAfterIt) {
    viewer::ScriptInput input(
        viewer::parse_script("{\"frame\": 3, \"say\": \"pause\"}\n"
                             "{\"frame\": 7, \"hand\": [0.5, 0, -0.3]}\n"
                             "{\"frame\": 7, \"left_hand\": [-0.5, 0, -0.3]}\n",
                             "t"));
    auto first = input.read(0);
    ASSERT_TRUE(first.has_value());
    EXPECT_EQ(first->not_before_frame, 3u);
    EXPECT_FALSE(first->actions.body.has_value());
    auto second = input.read(0);
    ASSERT_TRUE(second.has_value());
    EXPECT_EQ(second->not_before_frame, 7u);
    ASSERT_TRUE(second->actions.body.has_value());
    EXPECT_DOUBLE_EQ(second->actions.body->right_hand.x, 0.5);
    EXPECT_DOUBLE_EQ(second->actions.body->left_hand.x, -0.5);
    EXPECT_EQ(second->actions.body->chest, steering::rest_pose().chest);
    EXPECT_FALSE(input.read(0).has_value());
}

std::string script_error(const std::string& text) {
    try {
        viewer::parse_script(text, "s.jsonl");
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

TEST(Script, ErrorsNameTheLineAndTheField) {
    const std::string ok = "{\"frame\": 1, \"say\": \"start\"}\n";
    EXPECT_EQ(script_error(ok + "{\"frame\": 2, \"say\": \"x\"\n"),
              "s.jsonl:2: not a JSON object (expected {\"frame\": N, \"say\": \"...\"} and the "
              "like)");
    EXPECT_EQ(script_error("{\"frame\": 2, \"sya\": \"x\"}"),
              "s.jsonl:1: unknown field 'sya' (fields: frame, and one of say, key, hand, "
              "left_hand, shoulders, orbit, zoom, screenshot, quit)");
    EXPECT_EQ(script_error("{\"say\": \"x\"}").rfind("s.jsonl:1: missing field 'frame'", 0), 0u);
    EXPECT_EQ(script_error("{\"frame\": -1, \"say\": \"x\"}"),
              "s.jsonl:1: 'frame' must be a whole number from 0 to 1000000000");
    EXPECT_EQ(script_error("{\"frame\": 1.5, \"say\": \"x\"}"),
              "s.jsonl:1: 'frame' must be a whole number from 0 to 1000000000");
    EXPECT_EQ(script_error(ok + ok + "{\"frame\": 2, \"hand\": [1, \"x\", 2]}"),
              "s.jsonl:3: 'hand[1]' must be a number");
    EXPECT_EQ(script_error("{\"frame\": 2, \"hand\": [1, 2]}"),
              "s.jsonl:1: 'hand' must be an array of 3 numbers");
    EXPECT_EQ(script_error("{\"frame\": 2, \"hand\": [1e999, 0, 0]}").rfind("s.jsonl:1: ", 0),
              0u);  // infinite: refused either by the parser or as not finite
    EXPECT_EQ(script_error("{\"frame\": 2, \"zoom\": 0}"),
              "s.jsonl:1: 'zoom' must be a finite number in [0.001, 1000.0]");
    EXPECT_EQ(script_error("{\"frame\": 2, \"key\": \"F13\"}")
                  .rfind("s.jsonl:1: unknown key 'F13' (known: space, p, n,", 0),
              0u);
    EXPECT_EQ(script_error("{\"frame\": 2, \"say\": \"a\", \"key\": \"n\"}"),
              "s.jsonl:1: more than one event on a line (one per line)");
    EXPECT_EQ(script_error("{\"frame\": 2}").rfind("s.jsonl:1: no event besides 'frame'", 0), 0u);
    EXPECT_EQ(script_error("{\"frame\": 2, \"quit\": false}"), "s.jsonl:1: 'quit' must be true");
    EXPECT_EQ(script_error("[1, 2]").rfind("s.jsonl:1: expected an object", 0), 0u);
    EXPECT_EQ(script_error("{\"frame\": 2, \"say\": \"\"}"),
              "s.jsonl:1: 'say' must have 1 to 1000 characters");
    EXPECT_EQ(script_error("{\"frame\": 2, \"say\": \"a\\u0001b\"}"),
              "s.jsonl:1: 'say' holds a control character");
    EXPECT_EQ(script_error(std::string(10000, '[')), "s.jsonl:1: line longer than 4096 characters");
    EXPECT_EQ(script_error(std::string(100, '[')), "s.jsonl:1: nested deeper than 4 levels");
    EXPECT_EQ(script_error(std::string(viewer::kMaxScriptBytes + 1, ' ')).find("larger than"), 9u);
    try {
        viewer::read_script("/no/such/script.jsonl");
        FAIL() << "expected an Error";
    } catch (const Error& error) {
        EXPECT_EQ(std::string(error.what()), "script /no/such/script.jsonl: cannot be opened");
    }
}

TEST(Gamepad, SticksMoveTheHandsTriggersPushThemForwardAndTheDPadLeans) {
    viewer::GamepadState rest, pad;
    EXPECT_FALSE(viewer::map_gamepad(rest, rest, 0.01).body.has_value());  // nothing changed
    pad.axes[2] = 0.5f;                                                    // right stick right
    pad.axes[3] = -1.f;      // and fully up (GLFW: y down is +)
    pad.axes[4] = 1.f;       // left trigger fully pressed
    pad.axes[0] = 0.05f;     // left stick inside the dead zone
    pad.buttons[12] = true;  // D-pad right
    const InputActions actions = viewer::map_gamepad(pad, rest, 0.01);
    ASSERT_TRUE(actions.body.has_value());
    const steering::TrackedBody r = steering::rest_pose();
    const double reach = steering::kDefaultReach;
    const auto& body = *actions.body;
    EXPECT_NEAR(body.right_hand.x, r.right_hand.x + 0.5 * reach, 1e-6);
    EXPECT_NEAR(body.right_hand.y, r.right_hand.y + reach, 1e-6);
    EXPECT_NEAR(body.left_hand.x, r.left_hand.x, 1e-12);
    EXPECT_NEAR(body.left_hand.z, r.left_hand.z - reach, 1e-6);  // forward: toward the screen
    EXPECT_NEAR(body.right_shoulder.x, r.right_shoulder.x + 0.5 * reach, 1e-6);
    EXPECT_NEAR(body.left_shoulder.x, r.left_shoulder.x + 0.5 * reach, 1e-6);
}

TEST(Gamepad, ButtonsActOnPressAndTheBumpersZoomWhileHeld) {
    viewer::GamepadState before, now;
    now.buttons[7] = true;  // Start
    now.buttons[5] = true;  // right bumper: in
    const InputActions pressed = viewer::map_gamepad(now, before, 0.2);
    EXPECT_TRUE(pressed.toggle_pause);
    EXPECT_NEAR(pressed.zoom, std::pow(1.5, -0.2), 1e-6);  // 1.5× per second, for 0.2 s
    const InputActions held = viewer::map_gamepad(now, now, 0.2);
    EXPECT_FALSE(held.toggle_pause);  // still held: no second press
    EXPECT_NEAR(held.zoom, std::pow(1.5, -0.2), 1e-6);
}

TEST(Camera, TurnsAboutAWorldAxisAndHasTheViewMatrixAxes) {
    viewer::Camera camera = viewer::camera_looking_at({0.f, 0.f, 5.f}, {0.f, 0.f, 0.f});
    viewer::turn(camera, {0.f, 1.f, 0.f}, 0.5f);  // counter-clockwise seen from above
    EXPECT_NEAR(camera.yaw, 0.5f, 1e-5f);
    EXPECT_NEAR(glm::length(viewer::camera_eye(camera)), 5.f, 1e-4f);
    const glm::vec3 eye = viewer::camera_eye(camera);
    EXPECT_NEAR(eye.x, 5.f * std::sin(0.5f), 1e-4f);
    viewer::turn(camera, {1.f, 0.f, 0.f}, 0.f);  // no turn
    EXPECT_NEAR(camera.yaw, 0.5f, 1e-5f);
    const viewer::CameraAxes axes = viewer::camera_axes(camera);
    const glm::mat4 view = viewer::view_matrix(camera);
    // The rows of the view rotation are the camera's axes.
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(view[i][0], axes.right[i], 1e-5f);
        EXPECT_NEAR(view[i][1], axes.up[i], 1e-5f);
        EXPECT_NEAR(view[i][2], axes.back[i], 1e-5f);
    }
}

}  // namespace
}  // namespace viper

namespace viper {
namespace {

TEST(PhraseSource, AcceptedPhrasesGoToTheSessionOthersAreShownOnly) {
    std::vector<viewer::Heard> queue = {{"select all spheres", true, 0.9, ""},
                                        {"select all sphere", false, 0.31, ""},
                                        {"", false, 0, ""},
                                        {"", false, 0, "microphone lost"}};
    std::size_t next = 0;
    viewer::PhraseSource speech("speech", [&]() -> std::optional<viewer::Heard> {
        if (next >= queue.size())
            return std::nullopt;
        return queue[next++];
    });
    auto accepted = speech.read(0);
    ASSERT_TRUE(accepted.has_value());
    EXPECT_EQ(accepted->actions.phrases, std::vector<std::string>{"select all spheres"});
    auto doubtful = speech.read(0);
    ASSERT_TRUE(doubtful.has_value());
    EXPECT_TRUE(doubtful->actions.phrases.empty());
    EXPECT_EQ(doubtful->actions.messages,
              std::vector<std::string>{
                  "speech heard 'select all sphere' (confidence 0.31): not applied"});
    EXPECT_FALSE(speech.read(0).has_value());  // nothing in the grammar
    auto failed = speech.read(0);
    ASSERT_TRUE(failed.has_value());
    EXPECT_EQ(failed->actions.messages, std::vector<std::string>{"speech: microphone lost"});
    EXPECT_FALSE(speech.read(0).has_value());
}

}  // namespace
}  // namespace viper

namespace viper {
namespace {

// The keyboard source fed through the window's real GLFW callbacks (called here as GLFW would
// call them from glfwPollEvents), read through PolledInput.
struct KeyboardHarness {
    GLFWwindow* native = testing::test_window().native();
    viewer::KeyboardMouse* keyboard = nullptr;
    std::unique_ptr<viewer::PolledInput> input;
    GLFWkeyfun key = nullptr;
    GLFWcharfun character = nullptr;
    GLFWmousebuttonfun button = nullptr;
    GLFWcursorposfun cursor = nullptr;

    KeyboardHarness() {
        auto source = std::make_unique<viewer::KeyboardMouse>(testing::test_window());
        keyboard = source.get();
        std::vector<std::unique_ptr<viewer::InputSource>> sources;
        sources.push_back(std::move(source));
        input = std::make_unique<viewer::PolledInput>(std::move(sources), 1000);
        // glfwSet*Callback returns the callback it replaces: the source's.
        key = glfwSetKeyCallback(native, nullptr);
        glfwSetKeyCallback(native, key);
        character = glfwSetCharCallback(native, nullptr);
        glfwSetCharCallback(native, character);
        button = glfwSetMouseButtonCallback(native, nullptr);
        glfwSetMouseButtonCallback(native, button);
        cursor = glfwSetCursorPosCallback(native, nullptr);
        glfwSetCursorPosCallback(native, cursor);
    }
    void press(int code) { key(native, code, 0, GLFW_PRESS, 0); }
    void type(const std::string& text) {
        for (const char c : text)
            character(native, static_cast<unsigned char>(c));
    }
    // Everything the source turns the events into, over a few frames.
    InputActions collect() {
        InputActions all;
        for (int i = 0; i < 50; ++i) {
            viewer::merge(all, input->poll());
            std::this_thread::sleep_for(2ms);
        }
        return all;
    }
};

TEST(KeyboardMouse, TheConsoleTakesTypedTextAndSubmitsItOnEnter) {
    KeyboardHarness keys;
    keys.type(":");  // opens the console
    keys.type("quit");
    keys.press(GLFW_KEY_Q);  // typed text, not the binding
    keys.press(GLFW_KEY_BACKSPACE);
    keys.type("t now");
    InputActions actions = keys.collect();
    ASSERT_TRUE(actions.console.has_value());  // the overlay shows the line being typed
    EXPECT_TRUE(actions.console->open);
    EXPECT_EQ(actions.console->text, "quit now");
    EXPECT_FALSE(actions.quit);
    EXPECT_TRUE(actions.phrases.empty());
    keys.press(GLFW_KEY_ENTER);
    actions = keys.collect();
    EXPECT_EQ(actions.phrases, std::vector<std::string>{"quit now"});
    ASSERT_TRUE(actions.console.has_value());
    EXPECT_FALSE(actions.console->open);  // closed again
    keys.press(GLFW_KEY_ENTER);           // opens it too
    keys.type("pause");
    keys.press(GLFW_KEY_ESCAPE);  // cancels: no phrase, no quit
    keys.press(GLFW_KEY_SPACE);   // closed again: the binding
    actions = keys.collect();
    EXPECT_TRUE(actions.phrases.empty());
    EXPECT_FALSE(actions.quit);
    EXPECT_TRUE(actions.toggle_pause);
}

TEST(KeyboardMouse, WithAPointerModeOnADragMovesTheRightHand) {
    KeyboardHarness keys;
    int width = 0, height = 0;
    glfwGetWindowSize(keys.native, &width, &height);
    keys.input->poll();  // samples the window height
    keys.cursor(keys.native, 10, 10);
    InputActions actions = keys.collect();
    EXPECT_FALSE(actions.body.has_value());
    keys.input->set_pointer_mode(true);
    keys.button(keys.native, GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
    // A quarter of the height right and up: half the reach each way.
    keys.cursor(keys.native, 10 + 0.25 * height, 10 - 0.25 * height);
    keys.button(keys.native, GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0);
    actions = keys.collect();
    keys.input->set_pointer_mode(false);
    ASSERT_TRUE(actions.body.has_value());
    const steering::TrackedBody rest = steering::rest_pose();
    EXPECT_NEAR(actions.body->right_hand.x, rest.right_hand.x + 0.5 * steering::kDefaultReach,
                1e-6);
    EXPECT_NEAR(actions.body->right_hand.y, rest.right_hand.y + 0.5 * steering::kDefaultReach,
                1e-6);
    EXPECT_EQ(actions.orbit_yaw, 0.f);  // the drag did not orbit
}

}  // namespace
}  // namespace viper

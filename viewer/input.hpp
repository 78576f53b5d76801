// input.hpp — the viewer's input layer (thesis §2.2, §5): whatever the user does becomes one
// InputActions per frame. Every input system is an InputSource with a dummy (DummySource);
// PolledInput reads each source in its own thread at a bounded rate and hands each update to
// the frame, taking the next one only after the frame took that one (§5.1: none is lost).
//
// The systems: keyboard and mouse (with the console line, viewer/console.hpp), a gamepad (GLFW's
// gamepad API) and a scripted input file (viewer/script_input.hpp). The mouse and the gamepad
// both feed the tracked body (libcompute/steering/tracked_body.hpp) that the pointer modes use.
//
// GLFW allows its event and joystick functions on the main thread only. So its sources split:
// sample() runs on the main thread right after the window's events were polled and copies what
// GLFW reported (key, character, cursor and scroll events from the callbacks, the gamepad state
// from glfwGetGamepadState) into the source, under the source's lock; read() runs in the source's
// own thread and turns those copies into actions (key bindings, the console, the stick and
// cursor → body mapping). No GLFW function is called off the main thread.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/steering/tracked_body.hpp"

namespace viper::viewer {

class Window;

// What the user asked for since the last frame.
struct InputActions {
    float orbit_yaw = 0.f;    // radians
    float orbit_pitch = 0.f;  // radians
    float zoom = 1.f;         // distance factor (< 1: closer)
    float pan_right = 0.f;    // fractions of the visible height
    float pan_up = 0.f;
    bool toggle_pause = false;
    bool single_step = false;
    bool reset = false;           // the active data set back to its initial state
    bool next_data_set = false;   // switch to the next data set
    bool next_colouring = false;  // colour by the next attribute (none → attributes → none)
    bool next_stereo = false;     // off → side by side → top and bottom → anaglyph → off
    float colour_range = 1.f;     // factor on the colouring range (max − min), min kept
    bool quit = false;
    std::vector<std::string> toggle_effects;  // effect names (render_settings.hpp)
    // Phrases of the command language (typed in the console, scripted, spoken), in order.
    std::vector<std::string> phrases;
    // The tracked body's latest pose, when a device moved it (view space).
    std::optional<steering::TrackedBody> body;
    // The console line (console.hpp) when it opened, changed or closed.
    struct Console {
        bool open = false;
        std::string text;
    };
    std::optional<Console> console;
    // PNGs to write of this frame, showing every command submitted before (scripts).
    std::vector<std::string> screenshots;
    std::vector<std::string> messages;  // for the overlay (a source's error)
};

// Adds `later` to `earlier`, as if both had happened in one frame: moves add, zooms multiply,
// flags and lists accumulate, the latest body and console win.
void merge(InputActions& earlier, InputActions&& later);

class Input {
  public:
    virtual ~Input() = default;
    // Called once per frame by the render thread.
    virtual InputActions poll() = 0;
    // The viewer tells the input whether a pointer mode is on (the mouse then moves the hand).
    virtual void set_pointer_mode(bool /*on*/) {}
};

// Does nothing unless scripted: push() queues actions, one entry per frame (tests, headless).
class DummyInput final : public Input {
  public:
    void push(InputActions actions) { script_.push_back(std::move(actions)); }
    InputActions poll() override;

  private:
    std::deque<InputActions> script_;
};

// One input system. read() is called from the source's own thread only; sample() and
// set_pointer_mode() from the main thread (see the top of this file).
class InputSource {
  public:
    virtual ~InputSource() = default;
    virtual std::string name() const = 0;
    // Main thread, once per frame after the window's events were polled.
    virtual void sample() {}
    // The source's thread: what happened since the last read; none when nothing did. `frame` is
    // the number of frames the viewer has begun. An update may ask to wait for a later frame.
    struct Update {
        InputActions actions;
        std::uint64_t not_before_frame = 0;
    };
    virtual std::optional<Update> read(std::uint64_t frame) = 0;
    virtual void set_pointer_mode(bool /*on*/) {}
};

// The dummy of every input system: hands out what was pushed, one update per read.
class DummySource final : public InputSource {
  public:
    std::string name() const override { return "dummy"; }
    // Any thread.
    void push(InputActions actions, std::uint64_t not_before_frame = 0);
    std::optional<Update> read(std::uint64_t frame) override;

  private:
    std::mutex mutex_;
    std::deque<Update> queue_;
};

// Reads each source in its own thread, at most `rate_hz` times per second, into a one-update
// slot; poll() takes every full slot (whose frame has come) and frees it — the acknowledgement
// that lets that thread read again. A source that throws stops with its error as a message;
// the other sources go on.
class PolledInput final : public Input {
  public:
    explicit PolledInput(std::vector<std::unique_ptr<InputSource>> sources, double rate_hz = 200);
    ~PolledInput() override;
    PolledInput(const PolledInput&) = delete;
    PolledInput& operator=(const PolledInput&) = delete;

    InputActions poll() override;
    void set_pointer_mode(bool on) override;
    // Updates handed to frames so far, per source (in the order given).
    std::vector<std::uint64_t> updates_taken() const;

  private:
    struct Poller;
    std::vector<std::unique_ptr<Poller>> pollers_;
    std::uint64_t frame_ = 0;
};

// Mouse and keyboard of a GLFW window (keys in docs/viewer.md): left drag orbits, right drag
// pans, the wheel zooms; arrows orbit, +/- zoom; Space pause/run, N single step, R reset,
// D next data set, C next colouring, ','/'.' narrow/widen the colouring range, V next stereo
// mode, 1–8 toggle effects, Esc/Q quit; Enter or ':' opens the console line. With a pointer
// mode on, left drag moves the tracked body's right hand (Shift: the left hand, Ctrl: the
// shoulders), the wheel moves it forward and back, Home puts the body at rest.
class KeyboardMouse final : public InputSource {
  public:
    explicit KeyboardMouse(Window& window);  // installs the window's GLFW callbacks
    ~KeyboardMouse() override;
    std::string name() const override { return "keyboard and mouse"; }
    void sample() override;
    std::optional<Update> read(std::uint64_t frame) override;
    void set_pointer_mode(bool on) override;

    struct State;  // the callbacks' copies and the mapping's state

  private:
    Window& window_;
    std::unique_ptr<State> state_;
};

// A gamepad's state as GLFW reports it (GLFWgamepadstate; axes in [-1, 1], the triggers -1 at
// rest), and its mapping onto actions and the tracked body: the left stick moves the left hand,
// the right stick the right hand (x right, y up), the triggers push the hands forward, the D-pad
// leans the shoulders; Start run/pause, the bumpers zoom out/in, Y next colouring. Sticks
// inside ±dead_zone rest. Pure, so it is tested without a device.
struct GamepadState {
    float axes[6] = {0, 0, 0, 0, -1, -1};  // left x, left y (down +), right x, right y, LT, RT
    bool buttons[15] = {};                 // GLFW_GAMEPAD_BUTTON_* order
};
InputActions map_gamepad(const GamepadState& now, const GamepadState& before, double dt,
                         float dead_zone = 0.12f);
// The first connected gamepad (GLFW's mappings), sampled on the main thread.
class Gamepad final : public InputSource {
  public:
    Gamepad();
    ~Gamepad() override;
    std::string name() const override { return "gamepad"; }
    void sample() override;
    std::optional<Update> read(std::uint64_t frame) override;

  private:
    struct State;
    std::unique_ptr<State> state_;
};

// A key's binding by name, as the keyboard has it with the console closed: "space", "p", "n",
// "r", "d", "c", "v", "comma", "period", "q", "escape", "1"…"8", "left", "right", "up", "down",
// "plus", "minus", "w", "a", "s", "f". False for other names (then `actions` is unchanged).
bool press_key(std::string_view name, InputActions& actions);
std::string key_names();  // "space, p, n, ..." for error messages

// The window's input: keyboard and mouse, and the gamepad (when one is connected).
std::unique_ptr<Input> make_window_input(Window& window,
                                         std::vector<std::unique_ptr<InputSource>> more = {});

}  // namespace viper::viewer

// input.hpp — the viewer's input layer: a small interface that turns whatever the user does into
// one InputActions per frame (thesis §5: every input system has a dummy variant). The steering
// issue extends this with selection, gravity following the camera and typed commands.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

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
};

class Input {
  public:
    virtual ~Input() = default;
    // Called once per frame by the render thread.
    virtual InputActions poll() = 0;
};

// Does nothing unless scripted: push() queues actions, one entry per frame (tests, headless).
class DummyInput final : public Input {
  public:
    void push(InputActions actions) { script_.push_back(std::move(actions)); }
    InputActions poll() override;

  private:
    std::deque<InputActions> script_;
};

// Mouse and keyboard of a GLFW window (keys in docs/viewer.md): left drag orbits, right drag
// pans, the wheel zooms; arrows orbit, +/- zoom; Space pause/run, N single step, R reset,
// D next data set, C next colouring, ','/'.' narrow/widen the colouring range, V next stereo
// mode, 1–7 toggle effects, Esc/Q quit.
class GlfwInput final : public Input {
  public:
    explicit GlfwInput(Window& window);
    ~GlfwInput() override;
    InputActions poll() override;

    struct State;  // callbacks accumulate here

  private:
    Window& window_;
    std::unique_ptr<State> state_;
};

}  // namespace viper::viewer

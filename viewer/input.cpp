#include "viewer/input.hpp"

#include <GLFW/glfw3.h>

#include "viewer/render_settings.hpp"
#include "viewer/window.hpp"

namespace viper::viewer {

InputActions DummyInput::poll() {
    if (script_.empty())
        return {};
    InputActions actions = std::move(script_.front());
    script_.pop_front();
    return actions;
}

struct GlfwInput::State {
    InputActions pending;
    double last_x = 0, last_y = 0;
    bool have_cursor = false;
};

namespace {

GlfwInput::State& state_of(GLFWwindow* window) {
    return *static_cast<GlfwInput::State*>(glfwGetWindowUserPointer(window));
}

void on_key(GLFWwindow* window, int key, int, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT)
        return;
    auto& actions = state_of(window).pending;
    constexpr float step = 0.05f;
    switch (key) {
        case GLFW_KEY_LEFT:
            actions.orbit_yaw -= step;
            break;
        case GLFW_KEY_RIGHT:
            actions.orbit_yaw += step;
            break;
        case GLFW_KEY_UP:
            actions.orbit_pitch += step;
            break;
        case GLFW_KEY_DOWN:
            actions.orbit_pitch -= step;
            break;
        case GLFW_KEY_EQUAL:
        case GLFW_KEY_KP_ADD:
            actions.zoom *= 0.9f;
            break;
        case GLFW_KEY_MINUS:
        case GLFW_KEY_KP_SUBTRACT:
            actions.zoom /= 0.9f;
            break;
        case GLFW_KEY_W:
            actions.pan_up += 0.02f;
            break;
        case GLFW_KEY_S:
            actions.pan_up -= 0.02f;
            break;
        case GLFW_KEY_A:
            actions.pan_right -= 0.02f;
            break;
        case GLFW_KEY_F:
            actions.pan_right += 0.02f;
            break;
        case GLFW_KEY_SPACE:
        case GLFW_KEY_P:
            actions.toggle_pause = action == GLFW_PRESS;
            break;
        case GLFW_KEY_N:
            actions.single_step = true;
            break;
        case GLFW_KEY_R:
            actions.reset = action == GLFW_PRESS;
            break;
        case GLFW_KEY_D:
            actions.next_data_set = action == GLFW_PRESS;
            break;
        case GLFW_KEY_C:
            actions.next_colouring = action == GLFW_PRESS;
            break;
        case GLFW_KEY_V:
            actions.next_stereo = action == GLFW_PRESS;
            break;
        case GLFW_KEY_COMMA:
            actions.colour_range *= 0.8f;
            break;
        case GLFW_KEY_PERIOD:
            actions.colour_range *= 1.25f;
            break;
        case GLFW_KEY_ESCAPE:
        case GLFW_KEY_Q:
            actions.quit = true;
            break;
        default:
            if (key >= GLFW_KEY_1 && key < GLFW_KEY_1 + int(std::size(kEffectNames)) &&
                action == GLFW_PRESS)
                actions.toggle_effects.emplace_back(kEffectNames[key - GLFW_KEY_1]);
    }
}

void on_scroll(GLFWwindow* window, double, double y) {
    state_of(window).pending.zoom *= y > 0 ? 0.9f : 1.f / 0.9f;
}

void on_cursor(GLFWwindow* window, double x, double y) {
    auto& state = state_of(window);
    if (state.have_cursor) {
        int width = 1, height = 1;
        glfwGetWindowSize(window, &width, &height);
        const float dx = float(x - state.last_x) / float(std::max(height, 1));
        const float dy = float(y - state.last_y) / float(std::max(height, 1));
        if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
            state.pending.orbit_yaw -= 3.f * dx;
            state.pending.orbit_pitch += 3.f * dy;
        } else if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
            state.pending.pan_right -= dx;
            state.pending.pan_up += dy;
        }
    }
    state.last_x = x;
    state.last_y = y;
    state.have_cursor = true;
}

}  // namespace

GlfwInput::GlfwInput(Window& window) : window_(window), state_(std::make_unique<State>()) {
    GLFWwindow* native = window_.native();
    glfwSetWindowUserPointer(native, state_.get());
    glfwSetKeyCallback(native, on_key);
    glfwSetScrollCallback(native, on_scroll);
    glfwSetCursorPosCallback(native, on_cursor);
}

GlfwInput::~GlfwInput() {
    GLFWwindow* native = window_.native();
    glfwSetKeyCallback(native, nullptr);
    glfwSetScrollCallback(native, nullptr);
    glfwSetCursorPosCallback(native, nullptr);
    glfwSetWindowUserPointer(native, nullptr);
}

InputActions GlfwInput::poll() {
    InputActions actions = std::move(state_->pending);
    state_->pending = {};
    return actions;
}

}  // namespace viper::viewer

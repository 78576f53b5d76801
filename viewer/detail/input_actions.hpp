// input_actions.hpp — the key bindings that the keyboard (input.cpp) and press_key
// (input_actions.cpp, for scripts) share.
#pragma once

#include "viewer/input.hpp"

namespace viper::viewer::detail {

// Adds to `actions` what `key` does (a GLFW_KEY_* code) while the console is closed; `action`
// is GLFW_PRESS, GLFW_REPEAT or GLFW_RELEASE (toggles and one-shot actions need a press).
void bind_key(int key, int action, InputActions& actions);

}  // namespace viper::viewer::detail

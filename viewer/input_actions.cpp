// input_actions.cpp — what of the input layer needs no window (input.hpp): merging the actions
// of several updates, and the key bindings, which scripts name (script_input.hpp). GLFW's key
// codes are the bindings' names for keys; no GLFW function is called, so this file links
// without GLFW (the script reader's fuzzer, fuzz/viewer_script_fuzzer.cpp, compiles it).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <iterator>
#include <string>
#include <utility>

#include "viewer/detail/input_actions.hpp"
#include "viewer/input.hpp"
#include "viewer/render_settings.hpp"

namespace viper::viewer {

namespace {

template <class T>
void append(std::vector<T>& to, std::vector<T>&& from) {
    to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
}

}  // namespace

void merge(InputActions& earlier, InputActions&& later) {
    earlier.orbit_yaw += later.orbit_yaw;
    earlier.orbit_pitch += later.orbit_pitch;
    earlier.zoom *= later.zoom;
    earlier.pan_right += later.pan_right;
    earlier.pan_up += later.pan_up;
    // Two toggles in one frame cancel, as two presses would.
    earlier.toggle_pause = earlier.toggle_pause != later.toggle_pause;
    earlier.single_step |= later.single_step;
    earlier.reset |= later.reset;
    earlier.next_data_set |= later.next_data_set;
    earlier.next_colouring |= later.next_colouring;
    earlier.next_stereo |= later.next_stereo;
    earlier.colour_range *= later.colour_range;
    earlier.quit |= later.quit;
    append(earlier.toggle_effects, std::move(later.toggle_effects));
    append(earlier.phrases, std::move(later.phrases));
    if (later.body)
        earlier.body = later.body;
    if (later.console)
        earlier.console = std::move(later.console);
    append(earlier.screenshots, std::move(later.screenshots));
    append(earlier.messages, std::move(later.messages));
}

namespace detail {

// The bindings of a key while the console is closed.
void bind_key(int key, int action, InputActions& actions) {
    constexpr float step = 0.05f;
    const bool press = action == GLFW_PRESS;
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
            actions.toggle_pause = actions.toggle_pause != press;
            break;
        case GLFW_KEY_N:
            actions.single_step = true;
            break;
        case GLFW_KEY_R:
            actions.reset |= press;
            break;
        case GLFW_KEY_D:
            actions.next_data_set |= press;
            break;
        case GLFW_KEY_C:
            actions.next_colouring |= press;
            break;
        case GLFW_KEY_V:
            actions.next_stereo |= press;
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
            if (key >= GLFW_KEY_1 && key < GLFW_KEY_1 + int(std::size(kEffectNames)) && press)
                actions.toggle_effects.emplace_back(kEffectNames[key - GLFW_KEY_1]);
    }
}

}  // namespace detail

namespace {

constexpr std::pair<const char*, int> kKeyNames[] = {{"space", GLFW_KEY_SPACE},
                                                     {"p", GLFW_KEY_P},
                                                     {"n", GLFW_KEY_N},
                                                     {"r", GLFW_KEY_R},
                                                     {"d", GLFW_KEY_D},
                                                     {"c", GLFW_KEY_C},
                                                     {"v", GLFW_KEY_V},
                                                     {"comma", GLFW_KEY_COMMA},
                                                     {"period", GLFW_KEY_PERIOD},
                                                     {"q", GLFW_KEY_Q},
                                                     {"escape", GLFW_KEY_ESCAPE},
                                                     {"1", GLFW_KEY_1},
                                                     {"2", GLFW_KEY_2},
                                                     {"3", GLFW_KEY_3},
                                                     {"4", GLFW_KEY_4},
                                                     {"5", GLFW_KEY_5},
                                                     {"6", GLFW_KEY_6},
                                                     {"7", GLFW_KEY_7},
                                                     {"8", GLFW_KEY_8},
                                                     {"left", GLFW_KEY_LEFT},
                                                     {"right", GLFW_KEY_RIGHT},
                                                     {"up", GLFW_KEY_UP},
                                                     {"down", GLFW_KEY_DOWN},
                                                     {"plus", GLFW_KEY_EQUAL},
                                                     {"minus", GLFW_KEY_MINUS},
                                                     {"w", GLFW_KEY_W},
                                                     {"a", GLFW_KEY_A},
                                                     {"s", GLFW_KEY_S},
                                                     {"f", GLFW_KEY_F}};

}  // namespace

bool press_key(std::string_view name, InputActions& actions) {
    for (const auto& [known, key] : kKeyNames)
        if (name == known) {
            detail::bind_key(key, GLFW_PRESS, actions);
            return true;
        }
    return false;
}

std::string key_names() {
    std::string names;
    for (const auto& entry : kKeyNames)
        names += (names.empty() ? "" : ", ") + std::string(entry.first);
    return names;
}

}  // namespace viper::viewer

#include "viewer/input.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <thread>

#include "viewer/console.hpp"
#include "viewer/detail/input_actions.hpp"
#include "viewer/window.hpp"

namespace viper::viewer {

namespace {

using Clock = std::chrono::steady_clock;

bool is_empty(const InputActions& a) {
    return a.orbit_yaw == 0 && a.orbit_pitch == 0 && a.zoom == 1 && a.pan_right == 0 &&
           a.pan_up == 0 && !a.toggle_pause && !a.single_step && !a.reset && !a.next_data_set &&
           !a.next_colouring && !a.next_stereo && a.colour_range == 1 && !a.quit &&
           a.toggle_effects.empty() && a.phrases.empty() && !a.body && !a.console &&
           a.screenshots.empty() && a.messages.empty();
}

}  // namespace

InputActions DummyInput::poll() {
    if (script_.empty())
        return {};
    InputActions actions = std::move(script_.front());
    script_.pop_front();
    return actions;
}

void DummySource::push(InputActions actions, std::uint64_t not_before_frame) {
    const std::lock_guard lock(mutex_);
    queue_.push_back({std::move(actions), not_before_frame});
}

std::optional<InputSource::Update> DummySource::read(std::uint64_t) {
    const std::lock_guard lock(mutex_);
    if (queue_.empty())
        return std::nullopt;
    Update update = std::move(queue_.front());
    queue_.pop_front();
    return update;
}

// ---- PolledInput: one thread and one acknowledged slot per source (§5.1) ----

struct PolledInput::Poller {
    std::unique_ptr<InputSource> source;
    std::mutex mutex;
    std::condition_variable changed;
    std::optional<InputSource::Update> slot;  // full: waiting for the frame to take it
    bool stop = false;
    std::atomic<std::uint64_t> frame{0};
    std::uint64_t taken = 0;
    std::thread thread;

    void run(Clock::duration period) {
        auto next = Clock::now();
        for (;;) {
            {
                std::unique_lock lock(mutex);
                changed.wait(lock, [&] { return stop || !slot; });  // the last one was taken
                if (changed.wait_until(lock, next, [&] { return stop; }))
                    return;
            }
            next = std::max(next + period, Clock::now());
            std::optional<InputSource::Update> update;
            bool failed = false;
            try {
                update = source->read(frame.load());
            } catch (const std::exception& error) {
                update.emplace();
                update->actions.messages.push_back(source->name() + ": " + error.what());
                failed = true;
            }
            if (update) {
                const std::lock_guard lock(mutex);
                slot = std::move(update);
            }
            if (failed)
                return;
        }
    }
};

PolledInput::PolledInput(std::vector<std::unique_ptr<InputSource>> sources, double rate_hz) {
    const double rate = std::isfinite(rate_hz) ? std::clamp(rate_hz, 1.0, 10000.0) : 200.0;
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
    for (auto& source : sources) {
        if (!source)
            continue;
        auto poller = std::make_unique<Poller>();
        poller->source = std::move(source);
        pollers_.push_back(std::move(poller));
    }
    for (auto& poller : pollers_)
        poller->thread = std::thread([p = poller.get(), period] { p->run(period); });
}

PolledInput::~PolledInput() {
    for (auto& poller : pollers_) {
        {
            const std::lock_guard lock(poller->mutex);
            poller->stop = true;
        }
        poller->changed.notify_all();
    }
    for (auto& poller : pollers_)
        if (poller->thread.joinable())
            poller->thread.join();
}

InputActions PolledInput::poll() {
    for (auto& poller : pollers_)
        poller->source->sample();
    InputActions actions;
    for (auto& poller : pollers_) {
        std::unique_lock lock(poller->mutex);
        if (poller->slot && poller->slot->not_before_frame <= frame_) {
            merge(actions, std::move(poller->slot->actions));
            poller->slot.reset();
            ++poller->taken;
            lock.unlock();
            poller->changed.notify_all();  // acknowledged: the source may be read again
        }
    }
    ++frame_;
    for (auto& poller : pollers_)
        poller->frame.store(frame_);
    return actions;
}

void PolledInput::set_pointer_mode(bool on) {
    for (auto& poller : pollers_)
        poller->source->set_pointer_mode(on);
}

std::vector<std::uint64_t> PolledInput::updates_taken() const {
    std::vector<std::uint64_t> taken;
    for (const auto& poller : pollers_) {
        const std::lock_guard lock(poller->mutex);
        taken.push_back(poller->taken);
    }
    return taken;
}

// ---- Keyboard and mouse ----

struct KeyboardMouse::State {
    // Written by the GLFW callbacks and sample() on the main thread, taken by read().
    struct Event {
        enum Kind { Key, Char, Scroll, Cursor, Button } kind;
        int code = 0, action = 0, mods = 0;  // key or button; GLFW_PRESS...; GLFW_MOD_*
        double x = 0, y = 0;                 // cursor position, scroll offsets; x: the char
    };
    static constexpr std::size_t kMaxEvents = 1 << 14;
    std::mutex mutex;
    std::vector<Event> events;
    int window_height = 1;
    std::atomic<bool> pointer_mode{false};

    void add(const Event& event) {
        const std::lock_guard lock(mutex);
        if (events.size() < kMaxEvents)  // a stalled reader must not grow this without bound
            events.push_back(event);
    }

    // The mapping's state: read()'s thread only.
    ConsoleLine console;
    double last_x = 0, last_y = 0;
    bool have_cursor = false;
    bool left = false, right = false;
    int drag_mods = 0;
    steering::BodyOffsets offsets;
};

namespace {

KeyboardMouse::State& state_of(GLFWwindow* window) {
    return *static_cast<KeyboardMouse::State*>(glfwGetWindowUserPointer(window));
}

using Event = KeyboardMouse::State::Event;

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
    state_of(window).add({Event::Key, key, action, mods});
}
void on_char(GLFWwindow* window, unsigned int codepoint) {
    state_of(window).add({Event::Char, 0, 0, 0, double(codepoint)});
}
void on_scroll(GLFWwindow* window, double x, double y) {
    state_of(window).add({Event::Scroll, 0, 0, 0, x, y});
}
void on_cursor(GLFWwindow* window, double x, double y) {
    state_of(window).add({Event::Cursor, 0, 0, 0, x, y});
}
void on_button(GLFWwindow* window, int button, int action, int mods) {
    state_of(window).add({Event::Button, button, action, mods});
}

}  // namespace

KeyboardMouse::KeyboardMouse(Window& window) : window_(window), state_(std::make_unique<State>()) {
    GLFWwindow* native = window_.native();
    glfwSetWindowUserPointer(native, state_.get());
    glfwSetKeyCallback(native, on_key);
    glfwSetCharCallback(native, on_char);
    glfwSetScrollCallback(native, on_scroll);
    glfwSetCursorPosCallback(native, on_cursor);
    glfwSetMouseButtonCallback(native, on_button);
}

KeyboardMouse::~KeyboardMouse() {
    GLFWwindow* native = window_.native();
    glfwSetKeyCallback(native, nullptr);
    glfwSetCharCallback(native, nullptr);
    glfwSetScrollCallback(native, nullptr);
    glfwSetCursorPosCallback(native, nullptr);
    glfwSetMouseButtonCallback(native, nullptr);
    glfwSetWindowUserPointer(native, nullptr);
}

void KeyboardMouse::sample() {
    int width = 1, height = 1;
    glfwGetWindowSize(window_.native(), &width, &height);
    const std::lock_guard lock(state_->mutex);
    state_->window_height = std::max(height, 1);
}

void KeyboardMouse::set_pointer_mode(bool on) {
    state_->pointer_mode.store(on);
}

std::optional<InputSource::Update> KeyboardMouse::read(std::uint64_t) {
    State& s = *state_;
    std::vector<Event> events;
    int height = 1;
    {
        const std::lock_guard lock(s.mutex);
        events.swap(s.events);
        height = s.window_height;
    }
    const bool pointer = s.pointer_mode.load();
    InputActions actions;
    const ConsoleLine before = s.console;
    bool body_moved = false;
    for (const Event& e : events) {
        switch (e.kind) {
            case Event::Key: {
                if (e.action != GLFW_PRESS && e.action != GLFW_REPEAT)
                    break;
                if (s.console.is_open()) {
                    std::optional<std::string> phrase;
                    if (e.code == GLFW_KEY_ENTER || e.code == GLFW_KEY_KP_ENTER)
                        phrase = s.console.press(ConsoleLine::Key::Enter);
                    else if (e.code == GLFW_KEY_ESCAPE)
                        s.console.press(ConsoleLine::Key::Escape);
                    else if (e.code == GLFW_KEY_BACKSPACE)
                        s.console.press(ConsoleLine::Key::Backspace);
                    if (phrase)
                        actions.phrases.push_back(std::move(*phrase));
                } else if (e.code == GLFW_KEY_ENTER && e.action == GLFW_PRESS) {
                    s.console.press(ConsoleLine::Key::Open);
                } else if (e.code == GLFW_KEY_HOME && pointer) {
                    s.offsets = {};
                    body_moved = true;
                } else {
                    detail::bind_key(e.code, e.action, actions);
                }
                break;
            }
            case Event::Char:
                if (s.console.is_open())
                    s.console.type(char32_t(e.x));
                else if (char32_t(e.x) == U':')
                    s.console.press(ConsoleLine::Key::Open);
                break;
            case Event::Scroll:
                if (pointer) {  // the hand forward (scroll up) and back
                    s.offsets.right_hand.z =
                        std::clamp(s.offsets.right_hand.z - 0.1 * e.y, -1.0, 1.0);
                    body_moved = true;
                } else {
                    actions.zoom *= e.y > 0 ? 0.9f : 1.f / 0.9f;
                }
                break;
            case Event::Button:
                if (e.code == GLFW_MOUSE_BUTTON_LEFT)
                    s.left = e.action == GLFW_PRESS;
                if (e.code == GLFW_MOUSE_BUTTON_RIGHT)
                    s.right = e.action == GLFW_PRESS;
                if (e.action == GLFW_PRESS)
                    s.drag_mods = e.mods;
                break;
            case Event::Cursor: {
                if (s.have_cursor) {
                    const float dx = float(e.x - s.last_x) / float(height);
                    const float dy = float(e.y - s.last_y) / float(height);
                    if (s.left && pointer) {
                        // Half the window's height moves a point by its full reach.
                        steering::Vec3* point = &s.offsets.right_hand;
                        if (s.drag_mods & GLFW_MOD_SHIFT)
                            point = &s.offsets.left_hand;
                        else if (s.drag_mods & GLFW_MOD_CONTROL)
                            point = &s.offsets.shoulders;
                        point->x = std::clamp(point->x + 2.0 * dx, -1.0, 1.0);
                        point->y = std::clamp(point->y - 2.0 * dy, -1.0, 1.0);
                        body_moved = true;
                    } else if (s.left) {
                        actions.orbit_yaw -= 3.f * dx;
                        actions.orbit_pitch += 3.f * dy;
                    } else if (s.right) {
                        actions.pan_right -= dx;
                        actions.pan_up += dy;
                    }
                }
                s.last_x = e.x;
                s.last_y = e.y;
                s.have_cursor = true;
                break;
            }
        }
    }
    if (body_moved)
        actions.body = steering::posed(s.offsets);
    if (s.console.is_open() != before.is_open() || s.console.text() != before.text())
        actions.console = InputActions::Console{s.console.is_open(), s.console.text()};
    if (is_empty(actions))
        return std::nullopt;
    return Update{std::move(actions), 0};
}

// ---- Gamepad ----

InputActions map_gamepad(const GamepadState& now, const GamepadState& before, double dt,
                         float dead_zone) {
    const auto body_of = [dead_zone](const GamepadState& pad) {
        const auto stick = [dead_zone](float v) {
            return std::isfinite(v) && std::abs(v) > dead_zone ? double(v) : 0.0;
        };
        const auto trigger = [](float v) { return std::isfinite(v) ? -0.5 * (v + 1.0) : 0.0; };
        const auto button = [&pad](int b) { return pad.buttons[b] ? 1.0 : 0.0; };
        steering::BodyOffsets offsets;
        offsets.left_hand = {stick(pad.axes[GLFW_GAMEPAD_AXIS_LEFT_X]),
                             -stick(pad.axes[GLFW_GAMEPAD_AXIS_LEFT_Y]),
                             trigger(pad.axes[GLFW_GAMEPAD_AXIS_LEFT_TRIGGER])};
        offsets.right_hand = {stick(pad.axes[GLFW_GAMEPAD_AXIS_RIGHT_X]),
                              -stick(pad.axes[GLFW_GAMEPAD_AXIS_RIGHT_Y]),
                              trigger(pad.axes[GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER])};
        offsets.shoulders = {
            0.5 * (button(GLFW_GAMEPAD_BUTTON_DPAD_RIGHT) - button(GLFW_GAMEPAD_BUTTON_DPAD_LEFT)),
            0.5 * (button(GLFW_GAMEPAD_BUTTON_DPAD_UP) - button(GLFW_GAMEPAD_BUTTON_DPAD_DOWN)), 0};
        return steering::posed(offsets);
    };
    InputActions actions;
    const steering::TrackedBody body = body_of(now);
    if (!(body == body_of(before)))
        actions.body = body;
    const auto pressed = [&](int b) { return now.buttons[b] && !before.buttons[b]; };
    actions.toggle_pause = pressed(GLFW_GAMEPAD_BUTTON_START);
    actions.next_colouring = pressed(GLFW_GAMEPAD_BUTTON_Y);
    const double seconds = std::isfinite(dt) ? std::clamp(dt, 0.0, 0.25) : 0.0;
    if (now.buttons[GLFW_GAMEPAD_BUTTON_LEFT_BUMPER])  // out at 1.5× per second
        actions.zoom *= float(std::pow(1.5, seconds));
    if (now.buttons[GLFW_GAMEPAD_BUTTON_RIGHT_BUMPER])
        actions.zoom /= float(std::pow(1.5, seconds));
    return actions;
}

struct Gamepad::State {
    std::mutex mutex;
    GamepadState sampled;  // main thread → read()
    GamepadState before;   // read()'s thread
    Clock::time_point last_read = Clock::now();
};

Gamepad::Gamepad() : state_(std::make_unique<State>()) {}
Gamepad::~Gamepad() = default;

void Gamepad::sample() {
    GamepadState pad;  // none connected: at rest
    for (int joystick = GLFW_JOYSTICK_1; joystick <= GLFW_JOYSTICK_LAST; ++joystick) {
        GLFWgamepadstate glfw;
        if (glfwJoystickIsGamepad(joystick) && glfwGetGamepadState(joystick, &glfw)) {
            for (int i = 0; i < 6; ++i)
                pad.axes[i] = glfw.axes[i];
            for (int i = 0; i < 15; ++i)
                pad.buttons[i] = glfw.buttons[i] == GLFW_PRESS;
            break;
        }
    }
    const std::lock_guard lock(state_->mutex);
    state_->sampled = pad;
}

std::optional<InputSource::Update> Gamepad::read(std::uint64_t) {
    GamepadState now;
    {
        const std::lock_guard lock(state_->mutex);
        now = state_->sampled;
    }
    const auto time = Clock::now();
    const double dt = std::chrono::duration<double>(time - state_->last_read).count();
    state_->last_read = time;
    InputActions actions = map_gamepad(now, state_->before, dt);
    state_->before = now;
    if (is_empty(actions))
        return std::nullopt;
    return Update{std::move(actions), 0};
}

std::unique_ptr<Input> make_window_input(Window& window,
                                         std::vector<std::unique_ptr<InputSource>> more) {
    std::vector<std::unique_ptr<InputSource>> sources;
    sources.push_back(std::make_unique<KeyboardMouse>(window));
    sources.push_back(std::make_unique<Gamepad>());
    for (auto& source : more)
        sources.push_back(std::move(source));
    return std::make_unique<PolledInput>(std::move(sources));
}

}  // namespace viper::viewer

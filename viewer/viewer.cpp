#include "viewer/viewer.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <deque>
#include <thread>

#include "libcompute/runtime/error.hpp"
#include "viewer/image.hpp"

namespace viper::viewer {

namespace {

using Clock = std::chrono::steady_clock;

// Written in the simulator thread by the snapshot command, read by the render thread.
struct Snapshot {
    std::atomic<std::uint64_t> generation{0};
    std::atomic<const DataSet*> active{nullptr};
    std::atomic<std::uint64_t> iteration{0};
    std::atomic<bool> pending{false};
};

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
    char text[128];
    std::snprintf(text, sizeof text, pattern, a, b, c);
    return text;
}

}  // namespace

struct Viewer::Impl {
    Window& window;
    Simulator& simulator;
    Input& input;
    ViewerOptions options;
    RenderSettings settings;
    Renderer renderer;
    RenderQueue queue;
    std::shared_ptr<Snapshot> snapshot = std::make_shared<Snapshot>();
    std::vector<std::string> data_set_names;
    Camera camera;
    ViewerStats stats;
    std::uint64_t uploaded_generation = 0;
    const DataSet* uploaded_set = nullptr;
    bool colouring_changed = false;
    bool running = false;  // the simulator was last asked to run (Start) rather than pause
    Clock::time_point last_request{};
    std::deque<std::pair<std::string, Clock::time_point>> messages;
    std::vector<std::string> pending_screenshots;
    // Rate window for FPS and steps/s.
    Clock::time_point window_start = Clock::now();
    std::uint64_t window_frames = 0, window_iteration = 0;
    double last_frame_ms = 0;

    Impl(Window& w, Simulator& s, Input& i, ViewerOptions o)
        : window(w), simulator(s), input(i), options(std::move(o)), settings(options.settings) {
        data_set_names = simulator.data_sets().names();
    }

    void request_snapshot() {
        if (snapshot->pending.exchange(true))
            return;
        last_request = Clock::now();
        // A Read: the simulator copies its state to the host and goes on with its device state
        // as it was (for DEM no neighbour-list rebuild, for SPH no re-sort per snapshot).
        simulator.submit(
            commands::Read{"viewer snapshot", [state = snapshot](const Simulator& sim) {
                               state->active.store(&sim.data_sets().active());
                               state->iteration.store(sim.iteration());
                               state->generation.fetch_add(1);
                               state->pending.store(false);
                           }});
    }

    bool wait_for_snapshot() {
        const auto deadline = Clock::now() + options.snapshot_timeout;
        while (snapshot->pending.load()) {
            simulator.rethrow_if_failed();
            if (!simulator.thread_running() || Clock::now() > deadline)
                return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return true;
    }

    void upload_if_new() {
        const auto generation = snapshot->generation.load();
        const DataSet* set = snapshot->active.load();
        if (!set || (generation == uploaded_generation && !colouring_changed))
            return;
        if (set != uploaded_set && uploaded_set != nullptr)
            renderer.set_scene_box(scene_box(*set));
        renderer.upload(*set, settings);
        uploaded_generation = generation;
        uploaded_set = set;
        colouring_changed = false;
        ++stats.uploads;
    }

    void message(std::string text) {
        messages.emplace_back(std::move(text), Clock::now() + std::chrono::seconds(4));
        while (messages.size() > 4)
            messages.pop_front();
    }

    // Colour by the next attribute of the first drawn sphere group (none → each → none), with
    // [min, max] the attribute's current range (computed on this key press only).
    void next_colouring() {
        const DataSet* set = uploaded_set;
        if (!set)
            return;
        for (const ObjectGroup& group : set->groups()) {
            if (!drawn_as_spheres(group.type()))
                continue;
            std::vector<std::string> names;
            for (const Attribute& attribute : group.attributes())
                if (attribute.type() != ElementType::Quaternion)
                    names.push_back(attribute.name());
            auto it = std::find(names.begin(), names.end(), settings.colouring.attribute);
            std::string next = it == names.end()
                                   ? (names.empty() ? "" : names.front())
                                   : (std::next(it) == names.end() ? "" : *std::next(it));
            Colouring colouring{next, 0.f, 1.f};
            if (!next.empty()) {
                const Attribute& attribute = group.attribute(next);
                const auto lock = attribute.lock();
                double lo = 0, hi = 0;
                for (std::size_t i = 0; i < attribute.size(); ++i) {
                    const double v = attribute.to_scalar(i);
                    lo = i ? std::min(lo, v) : v;
                    hi = i ? std::max(hi, v) : v;
                }
                colouring.min = float(lo);
                colouring.max = float(hi);
            }
            apply(render_commands::SetColouring{colouring});
            return;
        }
    }

    void apply(const RenderCommand& command) {
        std::visit(
            [&](const auto& c) {
                using T = std::decay_t<decltype(c)>;
                if constexpr (std::is_same_v<T, render_commands::SetEffect>) {
                    set_effect(settings.effects, c.name, c.enabled);
                } else if constexpr (std::is_same_v<T, render_commands::ToggleEffect>) {
                    const bool on = !effect_enabled(settings.effects, c.name);
                    set_effect(settings.effects, c.name, on);
                    message(c.name + (on ? " on" : " off"));
                } else if constexpr (std::is_same_v<T, render_commands::SetColouring>) {
                    settings.colouring = c.colouring;
                    colouring_changed = true;
                    message(c.colouring.attribute.empty()
                                ? std::string("colour: material")
                                : "colour: " + c.colouring.attribute +
                                      format(" [%.3g, %.3g]", c.colouring.min, c.colouring.max));
                } else if constexpr (std::is_same_v<T, render_commands::SetCamera>) {
                    camera = c.camera;
                } else if constexpr (std::is_same_v<T, render_commands::Screenshot>) {
                    pending_screenshots.push_back(c.path);
                } else {
                    message(c.text);
                }
            },
            command);
    }

    void handle_input() {
        const InputActions actions = input.poll();
        orbit(camera, actions.orbit_yaw, actions.orbit_pitch);
        zoom(camera, actions.zoom);
        pan(camera, actions.pan_right, actions.pan_up);
        if (actions.toggle_pause) {
            // What the viewer last asked for, not is_paused(): a Start still in the queue would
            // make that say "paused" and the toggle start it again.
            running = !running;
            simulator.submit(running ? Command{commands::Start{}} : Command{commands::Pause{}});
            message(running ? "running" : "paused");
        }
        if (actions.single_step) {
            running = false;  // Step pauses after its iterations
            simulator.submit(commands::Step{1});
        }
        if (actions.reset) {
            simulator.submit(commands::Reset{});
            message("reset");
        }
        if (actions.next_data_set && !data_set_names.empty()) {
            const DataSet* set = uploaded_set;
            std::size_t index = 0;
            for (std::size_t i = 0; i < data_set_names.size(); ++i)
                if (set && set->name() == data_set_names[i])
                    index = i;
            const auto& next = data_set_names[(index + 1) % data_set_names.size()];
            simulator.submit(commands::SwitchDataSet{next});
            message("data set " + next);
        }
        if (actions.next_colouring)
            next_colouring();
        if (actions.colour_range != 1.f && actions.colour_range > 0.f &&
            !settings.colouring.attribute.empty()) {
            Colouring colouring = settings.colouring;
            colouring.max = colouring.min + (colouring.max - colouring.min) * actions.colour_range;
            apply(render_commands::SetColouring{colouring});
        }
        if (actions.next_stereo) {
            static constexpr const char* names[] = {"off", "side-by-side", "top-bottom",
                                                    "anaglyph"};
            const int next = (int(settings.stereo) + 1) % 4;
            settings.stereo = StereoMode(next);
            message(std::string("stereo ") + names[next]);
        }
        for (const auto& name : actions.toggle_effects)
            apply(render_commands::ToggleEffect{name});
        if (actions.quit)
            window.request_close();
    }

    std::vector<std::string> overlay_lines() {
        std::vector<std::string> lines;
        lines.push_back(format("FPS %.1f  (%.1f MS)", stats.frames_per_second, last_frame_ms));
        lines.push_back(format("STEPS/S %.0f  STEP %.0f", stats.steps_per_second,
                               double(simulator.iteration())) +
                        (simulator.is_paused() ? "  PAUSED" : ""));
        const auto& drawn = renderer.stats();
        lines.push_back(
            format("SPHERES %.0f  PLANES %.0f", double(drawn.spheres), double(drawn.planes)) +
            (drawn.fluid_particles ? format("  FLUID %.0f", double(drawn.fluid_particles)) : ""));
        const auto now = Clock::now();
        while (!messages.empty() && messages.front().second < now)
            messages.pop_front();
        for (const auto& entry : messages)
            lines.push_back(entry.first);
        return lines;
    }

    void update_rates() {
        const auto now = Clock::now();
        ++window_frames;
        const double seconds = std::chrono::duration<double>(now - window_start).count();
        if (seconds >= 1.0) {
            const auto iteration = simulator.iteration();
            stats.frames_per_second = double(window_frames) / seconds;
            stats.steps_per_second = double(iteration - window_iteration) / seconds;
            window_frames = 0;
            window_iteration = iteration;
            window_start = now;
        }
    }

    void run() {
        if (!simulator.thread_running())
            throw Error("viewer: start the simulator's thread (Simulator::start_thread) first");
        // The first frame shows the initial state: wait for it before the simulation starts.
        request_snapshot();
        if (!wait_for_snapshot())
            throw Error("viewer: the simulator did not answer the first snapshot request");
        upload_if_new();
        camera = options.camera ? *options.camera
                                : fit_camera(renderer.scene_box(),
                                             float(std::max(1, window.framebuffer_width())) /
                                                 float(std::max(1, window.framebuffer_height())));
        if (options.start_simulation) {
            simulator.submit(commands::Start{});
            running = true;
        }
        window_iteration = simulator.iteration();
        while (!window.should_close()) {
            const auto frame_start = Clock::now();
            window.poll_events();
            handle_input();
            for (const auto& command : queue.drain())
                apply(command);
            const bool last = options.frames > 0 && stats.frames + 1 >= options.frames;
            if (last) {
                // The last frame of a headless run shows the state after the final snapshot.
                request_snapshot();
                wait_for_snapshot();
            } else if (Clock::now() - last_request >= options.min_snapshot_interval) {
                request_snapshot();
            }
            simulator.rethrow_if_failed();
            upload_if_new();
            const int width = options.width > 0 ? options.width : window.framebuffer_width();
            const int height = options.height > 0 ? options.height : window.framebuffer_height();
            if (width > 0 && height > 0) {
                renderer.render(camera, settings, width, height);
                if (settings.effects.overlay)
                    renderer.draw_overlay(overlay_lines());
                for (const auto& path : pending_screenshots)
                    save_png(path, renderer.read_image());
                pending_screenshots.clear();
                if (options.present) {
                    renderer.present(window.framebuffer_width(), window.framebuffer_height());
                    window.swap_buffers();
                }
            }
            ++stats.frames;
            last_frame_ms =
                std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count();
            update_rates();
            if (last)
                break;
        }
        if (!options.screenshot.empty())
            save_png(options.screenshot, renderer.read_image());
        simulator.rethrow_if_failed();
    }
};

Viewer::Viewer(Window& window, Simulator& simulator, Input& input, ViewerOptions options)
    : impl_(std::make_unique<Impl>(window, simulator, input, std::move(options))) {}
Viewer::~Viewer() = default;

void Viewer::submit(RenderCommand command) {
    impl_->queue.push(std::move(command));
}
void Viewer::run() {
    impl_->run();
}
const ViewerStats& Viewer::stats() const {
    return impl_->stats;
}
const Camera& Viewer::camera() const {
    return impl_->camera;
}
const RenderSettings& Viewer::settings() const {
    return impl_->settings;
}
Renderer& Viewer::renderer() {
    return impl_->renderer;
}

}  // namespace viper::viewer

#include "viewer/viewer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <deque>
#include <thread>

#include <iostream>
#include <sstream>

#include "libcompute/runtime/error.hpp"
#include "libcompute/steering/pointer.hpp"
#include "libcompute/steering/session.hpp"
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

steering::CameraBasis basis_of(const Camera& camera) {
    const CameraAxes axes = camera_axes(camera);
    const auto vec = [](const glm::vec3& v) { return steering::Vec3{v.x, v.y, v.z}; };
    return {vec(axes.right), vec(axes.up), vec(axes.back)};
}

glm::vec3 to_glm(const steering::Vec3& v) {
    return {float(v.x), float(v.y), float(v.z)};
}

std::vector<double> components(const Value& value) {
    return std::visit(
        [](const auto& v) -> std::vector<double> {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_arithmetic_v<T>)
                return {double(v)};
            else if constexpr (std::is_same_v<T, Float2>)
                return {v.x, v.y};
            else if constexpr (std::is_same_v<T, Float3>)
                return {v.x, v.y, v.z};
            else
                return {v.x, v.y, v.z, v.w};
        },
        value);
}

// What the viewer does with the pointer while a mode is on (issue 15 §2, thesis §6.3–§6.5).
struct PointerState {
    steering::PointerMode mode = steering::PointerMode::None;
    steering::Target target = steering::Target::Parameter;
    std::string name;  // fine tune
    std::optional<steering::FineTune> fine_tune;
    std::vector<double> last_value;  // fine tune: what was last submitted
    double push_scale = 1;
    std::optional<steering::Vec3> last_force;
    // Move boundary: the target the hands set relative to where it was when the mode began (the
    // simulator's spring pulls the walls there,
    // libcompute/simulators/particle/moving_boundary.hpp).
    steering::Vec3 boundary_target_at_start;
    std::optional<steering::Vec3> last_boundary_target;
    steering::Vec3 hands_at_start;
    double boundary_scale = 1;
};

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

    // Steering.
    std::unique_ptr<steering::Session> own_session;
    steering::Session* session = nullptr;
    steering::TrackedBody body = steering::rest_pose(), previous_body = body;
    bool body_moved = false;
    PointerState pointer;
    steering::GravityFollower gravity;
    std::optional<steering::Vec3> last_gravity;  // what following last submitted
    std::optional<InputActions::Console> console;
    std::vector<std::string> synced_screenshots;  // after the commands before them
    Clock::time_point last_frame_start = Clock::now();

    Impl(Window& w, Simulator& s, Input& i, ViewerOptions o)
        : window(w), simulator(s), input(i), options(std::move(o)), settings(options.settings) {
        data_set_names = simulator.data_sets().names();
        session = options.session;
        if (!session) {
            own_session = std::make_unique<steering::Session>(simulator);
            session = own_session.get();
        }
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

    void message(std::string text, std::chrono::seconds shown = std::chrono::seconds(4),
                 std::size_t most = 4) {
        if (options.echo_messages)
            std::cerr << "viewer: " << text << "\n";
        messages.emplace_back(std::move(text), Clock::now() + shown);
        while (messages.size() > most)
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
            if (!next.empty())
                std::tie(colouring.min, colouring.max) = range_of(group.attribute(next));
            apply(render_commands::SetColouring{colouring});
            return;
        }
    }

    static std::pair<float, float> range_of(const Attribute& attribute) {
        const auto lock = attribute.lock();
        double lo = 0, hi = 0;
        for (std::size_t i = 0; i < attribute.size(); ++i) {
            const double v = attribute.to_scalar(i);
            lo = i ? std::min(lo, v) : v;
            hi = i ? std::max(hi, v) : v;
        }
        return {float(lo), float(hi)};
    }

    // ---- Steering ----

    void submit_phrase(const std::string& phrase) {
        message("> " + phrase);
        if (std::string error = session->submit_phrase(phrase); !error.empty())
            message(error, std::chrono::seconds(8));
    }

    // Visualize (§6.2): the attribute of the drawn groups, over [from, to] or its current range.
    void visualize(const steering::Visualize& command) {
        if (command.name.empty()) {
            apply(render_commands::SetColouring{Colouring{}});
            return;
        }
        const DataSet* set = uploaded_set;
        if (!set)
            return;
        const bool material = command.target == steering::Target::MaterialAttribute;
        // The range over the drawn objects: their own values, or their materials' (§6.5).
        std::optional<std::pair<float, float>> range;
        const auto widen = [&range](float lo, float hi) {
            range = range ? std::pair{std::min(range->first, lo), std::max(range->second, hi)}
                          : std::pair{lo, hi};
        };
        for (const ObjectGroup& group : set->groups()) {
            if (!drawn_as_spheres(group.type()))
                continue;
            if (material) {
                if (const auto values = material_values(group, set->materials(), command.name);
                    values && !values->empty())
                    widen(*std::min_element(values->begin(), values->end()),
                          *std::max_element(values->begin(), values->end()));
            } else if (group.has_attribute(command.name)) {
                const auto group_range = range_of(group.attribute(command.name));
                widen(group_range.first, group_range.second);
            }
        }
        if (!range) {
            message(std::string("visualize: no drawn group has the ") +
                    (material ? "material attribute '" : "attribute '") + command.name + "'");
            return;
        }
        Colouring colouring{command.name, float(command.from.value_or(range->first)),
                            float(command.to.value_or(range->second)), material};
        apply(render_commands::SetColouring{colouring});
    }

    // A parameter's current value, read under its lock from the data set last shown.
    std::optional<std::vector<double>> parameter_value(const std::string& name) {
        const DataSet* set = uploaded_set;
        if (!set || !set->parameters().has(name))
            return std::nullopt;
        const Attribute& attribute = set->parameters().get(name);
        const auto lock = attribute.lock();
        return components(attribute.get(0));
    }

    // The mean mass of the drawn bodies (1 without a "mass" attribute), for push's scale.
    double mean_mass() {
        const DataSet* set = uploaded_set;
        if (!set)
            return 1.0;
        double sum = 0;
        std::size_t count = 0;
        for (const ObjectGroup& group : set->groups()) {
            if (!drawn_as_spheres(group.type()) || !group.has_attribute("mass"))
                continue;
            const Attribute& mass = group.attribute("mass");
            const auto lock = mass.lock();
            for (std::size_t i = 0; i < mass.size(); ++i)
                sum += mass.to_scalar(i);
            count += mass.size();
        }
        return count && sum > 0 ? sum / double(count) : 1.0;
    }

    void modify(steering::Target target, const std::string& name, Op op,
                std::vector<double> modifier) {
        session->submit(steering::Modify{target, name, op, std::move(modifier)});
    }

    void start_pointer(const steering::Pointer& command) {
        using steering::PointerMode;
        if (pointer.mode == PointerMode::Push && pointer.last_force)
            modify(steering::Target::Parameter, "external_force", Op::Assign, {0, 0, 0});
        pointer = PointerState{};
        pointer.mode = command.mode;
        input.set_pointer_mode(command.mode != PointerMode::None);
        static constexpr const char* names[] = {"off",
                                                "push",
                                                "move boundary",
                                                "fine tune",
                                                "camera: two hands",
                                                "camera: one hand",
                                                "camera: shoulders"};
        message(std::string("pointer ") + names[int(command.mode)]);
        const auto& settings_ = options.pointer;
        switch (command.mode) {
            case PointerMode::Push: {
                if (!parameter_value("external_force")) {
                    message("push: this data set has no parameter 'external_force'");
                    pointer.mode = PointerMode::None;
                    input.set_pointer_mode(false);
                    return;
                }
                const auto g = parameter_value("gravity");
                const double weight_g =
                    g && g->size() == 3
                        ? std::max(1.0, std::sqrt((*g)[0] * (*g)[0] + (*g)[1] * (*g)[1] +
                                                  (*g)[2] * (*g)[2]))
                        : 1.0;
                pointer.push_scale = settings_.push_weights * mean_mass() * weight_g;
                break;
            }
            case PointerMode::MoveBoundary: {
                const auto target = parameter_value("boundary_target");
                // LabSphere (thesis §7.1): the double sphere and the maze inside it are one
                // rigid game board that the simulators do not move; the game tilts gravity.
                const char* refusal =
                    parameter_value("double_sphere_outer_radius")
                        ? "move boundary: a LabSphere data set's double-sphere boundary and its "
                          "maze stay in place (turn gravity with the camera instead)"
                    : !target || target->size() != 3
                        ? "move boundary: this data set has no parameter 'boundary_target'"
                        : nullptr;
                if (refusal) {
                    message(refusal);
                    pointer.mode = PointerMode::None;
                    input.set_pointer_mode(false);
                    return;
                }
                pointer.boundary_target_at_start = {(*target)[0], (*target)[1], (*target)[2]};
                pointer.hands_at_start = 0.5 * (body.left_hand + body.right_hand);
                pointer.boundary_scale = settings_.boundary_scale * renderer.scene_box().radius();
                break;
            }
            case PointerMode::FineTune: {
                pointer.target = command.target;
                pointer.name = command.name;
                std::vector<double> start{0, 0, 0};
                double sensitivity = settings_.fine_tune_fraction;
                if (command.target == steering::Target::Parameter) {
                    const auto value = parameter_value(command.name);
                    if (!value) {
                        message("fine tune: no parameter '" + command.name + "'");
                        pointer.mode = PointerMode::None;
                        input.set_pointer_mode(false);
                        return;
                    }
                    start = *value;
                    double magnitude = 0;
                    for (double v : start)
                        magnitude += v * v;
                    magnitude = std::sqrt(magnitude);
                    sensitivity *= magnitude > 0 ? magnitude : 1.0;
                } else {
                    // The change is added to each selected object's own value: start at 0 with
                    // as many components as the (material) attribute has.
                    const steering::Vocabulary words = session->vocabulary();
                    std::optional<ElementType> type;
                    const auto find = [&](const std::vector<steering::Word>& list) {
                        for (const steering::Word& word : list)
                            if (word.key == command.name)
                                type = word.type;
                    };
                    if (command.target == steering::Target::MaterialAttribute)
                        find(words.material_attributes);
                    else
                        for (const auto& t : words.types)
                            find(t.attributes);
                    if (!type) {
                        message("fine tune: no attribute '" + command.name + "'");
                        pointer.mode = PointerMode::None;
                        input.set_pointer_mode(false);
                        return;
                    }
                    start.assign(component_count(*type), 0.0);
                }
                pointer.fine_tune.emplace(start, body.right_hand, sensitivity);
                pointer.last_value = start;
                break;
            }
            default:
                break;
        }
    }

    void carry_out(const steering::Command& command) {
        std::visit(
            [&](const auto& c) {
                using T = std::decay_t<decltype(c)>;
                if constexpr (std::is_same_v<T, steering::Visualize>) {
                    visualize(c);
                } else if constexpr (std::is_same_v<T, steering::Pointer>) {
                    start_pointer(c);
                } else if constexpr (std::is_same_v<T, steering::GravityFollowsCamera>) {
                    if (c.on) {
                        const auto g = parameter_value("gravity");
                        if (!g || g->size() != 3) {
                            message("gravity follows camera: this data set has no gravity");
                            return;
                        }
                        gravity.start({(*g)[0], (*g)[1], (*g)[2]}, basis_of(camera));
                        last_gravity = steering::Vec3{(*g)[0], (*g)[1], (*g)[2]};
                        message("gravity follows the camera");
                    } else {
                        gravity.stop();
                        message("gravity stays");
                    }
                } else if constexpr (std::is_same_v<T, steering::Gravity>) {
                    if (c.change == steering::GravityChange::Freeze) {
                        gravity.freeze();
                        message("gravity frozen");
                    } else if (c.change == steering::GravityChange::Unfreeze) {
                        gravity.unfreeze();
                        message("gravity unfrozen");
                    }
                } else if constexpr (std::is_same_v<T, steering::Help>) {
                    std::istringstream lines(steering::help_text(session->vocabulary()));
                    for (std::string line; std::getline(lines, line);)
                        message(line, std::chrono::seconds(20), 40);
                } else if constexpr (std::is_same_v<T, steering::Exit>) {
                    window.request_close();  // the session stopped the simulator
                } else if constexpr (std::is_same_v<T, steering::Start>) {
                    running = true;  // what space toggles next
                } else if constexpr (std::is_same_v<T, steering::Pause> ||
                                     std::is_same_v<T, steering::Step>) {
                    running = false;
                }
            },
            command);
    }

    // Replies and front-end commands of the session, then what the pointer and gravity do.
    void steer_commands() {
        for (std::string& reply : session->take_replies())
            message(std::move(reply), std::chrono::seconds(6));
        for (const steering::Command& command : session->take_front_end_commands())
            carry_out(command);
    }

    void steer_frame(double dt) {
        using steering::PointerMode;
        steer_commands();
        const steering::CameraBasis basis = basis_of(camera);
        std::optional<steering::CameraMotion> motion;
        switch (pointer.mode) {
            case PointerMode::CameraTwoHands:
                if (body_moved)
                    motion = steering::two_hands_motion(previous_body, body);
                break;
            case PointerMode::CameraOneHand:
                motion = steering::one_hand_motion(body, dt);
                break;
            case PointerMode::CameraShoulders:
                motion = steering::shoulders_motion(body, dt);
                break;
            case PointerMode::Push: {
                const steering::Vec3 force = steering::push_force(body, basis, pointer.push_scale);
                if (!pointer.last_force ||
                    length(force - *pointer.last_force) > 1e-4 * std::max(1.0, length(force))) {
                    modify(steering::Target::Parameter, "external_force", Op::Assign,
                           {force.x, force.y, force.z});
                    pointer.last_force = force;
                }
                break;
            }
            case PointerMode::MoveBoundary: {
                // The hands set the spring's target; the simulator moves the walls toward it
                // step by step, with the velocity their contacts see (thesis §6.4).
                const steering::Vec3 hands = 0.5 * (body.left_hand + body.right_hand);
                const steering::Vec3 target =
                    pointer.boundary_target_at_start +
                    steering::view_to_world(
                        basis, pointer.boundary_scale * (hands - pointer.hands_at_start));
                const double resolution = 1e-4 * std::max(1.f, renderer.scene_box().radius());
                if (!pointer.last_boundary_target ||
                    length(target - *pointer.last_boundary_target) > resolution) {
                    modify(steering::Target::Parameter, "boundary_target", Op::Assign,
                           {target.x, target.y, target.z});
                    pointer.last_boundary_target = target;
                }
                break;
            }
            case PointerMode::FineTune: {
                if (!body_moved || !pointer.fine_tune)
                    break;
                const std::vector<double> value = pointer.fine_tune->value(body.right_hand);
                if (pointer.target == steering::Target::Parameter) {
                    modify(pointer.target, pointer.name, Op::Assign, value);
                } else {
                    // Attributes: each selected object keeps its own value, so the change is
                    // added (a vector component by component through its views).
                    for (std::size_t i = 0; i < value.size() && i < 3; ++i) {
                        const double change = value[i] - pointer.last_value[i];
                        if (change == 0)
                            continue;
                        static constexpr const char* suffix[] = {".x", ".y", ".z"};
                        modify(pointer.target, pointer.name + (value.size() > 1 ? suffix[i] : ""),
                               Op::Add, {change});
                    }
                }
                pointer.last_value = value;
                break;
            }
            case PointerMode::None:
                break;
        }
        if (motion && (motion->angle != 0 || motion->zoom != 1)) {
            // The scene turns by the motion as the user sees it: the camera by its inverse.
            turn(camera, to_glm(steering::view_to_world(basis, motion->axis)),
                 -float(motion->angle));
            zoom(camera, float(motion->zoom));
        }
        body_moved = false;
        previous_body = body;
        // Gravity follows the camera (§6.4): the base turned with the camera's basis, unless
        // frozen; submitted when it changed.
        if (const auto g = gravity.update(basis_of(camera))) {
            if (!last_gravity || length(*g - *last_gravity) > 1e-5 * std::max(1.0, length(*g))) {
                modify(steering::Target::Parameter, "gravity", Op::Assign, {g->x, g->y, g->z});
                last_gravity = *g;
            }
        }
    }

    // The next frame shows every command submitted so far: a snapshot after them.
    void sync_snapshot() {
        wait_for_snapshot();
        request_snapshot();
        wait_for_snapshot();
        steer_commands();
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
        InputActions actions = input.poll();
        for (auto& text : actions.messages)
            message(std::move(text), std::chrono::seconds(8));
        if (actions.console)
            console = actions.console->open ? actions.console : std::nullopt;
        if (actions.body) {
            body = *actions.body;
            body_moved = true;
        }
        for (const auto& phrase : actions.phrases)
            submit_phrase(phrase);
        for (auto& path : actions.screenshots)
            synced_screenshots.push_back(std::move(path));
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
        if (console)
            lines.push_back("> " + console->text + "_");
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
            const double dt = std::chrono::duration<double>(frame_start - last_frame_start).count();
            last_frame_start = frame_start;
            steer_frame(std::min(dt, 0.1));  // a stalled frame does not fling the camera
            if (!synced_screenshots.empty()) {
                sync_snapshot();
                for (auto& path : synced_screenshots)
                    pending_screenshots.push_back(std::move(path));
                synced_screenshots.clear();
            }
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
steering::Session& Viewer::session() {
    return *impl_->session;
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

// viewer.hpp — the live view of a running simulation (thesis §4.1): the simulator runs in its own
// thread (Simulator::start_thread), the viewer's loop in the thread that owns the window.
//
// They share only the data model and command queues. Once per frame the viewer
//   1. turns input (Input: mouse/keyboard or a dummy) into camera moves, simulator commands
//      (pause, single step, reset, switch data set) and render commands;
//   2. processes its own RenderQueue (commands from any thread);
//   3. asks the simulator for a snapshot: a Read command that runs between iterations, after the
//      simulator brought its host attributes up to date (Simulator::before_commands), and marks a
//      new generation; when one arrived, uploads the active data set (Renderer::upload, under the
//      attributes' locks) — the only O(N) CPU work, and not more often than min_snapshot_interval;
//   4. renders, draws the overlay (FPS, steps/s, messages) and presents or writes screenshots.
//
// Steering (issue 15, docs/viewer.md "Steering"): phrases from the console, a script or speech
// go to a steering::Session; its replies become overlay messages, and the commands only the
// front end can carry out — visualize, the pointer modes (camera modes, push, move boundary,
// fine tune), gravity following the camera and its freeze, help, exit — are carried out here,
// each frame, with the tracked body the input feeds (libcompute/steering/pointer.hpp).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "libcompute/runtime/simulator/simulator.hpp"
#include "viewer/camera.hpp"
#include "viewer/input.hpp"
#include "viewer/render_commands.hpp"
#include "viewer/render_settings.hpp"
#include "viewer/renderer.hpp"
#include "viewer/window.hpp"

namespace viper::steering {
class Session;
}

namespace viper::viewer {

// How strongly the pointer acts (§6.4, §6.5).
struct PointerSettings {
    // Push: the external force per unit of arm extent, in units of the mean body's weight
    // m |g| (at least m · 1 m/s² without gravity): the rest pose's arm (0.36) pushes with
    // about 0.36 of the weight times this.
    double push_weights = 3.0;
    // Move boundary: the boundary moves this fraction of the scene's radius per unit of the
    // hands' movement; the spring (pointer.hpp) pulls it there.
    double boundary_scale = 1.0;
    // Fine tune: a parameter changes by this fraction of its value (1 for a zero value) per unit
    // of hand movement; an attribute by this many units.
    double fine_tune_fraction = 1.0;
};

struct ViewerOptions {
    RenderSettings settings;
    std::uint64_t frames = 0;      // stop after this many frames; 0: until the window closes
    std::string screenshot;        // PNG of the last frame (headless runs), empty: none
    bool start_simulation = true;  // submit Start once the first snapshot is drawn
    bool present = true;           // copy frames to the window (false: offscreen only)
    int width = 0, height = 0;     // image size; 0: the window's framebuffer size
    std::optional<Camera> camera;  // else fit_camera(the scene box)
    // Snapshots are commands for the simulator (commands::Read): each costs it a device → host
    // copy, so the viewer asks at most this often.
    std::chrono::milliseconds min_snapshot_interval{33};
    std::chrono::seconds snapshot_timeout{120};  // for the first and the last frame
    // The steering session (it must outlive the viewer); none: the viewer makes its own.
    steering::Session* session = nullptr;
    PointerSettings pointer;
    bool echo_messages = false;  // every overlay message also to std::cerr ("viewer: ...")
};

struct ViewerStats {
    std::uint64_t frames = 0;
    std::uint64_t uploads = 0;
    double frames_per_second = 0;  // over the last second
    double steps_per_second = 0;   // simulator iterations, same window
};

class Viewer {
  public:
    Viewer(Window& window, Simulator& simulator, Input& input, ViewerOptions options = {});
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;

    // Any thread: processed at the start of the next frame.
    void submit(RenderCommand command);
    // The steering session the viewer submits phrases to.
    steering::Session& session();
    // The loop (in the window's thread) until the window closes, quit is asked for or the frame
    // count is reached. Rethrows a failure of the simulator thread.
    void run();

    const ViewerStats& stats() const;
    const Camera& camera() const;
    const RenderSettings& settings() const;
    Renderer& renderer();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace viper::viewer

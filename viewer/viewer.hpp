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

namespace viper::viewer {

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

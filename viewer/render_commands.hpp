// render_commands.hpp — commands to the renderer (thesis §4.1): "the core modules can issue new
// commands to the renderer, which are temporarily stored in a synchronized queue. Then, usually
// once per frame, the renderer processes all elements currently in the queue." Only the render
// thread changes the renderer's state; any thread may push.
#pragma once

#include <mutex>
#include <string>
#include <variant>
#include <vector>

#include "viewer/camera.hpp"
#include "viewer/render_settings.hpp"

namespace viper::viewer {

namespace render_commands {
struct SetEffect {
    std::string name;  // render_settings.hpp kEffectNames
    bool enabled = true;
};
struct ToggleEffect {
    std::string name;
};
struct SetColouring {
    Colouring colouring;  // empty attribute: material colour
};
struct SetCamera {
    Camera camera;
};
struct Screenshot {
    std::string path;  // PNG of the next frame
};
struct ShowMessage {
    std::string text;  // shown in the overlay for a few seconds
};
}  // namespace render_commands

using RenderCommand = std::variant<render_commands::SetEffect, render_commands::ToggleEffect,
                                   render_commands::SetColouring, render_commands::SetCamera,
                                   render_commands::Screenshot, render_commands::ShowMessage>;

class RenderQueue {
  public:
    void push(RenderCommand command);
    std::vector<RenderCommand> drain();  // everything pending, oldest first

  private:
    std::mutex mutex_;
    std::vector<RenderCommand> pending_;
};

}  // namespace viper::viewer

// window.hpp — a GLFW window with an OpenGL 3.3 core context (loaded with GLEW), visible for
// `viper view` or hidden for headless rendering under Xvfb (docs/viewer.md).
#pragma once

#include <string>

struct GLFWwindow;

namespace viper::viewer {

struct WindowOptions {
    int width = 1280;
    int height = 720;
    std::string title = "viper";
    bool visible = true;  // false: nothing is shown; render offscreen and read pixels back
};

// The largest window this display and its OpenGL draw: the GL limits GL_MAX_VIEWPORT_DIMS,
// GL_MAX_TEXTURE_SIZE and GL_MAX_RENDERBUFFER_SIZE (the renderer draws into textures and
// renderbuffers of the window's size), queried once with a hidden 1×1 window, and for a visible
// window also the screen (the primary monitor's current mode). Error without a display.
struct WindowSizeLimit {
    int width = 0;
    int height = 0;
    std::string reasons;  // "GL_MAX_VIEWPORT_DIMS 16384×16384, GL_MAX_TEXTURE_SIZE 16384, ..."
};
WindowSizeLimit window_size_limit(bool visible);
// Error when `options` asks for more than window_size_limit, naming the size asked for, the
// limit and where it comes from (the window system would otherwise fail with a raw X error).
void check_window_size(const WindowOptions& options);

class Window {
  public:
    // Error naming the reason (no display: "run under xvfb-run or set DISPLAY"; no OpenGL 3.3;
    // a size beyond window_size_limit).
    explicit Window(const WindowOptions& options);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    bool should_close() const;
    void request_close();
    void poll_events();
    void swap_buffers();
    int framebuffer_width() const;
    int framebuffer_height() const;
    // "llvmpipe (LLVM 15.0.6, 256 bits)", the GL_RENDERER string.
    std::string renderer_name() const;
    GLFWwindow* native() const { return window_; }

  private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace viper::viewer

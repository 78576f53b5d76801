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

class Window {
  public:
    // Error naming the reason (no display: "run under xvfb-run or set DISPLAY"; no OpenGL 3.3).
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

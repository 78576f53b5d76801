#include "viewer/window.hpp"

#include "viewer/detail/gl.hpp"  // before GLFW, which must not include a GL header first

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <optional>

#include "libcompute/runtime/error.hpp"

namespace viper::viewer {

namespace {

std::string& last_glfw_error() {
    static std::string message;
    return message;
}

void record_glfw_error(int code, const char* description) {
    last_glfw_error() = "GLFW error " + std::to_string(code) + ": " + description;
}

// GLFW is initialised once per process and terminated at exit: terminating and re-initialising
// it per window is slow and leaks inside some X libraries.
void initialise_glfw() {
    static std::once_flag once;
    static bool ok = false;
    std::call_once(once, [] {
        glfwSetErrorCallback(record_glfw_error);
        ok = glfwInit() == GLFW_TRUE;
        if (ok)
            std::atexit(glfwTerminate);
    });
    if (!ok) {
        const char* display = std::getenv("DISPLAY");
        throw Error("cannot open a window (" + last_glfw_error() + "); DISPLAY is " +
                    (display ? "'" + std::string(display) + "'" : std::string("not set")) +
                    ": run under `xvfb-run -a` for headless rendering");
    }
}

void set_context_hints(bool visible) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
}

// The OpenGL limits on a framebuffer's size, from a hidden 1×1 window with the viewer's context
// (the limits belong to the implementation, not to a window); once per process.
const WindowSizeLimit& gl_size_limit() {
    static std::mutex mutex;
    static std::optional<WindowSizeLimit> limit;
    const std::lock_guard lock(mutex);
    if (limit)
        return *limit;
    initialise_glfw();
    set_context_hints(false);
    GLFWwindow* previous = glfwGetCurrentContext();
    GLFWwindow* probe = glfwCreateWindow(1, 1, "viper size probe", nullptr, nullptr);
    if (!probe)
        throw Error("cannot create an OpenGL 3.3 core window (" + last_glfw_error() + ")");
    glfwMakeContextCurrent(probe);
    GLint viewport[2] = {0, 0};
    GLint texture = 0, renderbuffer = 0;
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string renderer_name = renderer ? renderer : "unknown renderer";
    glfwMakeContextCurrent(previous);
    glfwDestroyWindow(probe);
    WindowSizeLimit found;
    found.width = std::min({viewport[0], texture, renderbuffer});
    found.height = std::min({viewport[1], texture, renderbuffer});
    found.reasons = "GL_MAX_VIEWPORT_DIMS " + std::to_string(viewport[0]) + "×" +
                    std::to_string(viewport[1]) + ", GL_MAX_TEXTURE_SIZE " +
                    std::to_string(texture) + ", GL_MAX_RENDERBUFFER_SIZE " +
                    std::to_string(renderbuffer) + " of " + renderer_name;
    // X11 addresses window pixels with 16-bit signed coordinates.
    constexpr int kLargestX11Window = 32767;
    if (found.width > kLargestX11Window || found.height > kLargestX11Window) {
        found.width = std::min(found.width, kLargestX11Window);
        found.height = std::min(found.height, kLargestX11Window);
        found.reasons += "; X11 windows are at most 32767 pixels wide and high";
    }
    limit = found;
    return *limit;
}

}  // namespace

WindowSizeLimit window_size_limit(bool visible) {
    WindowSizeLimit limit = gl_size_limit();
    if (!visible)
        return limit;
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (mode) {
        limit.width = std::min(limit.width, mode->width);
        limit.height = std::min(limit.height, mode->height);
        limit.reasons +=
            "; the screen is " + std::to_string(mode->width) + "×" + std::to_string(mode->height);
    }
    return limit;
}

void check_window_size(const WindowOptions& options) {
    const std::string asked = std::to_string(options.width) + "×" + std::to_string(options.height);
    if (options.width <= 0 || options.height <= 0)
        throw Error("window size " + asked + " is empty");
    const WindowSizeLimit limit = window_size_limit(options.visible);
    if (options.width > limit.width || options.height > limit.height)
        throw Error("window size " + asked + " is larger than this display draws: at most " +
                    std::to_string(limit.width) + "×" + std::to_string(limit.height) + " (" +
                    limit.reasons + ")");
}

Window::Window(const WindowOptions& options) {
    check_window_size(options);
    set_context_hints(options.visible);
    window_ =
        glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window_)
        throw Error("cannot create an OpenGL 3.3 core window (" + last_glfw_error() + ")");
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(options.visible ? 1 : 0);
    glewExperimental = GL_TRUE;
    const GLenum status = glewInit();
    if (status != GLEW_OK) {
        glfwDestroyWindow(window_);
        throw Error(std::string("GLEW cannot load OpenGL: ") +
                    reinterpret_cast<const char*>(glewGetErrorString(status)));
    }
    while (glGetError() != GL_NO_ERROR) {
        // glewInit can leave GL_INVALID_ENUM behind on core profiles; it means nothing.
    }
}

Window::~Window() {
    if (window_)
        glfwDestroyWindow(window_);
}

bool Window::should_close() const {
    return glfwWindowShouldClose(window_) == GLFW_TRUE;
}
void Window::request_close() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}
void Window::poll_events() {
    glfwPollEvents();
}
void Window::swap_buffers() {
    glfwSwapBuffers(window_);
}
int Window::framebuffer_width() const {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    return width;
}
int Window::framebuffer_height() const {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    return height;
}
std::string Window::renderer_name() const {
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return name ? name : "unknown";
}

}  // namespace viper::viewer

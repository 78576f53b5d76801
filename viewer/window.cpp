#include "viewer/window.hpp"

#include "viewer/detail/gl.hpp"  // before GLFW, which must not include a GL header first

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <mutex>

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

}  // namespace

Window::Window(const WindowOptions& options) {
    if (options.width <= 0 || options.height <= 0)
        throw Error("window size " + std::to_string(options.width) + "×" +
                    std::to_string(options.height) + " is empty");
    initialise_glfw();
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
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

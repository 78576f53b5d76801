// viewer_fixture.hpp — one hidden window (OpenGL 3.3 core context) and renderer shared by the
// viewer tests of this executable, and helpers to build small scenes and to read pixels.
//
// The tests run under Xvfb with Mesa's llvmpipe (tests/viewer/with_xvfb.sh starts it).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

#include "libcompute/runtime/data/data_set.hpp"
#include "viewer/renderer.hpp"
#include "viewer/window.hpp"

namespace viper::testing {

// Mesa's llvmpipe keeps two small objects per process that it never frees and whose allocating
// frames LeakSanitizer cannot unwind (no frame pointers), so lsan_suppressions.txt cannot name
// them. They are allocated when the context, the shaders and the first frame are set up: only
// that setup (and one warm-up frame of an empty scene) runs with leak tracking off; everything
// the tests do afterwards is checked.
struct UntrackedAllocations {
#if defined(__SANITIZE_ADDRESS__)
    UntrackedAllocations() {
        __lsan_disable();
    }
    ~UntrackedAllocations() {
        __lsan_enable();
    }
#else
    UntrackedAllocations() {}  // user-provided: a scope guard, not an unused variable
    ~UntrackedAllocations() {}
#endif
};

struct GlFixture {
    viewer::Window window{{.width = 64, .height = 64, .title = "viper tests", .visible = false}};
    viewer::Renderer renderer;

    GlFixture() {
        viewer::RenderSettings settings;
        settings.effects = viewer::parse_effects("all");
        renderer.upload(DataSet("warm-up"), settings);
        renderer.render(viewer::Camera{}, settings, 8, 8);
        renderer.read_image();
        renderer.read_depth();
    }
};

inline GlFixture& gl_fixture() {
    static GlFixture fixture = [] {
        const UntrackedAllocations untracked;
        return GlFixture();
    }();
    return fixture;
}

inline viewer::Window& test_window() {
    return gl_fixture().window;
}

inline viewer::Renderer& test_renderer() {
    return gl_fixture().renderer;
}

struct TestSphere {
    glm::vec3 centre;
    float radius;
    glm::vec3 velocity{0.f};
    float id = 0.f;
};

// A data set with a sphere group "spheres" (position, radius, velocity, id) and optionally the
// domain parameters and a plane group "walls".
inline DataSet make_scene(const std::vector<TestSphere>& spheres) {
    DataSet set("test");
    auto& group = set.add_group("spheres", ObjectType::Sphere, spheres.size());
    auto& position = group.add_attribute("position", ElementType::Float3, Float3{});
    auto& radius = group.add_attribute("radius", ElementType::Float, 0.5f);
    auto& velocity = group.add_attribute("velocity", ElementType::Float3, Float3{});
    auto& id = group.add_attribute("id", ElementType::Float, 0.f);
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const auto& s = spheres[i];
        position.set(i, Float3{s.centre.x, s.centre.y, s.centre.z});
        radius.set(i, s.radius);
        velocity.set(i, Float3{s.velocity.x, s.velocity.y, s.velocity.z});
        id.set(i, s.id);
    }
    return set;
}

inline void add_domain(DataSet& set, const glm::vec3& lo, const glm::vec3& hi) {
    set.parameters().add("domain_min", Float3{lo.x, lo.y, lo.z});
    set.parameters().add("domain_max", Float3{hi.x, hi.y, hi.z});
}

inline void add_wall(DataSet& set, const glm::vec3& point, const glm::vec3& normal) {
    if (!set.has_group("walls")) {
        auto& walls = set.add_group("walls", ObjectType::Plane);
        walls.add_attribute("point", ElementType::Float3, Float3{});
        walls.add_attribute("normal", ElementType::Float3, Float3{0, 1, 0});
    }
    auto& walls = set.group("walls");
    const auto index = walls.add_objects(1);
    walls.attribute("point").set(index, Float3{point.x, point.y, point.z});
    walls.attribute("normal").set(index, Float3{normal.x, normal.y, normal.z});
}

// The renderer's defaults (a named object: GCC 12 warns about braced temporaries here).
inline const viewer::RenderSettings& default_settings() {
    static const viewer::RenderSettings settings;
    return settings;
}

// Settings with every effect off and plain white light from the camera's side, so a body's
// colour is its albedo times a scalar (hue preserved).
inline viewer::RenderSettings plain_settings() {
    viewer::RenderSettings settings;
    settings.effects = viewer::parse_effects("none");
    settings.lights = {{{0.f, 0.f, -1.f}, {0.7f, 0.7f, 0.7f}}};
    settings.ambient = 0.3f;
    settings.background = {0.f, 0.f, 0.f};
    return settings;
}

// Pixel (x, y) (top left origin, pixel centre) → world-space ray of the camera.
struct Ray {
    glm::vec3 origin, direction;
};
inline Ray pixel_ray(const viewer::Camera& camera, int width, int height, int x, int y) {
    const glm::mat4 inverse =
        glm::inverse(viewer::projection_matrix(camera, float(width) / float(height)) *
                     viewer::view_matrix(camera));
    const float nx = (float(x) + 0.5f) / float(width) * 2.f - 1.f;
    const float ny = 1.f - (float(y) + 0.5f) / float(height) * 2.f;
    glm::vec4 near = inverse * glm::vec4(nx, ny, -1.f, 1.f);
    glm::vec4 far = inverse * glm::vec4(nx, ny, 1.f, 1.f);
    const glm::vec3 a = glm::vec3(near) / near.w, b = glm::vec3(far) / far.w;
    return {viewer::camera_eye(camera), glm::normalize(b - a)};
}

// The pixel a world point projects to (top left origin).
inline glm::ivec2 project_to_pixel(const viewer::Camera& camera, int width, int height,
                                   const glm::vec3& world) {
    const glm::vec4 clip = viewer::projection_matrix(camera, float(width) / float(height)) *
                           viewer::view_matrix(camera) * glm::vec4(world, 1.f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {int(std::floor((ndc.x * 0.5f + 0.5f) * float(width))),
            int(std::floor((0.5f - ndc.y * 0.5f) * float(height)))};
}

inline std::size_t covered_pixels(const std::vector<float>& depth) {
    std::size_t covered = 0;
    for (float d : depth)
        covered += d < 1.f;
    return covered;
}

}  // namespace viper::testing

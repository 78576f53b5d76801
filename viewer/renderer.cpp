#include "viewer/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "libcompute/runtime/error.hpp"
#include "viewer/detail/bitmap_font.hpp"
#include "viewer/detail/gl.hpp"
#include "viewer/detail/gl_program.hpp"
#include "viewer/detail/gl_textures.hpp"
#include "viewer/fluid_renderer.hpp"
#include "viewer/sky_box.hpp"

namespace viper::viewer {

using detail::Program;

namespace {

// Vertex attribute locations of sphere.vert and plane.vert.
constexpr GLuint kPosition = 0, kRadius = 1, kOrientation = 2, kValue = 3, kHalfLength = 4,
                 kSelected = 5, kHalfExtents = 6;
constexpr GLuint kPoint = 0, kNormal = 1;

struct Buffer {
    GLuint id = 0;
    std::size_t capacity = 0;  // bytes allocated on the GL side
};

// Uploads an attribute's storage (a view's base storage) as it is: Float3 keeps its 16-byte
// layout, so no element is touched on the CPU. Returns the bytes copied.
std::size_t upload_attribute(Buffer& buffer, const Attribute& attribute) {
    const auto lock = attribute.lock();
    const std::size_t bytes = attribute.byte_size();
    if (buffer.id == 0)
        glGenBuffers(1, &buffer.id);
    glBindBuffer(GL_ARRAY_BUFFER, buffer.id);
    if (bytes > buffer.capacity || buffer.capacity == 0) {
        // At least 16 bytes, never empty; the data is copied separately (it may be shorter).
        buffer.capacity = std::max<std::size_t>(bytes, 16);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(buffer.capacity), nullptr, GL_DYNAMIC_DRAW);
    }
    if (bytes > 0) {
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(bytes), attribute.bytes());
    }
    return bytes;
}

void delete_buffer(Buffer& buffer) {
    if (buffer.id)
        glDeleteBuffers(1, &buffer.id);
    buffer = {};
}

const Attribute* find_attribute(const ObjectGroup& group, const std::string& name,
                                ElementType type) {
    if (!group.has_attribute(name))
        return nullptr;
    const Attribute& attribute = group.attribute(name);
    return attribute.type() == type ? &attribute : nullptr;
}

enum class BodyKind { Sphere, Capsule, Cylinder, Box };

// Spheres, capsules and cylinders: one point each, drawn by the impostor programs of their kind.
struct SphereBatch {
    BodyKind kind = BodyKind::Sphere;
    bool sink = false;  // drawn in the sink material
    GLuint vao = 0;
    Buffer position, radius, orientation, value, half_length, selected, half_extents;
    GLsizei count = 0;
    bool has_radius = false, has_orientation = false, has_half_length = false;
    bool has_selection = false, has_half_extents = false;
    int value_components = 0;  // 0: not coloured
    // SPH particles with the fluid parameters: drawn by the FluidRenderer (effect "fluid").
    bool fluid = false;
    float smoothing_length = 0.f, particle_volume = 0.f;
    glm::vec3 lo{0.f}, hi{0.f};  // bounds of the centres
};

// LabSphere wedges: three corners each.
struct WedgeBatch {
    GLuint vao = 0;
    Buffer a, b, c;
    GLsizei count = 0;
};

struct PlaneBatch {
    GLuint vao = 0;
    Buffer point, normal;
    GLsizei count = 0;
};

using detail::check_framebuffer;
using detail::make_texture;

// The G-buffer (thesis §4.2) and the image it is composed into; both share one depth texture so
// the transparent planes are depth tested against the ray-cast surfaces.
struct Targets {
    int width = 0, height = 0;
    GLuint gbuffer = 0, position = 0, normal = 0, surface = 0, depth = 0;
    GLuint image = 0, colour = 0;
    // Ambient occlusion: raw, blurred horizontally, blurred both ways.
    std::array<GLuint, 3> occlusion{}, occlusion_target{};
    // Selection: depth of the selected objects alone; halo raw, blurred once, blurred twice.
    GLuint selection_depth = 0, selection_target = 0;
    std::array<GLuint, 3> halo{}, halo_target{};

    void resize(int w, int h) {
        if (w == width && h == height)
            return;
        release();
        width = w;
        height = h;
        position = make_texture(GL_RGBA32F, w, h, GL_RGBA, GL_FLOAT);
        normal = make_texture(GL_RGBA16F, w, h, GL_RGBA, GL_FLOAT);
        surface = make_texture(GL_RGBA16F, w, h, GL_RGBA, GL_FLOAT);
        depth = make_texture(GL_DEPTH_COMPONENT32F, w, h, GL_DEPTH_COMPONENT, GL_FLOAT);
        colour = make_texture(GL_RGBA8, w, h, GL_RGBA, GL_UNSIGNED_BYTE);
        glGenFramebuffers(1, &gbuffer);
        glBindFramebuffer(GL_FRAMEBUFFER, gbuffer);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, position, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, normal, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, surface, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
        const GLenum buffers[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1,
                                   GL_COLOR_ATTACHMENT2};
        glDrawBuffers(3, buffers);
        check_framebuffer("G-buffer");
        glGenFramebuffers(1, &image);
        glBindFramebuffer(GL_FRAMEBUFFER, image);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
        check_framebuffer("image");
        for (int i = 0; i < 3; ++i) {
            occlusion[i] = make_texture(GL_R8, w, h, GL_RED, GL_UNSIGNED_BYTE);
            glGenFramebuffers(1, &occlusion_target[i]);
            glBindFramebuffer(GL_FRAMEBUFFER, occlusion_target[i]);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                                   occlusion[i], 0);
            check_framebuffer("ambient occlusion");
            halo[i] = make_texture(GL_R8, w, h, GL_RED, GL_UNSIGNED_BYTE);
            glGenFramebuffers(1, &halo_target[i]);
            glBindFramebuffer(GL_FRAMEBUFFER, halo_target[i]);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, halo[i], 0);
            check_framebuffer("halo");
        }
        selection_depth = make_texture(GL_DEPTH_COMPONENT32F, w, h, GL_DEPTH_COMPONENT, GL_FLOAT);
        glGenFramebuffers(1, &selection_target);
        glBindFramebuffer(GL_FRAMEBUFFER, selection_target);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, selection_depth,
                               0);
        glDrawBuffer(GL_NONE);
        check_framebuffer("selection");
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    void release() {
        if (!width)
            return;
        const GLuint textures[5] = {position, normal, surface, depth, colour};
        glDeleteTextures(5, textures);
        glDeleteFramebuffers(1, &gbuffer);
        glDeleteFramebuffers(1, &image);
        glDeleteTextures(3, occlusion.data());
        glDeleteFramebuffers(3, occlusion_target.data());
        glDeleteTextures(3, halo.data());
        glDeleteFramebuffers(3, halo_target.data());
        glDeleteTextures(1, &selection_depth);
        glDeleteFramebuffers(1, &selection_target);
        width = height = 0;
    }
};

// One depth map per light, aimed orthographically along the light over the scene box.
struct ShadowMaps {
    int size = 0;
    std::array<GLuint, 2> framebuffer{}, depth{};

    void resize(int s) {
        if (s == size)
            return;
        release();
        size = s;
        for (int i = 0; i < 2; ++i) {
            depth[i] = make_texture(GL_DEPTH_COMPONENT32F, s, s, GL_DEPTH_COMPONENT, GL_FLOAT);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
            glGenFramebuffers(1, &framebuffer[i]);
            glBindFramebuffer(GL_FRAMEBUFFER, framebuffer[i]);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth[i], 0);
            glDrawBuffer(GL_NONE);
            glReadBuffer(GL_NONE);
            check_framebuffer("shadow map");
        }
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    void release() {
        if (!size)
            return;
        glDeleteTextures(2, depth.data());
        glDeleteFramebuffers(2, framebuffer.data());
        size = 0;
    }
};

struct View {
    glm::mat4 view_projection;
    glm::vec3 eye, forward, up;
    bool orthographic;
};

}  // namespace

struct Renderer::Impl {
    Program sphere_gbuffer{"sphere G-buffer",
                           {{GL_VERTEX_SHADER, "sphere.vert"},
                            {GL_GEOMETRY_SHADER, "sphere.geom"},
                            {GL_FRAGMENT_SHADER, "sphere.frag"}}};
    Program sphere_depth{"sphere shadow depth",
                         {{GL_VERTEX_SHADER, "sphere.vert"},
                          {GL_GEOMETRY_SHADER, "sphere.geom"},
                          {GL_FRAGMENT_SHADER, "sphere.frag"}},
                         "#define DEPTH_ONLY"};
    Program capsule_gbuffer{"capsule G-buffer",
                            {{GL_VERTEX_SHADER, "capsule.vert"},
                             {GL_GEOMETRY_SHADER, "capsule.geom"},
                             {GL_FRAGMENT_SHADER, "capsule.frag"}}};
    Program capsule_depth{"capsule shadow depth",
                          {{GL_VERTEX_SHADER, "capsule.vert"},
                           {GL_GEOMETRY_SHADER, "capsule.geom"},
                           {GL_FRAGMENT_SHADER, "capsule.frag"}},
                          "#define DEPTH_ONLY"};
    Program cylinder_gbuffer{"cylinder G-buffer",
                             {{GL_VERTEX_SHADER, "capsule.vert"},
                              {GL_GEOMETRY_SHADER, "capsule.geom"},
                              {GL_FRAGMENT_SHADER, "capsule.frag"}},
                             "#define CYLINDER"};
    Program cylinder_depth{"cylinder shadow depth",
                           {{GL_VERTEX_SHADER, "capsule.vert"},
                            {GL_GEOMETRY_SHADER, "capsule.geom"},
                            {GL_FRAGMENT_SHADER, "capsule.frag"}},
                           "#define CYLINDER\n#define DEPTH_ONLY"};
    Program box_gbuffer{"box G-buffer",
                        {{GL_VERTEX_SHADER, "box.vert"},
                         {GL_GEOMETRY_SHADER, "box.geom"},
                         {GL_FRAGMENT_SHADER, "box.frag"}}};
    Program box_depth{"box shadow depth",
                      {{GL_VERTEX_SHADER, "box.vert"},
                       {GL_GEOMETRY_SHADER, "box.geom"},
                       {GL_FRAGMENT_SHADER, "box.frag"}},
                      "#define DEPTH_ONLY"};
    Program wedge_gbuffer{"wedge G-buffer",
                          {{GL_VERTEX_SHADER, "wedge.vert"},
                           {GL_GEOMETRY_SHADER, "wedge.geom"},
                           {GL_FRAGMENT_SHADER, "wedge.frag"}}};
    Program wedge_depth{"wedge shadow depth",
                        {{GL_VERTEX_SHADER, "wedge.vert"},
                         {GL_GEOMETRY_SHADER, "wedge.geom"},
                         {GL_FRAGMENT_SHADER, "wedge.frag"}},
                        "#define DEPTH_ONLY"};
    Program lighting{
        "deferred lighting",
        {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "lighting.frag"}}};
    Program planes{"planes",
                   {{GL_VERTEX_SHADER, "plane.vert"},
                    {GL_GEOMETRY_SHADER, "plane.geom"},
                    {GL_FRAGMENT_SHADER, "plane.frag"}}};
    Program ssao{"ambient occlusion",
                 {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "ssao.frag"}}};
    Program blur{"separable blur",
                 {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "blur.frag"}}};
    Program halo{"selection halo",
                 {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "halo.frag"}}};
    Program stereo{"stereo composition",
                   {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "stereo.frag"}}};
    Program text{"text overlay",
                 {{GL_VERTEX_SHADER, "text.vert"}, {GL_FRAGMENT_SHADER, "text.frag"}}};

    std::map<std::string, SphereBatch, std::less<>> spheres;
    std::map<std::string, PlaneBatch, std::less<>> walls;
    std::map<std::string, WedgeBatch, std::less<>> wedges;
    glm::vec3 boundary_centre{0.f};
    float boundary_radius = 0.f;  // the double-sphere boundary's outer radius, 0: none
    Targets targets;
    ShadowMaps shadows;
    SkyBox sky;  // RenderSettings::sky_box, on texture unit 8 while rendering
    GLuint empty_vao = 0, text_vao = 0, font = 0, noise = 0;
    std::array<GLuint, 2> eyes{};  // the left and right eye images (stereo)
    int eyes_width = 0, eyes_height = 0;
    std::array<glm::vec3, 16> ssao_kernel{};
    Buffer text_vertices;
    std::optional<SceneBox> box;
    SceneBox fallback_box;
    float max_radius = 0.f;
    bool any_selection = false;  // a drawn group has the selection attribute
    RenderStats stats;
    FluidRenderer fluid;

    Impl() {
        glGenVertexArrays(1, &empty_vao);
        glGenVertexArrays(1, &text_vao);
        make_font();
        make_ssao_samples();
    }
    ~Impl() {
        for (auto& [name, batch] : spheres)
            release(batch);
        for (auto& [name, batch] : walls)
            release(batch);
        for (auto& [name, batch] : wedges)
            release(batch);
        targets.release();
        shadows.release();
        delete_buffer(text_vertices);
        glDeleteVertexArrays(1, &empty_vao);
        glDeleteVertexArrays(1, &text_vao);
        glDeleteTextures(1, &font);
        glDeleteTextures(1, &noise);
        glDeleteTextures(2, eyes.data());
    }

    // Stereo (§4.6): each eye rendered whole, copied aside, then composed into the image.
    void render_stereo(const Camera& camera, const RenderSettings& settings, int width,
                       int height) {
        if (eyes_width != width || eyes_height != height) {
            glDeleteTextures(2, eyes.data());
            for (auto& eye : eyes) {
                eye = make_texture(GL_RGBA8, width, height, GL_RGBA, GL_UNSIGNED_BYTE);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            }
            eyes_width = width;
            eyes_height = height;
        }
        const float separation =
            settings.eye_separation > 0.f ? settings.eye_separation : camera.distance / 30.f;
        const glm::vec3 forward = camera_forward(camera);
        const glm::vec3 side = glm::normalize(glm::cross(forward, glm::vec3(0.f, 1.f, 0.f)));
        for (int i = 0; i < 2; ++i) {
            Camera eye = camera;  // parallel cameras: eye and target move together
            eye.target += (i == 0 ? -0.5f : 0.5f) * separation * side;
            render_mono(eye, settings, width, height);
            glBindFramebuffer(GL_READ_FRAMEBUFFER, targets.image);
            glBindTexture(GL_TEXTURE_2D, eyes[i]);
            glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, width, height);
        }
        glBindFramebuffer(GL_FRAMEBUFFER, targets.image);
        glViewport(0, 0, width, height);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        stereo.use();
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, eyes[0]);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, eyes[1]);
        stereo.set("left_eye", 0);
        stereo.set("right_eye", 1);
        stereo.set("mode", settings.stereo == StereoMode::SideBySide  ? 1
                           : settings.stereo == StereoMode::TopBottom ? 2
                                                                      : 3);
        glBindVertexArray(empty_vao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glActiveTexture(GL_TEXTURE0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }

    // The SSAO kernel (16 points in the unit hemisphere z > 0, scaled toward the centre so near
    // occluders count more) and a 4 × 4 texture of random rotations; fixed seed, so frames are
    // reproducible.
    void make_ssao_samples() {
        std::uint32_t state = 12345u;
        const auto uniform = [&state] {
            state = state * 1664525u + 1013904223u;  // LCG (Numerical Recipes)
            return float(state >> 8) / float(1u << 24);
        };
        for (std::size_t i = 0; i < ssao_kernel.size(); ++i) {
            glm::vec3 v{uniform() * 2.f - 1.f, uniform() * 2.f - 1.f, uniform()};
            v = glm::normalize(v + glm::vec3(0.f, 0.f, 0.05f)) * uniform();
            const float scale = float(i) / float(ssao_kernel.size());
            ssao_kernel[i] = v * (0.1f + 0.9f * scale * scale);
        }
        std::array<float, 16 * 4> texels{};
        for (std::size_t i = 0; i < 16; ++i) {
            const float angle = 6.2831853f * uniform();
            texels[i * 4] = std::cos(angle);
            texels[i * 4 + 1] = std::sin(angle);
        }
        noise = make_texture(GL_RGBA16F, 4, 4, GL_RGBA, GL_FLOAT);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_FLOAT, texels.data());
    }

    // SSAO into occlusion[0], then the separable blur: horizontal into [1], vertical into [2].
    void ambient_occlusion(const View& view, const RenderSettings& settings) {
        glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        glBindVertexArray(empty_vao);
        glBindFramebuffer(GL_FRAMEBUFFER, targets.occlusion_target[0]);
        glViewport(0, 0, targets.width, targets.height);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, targets.position);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, targets.normal);
        glActiveTexture(GL_TEXTURE2);
        glBindTexture(GL_TEXTURE_2D, noise);
        ssao.use();
        ssao.set("g_position", 0);
        ssao.set("g_normal", 1);
        ssao.set("noise", 2);
        ssao.set("kernel", ssao_kernel.data(), int(ssao_kernel.size()));
        ssao.set("view_projection", view.view_projection);
        ssao.set("eye_position", view.eye);
        const float radius = settings.ssao_radius > 0.f ? settings.ssao_radius
                             : max_radius > 0.f         ? max_radius
                                                        : settings.default_radius;
        ssao.set("radius", radius);
        ssao.set("image_size", glm::vec2(targets.width, targets.height));
        glDrawArrays(GL_TRIANGLES, 0, 3);
        separable_blur(targets.occlusion[0], targets.occlusion_target[1], targets.occlusion[1],
                       targets.occlusion_target[2]);
    }

    // The selected objects' depth, then the halo search, then the separable blur (§4.4).
    void selection_halo(const View& view, const RenderSettings& settings) {
        glBindFramebuffer(GL_FRAMEBUFFER, targets.selection_target);
        glViewport(0, 0, targets.width, targets.height);
        glEnable(GL_DEPTH_TEST);
        glDepthMask(GL_TRUE);
        glClear(GL_DEPTH_BUFFER_BIT);
        const std::size_t drawn = stats.spheres;
        draw_spheres(true, settings, view, true);
        stats.spheres = drawn;
        glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        glBindVertexArray(empty_vao);
        glBindFramebuffer(GL_FRAMEBUFFER, targets.halo_target[0]);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, targets.depth);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, targets.selection_depth);
        halo.use();
        halo.set("scene_depth", 0);
        halo.set("selection_depth", 1);
        const int radius = std::max(1, settings.halo_radius);
        halo.set("search_radius", radius);
        halo.set("search_step", std::max(1, radius / 6));
        glDrawArrays(GL_TRIANGLES, 0, 3);
        separable_blur(targets.halo[0], targets.halo_target[1], targets.halo[1],
                       targets.halo_target[2]);
    }

    void separable_blur(GLuint source, GLuint middle_target, GLuint middle, GLuint target) {
        blur.use();
        blur.set("source", 0);
        glActiveTexture(GL_TEXTURE0);
        glBindFramebuffer(GL_FRAMEBUFFER, middle_target);
        glBindTexture(GL_TEXTURE_2D, source);
        glUniform2i(glGetUniformLocation(blur.id(), "direction"), 1, 0);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindFramebuffer(GL_FRAMEBUFFER, target);
        glBindTexture(GL_TEXTURE_2D, middle);
        glUniform2i(glGetUniformLocation(blur.id(), "direction"), 0, 1);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }

    static void release(SphereBatch& batch) {
        delete_buffer(batch.position);
        delete_buffer(batch.radius);
        delete_buffer(batch.orientation);
        delete_buffer(batch.value);
        delete_buffer(batch.half_length);
        delete_buffer(batch.selected);
        delete_buffer(batch.half_extents);
        glDeleteVertexArrays(1, &batch.vao);
    }
    static void release(WedgeBatch& batch) {
        delete_buffer(batch.a);
        delete_buffer(batch.b);
        delete_buffer(batch.c);
        glDeleteVertexArrays(1, &batch.vao);
    }
    static void release(PlaneBatch& batch) {
        delete_buffer(batch.point);
        delete_buffer(batch.normal);
        glDeleteVertexArrays(1, &batch.vao);
    }

    // The font atlas: 16 × 6 cells of 6 × 8 texels for the characters 32..127.
    void make_font() {
        constexpr int cell_w = detail::kGlyphWidth + 1, cell_h = detail::kGlyphHeight + 1;
        constexpr int width = 16 * cell_w, height = 6 * cell_h;
        std::vector<std::uint8_t> texels(width * height, 0);
        for (int c = 32; c < 128; ++c) {
            const auto rows = detail::glyph(static_cast<char>(c));
            const int cx = (c - 32) % 16 * cell_w, cy = (c - 32) / 16 * cell_h;
            for (int y = 0; y < detail::kGlyphHeight; ++y)
                for (int x = 0; x < detail::kGlyphWidth; ++x)
                    if (rows[y] & (1 << (detail::kGlyphWidth - 1 - x)))
                        texels[(cy + y) * width + cx + x] = 255;
        }
        glGenTextures(1, &font);
        glBindTexture(GL_TEXTURE_2D, font);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE,
                     texels.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }

    void upload_bodies(const ObjectGroup& group, BodyKind kind, const RenderSettings& settings) {
        const Colouring& colouring = settings.colouring;
        const Attribute* position = find_attribute(group, "position", ElementType::Float3);
        if (!position)
            return;
        auto& batch = spheres[group.name()];
        batch.kind = kind;
        if (!batch.vao)
            glGenVertexArrays(1, &batch.vao);
        glBindVertexArray(batch.vao);
        std::size_t count = position->size();
        stats.uploaded_bytes += upload_attribute(batch.position, *position);
        glVertexAttribPointer(kPosition, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
        glEnableVertexAttribArray(kPosition);

        const Attribute* radius = find_attribute(group, "radius", ElementType::Float);
        batch.has_radius = radius != nullptr;
        if (radius) {
            count = std::min(count, radius->size());
            stats.uploaded_bytes += upload_attribute(batch.radius, *radius);
            glVertexAttribPointer(kRadius, 1, GL_FLOAT, GL_FALSE, 4, nullptr);
            glEnableVertexAttribArray(kRadius);
            if (!box) {
                const auto lock = radius->lock();
                for (float r : radius->values<float>())
                    max_radius = std::max(max_radius, r);
            }
        } else {
            glDisableVertexAttribArray(kRadius);
        }

        const Attribute* orientation =
            find_attribute(group, "orientation", ElementType::Quaternion);
        batch.has_orientation = orientation != nullptr;
        if (orientation) {
            count = std::min(count, orientation->size());
            stats.uploaded_bytes += upload_attribute(batch.orientation, *orientation);
            glVertexAttribPointer(kOrientation, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
            glEnableVertexAttribArray(kOrientation);
        } else {
            glDisableVertexAttribArray(kOrientation);
        }

        const Attribute* half_extents =
            kind == BodyKind::Box ? find_attribute(group, "half_extents", ElementType::Float3)
                                  : nullptr;
        batch.has_half_extents = half_extents != nullptr;
        if (half_extents) {
            count = std::min(count, half_extents->size());
            stats.uploaded_bytes += upload_attribute(batch.half_extents, *half_extents);
            glVertexAttribPointer(kHalfExtents, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
            glEnableVertexAttribArray(kHalfExtents);
        } else {
            glDisableVertexAttribArray(kHalfExtents);
        }
        const Attribute* half_length =
            kind == BodyKind::Sphere || kind == BodyKind::Box
                ? nullptr
                : find_attribute(group, "half_length", ElementType::Float);
        batch.has_half_length = half_length != nullptr;
        if (half_length) {
            count = std::min(count, half_length->size());
            stats.uploaded_bytes += upload_attribute(batch.half_length, *half_length);
            glVertexAttribPointer(kHalfLength, 1, GL_FLOAT, GL_FALSE, 4, nullptr);
            glEnableVertexAttribArray(kHalfLength);
        } else {
            glDisableVertexAttribArray(kHalfLength);
        }

        batch.has_selection = false;
        glDisableVertexAttribArray(kSelected);
        const std::string& selection = settings.selection_attribute;
        if (!selection.empty() && group.has_attribute(selection)) {
            const Attribute& selected = group.attribute(selection);
            if (component_count(selected.type()) == 1) {
                count = std::min(count, selected.size());
                stats.uploaded_bytes += upload_attribute(batch.selected, selected);
                const auto scalar = component_type(selected.type());
                const GLenum gl_type = scalar == ElementType::Int    ? GL_INT
                                       : scalar == ElementType::UInt ? GL_UNSIGNED_INT
                                                                     : GL_FLOAT;
                glVertexAttribPointer(kSelected, 1, gl_type, GL_FALSE, GLsizei(selected.stride()),
                                      reinterpret_cast<const void*>(selected.byte_offset()));
                glEnableVertexAttribArray(kSelected);
                batch.has_selection = true;
                any_selection = true;
            }
        }

        batch.value_components = 0;
        glDisableVertexAttribArray(kValue);
        if (!colouring.attribute.empty() && group.has_attribute(colouring.attribute)) {
            const Attribute& value = group.attribute(colouring.attribute);
            count = std::min(count, value.size());
            stats.uploaded_bytes += upload_attribute(batch.value, value);
            const auto components = GLint(component_count(value.type()));
            const auto offset = reinterpret_cast<const void*>(value.byte_offset());
            const auto stride = GLsizei(value.stride());
            const auto scalar = component_type(value.type());
            const GLenum gl_type = scalar == ElementType::Int    ? GL_INT
                                   : scalar == ElementType::UInt ? GL_UNSIGNED_INT
                                                                 : GL_FLOAT;
            glVertexAttribPointer(kValue, components, gl_type, GL_FALSE, stride, offset);
            glEnableVertexAttribArray(kValue);
            batch.value_components = components;
        }
        batch.count = GLsizei(count);
        glBindVertexArray(0);
    }

    void upload_wedges(const ObjectGroup& group) {
        const Attribute* corners[3] = {find_attribute(group, "corner_a", ElementType::Float3),
                                       find_attribute(group, "corner_b", ElementType::Float3),
                                       find_attribute(group, "corner_c", ElementType::Float3)};
        if (!corners[0] || !corners[1] || !corners[2])
            return;
        auto& batch = wedges[group.name()];
        if (!batch.vao)
            glGenVertexArrays(1, &batch.vao);
        glBindVertexArray(batch.vao);
        Buffer* buffers[3] = {&batch.a, &batch.b, &batch.c};
        std::size_t count = corners[0]->size();
        for (GLuint i = 0; i < 3; ++i) {
            count = std::min(count, corners[i]->size());
            stats.uploaded_bytes += upload_attribute(*buffers[i], *corners[i]);
            glVertexAttribPointer(i, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
            glEnableVertexAttribArray(i);
        }
        batch.count = GLsizei(count);
        glBindVertexArray(0);
    }

    void draw_wedges(bool depth_only, const View& view) {
        if (wedges.empty())
            return;
        Program& program = depth_only ? wedge_depth : wedge_gbuffer;
        program.use();
        set_view_uniforms(program, view);
        program.set("boundary_centre", boundary_centre);
        program.set("boundary_radius", boundary_radius);
        for (auto& [name, batch] : wedges) {
            glBindVertexArray(batch.vao);
            glDrawArrays(GL_POINTS, 0, batch.count);
        }
        glBindVertexArray(0);
    }

    void upload_planes(const ObjectGroup& group) {
        const Attribute* point = find_attribute(group, "point", ElementType::Float3);
        const Attribute* normal = find_attribute(group, "normal", ElementType::Float3);
        if (!point || !normal)
            return;
        auto& batch = walls[group.name()];
        if (!batch.vao)
            glGenVertexArrays(1, &batch.vao);
        glBindVertexArray(batch.vao);
        stats.uploaded_bytes += upload_attribute(batch.point, *point);
        glVertexAttribPointer(kPoint, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
        glEnableVertexAttribArray(kPoint);
        stats.uploaded_bytes += upload_attribute(batch.normal, *normal);
        glVertexAttribPointer(kNormal, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
        glEnableVertexAttribArray(kNormal);
        batch.count = GLsizei(std::min(point->size(), normal->size()));
        glBindVertexArray(0);
    }

    const SceneBox& current_box() const { return box ? *box : fallback_box; }

    void set_view_uniforms(Program& program, const View& view) {
        program.set("view_projection", view.view_projection);
        program.set("eye", view.eye);
        program.set("view_direction", view.forward);
        program.set("camera_up", view.up);
        program.set("orthographic", int(view.orthographic));
    }

    // The G-buffer programs (depth_only: the shadow-map programs) of each body kind.
    Program& program_for(BodyKind kind, bool depth_only) {
        switch (kind) {
            case BodyKind::Capsule:
                return depth_only ? capsule_depth : capsule_gbuffer;
            case BodyKind::Cylinder:
                return depth_only ? cylinder_depth : cylinder_gbuffer;
            case BodyKind::Box:
                return depth_only ? box_depth : box_gbuffer;
            default:
                return depth_only ? sphere_depth : sphere_gbuffer;
        }
    }

    void draw_spheres(bool depth_only, const RenderSettings& settings, const View& view,
                      bool selected_only = false) {
        for (auto& [name, batch] : spheres) {
            if (batch.count == 0 || (selected_only && !batch.has_selection))
                continue;
            // The fluid renderer draws these; they still cast their shadows as spheres.
            if (batch.fluid && settings.effects.fluid && !depth_only)
                continue;
            Program& program = program_for(batch.kind, depth_only);
            program.use();
            set_view_uniforms(program, view);
            program.set("selected_only", int(selected_only));
            program.set("material_kind", batch.sink ? 1.f : 0.f);
            if (!batch.has_selection)
                glVertexAttrib1f(kSelected, 0.f);
            program.set("value_min", settings.colouring.min);
            program.set("value_max", settings.colouring.max);
            glBindVertexArray(batch.vao);
            if (!batch.has_half_length)
                glVertexAttrib1f(kHalfLength, 0.f);
            if (!batch.has_half_extents)
                glVertexAttrib4f(kHalfExtents, 0.5f, 0.5f, 0.5f, 0.f);
            // Constant attributes are context state, not vertex array state: set them per batch.
            if (!batch.has_radius)
                glVertexAttrib1f(kRadius, settings.default_radius);
            if (!batch.has_orientation)
                glVertexAttrib4f(kOrientation, 0.f, 0.f, 0.f, 1.f);
            if (batch.value_components == 0)
                glVertexAttrib4f(kValue, 0.f, 0.f, 0.f, 0.f);
            program.set("value_components", batch.value_components);
            glDrawArrays(GL_POINTS, 0, batch.count);
            stats.spheres += std::size_t(batch.count);
        }
        glBindVertexArray(0);
    }

    // Orthographic light views over the scene box (plus the largest radius as a margin).
    std::array<View, 2> light_views(const RenderSettings& settings) const {
        std::array<View, 2> views{};
        const SceneBox& scene = current_box();
        const glm::vec3 centre = scene.centre();
        const float r = std::max(scene.radius() + max_radius, 1e-3f);
        for (std::size_t i = 0; i < 2 && i < settings.lights.size(); ++i) {
            const glm::vec3 direction = glm::normalize(settings.lights[i].direction);
            const glm::vec3 helper =
                std::abs(direction.y) < 0.99f ? glm::vec3(0.f, 1.f, 0.f) : glm::vec3(1.f, 0.f, 0.f);
            const glm::mat4 view = glm::lookAt(centre - 2.f * r * direction, centre, helper);
            const glm::mat4 projection = glm::ortho(-r, r, -r, r, 0.5f * r, 3.5f * r);
            const glm::vec3 right = glm::normalize(glm::cross(direction, helper));
            views[i] = {projection * view, centre - 2.f * r * direction, direction,
                        glm::cross(right, direction), true};
        }
        return views;
    }

    void render(const Camera& camera, const RenderSettings& settings, int width, int height) {
        if (settings.stereo == StereoMode::Off)
            render_mono(camera, settings, width, height);
        else
            render_stereo(camera, settings, width, height);
    }

    void render_mono(const Camera& camera, const RenderSettings& settings, int width, int height) {
        if (width <= 0 || height <= 0)
            throw Error("render: the image size " + std::to_string(width) + "×" +
                        std::to_string(height) + " is empty");
        if (settings.lights.size() > 2)
            throw Error("render: at most two lights, got " +
                        std::to_string(settings.lights.size()));
        stats.spheres = 0;
        stats.planes = 0;
        stats.fluid_particles = 0;
        stats.fluid_grid = glm::ivec3(0);
        targets.resize(width, height);
        const float aspect = float(width) / float(height);
        const glm::mat4 view_m = view_matrix(camera);
        const glm::mat4 projection = projection_matrix(camera, aspect);
        const glm::vec3 forward = camera_forward(camera);
        const glm::vec3 side = glm::normalize(glm::cross(forward, glm::vec3(0.f, 1.f, 0.f)));
        const View view{projection * view_m, camera_eye(camera), forward, glm::cross(side, forward),
                        false};
        const int light_count = int(settings.lights.size());
        const bool shadows_on = settings.effects.shadows && light_count > 0;

        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);

        // Shadow maps: the same impostors, depth only, seen from each light.
        std::array<View, 2> lights = light_views(settings);
        std::array<glm::mat4, 2> to_map{glm::mat4(1.f), glm::mat4(1.f)};
        if (shadows_on) {
            shadows.resize(std::max(16, settings.shadow_map_size));
            const glm::mat4 bias = glm::translate(glm::mat4(1.f), glm::vec3(0.5f)) *
                                   glm::scale(glm::mat4(1.f), glm::vec3(0.5f));
            for (int i = 0; i < light_count; ++i) {
                glBindFramebuffer(GL_FRAMEBUFFER, shadows.framebuffer[i]);
                glViewport(0, 0, shadows.size, shadows.size);
                glClear(GL_DEPTH_BUFFER_BIT);
                draw_spheres(true, settings, lights[i]);
                draw_wedges(true, lights[i]);
                to_map[i] = bias * lights[i].view_projection;
            }
            stats.spheres = 0;
        }

        // Geometry pass into the G-buffer.
        glBindFramebuffer(GL_FRAMEBUFFER, targets.gbuffer);
        glViewport(0, 0, width, height);
        glClearColor(0.f, 0.f, 0.f, 0.f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_spheres(false, settings, view);
        draw_wedges(false, view);

        if (settings.effects.ssao)
            ambient_occlusion(view, settings);
        const bool halo_on = settings.effects.halo && any_selection;
        if (halo_on)
            selection_halo(view, settings);

        // Lighting pass into the image.
        glBindFramebuffer(GL_FRAMEBUFFER, targets.image);
        glViewport(0, 0, width, height);
        glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        std::array<glm::vec3, 2> directions{glm::vec3(0.f, -1.f, 0.f), glm::vec3(0.f, -1.f, 0.f)};
        std::array<glm::vec3, 2> colours{glm::vec3(0.f), glm::vec3(0.f)};
        for (int i = 0; i < light_count; ++i) {
            directions[i] = glm::normalize(settings.lights[i].direction);
            colours[i] = settings.lights[i].colour;
        }
        const float texel =
            2.f * (current_box().radius() + max_radius) / float(std::max(shadows.size, 16));
        const auto set_shading = [&](Program& program) {
            program.set("light_count", light_count);
            program.set("light_direction", directions.data(), 2);
            program.set("light_colour", colours.data(), 2);
            program.set("light_matrix", to_map.data(), 2);
            program.set("shadow_map0", 4);
            program.set("shadow_map1", 5);
            program.set("shadow_normal_offset", 1.5f * texel);
            program.set("shadows_enabled", int(shadows_on));
            program.set("environment_enabled", int(settings.effects.environment));
            program.set("eye_position", view.eye);
            program.set("ambient", settings.ambient);
            program.set("sky_box", 8);
            program.set("sky_sun", int(sky.builtin()));
        };
        glActiveTexture(GL_TEXTURE4);
        glBindTexture(GL_TEXTURE_2D, shadows.size ? shadows.depth[0] : 0);
        glActiveTexture(GL_TEXTURE5);
        glBindTexture(GL_TEXTURE_2D, shadows.size ? shadows.depth[1] : 0);
        // Texture units: 0–3 the G-buffer, 4–5 the shadow maps, 6 the ambient occlusion, 7 the
        // halo, 8 the sky box (a cube map; loaded again when settings.sky_box changed).
        sky.use(settings.sky_box);
        glActiveTexture(GL_TEXTURE8);
        glBindTexture(GL_TEXTURE_CUBE_MAP, sky.texture());
        glActiveTexture(GL_TEXTURE6);
        glBindTexture(GL_TEXTURE_2D, targets.occlusion[2]);
        const GLuint gbuffer_textures[4] = {targets.position, targets.normal, targets.surface,
                                            targets.depth};
        for (int i = 0; i < 4; ++i) {
            glActiveTexture(GLenum(GL_TEXTURE0 + i));
            glBindTexture(GL_TEXTURE_2D, gbuffer_textures[i]);
        }
        lighting.use();
        set_shading(lighting);
        lighting.set("g_position", 0);
        lighting.set("g_normal", 1);
        lighting.set("g_surface", 2);
        lighting.set("g_depth", 3);
        lighting.set("ambient_occlusion", 6);
        glActiveTexture(GL_TEXTURE7);
        glBindTexture(GL_TEXTURE_2D, targets.halo[2]);
        lighting.set("halo", 7);
        lighting.set("halo_enabled", int(halo_on));
        lighting.set("halo_colour", settings.halo_colour);
        lighting.set("ssao_enabled", int(settings.effects.ssao));
        lighting.set("inverse_view_projection", glm::inverse(view.view_projection));
        lighting.set("material_colour", settings.material_colour);
        lighting.set("sink_colour", settings.sink_colour);
        lighting.set("wedge_colour", settings.wedge_colour);
        lighting.set("background_colour", settings.background);
        lighting.set("texture_enabled", int(settings.effects.texture));
        glBindVertexArray(empty_vao);
        glDrawArrays(GL_TRIANGLES, 0, 3);

        // The fluid (§7.2) over the lit image; it writes its surface's depth for the planes.
        draw_fluids(camera, view_m, projection, settings, set_shading);

        // Transparent planes, depth tested against the ray-cast surfaces, not writing depth.
        if (settings.effects.planes && !walls.empty()) {
            glEnable(GL_DEPTH_TEST);
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
            planes.use();
            set_shading(planes);
            const SceneBox& scene = current_box();
            planes.set("view_projection", view.view_projection);
            planes.set("domain_min", scene.min);
            planes.set("domain_max", scene.max);
            planes.set("plane_colour", settings.plane_colour);
            planes.set("plane_opacity", settings.plane_opacity);
            planes.set("edge_width", 0.004f * glm::length(scene.max - scene.min));
            for (auto& [name, batch] : walls) {
                glBindVertexArray(batch.vao);
                glDrawArrays(GL_POINTS, 0, batch.count);
                stats.planes += std::size_t(batch.count);
            }
            glDisable(GL_BLEND);
            glDisable(GL_DEPTH_TEST);
        }
        glBindVertexArray(0);
        glActiveTexture(GL_TEXTURE0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }

    void draw_fluids(const Camera& camera, const glm::mat4& view_m, const glm::mat4& projection,
                     const RenderSettings& settings,
                     const std::function<void(Program&)>& set_shading) {
        std::vector<FluidParticles> fluids;
        for (const auto& [name, batch] : spheres)
            if (batch.fluid && batch.count > 0 && settings.effects.fluid)
                fluids.push_back({batch.position.id, batch.count,
                                  settings.fluid_kernel_scale * batch.smoothing_length,
                                  batch.particle_volume, batch.lo, batch.hi});
        // Called without fluids too: the fluid renderer then forgets its last surface. The
        // shadow maps and the sky are still bound from the lighting pass.
        fluid.render(
            fluids, {view_m, projection, camera_eye(camera), camera.near_plane}, settings,
            {targets.width, targets.height, targets.colour, targets.depth, targets.position},
            set_shading);
        stats.fluid_particles += fluid.stats().particles;
        stats.fluid_grid = fluid.stats().grid;
        glBindFramebuffer(GL_FRAMEBUFFER, targets.image);  // the planes are drawn next
        glViewport(0, 0, targets.width, targets.height);
    }

    void draw_overlay(const std::vector<std::string>& lines) {
        if (!targets.width || lines.empty())
            return;
        constexpr float scale = 2.f;
        constexpr int cell_w = detail::kGlyphWidth + 1, cell_h = detail::kGlyphHeight + 1;
        constexpr float atlas_w = 16.f * cell_w, atlas_h = 6.f * cell_h;
        std::vector<float> vertices;  // x, y, u, v per vertex, six per glyph
        float y = 4.f;
        for (const auto& line : lines) {
            float x = 4.f;
            for (char raw : line) {
                const int c = (raw < 32 || raw > 126) ? '?' : raw;
                const float u0 = float((c - 32) % 16 * cell_w) / atlas_w;
                const float v0 = float((c - 32) / 16 * cell_h) / atlas_h;
                const float u1 = u0 + cell_w / atlas_w, v1 = v0 + cell_h / atlas_h;
                const float x1 = x + cell_w * scale, y1 = y + cell_h * scale;
                const float quad[6][4] = {{x, y, u0, v0},  {x1, y, u1, v0},  {x, y1, u0, v1},
                                          {x1, y, u1, v0}, {x1, y1, u1, v1}, {x, y1, u0, v1}};
                for (const auto& vertex : quad)
                    vertices.insert(vertices.end(), vertex, vertex + 4);
                x = x1;
            }
            y += cell_h * scale + 2.f;
        }
        glBindFramebuffer(GL_FRAMEBUFFER, targets.image);
        glViewport(0, 0, targets.width, targets.height);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
        glBindVertexArray(text_vao);
        if (!text_vertices.id)
            glGenBuffers(1, &text_vertices.id);
        glBindBuffer(GL_ARRAY_BUFFER, text_vertices.id);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(),
                     GL_STREAM_DRAW);
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 16, nullptr);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 16, reinterpret_cast<const void*>(8));
        glEnableVertexAttribArray(1);
        text.use();
        text.set("viewport_size", glm::vec2(targets.width, targets.height));
        text.set("font_atlas", 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, font);
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size() / 4));
        glDisable(GL_BLEND);
        glBindVertexArray(0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }

    void require_image(const char* what) const {
        if (!targets.width)
            throw Error(std::string(what) + ": nothing rendered yet");
    }
};

namespace {

// SPH particles (group type sph_particle) become a fluid when the data set has the fluid
// parameters (docs/sph.md): h = smoothing_length, the volume m/ρ0 of particle_mass/rest_density.
// The bounds of the centres (O(N), like the upload they follow) give the fluid grid its depth.
void set_fluid(SphereBatch& batch, const ObjectGroup& group, const Parameters& parameters) {
    batch.fluid = false;
    if (group.type() != ObjectType::SphParticle || !parameters.has("smoothing_length") ||
        !parameters.has("particle_mass") || !parameters.has("rest_density"))
        return;
    batch.smoothing_length = parameters.as<float>("smoothing_length");
    const float rest_density = parameters.as<float>("rest_density");
    batch.particle_volume =
        rest_density > 0.f ? parameters.as<float>("particle_mass") / rest_density : 0.f;
    if (!(batch.smoothing_length > 0.f) || !(batch.particle_volume > 0.f))
        return;
    const Attribute& position = group.attribute("position");
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    {
        const auto lock = position.lock();
        for (std::size_t i = 0; i < std::size_t(batch.count); ++i) {
            const auto& p = position.at<Float3>(i);
            lo = glm::min(lo, glm::vec3(p.x, p.y, p.z));
            hi = glm::max(hi, glm::vec3(p.x, p.y, p.z));
        }
    }
    batch.lo = lo;
    batch.hi = hi;
    batch.fluid = batch.count > 0;
}

}  // namespace

SceneBox scene_box(const DataSet& set) {
    const auto& parameters = set.parameters();
    if (parameters.has("domain_min") && parameters.has("domain_max")) {
        const auto lo = parameters.as<Float3>("domain_min");
        const auto hi = parameters.as<Float3>("domain_max");
        const auto finite = [](const Float3& v) {
            return std::abs(v.x) < 1e20f && std::abs(v.y) < 1e20f && std::abs(v.z) < 1e20f;
        };
        if (finite(lo) && finite(hi) && lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)
            return {{lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z}};
    }
    if (parameters.has("double_sphere_centre") && parameters.has("double_sphere_outer_radius")) {
        // LabSphere: the outer boundary sphere holds everything (docs/labsphere.md).
        const auto c = parameters.as<Float3>("double_sphere_centre");
        const float r = parameters.as<float>("double_sphere_outer_radius");
        if (r > 0.f)
            return {glm::vec3(c.x, c.y, c.z) - r, glm::vec3(c.x, c.y, c.z) + r};
    }
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    bool any = false;
    for (const ObjectGroup& group : set.groups()) {
        if (!drawn_as_spheres(group.type()) || !group.has_attribute("position"))
            continue;
        const Attribute& position = group.attribute("position");
        if (position.type() != ElementType::Float3)
            continue;
        const Attribute* radius = find_attribute(group, "radius", ElementType::Float);
        const auto lock = position.lock();
        for (std::size_t i = 0; i < position.size(); ++i) {
            const auto& p = position.at<Float3>(i);
            const float r = radius && i < radius->size() ? radius->at<float>(i) : 0.f;
            lo = glm::min(lo, glm::vec3(p.x, p.y, p.z) - r);
            hi = glm::max(hi, glm::vec3(p.x, p.y, p.z) + r);
            any = true;
        }
    }
    if (!any)
        return {};
    const glm::vec3 margin = glm::max(0.05f * (hi - lo), glm::vec3(1e-3f));
    return {lo - margin, hi + margin};
}

bool drawn_as_spheres(ObjectType type) {
    return type == ObjectType::Sphere || type == ObjectType::SphParticle ||
           type == ObjectType::Sink;
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

void Renderer::upload(const DataSet& set, const RenderSettings& settings) {
    impl_->stats.uploaded_bytes = 0;
    impl_->any_selection = false;
    std::vector<std::string> seen_spheres, seen_planes, seen_wedges;
    for (const ObjectGroup& group : set.groups()) {
        if (drawn_as_spheres(group.type()) || group.type() == ObjectType::Capsule ||
            group.type() == ObjectType::Cylinder || group.type() == ObjectType::Box) {
            const BodyKind kind = group.type() == ObjectType::Capsule    ? BodyKind::Capsule
                                  : group.type() == ObjectType::Cylinder ? BodyKind::Cylinder
                                  : group.type() == ObjectType::Box      ? BodyKind::Box
                                                                         : BodyKind::Sphere;
            impl_->upload_bodies(group, kind, settings);
            if (impl_->spheres.count(group.name())) {
                auto& batch = impl_->spheres[group.name()];
                batch.sink = group.type() == ObjectType::Sink;
                set_fluid(batch, group, set.parameters());
            }
            seen_spheres.push_back(group.name());
        } else if (group.type() == ObjectType::Plane) {
            impl_->upload_planes(group);
            seen_planes.push_back(group.name());
        } else if (group.type() == ObjectType::Wedge) {
            impl_->upload_wedges(group);
            seen_wedges.push_back(group.name());
        }
    }
    // Groups gone from the data set (another set became active) are dropped.
    const auto prune = [](auto& batches, const std::vector<std::string>& seen) {
        for (auto it = batches.begin(); it != batches.end();) {
            if (std::find(seen.begin(), seen.end(), it->first) == seen.end()) {
                Impl::release(it->second);
                it = batches.erase(it);
            } else {
                ++it;
            }
        }
    };
    // An SPH tank's walls are penalty forces on the domain's faces, not plane groups: drawn as
    // the six faces of the domain box, like a DEM scene's walls.
    const bool any_fluid = std::any_of(impl_->spheres.begin(), impl_->spheres.end(),
                                       [](const auto& entry) { return entry.second.fluid; });
    if (seen_planes.empty() && any_fluid && set.parameters().has("domain_min") &&
        set.parameters().has("domain_max")) {
        const auto lo = set.parameters().as<Float3>("domain_min");
        const auto hi = set.parameters().as<Float3>("domain_max");
        DataSet tank("tank");
        auto& faces = tank.add_group("tank walls", ObjectType::Plane, 6);
        auto& point = faces.add_attribute("point", ElementType::Float3, Float3{});
        auto& normal = faces.add_attribute("normal", ElementType::Float3, Float3{});
        const Float3 inward[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
        for (std::size_t i = 0; i < 6; ++i) {
            point.set(i, i % 2 == 0 ? lo : hi);
            normal.set(i, inward[i]);
        }
        impl_->upload_planes(faces);
        seen_planes.push_back(faces.name());
    }
    prune(impl_->spheres, seen_spheres);
    prune(impl_->walls, seen_planes);
    prune(impl_->wedges, seen_wedges);
    // Wedges are clipped by the outer sphere of the double-sphere boundary (docs/labsphere.md).
    const auto& parameters = set.parameters();
    impl_->boundary_radius = 0.f;
    if (parameters.has("double_sphere_centre") && parameters.has("double_sphere_outer_radius")) {
        const auto centre = parameters.as<Float3>("double_sphere_centre");
        impl_->boundary_centre = {centre.x, centre.y, centre.z};
        impl_->boundary_radius = parameters.as<float>("double_sphere_outer_radius");
    }
    if (!impl_->box)
        impl_->box = viewer::scene_box(set);
}

void Renderer::set_scene_box(const SceneBox& box) {
    impl_->box = box;
}
const SceneBox& Renderer::scene_box() const {
    return impl_->current_box();
}

void Renderer::render(const Camera& camera, const RenderSettings& settings, int width, int height) {
    impl_->render(camera, settings, width, height);
}

void Renderer::draw_overlay(const std::vector<std::string>& lines) {
    impl_->draw_overlay(lines);
}

void Renderer::present(int window_width, int window_height) const {
    impl_->require_image("present");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->targets.image);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, impl_->targets.width, impl_->targets.height, 0, 0, window_width,
                      window_height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::finish() const {
    glFinish();
}

Image Renderer::read_image() const {
    impl_->require_image("read_image");
    const auto& t = impl_->targets;
    Image image{t.width, t.height, std::vector<std::uint8_t>(std::size_t(t.width) * t.height * 4)};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t.image);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> bottom_up(image.rgba.size());
    glReadPixels(0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    const std::size_t row = std::size_t(t.width) * 4;
    for (int y = 0; y < t.height; ++y)
        std::copy_n(&bottom_up[std::size_t(t.height - 1 - y) * row], row, &image.rgba[y * row]);
    return image;
}

std::vector<float> Renderer::read_depth() const {
    impl_->require_image("read_depth");
    const auto& t = impl_->targets;
    std::vector<float> bottom_up(std::size_t(t.width) * t.height), depth(bottom_up.size());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t.gbuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, t.width, t.height, GL_DEPTH_COMPONENT, GL_FLOAT, bottom_up.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    for (int y = 0; y < t.height; ++y)
        std::copy_n(&bottom_up[std::size_t(t.height - 1 - y) * t.width], t.width,
                    &depth[std::size_t(y) * t.width]);
    return depth;
}

std::vector<glm::vec4> Renderer::read_fluid_surface() const {
    impl_->require_image("read_fluid_surface");
    return impl_->fluid.read_surface();
}

const RenderStats& Renderer::stats() const {
    return impl_->stats;
}

}  // namespace viper::viewer

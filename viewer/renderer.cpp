#include "viewer/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "libcompute/runtime/error.hpp"
#include "viewer/detail/body_batches.hpp"
#include "viewer/detail/frame_targets.hpp"
#include "viewer/detail/fullscreen_triangle.hpp"
#include "viewer/detail/gl.hpp"
#include "viewer/detail/gl_program.hpp"
#include "viewer/detail/screen_effects.hpp"
#include "viewer/detail/stereo_composer.hpp"
#include "viewer/detail/text_overlay.hpp"
#include "viewer/fluid_renderer.hpp"
#include "viewer/sky_box.hpp"

namespace viper::viewer {

using detail::find_attribute;
using detail::Program;
using detail::View;

namespace {

// What shading.glsl reads: the lights, their shadow maps (texture units 4 and 5) and the sky box
// (unit 8). Set on every program that includes it, so bodies, fluid and planes are lit alike.
struct Shading {
    int light_count = 0;
    std::array<glm::vec3, 2> directions{glm::vec3(0.f, -1.f, 0.f), glm::vec3(0.f, -1.f, 0.f)};
    std::array<glm::vec3, 2> colours{glm::vec3(0.f), glm::vec3(0.f)};
    std::array<glm::mat4, 2> to_map{glm::mat4(1.f), glm::mat4(1.f)};  // world → shadow map
    float normal_offset = 0.f;  // against shadow acne: 1.5 shadow-map texels
    bool shadows = false, environment = false, sky_sun = false;
    glm::vec3 eye{0.f};
    float ambient = 0.f;

    void operator()(Program& program) const {
        program.set("light_count", light_count);
        program.set("light_direction", directions.data(), 2);
        program.set("light_colour", colours.data(), 2);
        program.set("light_matrix", to_map.data(), 2);
        program.set("shadow_map0", 4);
        program.set("shadow_map1", 5);
        program.set("shadow_normal_offset", normal_offset);
        program.set("shadows_enabled", int(shadows));
        program.set("environment_enabled", int(environment));
        program.set("eye_position", eye);
        program.set("ambient", ambient);
        program.set("sky_box", 8);
        program.set("sky_sun", int(sky_sun));
    }
};

View camera_view(const Camera& camera, float aspect) {
    const glm::vec3 forward = camera_forward(camera);
    const glm::vec3 side = glm::normalize(glm::cross(forward, glm::vec3(0.f, 1.f, 0.f)));
    return {projection_matrix(camera, aspect) * view_matrix(camera), camera_eye(camera), forward,
            glm::cross(side, forward), false};
}

void check_frame(const RenderSettings& settings, int width, int height) {
    if (width <= 0 || height <= 0)
        throw Error("render: the image size " + std::to_string(width) + "×" +
                    std::to_string(height) + " is empty");
    if (settings.lights.size() > 2)
        throw Error("render: at most two lights, got " + std::to_string(settings.lights.size()));
}

}  // namespace

struct Renderer::Impl {
    detail::BodyBatches bodies;
    detail::FrameTargets targets;
    detail::ShadowMaps shadows;
    SkyBox sky;  // RenderSettings::sky_box, on texture unit 8 while rendering
    FluidRenderer fluid;
    detail::ScreenEffects effects;
    detail::StereoComposer stereo;
    detail::TextOverlay overlay;
    Program lighting{
        "deferred lighting",
        {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "lighting.frag"}}};
    detail::FullscreenTriangle triangle;
    std::optional<SceneBox> box;
    SceneBox fallback_box;
    RenderStats stats;

    const SceneBox& current_box() const { return box ? *box : fallback_box; }

    void render(const Camera& camera, const RenderSettings& settings, int width, int height) {
        if (settings.stereo == StereoMode::Off)
            render_mono(camera, settings, width, height);
        else
            render_stereo(camera, settings, width, height);
    }

    // Stereo (§4.6): each eye rendered whole, copied aside, then composed into the image.
    void render_stereo(const Camera& camera, const RenderSettings& settings, int width,
                       int height) {
        stereo.resize(width, height);
        for (int eye = 0; eye < 2; ++eye) {
            render_mono(detail::eye_camera(camera, settings, eye), settings, width, height);
            stereo.keep(eye, targets.image);
        }
        stereo.compose(settings.stereo, targets.image);
    }

    void render_mono(const Camera& camera, const RenderSettings& settings, int width, int height) {
        check_frame(settings, width, height);
        stats.spheres = stats.planes = stats.fluid_particles = 0;
        stats.fluid_grid = glm::ivec3(0);
        targets.resize(width, height);
        const float aspect = float(width) / float(height);
        const View view = camera_view(camera, aspect);
        // The shadow and geometry passes draw opaque and depth tested.
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);

        const auto to_map = shadows.render(bodies, settings, current_box());
        geometry_pass(view, settings);
        if (settings.effects.ssao)
            effects.ambient_occlusion(targets, view, settings, bodies.max_radius());
        const bool halo_on = settings.effects.halo && bodies.any_selection();
        if (halo_on)
            effects.selection_halo(targets, bodies, view, settings);
        sky.use(settings.sky_box);  // a changed sky box is loaded before the shading reads it
        const Shading shading = shading_for(view, settings, to_map);
        lighting_pass(view, settings, shading, halo_on);
        fluid_pass(camera, aspect, settings, shading);
        if (settings.effects.planes)
            stats.planes += bodies.draw_planes(view, current_box(), settings, shading);
        glBindVertexArray(0);
        glActiveTexture(GL_TEXTURE0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }

    // The ray-cast bodies' position, normal, colouring value and texture coordinates (§4.2).
    void geometry_pass(const View& view, const RenderSettings& settings) {
        glBindFramebuffer(GL_FRAMEBUFFER, targets.gbuffer);
        glViewport(0, 0, targets.width, targets.height);
        glClearColor(0.f, 0.f, 0.f, 0.f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        stats.spheres = bodies.draw(view, settings, false);
    }

    Shading shading_for(const View& view, const RenderSettings& settings,
                        const std::array<glm::mat4, 2>& to_map) const {
        Shading shading;
        shading.light_count = int(settings.lights.size());
        for (std::size_t i = 0; i < settings.lights.size(); ++i) {
            shading.directions[i] = glm::normalize(settings.lights[i].direction);
            shading.colours[i] = settings.lights[i].colour;
        }
        shading.to_map = to_map;
        shading.normal_offset = 1.5f * shadows.texel(current_box(), bodies.max_radius());
        shading.shadows = detail::shadows_on(settings);
        shading.environment = settings.effects.environment;
        shading.sky_sun = sky.builtin();
        shading.eye = view.eye;
        shading.ambient = settings.ambient;
        return shading;
    }

    // Deferred lighting (§4.2) of the G-buffer into the image: two directional lights with
    // shadows, environment mapping, attribute colours, the effects' buffers; the sky behind.
    void lighting_pass(const View& view, const RenderSettings& settings, const Shading& shading,
                       bool halo_on) {
        glBindFramebuffer(GL_FRAMEBUFFER, targets.image);
        glViewport(0, 0, targets.width, targets.height);
        glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        // Texture units: 0–3 the G-buffer, 4–5 the shadow maps, 6 the ambient occlusion, 7 the
        // halo, 8 the sky box (a cube map).
        glActiveTexture(GL_TEXTURE4);
        glBindTexture(GL_TEXTURE_2D, shadows.depth(0));
        glActiveTexture(GL_TEXTURE5);
        glBindTexture(GL_TEXTURE_2D, shadows.depth(1));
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
        shading(lighting);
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
        triangle.draw();
    }

    // The fluid (§7.2) over the lit image; it writes its surface's depth for the planes.
    void fluid_pass(const Camera& camera, float aspect, const RenderSettings& settings,
                    const Shading& shading) {
        // Called without fluids too: the fluid renderer then forgets its last surface. The
        // shadow maps and the sky are still bound from the lighting pass.
        fluid.render(
            bodies.fluids(settings),
            {view_matrix(camera), projection_matrix(camera, aspect), camera_eye(camera),
             camera.near_plane},
            settings,
            {targets.width, targets.height, targets.colour, targets.depth, targets.position},
            shading);
        stats.fluid_particles += fluid.stats().particles;
        stats.fluid_grid = fluid.stats().grid;
        glBindFramebuffer(GL_FRAMEBUFFER, targets.image);  // the planes are drawn next
        glViewport(0, 0, targets.width, targets.height);
    }

    void draw_overlay(const std::vector<std::string>& lines) {
        if (targets.width)
            overlay.draw(lines, targets.image, targets.width, targets.height);
    }

    void require_image(const char* what) const {
        if (!targets.width)
            throw Error(std::string(what) + ": nothing rendered yet");
    }
};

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

std::optional<std::vector<float>> material_values(const ObjectGroup& group,
                                                  const ObjectGroup& materials,
                                                  const std::string& name) {
    if (!group.has_attribute("material") || !materials.has_attribute(name))
        return std::nullopt;
    const Attribute& ids = group.attribute("material");
    const Attribute& table = materials.attribute(name);
    if (ids.type() != ElementType::UInt || table.type() != ElementType::Float)
        return std::nullopt;
    const auto ids_lock = ids.lock();
    const auto table_lock = table.lock();
    std::vector<float> values(ids.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        const std::uint32_t id = ids.at<std::uint32_t>(i);
        // An id past the table (possible only between two commands' uploads) shows as 0.
        values[i] = id < table.size() ? table.at<float>(id) : 0.f;
    }
    return values;
}

bool drawn_as_spheres(ObjectType type) {
    return type == ObjectType::Sphere || type == ObjectType::SphParticle ||
           type == ObjectType::Sink;
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

void Renderer::upload(const DataSet& set, const RenderSettings& settings) {
    // The largest radius widens the shadow maps and sizes SSAO; measured until the box is set.
    impl_->stats.uploaded_bytes = impl_->bodies.upload(set, settings, !impl_->box);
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

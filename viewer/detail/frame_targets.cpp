#include "viewer/detail/frame_targets.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "viewer/detail/gl_textures.hpp"

namespace viper::viewer::detail {

void FrameTargets::resize(int w, int h) {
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
    gbuffer = make_framebuffer("G-buffer", {position, normal, surface}, depth);
    image = make_framebuffer("image", {colour}, depth);
    for (std::size_t i = 0; i < 3; ++i) {
        occlusion[i] = make_texture(GL_R8, w, h, GL_RED, GL_UNSIGNED_BYTE);
        occlusion_target[i] = make_framebuffer("ambient occlusion", {occlusion[i]});
        halo[i] = make_texture(GL_R8, w, h, GL_RED, GL_UNSIGNED_BYTE);
        halo_target[i] = make_framebuffer("halo", {halo[i]});
    }
    selection_depth = make_texture(GL_DEPTH_COMPONENT32F, w, h, GL_DEPTH_COMPONENT, GL_FLOAT);
    selection_target = make_framebuffer("selection", {}, selection_depth);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void FrameTargets::release() {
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

bool shadows_on(const RenderSettings& settings) {
    return settings.effects.shadows && !settings.lights.empty();
}

namespace {

// Orthographic light views over the scene box (plus the largest radius as a margin).
std::array<View, 2> light_views(const RenderSettings& settings, const SceneBox& scene,
                                float max_radius) {
    std::array<View, 2> views{};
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

}  // namespace

std::array<glm::mat4, 2> ShadowMaps::render(BodyBatches& bodies, const RenderSettings& settings,
                                            const SceneBox& box) {
    std::array<glm::mat4, 2> to_map{glm::mat4(1.f), glm::mat4(1.f)};
    if (!shadows_on(settings))
        return to_map;
    const std::array<View, 2> lights = light_views(settings, box, bodies.max_radius());
    resize(std::max(16, settings.shadow_map_size));
    // Clip space [-1, 1]³ to texture coordinates and depth [0, 1]³.
    const glm::mat4 bias = glm::translate(glm::mat4(1.f), glm::vec3(0.5f)) *
                           glm::scale(glm::mat4(1.f), glm::vec3(0.5f));
    for (std::size_t i = 0; i < settings.lights.size(); ++i) {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_[i]);
        glViewport(0, 0, size_, size_);
        glClear(GL_DEPTH_BUFFER_BIT);
        bodies.draw(lights[i], settings, true);
        to_map[i] = bias * lights[i].view_projection;
    }
    return to_map;
}

float ShadowMaps::texel(const SceneBox& box, float max_radius) const {
    return 2.f * (box.radius() + max_radius) / float(std::max(size_, 16));
}

void ShadowMaps::resize(int size) {
    if (size == size_)
        return;
    release();
    size_ = size;
    for (std::size_t i = 0; i < 2; ++i) {
        depth_[i] = make_texture(GL_DEPTH_COMPONENT32F, size, size, GL_DEPTH_COMPONENT, GL_FLOAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        framebuffer_[i] = make_framebuffer("shadow map", {}, depth_[i]);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void ShadowMaps::release() {
    if (!size_)
        return;
    glDeleteTextures(2, depth_.data());
    glDeleteFramebuffers(2, framebuffer_.data());
    size_ = 0;
}

}  // namespace viper::viewer::detail

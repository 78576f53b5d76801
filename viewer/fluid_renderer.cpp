#include "viewer/fluid_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "libcompute/runtime/error.hpp"
#include "viewer/detail/gl_textures.hpp"

namespace viper::viewer {

namespace {

// At most this many slices: 256 × (1920/4) × (1080/4) cells of 4 bytes are 133 MB.
constexpr int kMaxSlices = 256;
// Slices allocated in steps of this many, so a moving camera rarely reallocates the grid.
constexpr int kSliceGranularity = 32;
// The splat geometry shader emits at most 10 slices per particle: slices are kept at least
// 0.4 h thick (2h/0.4h + 1 = 6 slices at most).
constexpr float kMinSliceFraction = 0.4f;

// Where the support spheres of `fluids` lie in the view, from the 8 corners of each group's
// bounds (O(groups), not O(N)): the view-depth range [near, far] of the corners ± h, cut at the
// camera's near plane, and the pixel rectangle [x0, x1) × [y0, y1) the corners widened by h
// project into (the whole image when one is behind the camera).
struct FluidExtent {
    float near = 0.f, far = 0.f;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
FluidExtent fluid_extent(const std::vector<FluidParticles>& fluids, const FluidCamera& camera,
                         int width, int height) {
    FluidExtent extent{std::numeric_limits<float>::max(), -std::numeric_limits<float>::max()};
    glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    bool behind = false;
    const glm::mat4 clip_from_world = camera.projection * camera.view;
    for (const auto& fluid : fluids) {
        const float h = fluid.smoothing_length;
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 side{(i & 1) ? 1.f : -1.f, (i & 2) ? 1.f : -1.f, (i & 4) ? 1.f : -1.f};
            const glm::vec3 corner{(i & 1) ? fluid.hi.x : fluid.lo.x,
                                   (i & 2) ? fluid.hi.y : fluid.lo.y,
                                   (i & 4) ? fluid.hi.z : fluid.lo.z};
            const float depth = -(camera.view * glm::vec4(corner, 1.f)).z;
            extent.near = std::min(extent.near, depth - h);
            extent.far = std::max(extent.far, depth + h);
            const glm::vec4 clip = clip_from_world * glm::vec4(corner + h * side, 1.f);
            behind = behind || clip.w <= camera.near_plane;
            lo = glm::min(lo, glm::vec2(clip) / clip.w);
            hi = glm::max(hi, glm::vec2(clip) / clip.w);
        }
    }
    extent.near = std::max(extent.near, camera.near_plane);
    if (behind) {
        extent.x1 = width;
        extent.y1 = height;
        return extent;
    }
    const auto pixel = [](float ndc, int size) {
        return std::clamp(int(std::floor((ndc * 0.5f + 0.5f) * float(size))), 0, size);
    };
    extent.x0 = pixel(lo.x, width);
    extent.y0 = pixel(lo.y, height);
    extent.x1 = std::min(width, pixel(hi.x, width) + 1);
    extent.y1 = std::min(height, pixel(hi.y, height) + 1);
    return extent;
}

}  // namespace

FluidRenderer::FluidRenderer() {
    glGenVertexArrays(1, &vao_);
}

FluidRenderer::~FluidRenderer() {
    release();
    glDeleteVertexArrays(1, &vao_);
}

void FluidRenderer::release() {
    const GLuint textures[3] = {grid_, bounds_texture_, surface_};
    glDeleteTextures(3, textures);
    const GLuint framebuffers[3] = {grid_framebuffer_, bounds_framebuffer_, march_framebuffer_};
    glDeleteFramebuffers(3, framebuffers);
    grid_ = bounds_texture_ = surface_ = 0;
    grid_framebuffer_ = bounds_framebuffer_ = march_framebuffer_ = 0;
    grid_size_ = glm::ivec3(0);
    targets_ = {};
}

// (Re)allocates the grid for the image size and at least `slices` slices, and the march
// framebuffer for the Renderer's current targets.
void FluidRenderer::resize(const FluidTargets& targets, int tile, int slices) {
    const glm::ivec3 wanted{(targets.width + tile - 1) / tile, (targets.height + tile - 1) / tile,
                            std::min(kMaxSlices, (slices + kSliceGranularity - 1) /
                                                     kSliceGranularity * kSliceGranularity)};
    const bool grid_fits =
        grid_size_.x == wanted.x && grid_size_.y == wanted.y && grid_size_.z >= wanted.z;
    const bool targets_same = targets_.width == targets.width &&
                              targets_.height == targets.height &&
                              targets_.colour == targets.colour && targets_.depth == targets.depth;
    if (grid_fits && targets_same)
        return;
    release();
    grid_size_ = wanted;
    targets_ = targets;

    glGenTextures(1, &grid_);
    glBindTexture(GL_TEXTURE_3D, grid_);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_R32F, wanted.x, wanted.y, wanted.z, 0, GL_RED, GL_FLOAT,
                 nullptr);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    // Outside the grid there is no fluid.
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_BORDER);
    const float zero[4] = {0.f, 0.f, 0.f, 0.f};
    glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, zero);
    glGenFramebuffers(1, &grid_framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, grid_framebuffer_);
    glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, grid_, 0);  // layered
    detail::check_framebuffer("fluid grid");

    bounds_texture_ = detail::make_texture(GL_RG32F, wanted.x, wanted.y, GL_RG, GL_FLOAT);
    bounds_framebuffer_ = detail::make_framebuffer("fluid bounds", {bounds_texture_});

    surface_ = detail::make_texture(GL_RGBA32F, targets.width, targets.height, GL_RGBA, GL_FLOAT);
    march_framebuffer_ =
        detail::make_framebuffer("fluid march", {targets.colour, surface_}, targets.depth);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void FluidRenderer::render(const std::vector<FluidParticles>& fluids, const FluidCamera& camera,
                           const RenderSettings& settings, const FluidTargets& targets,
                           const std::function<void(detail::Program&)>& set_shading) {
    stats_ = {};
    drawn_ = false;
    if (settings.fluid_grid_tile < 1)
        throw Error("render: fluid_grid_tile must be at least 1 pixel, got " +
                    std::to_string(settings.fluid_grid_tile));
    float h_min = std::numeric_limits<float>::max();
    for (const auto& fluid : fluids)
        h_min = std::min(h_min, fluid.smoothing_length);
    const FluidExtent extent = fluid_extent(fluids, camera, targets.width, targets.height);
    if (fluids.empty() || !(extent.far > extent.near) || !(h_min > 0.f))
        return;
    // Slices of fluid_slice_fraction · h (not thinner than 0.4 h, the splat's limit), at most
    // kMaxSlices: a wide view of a fine fluid gets thicker slices.
    const float fraction = std::max(settings.fluid_slice_fraction, kMinSliceFraction);
    const int slices =
        std::clamp(int(std::ceil((extent.far - extent.near) / (fraction * h_min))), 1, kMaxSlices);
    resize(targets, settings.fluid_grid_tile, slices);
    const float slice = (extent.far - extent.near) / float(slices);
    const float grid_far = extent.near + slice * float(grid_size_.z);  // all allocated slices
    stats_.grid = {grid_size_.x, grid_size_.y, slices};

    const glm::vec2 projection_scale{camera.projection[0][0], camera.projection[1][1]};
    const auto set_grid = [&](detail::Program& program, const FluidParticles* fluid) {
        program.set("world_to_view", camera.view);
        program.set("projection_scale", projection_scale);
        program.set("grid_near", extent.near);
        program.set("grid_far", grid_far);
        program.set("grid_size", grid_size_);
        if (fluid) {
            program.set("smoothing_length", fluid->smoothing_length);
            program.set("particle_volume", fluid->particle_volume);
        }
    };
    const auto draw_particles = [&](detail::Program& program) {
        glBindVertexArray(vao_);
        for (const auto& fluid : fluids) {
            if (fluid.count == 0)
                continue;
            set_grid(program, &fluid);
            glBindBuffer(GL_ARRAY_BUFFER, fluid.position_buffer);
            glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
            glEnableVertexAttribArray(0);
            glDrawArrays(GL_POINTS, 0, fluid.count);
        }
        glBindVertexArray(0);
    };
    for (const auto& fluid : fluids)
        stats_.particles += std::size_t(fluid.count);
    drawn_ = true;

    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);

    // 1. Splat: the density sum into every slice (all layers cleared, summed by blending).
    glBindFramebuffer(GL_FRAMEBUFFER, grid_framebuffer_);
    glViewport(0, 0, grid_size_.x, grid_size_.y);
    glClearColor(0.f, 0.f, 0.f, 0.f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    splat_.use();
    draw_particles(splat_);

    // 2. Bounds: (−front, back) per tile, the largest of each.
    glBindFramebuffer(GL_FRAMEBUFFER, bounds_framebuffer_);
    const float none = -std::numeric_limits<float>::max();
    glClearColor(none, none, 0.f, 0.f);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearColor(0.f, 0.f, 0.f, 0.f);
    glBlendEquation(GL_MAX);
    bounds_.use();
    draw_particles(bounds_);
    glBlendEquation(GL_FUNC_ADD);

    // 3. March: over the image, writing the surface's depth for the planes drawn after it.
    glBindFramebuffer(GL_FRAMEBUFFER, march_framebuffer_);
    glViewport(0, 0, targets.width, targets.height);
    const float clear_surface[4] = {0.f, 0.f, 0.f, 0.f};
    glClearBufferfv(GL_COLOR, 1, clear_surface);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_TRUE);
    glEnablei(GL_BLEND, 0);
    glDisablei(GL_BLEND, 1);
    glBlendFunc(GL_ONE, GL_SRC_ALPHA);
    march_.use();
    set_shading(march_);
    set_grid(march_, &fluids.front());
    const glm::mat4 view_projection = camera.projection * camera.view;
    march_.set("view_projection", view_projection);
    march_.set("view_to_world", glm::inverse(camera.view));
    march_.set("fluid_colour", settings.fluid_colour);
    march_.set("absorption", settings.fluid_absorption / h_min);
    march_.set("iso_density", settings.fluid_iso_density);
    march_.set("slice_count", slices);
    // Units 0–7 (and the sky box's) belong to the Renderer's passes; the fluid takes 10–12.
    glActiveTexture(GL_TEXTURE10);
    glBindTexture(GL_TEXTURE_3D, grid_);
    glActiveTexture(GL_TEXTURE11);
    glBindTexture(GL_TEXTURE_2D, bounds_texture_);
    glActiveTexture(GL_TEXTURE12);
    glBindTexture(GL_TEXTURE_2D, targets.opaque_positions);
    march_.set("density_grid", 10);
    march_.set("fluid_bounds", 11);
    march_.set("g_position", 12);
    // Only the fluid's rectangle: the march's early exit still costs a whole shader invocation
    // on a CPU rasteriser (llvmpipe shades 4 × 4 pixels at a time, discarded or not).
    glEnable(GL_SCISSOR_TEST);
    glScissor(extent.x0, extent.y0, extent.x1 - extent.x0, extent.y1 - extent.y0);
    triangle_.draw();
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(0);
    glActiveTexture(GL_TEXTURE0);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<glm::vec4> FluidRenderer::read_surface() const {
    const int w = targets_.width, h = targets_.height;
    std::vector<glm::vec4> surface(std::size_t(w) * std::size_t(h), glm::vec4(0.f));
    if (!drawn_)
        return surface;
    std::vector<glm::vec4> bottom_up(surface.size());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, march_framebuffer_);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, bottom_up.data());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    for (int y = 0; y < h; ++y)
        std::copy_n(&bottom_up[std::size_t(h - 1 - y) * std::size_t(w)], w,
                    &surface[std::size_t(y) * std::size_t(w)]);
    return surface;
}

}  // namespace viper::viewer

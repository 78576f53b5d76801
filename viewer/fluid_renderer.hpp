// fluid_renderer.hpp — the SPH fluid renderer (thesis §7.2), the Renderer's second renderer:
// where the effect "fluid" is on, groups of SPH particles are drawn by it instead of as spheres.
//
// Per frame, three passes over a view-frustum grid (cells: screen tiles × slices of view depth,
// after [6] of the thesis, so a camera ray is a grid line of constant tile):
//  1. splat: every particle adds (m/ρ0) W_poly6 to the cells within h of it (layered rendering
//     into a 3D texture, additive blending) — the SPH density sum at the cell centres;
//  2. bounds: the front and back view depth of the particles' support spheres per tile (blend
//     MAX), stored at grid generation time so the march covers only that range;
//  3. march: per pixel, one sample per slice from the front to the back (or the opaque surface in
//     between), accumulating the thickness ∫ρ/ρ0 ds for the opacity and stopping the surface at
//     the iso density, whose normal is the density gradient's; Fresnel-weighted environment
//     reflection and specular highlights on the surface (docs/viewer.md, "Fluids").
//
// Internal to viewer::Renderer (it calls render() between its lighting pass and the planes); it
// reads the Renderer's position buffers and writes into its image, depth and G-buffer textures.
#pragma once

#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "viewer/detail/fullscreen_triangle.hpp"
#include "viewer/detail/gl.hpp"
#include "viewer/detail/gl_program.hpp"
#include "viewer/render_settings.hpp"

namespace viper::viewer {

// One group of SPH particles as the fluid renderer draws it.
struct FluidParticles {
    GLuint position_buffer = 0;  // Float3 elements (16 bytes), as the data model stores them
    GLsizei count = 0;
    float smoothing_length = 0.f;  // h
    float particle_volume = 0.f;   // m / ρ0
    glm::vec3 lo{0.f}, hi{0.f};    // bounds of the particle centres (at upload)
};

// Where the march draws: the Renderer's image (colour + depth) and its G-buffer positions.
struct FluidTargets {
    int width = 0, height = 0;
    GLuint colour = 0, depth = 0, opaque_positions = 0;
};

struct FluidCamera {
    glm::mat4 view{1.f}, projection{1.f};
    glm::vec3 eye{0.f};
    float near_plane = 0.05f;
};

struct FluidStats {
    std::size_t particles = 0;  // splatted by the last render
    glm::ivec3 grid{0};         // tiles × tiles × slices in use
};

class FluidRenderer {
  public:
    FluidRenderer();
    ~FluidRenderer();
    FluidRenderer(const FluidRenderer&) = delete;
    FluidRenderer& operator=(const FluidRenderer&) = delete;

    // Draws `fluids` over the image in `targets`. `set_shading` sets the lights, shadow maps and
    // sky uniforms of shading.glsl on a program (the Renderer's, so both light alike).
    void render(const std::vector<FluidParticles>& fluids, const FluidCamera& camera,
                const RenderSettings& settings, const FluidTargets& targets,
                const std::function<void(detail::Program&)>& set_shading);

    // Per pixel of the last render, top row first: the fluid surface's world normal (0 where the
    // ray met no surface) and the thickness ∫ρ/ρ0 ds along the ray (0 where it met no fluid).
    std::vector<glm::vec4> read_surface() const;
    const FluidStats& stats() const { return stats_; }

  private:
    void resize(const FluidTargets& targets, int tile, int slices);
    void release();

    detail::Program splat_{"fluid splat",
                           {{GL_VERTEX_SHADER, "fluid_particle.vert"},
                            {GL_GEOMETRY_SHADER, "fluid_splat.geom"},
                            {GL_FRAGMENT_SHADER, "fluid_splat.frag"}}};
    detail::Program bounds_{"fluid bounds",
                            {{GL_VERTEX_SHADER, "fluid_particle.vert"},
                             {GL_GEOMETRY_SHADER, "fluid_bounds.geom"},
                             {GL_FRAGMENT_SHADER, "fluid_bounds.frag"}}};
    detail::Program march_{
        "fluid ray march",
        {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "fluid_march.frag"}}};
    detail::FullscreenTriangle triangle_;  // the march
    GLuint vao_ = 0;
    GLuint grid_ = 0, grid_framebuffer_ = 0;              // the density grid (3D, R32F), layered
    GLuint bounds_texture_ = 0, bounds_framebuffer_ = 0;  // (−front, back) per tile (RG32F)
    GLuint surface_ = 0, march_framebuffer_ = 0;          // normal + thickness per pixel (RGBA32F)
    glm::ivec3 grid_size_{0};                             // allocated
    FluidTargets targets_;                                // the march framebuffer's attachments
    FluidStats stats_;
    bool drawn_ = false;  // the last render drew a fluid
};

}  // namespace viper::viewer

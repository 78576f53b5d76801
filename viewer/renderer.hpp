// renderer.hpp — the rigid-body renderer (thesis §4.1–4.4): draws what a data set holds, reading
// only the data model.
//
// Every object is one point: a geometry shader expands a sphere's point to the smallest quad that
// holds its silhouette (§4.3.1), the fragment shader ray casts it and writes the true depth; walls
// (planes) are quads clipped to the domain box and drawn transparent (§4.3.4). Deferred shading
// (§4.2): a G-buffer of position, normal + colouring value and texture coordinates, then one
// lighting pass with two directional lights, shadow maps with PCF, environment mapping of the sky
// box and attribute colours (§6.2); then the planes and the text overlay.
//
// Groups drawn: every group of type sphere, sph_particle or sink with a Float3 "position"
// (optional: Float "radius", else RenderSettings::default_radius; Quaternion "orientation"), and
// every group of type plane with Float3 "point" and "normal" (docs/viewer.md). SPH particles of
// a data set with the fluid parameters are drawn by the FluidRenderer instead (thesis §7.2,
// effect "fluid"): splatted into a view-frustum grid and ray marched.
//
// Threads: all calls from the thread that owns the OpenGL context (the render thread). upload()
// reads attributes under their locks, so a simulator may run meanwhile; it is the only O(N) CPU
// work (a copy of the changed buffers), called only when the data changed.
//
//   Window window({.width = 640, .height = 480, .visible = false});
//   Renderer renderer;
//   renderer.upload(data_set, settings.colouring);
//   renderer.render(fit_camera(renderer.scene_box()), settings, 640, 480);
//   save_png("out.png", renderer.read_image());
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "viewer/camera.hpp"
#include "viewer/image.hpp"
#include "viewer/render_settings.hpp"

namespace viper::viewer {

// The box planes are clipped to and shadow maps cover: the data set's "domain_min"/"domain_max"
// parameters when both exist and are finite, else the LabSphere outer boundary sphere's bounds,
// else the bounds of the drawn spheres (O(N), so called once, not per frame), else [-1, 1]³.
SceneBox scene_box(const DataSet& set);

// Group types drawn as spheres (DEM spheres, SPH particles, LabSphere sinks).
bool drawn_as_spheres(ObjectType type);
// The value of each object's material for the Float material attribute `name`, looked up
// through the group's UInt "material" (visualize a material attribute, thesis §6.5); none when
// the group or the materials lack them.
std::optional<std::vector<float>> material_values(const ObjectGroup& group,
                                                  const ObjectGroup& materials,
                                                  const std::string& name);

struct RenderStats {
    std::size_t spheres = 0;  // drawn by the last render()
    std::size_t planes = 0;
    std::size_t uploaded_bytes = 0;   // by the last upload()
    std::size_t fluid_particles = 0;  // SPH particles drawn as a fluid by the last render()
    glm::ivec3 fluid_grid{0};         // its frustum grid: tiles × tiles × slices in use
};

class Renderer {
  public:
    // Needs a current OpenGL 3.3 core context (Window). Compiles the shaders: Error with the
    // driver's log if one fails.
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Copies the drawn groups of `set` into vertex buffers (whole attributes: after a simulation
    // step every element changed), and the colouring and selection attributes of the settings
    // where a group has them. The first upload sets the scene box unless set_scene_box was called.
    void upload(const DataSet& set, const RenderSettings& settings);
    void set_scene_box(const SceneBox& box);
    const SceneBox& scene_box() const;

    // Draws the last upload into an offscreen image of width × height pixels.
    void render(const Camera& camera, const RenderSettings& settings, int width, int height);
    // Text lines on top of the last render (top left, 2× scaled 5×7 glyphs).
    void draw_overlay(const std::vector<std::string>& lines);
    // Copies the image to the window's default framebuffer (scaled to its size).
    void present(int window_width, int window_height) const;

    // Blocks until the GPU finished every command issued so far (timing).
    void finish() const;

    // The last image, top row first; the depth buffer of the G-buffer ([0, 1], 1 = nothing).
    Image read_image() const;
    std::vector<float> read_depth() const;
    // Per pixel of the last render, top row first: the fluid surface's world normal (xyz, 0
    // where the ray met no surface) and the thickness ∫ρ/ρ0 ds of fluid along the ray (w).
    std::vector<glm::vec4> read_fluid_surface() const;
    const RenderStats& stats() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace viper::viewer

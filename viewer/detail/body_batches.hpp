// body_batches.hpp — the Renderer's copies of the drawn groups on the GPU and the passes that draw
// them: bodies as impostors (thesis §4.3: one point each, expanded by a geometry shader and ray
// cast), LabSphere wedges, and the transparent planes clipped to the domain box (§4.3.4).
//
// upload() copies whole attributes as the data model stores them (no element is touched on the
// CPU); draw() runs the G-buffer programs or, depth only, the shadow-map programs of each kind.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "libcompute/runtime/data/data_set.hpp"
#include "viewer/camera.hpp"
#include "viewer/detail/gl.hpp"
#include "viewer/detail/gl_program.hpp"
#include "viewer/fluid_renderer.hpp"
#include "viewer/render_settings.hpp"

namespace viper::viewer::detail {

// What a pass sees from: the camera's (perspective) or a light's (orthographic) view.
struct View {
    glm::mat4 view_projection;
    glm::vec3 eye, forward, up;
    bool orthographic;
};

// The attribute `name` of `group` if it has one of `type`, else nullptr.
const Attribute* find_attribute(const ObjectGroup& group, const std::string& name,
                                ElementType type);

// A vertex buffer and the bytes allocated for it on the GL side.
struct Buffer {
    GLuint id = 0;
    std::size_t capacity = 0;
};

enum class BodyKind { Sphere, Capsule, Cylinder, Box };

// Spheres, capsules, cylinders and boxes: one point each, drawn by the impostor programs of their
// kind.
struct BodyBatch {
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

class BodyBatches {
  public:
    BodyBatches() = default;
    ~BodyBatches();
    BodyBatches(const BodyBatches&) = delete;
    BodyBatches& operator=(const BodyBatches&) = delete;

    // Copies the drawn groups of `set` (and the colouring and selection attributes of
    // `settings`), drops the groups gone from it; returns the bytes copied. `measure_radius`:
    // also take the largest radius into max_radius() (O(N), so only until the scene box is set).
    std::size_t upload(const DataSet& set, const RenderSettings& settings, bool measure_radius);

    // Bodies and wedges into the bound framebuffer: the G-buffer programs, or the depth-only
    // programs (shadow maps), for which the fluid's particles are spheres too. Returns the
    // bodies drawn.
    std::size_t draw(const View& view, const RenderSettings& settings, bool depth_only);
    // The depth of the bodies whose selection attribute is non-zero, alone (the halo, §4.4).
    void draw_selected(const View& view, const RenderSettings& settings);
    // The planes, blended over the bound image and depth tested against it; `set_shading` sets
    // the lights as for the lighting pass. Returns the planes drawn.
    std::size_t draw_planes(const View& view, const SceneBox& box, const RenderSettings& settings,
                            const std::function<void(Program&)>& set_shading);

    // The groups the fluid renderer draws (none with the effect "fluid" off).
    std::vector<FluidParticles> fluids(const RenderSettings& settings) const;
    float max_radius() const { return max_radius_; }
    bool any_selection() const { return any_selection_; }  // a group has the selection attribute

  private:
    std::size_t upload_bodies(const ObjectGroup& group, const ObjectGroup& materials, BodyKind kind,
                              const RenderSettings& settings, bool measure_radius);
    std::size_t upload_wedges(const ObjectGroup& group);
    std::size_t upload_planes(const ObjectGroup& group);
    std::size_t upload_tank_walls(const DataSet& set, std::vector<std::string>& seen_planes);
    std::size_t draw_bodies(const View& view, const RenderSettings& settings, bool depth_only,
                            bool selected_only);
    void draw_wedges(const View& view, bool depth_only);
    Program& program_for(BodyKind kind, bool depth_only);

    Program sphere_gbuffer_{"sphere G-buffer",
                            {{GL_VERTEX_SHADER, "sphere.vert"},
                             {GL_GEOMETRY_SHADER, "sphere.geom"},
                             {GL_FRAGMENT_SHADER, "sphere.frag"}}};
    Program sphere_depth_{"sphere shadow depth",
                          {{GL_VERTEX_SHADER, "sphere.vert"},
                           {GL_GEOMETRY_SHADER, "sphere.geom"},
                           {GL_FRAGMENT_SHADER, "sphere.frag"}},
                          "#define DEPTH_ONLY"};
    Program capsule_gbuffer_{"capsule G-buffer",
                             {{GL_VERTEX_SHADER, "capsule.vert"},
                              {GL_GEOMETRY_SHADER, "capsule.geom"},
                              {GL_FRAGMENT_SHADER, "capsule.frag"}}};
    Program capsule_depth_{"capsule shadow depth",
                           {{GL_VERTEX_SHADER, "capsule.vert"},
                            {GL_GEOMETRY_SHADER, "capsule.geom"},
                            {GL_FRAGMENT_SHADER, "capsule.frag"}},
                           "#define DEPTH_ONLY"};
    Program cylinder_gbuffer_{"cylinder G-buffer",
                              {{GL_VERTEX_SHADER, "capsule.vert"},
                               {GL_GEOMETRY_SHADER, "capsule.geom"},
                               {GL_FRAGMENT_SHADER, "capsule.frag"}},
                              "#define CYLINDER"};
    Program cylinder_depth_{"cylinder shadow depth",
                            {{GL_VERTEX_SHADER, "capsule.vert"},
                             {GL_GEOMETRY_SHADER, "capsule.geom"},
                             {GL_FRAGMENT_SHADER, "capsule.frag"}},
                            "#define CYLINDER\n#define DEPTH_ONLY"};
    Program box_gbuffer_{"box G-buffer",
                         {{GL_VERTEX_SHADER, "box.vert"},
                          {GL_GEOMETRY_SHADER, "box.geom"},
                          {GL_FRAGMENT_SHADER, "box.frag"}}};
    Program box_depth_{"box shadow depth",
                       {{GL_VERTEX_SHADER, "box.vert"},
                        {GL_GEOMETRY_SHADER, "box.geom"},
                        {GL_FRAGMENT_SHADER, "box.frag"}},
                       "#define DEPTH_ONLY"};
    Program wedge_gbuffer_{"wedge G-buffer",
                           {{GL_VERTEX_SHADER, "wedge.vert"},
                            {GL_GEOMETRY_SHADER, "wedge.geom"},
                            {GL_FRAGMENT_SHADER, "wedge.frag"}}};
    Program wedge_depth_{"wedge shadow depth",
                         {{GL_VERTEX_SHADER, "wedge.vert"},
                          {GL_GEOMETRY_SHADER, "wedge.geom"},
                          {GL_FRAGMENT_SHADER, "wedge.frag"}},
                         "#define DEPTH_ONLY"};
    Program planes_{"planes",
                    {{GL_VERTEX_SHADER, "plane.vert"},
                     {GL_GEOMETRY_SHADER, "plane.geom"},
                     {GL_FRAGMENT_SHADER, "plane.frag"}}};

    std::map<std::string, BodyBatch, std::less<>> bodies_;
    std::map<std::string, PlaneBatch, std::less<>> walls_;
    std::map<std::string, WedgeBatch, std::less<>> wedges_;
    glm::vec3 boundary_centre_{0.f};
    float boundary_radius_ = 0.f;  // the double-sphere boundary's outer radius, 0: none
    glm::vec3 boundary_offset_{
        0.f};  // the moving boundary's displacement: every wall is drawn moved
    float max_radius_ = 0.f;
    bool any_selection_ = false;
};

}  // namespace viper::viewer::detail

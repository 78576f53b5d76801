#include "viewer/detail/body_batches.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "viewer/renderer.hpp"

namespace viper::viewer::detail {

namespace {

// Vertex attribute locations of sphere.vert (and capsule.vert, box.vert).
constexpr GLuint kPosition = 0, kRadius = 1, kOrientation = 2, kValue = 3, kHalfLength = 4,
                 kSelected = 5, kHalfExtents = 6;

// Uploads an attribute's storage (a view's base storage) as it is: Float3 keeps its 16-byte
// layout, so no element is touched on the CPU. Returns the bytes copied.
std::size_t upload_bytes(Buffer& buffer, const void* data, std::size_t bytes) {
    if (buffer.id == 0)
        glGenBuffers(1, &buffer.id);
    glBindBuffer(GL_ARRAY_BUFFER, buffer.id);
    if (bytes > buffer.capacity || buffer.capacity == 0) {
        // At least 16 bytes, never empty; the data is copied separately (it may be shorter).
        buffer.capacity = std::max<std::size_t>(bytes, 16);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(buffer.capacity), nullptr, GL_DYNAMIC_DRAW);
    }
    if (bytes > 0) {
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(bytes), data);
    }
    return bytes;
}

std::size_t upload_attribute(Buffer& buffer, const Attribute& attribute) {
    const auto lock = attribute.lock();
    return upload_bytes(buffer, attribute.bytes(), attribute.byte_size());
}

// Copies `attribute` (Float: one component; Float3, Float4, Quaternion: four, 16 bytes apart) as
// the vertex attribute at `location` of the bound vertex array; without it (nullptr) the location
// reads its constant, set per draw. Shortens `count` to the attribute's; returns the bytes.
std::size_t upload_floats(Buffer& buffer, const Attribute* attribute, GLuint location,
                          std::size_t& count) {
    if (!attribute) {
        glDisableVertexAttribArray(location);
        return 0;
    }
    count = std::min(count, attribute->size());
    const std::size_t bytes = upload_attribute(buffer, *attribute);
    const bool scalar = attribute->type() == ElementType::Float;
    glVertexAttribPointer(location, scalar ? 1 : 4, GL_FLOAT, GL_FALSE, scalar ? 4 : 16, nullptr);
    glEnableVertexAttribArray(location);
    return bytes;
}

// Copies any attribute (Float, Int, UInt, their vectors, a view such as velocity.y) as the vertex
// attribute at `location`, read in place by its stride and offset; the shader converts to float.
// Shortens `count` to the attribute's; returns the bytes.
std::size_t upload_in_place(Buffer& buffer, const Attribute& attribute, GLuint location,
                            std::size_t& count) {
    count = std::min(count, attribute.size());
    const std::size_t bytes = upload_attribute(buffer, attribute);
    const auto scalar = component_type(attribute.type());
    const GLenum gl_type = scalar == ElementType::Int    ? GL_INT
                           : scalar == ElementType::UInt ? GL_UNSIGNED_INT
                                                         : GL_FLOAT;
    glVertexAttribPointer(location, GLint(component_count(attribute.type())), gl_type, GL_FALSE,
                          GLsizei(attribute.stride()),
                          // GL takes the offset into the bound buffer as a pointer.
                          reinterpret_cast<const void*>(  // NOLINT(performance-no-int-to-ptr)
                              attribute.byte_offset()));
    glEnableVertexAttribArray(location);
    return bytes;
}

// Copies one float per object as the vertex attribute at `location`; shortens `count`.
std::size_t upload_values(Buffer& buffer, const std::vector<float>& values, GLuint location,
                          std::size_t& count) {
    count = std::min(count, values.size());
    const std::size_t bytes = upload_bytes(buffer, values.data(), values.size() * sizeof(float));
    glVertexAttribPointer(location, 1, GL_FLOAT, GL_FALSE, sizeof(float), nullptr);
    glEnableVertexAttribArray(location);
    return bytes;
}

// Wedges (corners a, b, c) and planes (point, normal): groups of Float3 attributes only, at the
// locations 0, 1, … of wedge.vert and plane.vert; not drawn when one is missing.
template <typename Batch, std::size_t N>
std::size_t upload_float3_group(std::map<std::string, Batch, std::less<>>& batches,
                                const ObjectGroup& group, const std::array<const char*, N>& names,
                                const std::array<Buffer Batch::*, N>& buffers) {
    std::array<const Attribute*, N> attributes{};
    for (std::size_t i = 0; i < N; ++i)
        attributes[i] = find_attribute(group, names[i], ElementType::Float3);
    if (std::find(attributes.begin(), attributes.end(), nullptr) != attributes.end())
        return 0;
    auto& batch = batches[group.name()];
    if (!batch.vao)
        glGenVertexArrays(1, &batch.vao);
    glBindVertexArray(batch.vao);
    std::size_t count = attributes[0]->size(), bytes = 0;
    for (std::size_t i = 0; i < N; ++i)
        bytes += upload_floats(batch.*buffers[i], attributes[i], GLuint(i), count);
    batch.count = GLsizei(count);
    glBindVertexArray(0);
    return bytes;
}

void delete_buffer(Buffer& buffer) {
    if (buffer.id)
        glDeleteBuffers(1, &buffer.id);
    buffer = {};
}

void release(BodyBatch& batch) {
    delete_buffer(batch.position);
    delete_buffer(batch.radius);
    delete_buffer(batch.orientation);
    delete_buffer(batch.value);
    delete_buffer(batch.half_length);
    delete_buffer(batch.selected);
    delete_buffer(batch.half_extents);
    glDeleteVertexArrays(1, &batch.vao);
}
void release(WedgeBatch& batch) {
    delete_buffer(batch.a);
    delete_buffer(batch.b);
    delete_buffer(batch.c);
    glDeleteVertexArrays(1, &batch.vao);
}
void release(PlaneBatch& batch) {
    delete_buffer(batch.point);
    delete_buffer(batch.normal);
    glDeleteVertexArrays(1, &batch.vao);
}

// Groups gone from the data set (another set became active) are dropped.
template <typename Batches>
void prune(Batches& batches, const std::vector<std::string>& seen) {
    for (auto it = batches.begin(); it != batches.end();) {
        if (std::find(seen.begin(), seen.end(), it->first) == seen.end()) {
            release(it->second);
            it = batches.erase(it);
        } else {
            ++it;
        }
    }
}

// SPH particles (group type sph_particle) become a fluid when the data set has the fluid
// parameters (docs/sph.md): h = smoothing_length, the volume m/ρ0 of particle_mass/rest_density.
// The bounds of the centres (O(N), like the upload they follow) give the fluid grid its depth.
void set_fluid(BodyBatch& batch, const ObjectGroup& group, const Parameters& parameters) {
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

void set_view_uniforms(Program& program, const View& view) {
    program.set("view_projection", view.view_projection);
    program.set("eye", view.eye);
    program.set("view_direction", view.forward);
    program.set("camera_up", view.up);
    program.set("orthographic", int(view.orthographic));
}

}  // namespace

const Attribute* find_attribute(const ObjectGroup& group, const std::string& name,
                                ElementType type) {
    if (!group.has_attribute(name))
        return nullptr;
    const Attribute& attribute = group.attribute(name);
    return attribute.type() == type ? &attribute : nullptr;
}

BodyBatches::~BodyBatches() {
    for (auto& [name, batch] : bodies_)
        release(batch);
    for (auto& [name, batch] : walls_)
        release(batch);
    for (auto& [name, batch] : wedges_)
        release(batch);
}

std::size_t BodyBatches::upload(const DataSet& set, const RenderSettings& settings,
                                bool measure_radius) {
    std::size_t bytes = 0;
    any_selection_ = false;
    std::vector<std::string> seen_bodies, seen_planes, seen_wedges;
    for (const ObjectGroup& group : set.groups()) {
        if (drawn_as_spheres(group.type()) || group.type() == ObjectType::Capsule ||
            group.type() == ObjectType::Cylinder || group.type() == ObjectType::Box) {
            const BodyKind kind = group.type() == ObjectType::Capsule    ? BodyKind::Capsule
                                  : group.type() == ObjectType::Cylinder ? BodyKind::Cylinder
                                  : group.type() == ObjectType::Box      ? BodyKind::Box
                                                                         : BodyKind::Sphere;
            bytes += upload_bodies(group, set.materials(), kind, settings, measure_radius);
            if (bodies_.count(group.name())) {
                auto& batch = bodies_[group.name()];
                batch.sink = group.type() == ObjectType::Sink;
                set_fluid(batch, group, set.parameters());
            }
            seen_bodies.push_back(group.name());
        } else if (group.type() == ObjectType::Plane) {
            bytes += upload_planes(group);
            seen_planes.push_back(group.name());
        } else if (group.type() == ObjectType::Wedge) {
            bytes += upload_wedges(group);
            seen_wedges.push_back(group.name());
        }
    }
    bytes += upload_tank_walls(set, seen_planes);
    prune(bodies_, seen_bodies);
    prune(walls_, seen_planes);
    prune(wedges_, seen_wedges);
    // Wedges are clipped by the outer sphere of the double-sphere boundary (docs/labsphere.md).
    const auto& parameters = set.parameters();
    boundary_offset_ = glm::vec3(0.f);
    for (const char* part : {"boundary_offset", "boundary_offset_low"})
        if (parameters.has(part) && parameters.get(part).type() == ElementType::Float3) {
            const auto v = parameters.as<Float3>(part);
            boundary_offset_ += glm::vec3(v.x, v.y, v.z);
        }
    boundary_radius_ = 0.f;
    if (parameters.has("double_sphere_centre") && parameters.has("double_sphere_outer_radius")) {
        const auto centre = parameters.as<Float3>("double_sphere_centre");
        boundary_centre_ = {centre.x, centre.y, centre.z};
        boundary_radius_ = parameters.as<float>("double_sphere_outer_radius");
    }
    return bytes;
}

// An SPH tank's walls are penalty forces on the domain's faces, not plane groups: drawn as the
// six faces of the domain box, like a DEM scene's walls.
std::size_t BodyBatches::upload_tank_walls(const DataSet& set,
                                           std::vector<std::string>& seen_planes) {
    const bool any_fluid = std::any_of(bodies_.begin(), bodies_.end(),
                                       [](const auto& entry) { return entry.second.fluid; });
    if (!seen_planes.empty() || !any_fluid || !set.parameters().has("domain_min") ||
        !set.parameters().has("domain_max"))
        return 0;
    const auto lo = set.parameters().as<Float3>("domain_min");
    const auto hi = set.parameters().as<Float3>("domain_max");
    DataSet tank("tank");
    auto& faces = tank.add_group("tank walls", ObjectType::Plane, 6);
    auto& point = faces.add_attribute("point", ElementType::Float3, Float3{});
    auto& normal = faces.add_attribute("normal", ElementType::Float3, Float3{});
    const Float3 inward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (std::size_t i = 0; i < 6; ++i) {
        point.set(i, i % 2 == 0 ? lo : hi);
        normal.set(i, inward[i]);
    }
    const std::size_t bytes = upload_planes(faces);
    seen_planes.push_back(faces.name());
    return bytes;
}

std::size_t BodyBatches::upload_bodies(const ObjectGroup& group, const ObjectGroup& materials,
                                       BodyKind kind, const RenderSettings& settings,
                                       bool measure_radius) {
    const Colouring& colouring = settings.colouring;
    const Attribute* position = find_attribute(group, "position", ElementType::Float3);
    if (!position)
        return 0;
    std::size_t bytes = 0;
    auto& batch = bodies_[group.name()];
    batch.kind = kind;
    if (!batch.vao)
        glGenVertexArrays(1, &batch.vao);
    glBindVertexArray(batch.vao);
    std::size_t count = position->size();
    bytes += upload_floats(batch.position, position, kPosition, count);

    const Attribute* radius = find_attribute(group, "radius", ElementType::Float);
    batch.has_radius = radius != nullptr;
    bytes += upload_floats(batch.radius, radius, kRadius, count);
    if (radius && measure_radius) {
        const auto lock = radius->lock();
        for (float r : radius->values<float>())
            max_radius_ = std::max(max_radius_, r);
    }

    const Attribute* orientation = find_attribute(group, "orientation", ElementType::Quaternion);
    batch.has_orientation = orientation != nullptr;
    bytes += upload_floats(batch.orientation, orientation, kOrientation, count);

    const Attribute* half_extents = kind == BodyKind::Box
                                        ? find_attribute(group, "half_extents", ElementType::Float3)
                                        : nullptr;
    batch.has_half_extents = half_extents != nullptr;
    bytes += upload_floats(batch.half_extents, half_extents, kHalfExtents, count);
    const Attribute* half_length = kind == BodyKind::Sphere || kind == BodyKind::Box
                                       ? nullptr
                                       : find_attribute(group, "half_length", ElementType::Float);
    batch.has_half_length = half_length != nullptr;
    bytes += upload_floats(batch.half_length, half_length, kHalfLength, count);

    batch.has_selection = false;
    glDisableVertexAttribArray(kSelected);
    const std::string& selection = settings.selection_attribute;
    if (!selection.empty() && group.has_attribute(selection)) {
        const Attribute& selected = group.attribute(selection);
        if (component_count(selected.type()) == 1) {
            bytes += upload_in_place(batch.selected, selected, kSelected, count);
            batch.has_selection = true;
            any_selection_ = true;
        }
    }

    batch.value_components = 0;
    glDisableVertexAttribArray(kValue);
    if (colouring.material) {
        if (const auto values = material_values(group, materials, colouring.attribute)) {
            bytes += upload_values(batch.value, *values, kValue, count);
            batch.value_components = 1;
        }
    } else if (!colouring.attribute.empty() && group.has_attribute(colouring.attribute)) {
        const Attribute& value = group.attribute(colouring.attribute);
        bytes += upload_in_place(batch.value, value, kValue, count);
        batch.value_components = int(component_count(value.type()));
    }
    batch.count = GLsizei(count);
    glBindVertexArray(0);
    return bytes;
}

std::size_t BodyBatches::upload_wedges(const ObjectGroup& group) {
    return upload_float3_group<WedgeBatch, 3>(wedges_, group, {"corner_a", "corner_b", "corner_c"},
                                              {&WedgeBatch::a, &WedgeBatch::b, &WedgeBatch::c});
}

std::size_t BodyBatches::upload_planes(const ObjectGroup& group) {
    return upload_float3_group<PlaneBatch, 2>(walls_, group, {"point", "normal"},
                                              {&PlaneBatch::point, &PlaneBatch::normal});
}

std::size_t BodyBatches::draw(const View& view, const RenderSettings& settings, bool depth_only) {
    const std::size_t drawn = draw_bodies(view, settings, depth_only, false);
    draw_wedges(view, depth_only);
    return drawn;
}

void BodyBatches::draw_selected(const View& view, const RenderSettings& settings) {
    draw_bodies(view, settings, true, true);
}

// The G-buffer programs (depth_only: the shadow-map programs) of each body kind.
Program& BodyBatches::program_for(BodyKind kind, bool depth_only) {
    switch (kind) {
        case BodyKind::Capsule:
            return depth_only ? capsule_depth_ : capsule_gbuffer_;
        case BodyKind::Cylinder:
            return depth_only ? cylinder_depth_ : cylinder_gbuffer_;
        case BodyKind::Box:
            return depth_only ? box_depth_ : box_gbuffer_;
        default:
            return depth_only ? sphere_depth_ : sphere_gbuffer_;
    }
}

std::size_t BodyBatches::draw_bodies(const View& view, const RenderSettings& settings,
                                     bool depth_only, bool selected_only) {
    std::size_t drawn = 0;
    for (auto& [name, batch] : bodies_) {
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
        drawn += std::size_t(batch.count);
    }
    glBindVertexArray(0);
    return drawn;
}

void BodyBatches::draw_wedges(const View& view, bool depth_only) {
    if (wedges_.empty())
        return;
    Program& program = depth_only ? wedge_depth_ : wedge_gbuffer_;
    program.use();
    set_view_uniforms(program, view);
    program.set("boundary_centre", boundary_centre_);
    program.set("boundary_radius", boundary_radius_);
    for (auto& [name, batch] : wedges_) {
        glBindVertexArray(batch.vao);
        glDrawArrays(GL_POINTS, 0, batch.count);
    }
    glBindVertexArray(0);
}

// Transparent, depth tested against the ray-cast surfaces, not writing depth.
std::size_t BodyBatches::draw_planes(const View& view, const SceneBox& box,
                                     const RenderSettings& settings,
                                     const std::function<void(Program&)>& set_shading) {
    if (walls_.empty())
        return 0;
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    planes_.use();
    set_shading(planes_);
    planes_.set("view_projection", view.view_projection);
    planes_.set("domain_min", box.min);
    planes_.set("domain_max", box.max);
    planes_.set("boundary_offset", boundary_offset_);
    planes_.set("plane_colour", settings.plane_colour);
    planes_.set("plane_opacity", settings.plane_opacity);
    planes_.set("edge_width", 0.004f * glm::length(box.max - box.min));
    std::size_t drawn = 0;
    for (auto& [name, batch] : walls_) {
        glBindVertexArray(batch.vao);
        glDrawArrays(GL_POINTS, 0, batch.count);
        drawn += std::size_t(batch.count);
    }
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    return drawn;
}

std::vector<FluidParticles> BodyBatches::fluids(const RenderSettings& settings) const {
    std::vector<FluidParticles> fluids;
    for (const auto& [name, batch] : bodies_)
        if (batch.fluid && batch.count > 0 && settings.effects.fluid)
            fluids.push_back({batch.position.id, batch.count,
                              settings.fluid_kernel_scale * batch.smoothing_length,
                              batch.particle_volume, batch.lo, batch.hi});
    return fluids;
}

}  // namespace viper::viewer::detail

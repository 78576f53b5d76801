#include "libcompute/simulators/dem/dem_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/data/device_sync.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/simulators/labsphere/labsphere.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"

namespace viper::dem {

namespace {

constexpr const char* kAdvancePositions = "advance positions and rotations";
constexpr const char* kUpdateNeighbours = "update neighbour lists";
constexpr const char* kResetForces = "reset forces and torques";
constexpr const char* kSphereCollisions = "sphere collisions";
constexpr const char* kBoundaryCollisions = "boundary collisions";
constexpr const char* kGravity = "gravity";
constexpr const char* kAdvanceVelocities = "advance velocities";
constexpr const char* kCopyToHost = "copy to host";
constexpr const char* kCheck = "check for failures";
constexpr const char* kForces = "forces";       // reset + sphere + boundary collisions + gravity
constexpr const char* kFastStep = "fast step";  // a whole step, dem_fast_step.hpp
// LabSphere objects (labsphere.hpp): no-ops without a launch when the data set has none.
constexpr const char* kDoubleSphere = "double sphere boundary";
constexpr const char* kWedges = "wedge collisions";
constexpr const char* kSinks = "sinks";
// Overlap (of the smaller radius) beyond which the run stops: the contact model is no longer
// meaningful and dt is almost certainly too large (docs/dem.md, guards).
constexpr float kMaxOverlapRatio = 0.5f;
constexpr vp_uint kNoFailure = 0xFFFFFFFFu;

std::string fast_refusal(const std::string& data_set) {
    return "data set '" + data_set +
           "' has LabSphere objects (wedges, sinks or a double-sphere boundary), which the fast "
           "program does not handle: run the thesis or fused program (DemOptions::program, "
           "viper run --program thesis)";
}

// A domain bound beyond this is "unbounded": the grid then covers the spheres' bounding box.
constexpr float kUnbounded = 1e29f;

std::uint32_t checked_count(std::size_t n, const std::string& what) {
    if (n > std::numeric_limits<std::uint32_t>::max() / 2)
        throw Error(what + ": " + std::to_string(n) + " elements are more than viper supports");
    return static_cast<std::uint32_t>(n);
}

cl_float4 to_cl(const Float3& v) {
    return cl_float4{{v.x, v.y, v.z, 0.f}};
}

// The region the broad phase grid covers: the closed domain if it has one, else the spheres'
// bounding box with a margin (spheres leaving it are still found, only less efficiently).
void grid_bounds(const DataSet& set, const ObjectGroup& spheres, float max_radius, Float3& min,
                 Float3& max) {
    min = set.parameters().as<Float3>("domain_min");
    max = set.parameters().as<Float3>("domain_max");
    const bool bounded = std::abs(min.x) < kUnbounded && std::abs(min.y) < kUnbounded &&
                         std::abs(min.z) < kUnbounded && std::abs(max.x) < kUnbounded &&
                         std::abs(max.y) < kUnbounded && std::abs(max.z) < kUnbounded;
    if (bounded || spheres.size() == 0) {
        if (!bounded)
            min = Float3{}, max = Float3{1, 1, 1};
        return;
    }
    const auto& position = spheres.attribute("position");
    min = max = position.at<Float3>(0);
    for (std::size_t i = 1; i < spheres.size(); ++i) {
        const auto& p = position.at<Float3>(i);
        min = Float3{std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
        max = Float3{std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
    }
    const float margin =
        2.f * max_radius + 0.1f * std::max({max.x - min.x, max.y - min.y, max.z - min.z});
    min = Float3{min.x - margin, min.y - margin, min.z - margin};
    max = Float3{max.x + margin, max.y + margin, max.z + margin};
}

}  // namespace

struct DemSimulator::Bound {
    std::uint32_t spheres = 0;
    std::uint32_t walls = 0;
    std::uint32_t materials = 0;
    TranslationBuffers translation;
    RotationBuffers rotation;
    BufferId velocity, angular_velocity, radius, material, max_overlap;
    BufferId wall_point, wall_normal, wall_material;
    BufferId captured = kNoBuffer;  // the sinks' "captured" attribute, if the set has sinks
    ParticleBuffers particles;
    BroadphaseSettings settings;
};

DemSimulator::DemSimulator(ComputeContext& context, DataSets data_sets, DemOptions options)
    : ParticleSimulator("dem", "DEM", context, std::move(data_sets), options, named_programs()),
      options_(std::move(options)) {
    auto& kernels = context.kernels();
    const auto program = kernels.build_program("dem/dem.cl");
    sphere_kernel_ = kernels.create_kernel(program, "dem_sphere_collisions");
    wall_kernel_ = kernels.create_kernel(program, "dem_wall_collisions");
    gravity_kernel_ = kernels.create_kernel(program, "dem_gravity");
    check_kernel_ = kernels.create_kernel(program, "dem_check");
    forces_kernel_ = kernels.create_kernel(program, "dem_forces");
    check_status_ = context.buffers().create("dem check status", 3 * sizeof(vp_uint));

    auto& sequence = control_sequence();
    sequence.register_step(kAdvancePositions, [this] { advance_positions_and_rotations(); });
    sequence.register_step(kUpdateNeighbours, [this] { update_neighbour_lists(); });
    sequence.register_step(kResetForces, [this] { reset_forces_and_torques(); });
    sequence.register_step(kSphereCollisions, [this] { sphere_collisions(); });
    sequence.register_step(kBoundaryCollisions, [this] { boundary_collisions(); });
    sequence.register_step(kGravity, [this] { gravity(); });
    sequence.register_step(kAdvanceVelocities, [this] {
        advance_velocities();
        advance_clock(static_cast<double>(dt()));
    });
    sequence.register_step(kCopyToHost, [this] { copy_to_host(); });
    sequence.register_step(kCheck, [this] { check_for_failures(); });
    sequence.register_step(kForces, [this] { forces(); });
    sequence.register_step(kFastStep, [this] { fast_step(); });
    sequence.register_step(kDoubleSphere, [this] {
        if (labsphere_)
            labsphere_->double_sphere_boundary(labsphere_buffers(), params());
    });
    sequence.register_step(kWedges, [this] {
        if (labsphere_)
            labsphere_->wedge_collisions(labsphere_buffers(), params());
    });
    sequence.register_step(kSinks, [this] {
        if (labsphere_)
            labsphere_->apply_sinks(labsphere_buffers(), params());
    });
    start(options_);
}

DemSimulator::~DemSimulator() {
    shutdown();
    auto& buffers = context().buffers();
    buffers.destroy(check_status_);
    if (pair_table_ != kNoBuffer)
        buffers.destroy(pair_table_);
}

std::vector<std::string> DemSimulator::thesis_program() {
    return {kAdvancePositions,
            kUpdateNeighbours,
            kResetForces,
            kSphereCollisions,
            kBoundaryCollisions,
            kGravity,
            kDoubleSphere,
            kWedges,
            kSinks,
            kAdvanceVelocities,
            kCheck};
}

std::vector<std::string> DemSimulator::fused_program() {
    return {kAdvancePositions,
            kUpdateNeighbours,
            kForces,
            kDoubleSphere,
            kWedges,
            kSinks,
            kAdvanceVelocities,
            kCheck};
}

// The fast step includes the neighbour-list update, the check for failures and the clock.
std::vector<std::string> DemSimulator::fast_program() {
    return {kFastStep};
}

const std::vector<NamedProgram>& DemSimulator::named_programs() {
    static const std::vector<NamedProgram> programs = {{"thesis", DemSimulator::thesis_program()},
                                                       {"fused", DemSimulator::fused_program()},
                                                       {"fast", DemSimulator::fast_program()}};
    return programs;
}

std::vector<std::string> DemSimulator::program_named(const std::string& name) {
    return program_steps(named_programs(), name, "DEM");
}

// ---- host <-> device --------------------------------------------------------------------------

void DemSimulator::bind() {
    auto& buffers = context().buffers();
    allocate_device_buffers(data_sets(), buffers, BufferRole::Simulation);
    auto& set = data_sets().active();
    push_dirty(set, buffers, BufferRole::Simulation);

    auto& spheres = set.group(options_.spheres);
    auto& walls = set.group(options_.walls);
    // One sphere group is simulated; spheres elsewhere would silently stand still.
    for (const ObjectGroup& group : set.groups()) {
        if (group.type() == ObjectType::Sphere && group.name() != options_.spheres &&
            group.size() > 0)
            throw Error("data set '" + set.name() + "': sphere group '" + group.name() +
                        "' would not be simulated: the DEM simulator moves the group '" +
                        options_.spheres + "' only (put all spheres there)");
    }
    auto b = std::make_unique<Bound>();
    b->spheres = checked_count(spheres.size(), "group '" + options_.spheres + "'");
    b->walls = checked_count(walls.size(), "group '" + options_.walls + "'");
    b->materials = checked_count(set.materials().size(), "materials");
    if (b->materials == 0 && (b->spheres > 0))
        throw Error("data set '" + set.name() + "': spheres need at least one material");
    auto id = [](const ObjectGroup& group, const char* attribute) {
        return group.attribute(attribute).simulation_buffer();
    };
    b->translation = {id(spheres, "position"), id(spheres, "position_low"), id(spheres, "velocity"),
                      id(spheres, "force"), id(spheres, "mass")};
    b->rotation = {id(spheres, "angular_velocity"), id(spheres, "orientation"),
                   id(spheres, "torque"), id(spheres, "mass"), id(spheres, "radius")};
    b->velocity = id(spheres, "velocity");
    b->angular_velocity = id(spheres, "angular_velocity");
    b->radius = id(spheres, "radius");
    b->material = id(spheres, "material");
    b->max_overlap = id(spheres, "max_overlap");
    // Sinks mark what they captured (labsphere_data.hpp); the guard leaves those spheres be.
    if (labsphere::has_labsphere_objects(set) && spheres.has_attribute(labsphere::kCaptured))
        b->captured = id(spheres, labsphere::kCaptured);
    b->wall_point = id(walls, "point");
    b->wall_normal = id(walls, "normal");
    b->wall_material = id(walls, "material");
    b->particles = {b->translation.position, b->translation.position_low, b->radius, b->spheres};

    float max_radius = 0;
    const auto& radius = spheres.attribute("radius");
    const auto& material = spheres.attribute("material");
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        max_radius = std::max(max_radius, radius.at<float>(i));
        if (material.at<std::uint32_t>(i) >= b->materials)
            throw Error("group '" + options_.spheres + "': sphere " + std::to_string(i) +
                        " has material " + std::to_string(material.at<std::uint32_t>(i)) +
                        " but there are " + std::to_string(b->materials) + " materials");
    }
    b->settings.max_radius = max_radius > 0 ? max_radius : 0.5f;
    b->settings.skin = rebuild().policy().offset_fraction * b->settings.max_radius;
    grid_bounds(set, spheres, b->settings.max_radius, b->settings.bounds_min,
                b->settings.bounds_max);
    bound_ = std::move(b);
    rebuild().invalidate();  // positions or counts may have changed on the host
    upload_pair_table();
    // LabSphere objects: their steps exist only for data sets that have them (thesis §3.2).
    if (labsphere::has_labsphere_objects(set)) {
        if (!labsphere_)
            labsphere_ = std::make_unique<labsphere::LabSphereSteps>(context());
        labsphere_->bind(set, options_.spheres);
        const auto& steps = control_sequence().steps();
        if (std::find(steps.begin(), steps.end(), kFastStep) != steps.end())
            throw Error(fast_refusal(set.name()));
    } else {
        labsphere_.reset();
    }
}

void DemSimulator::upload_pair_table() {
    auto& set = data_sets().active();
    const auto n = bound_->materials;
    std::vector<vp_contact_params> table(std::size_t{n} * n);
    for (std::uint32_t a = 0; a < n; ++a) {
        for (std::uint32_t b = 0; b < n; ++b) {
            const auto pair = combine(material(set, a), material(set, b));
            table[a * n + b] = {pair.stiffness, pair.normal_damping, pair.tangential_damping,
                                pair.friction};
        }
    }
    auto& buffers = context().buffers();
    const auto bytes = std::max<std::size_t>(table.size(), 1) * sizeof(vp_contact_params);
    if (pair_table_ == kNoBuffer)
        pair_table_ = buffers.create("dem pair table", bytes);
    else if (buffers.size(pair_table_) < bytes)
        buffers.resize(pair_table_, bytes, false);
    buffers.write(pair_table_, std::span<const vp_contact_params>(table));
    set.materials().clear_dirty();  // materials live on the device only as this table
}

void DemSimulator::upload_dirty() {
    auto& set = data_sets().active();
    // What bind() derives from the data: the material count (the pair table's size and the
    // kernels' bound on the ids; steering splits materials, thesis §6.5) and the largest radius
    // (the broad phase's cell size and skin): a command that changed either binds again.
    if (set.materials().size() != bound_->materials ||
        !set.group(options_.spheres).attribute("radius").dirty().empty()) {
        bind();
        return;
    }
    push_dirty(set, context().buffers(), BufferRole::Simulation);
    bool materials_changed = false;
    for (const Attribute& attribute : set.materials().attributes())
        materials_changed = materials_changed || !attribute.dirty().empty();
    if (materials_changed)
        upload_pair_table();
}

// ---- the control sequence (thesis §3.2) -------------------------------------------------------

void DemSimulator::evaluate_forces() {
    update_neighbour_lists();
    forces();
    labsphere_forces();
}

void DemSimulator::advance_positions_and_rotations() {
    stop_fast_step();
    const float dt = this->dt();
    advance_moving_boundary(dt);
    integrator().advance_positions(bound_->translation, bound_->spheres, dt);
    integrator().advance_rotations(bound_->rotation, bound_->spheres, dt);
}

void DemSimulator::update_neighbour_lists() {
    ParticleSimulator::update_neighbour_lists(bound_->particles, bound_->settings, dt());
}

void DemSimulator::reset_forces_and_torques() {
    auto& buffers = context().buffers();
    const auto bytes = std::size_t{bound_->spheres} * sizeof(cl_float4);
    const cl_float4 zero{};
    buffers.fill(bound_->translation.force, &zero, sizeof(zero), 0, bytes);
    buffers.fill(bound_->rotation.torque, &zero, sizeof(zero), 0, bytes);
}

// The domain the guard counts spheres outside of: the scene's, moved with the boundary.
std::pair<Float3, Float3> DemSimulator::domain() const {
    const auto& parameters = data_sets().active().parameters();
    const Float3 shift = displacement(moving_boundary());
    const auto moved = [&](Float3 v) {
        return Float3{v.x + shift.x, v.y + shift.y, v.z + shift.z};
    };
    return {moved(parameters.as<Float3>("domain_min")), moved(parameters.as<Float3>("domain_max"))};
}

float DemSimulator::dt() const {
    return data_sets().active().parameters().as<float>("dt");
}

// The kernels' step parameters (kernels/common/viper_shared.h) from the active data set.
vp_dem_params DemSimulator::params() const {
    const auto& b = *bound_;
    const auto& parameters = data_sets().active().parameters();
    vp_dem_params p{};
    p.gravity = to_cl(parameters.as<Float3>("gravity"));
    p.external_force = to_cl(parameters.as<Float3>("external_force"));
    const MovingBoundary& boundary = moving_boundary();
    p.boundary_offset = to_cl(boundary.offset);
    p.boundary_offset_low = to_cl(boundary.offset_low);
    p.boundary_velocity = to_cl(boundary.velocity);
    p.dt = parameters.as<float>("dt");
    p.half_dt = 0.5f * p.dt;
    p.sphere_count = b.spheres;
    p.wall_count = b.walls;
    p.material_count = b.materials;
    return p;
}

labsphere::SphereBuffers DemSimulator::labsphere_buffers() const {
    const auto& b = *bound_;
    return {b.spheres,
            b.translation.position,
            b.translation.position_low,
            b.velocity,
            b.angular_velocity,
            b.radius,
            b.material,
            b.translation.force,
            b.rotation.torque,
            b.max_overlap,
            pair_table_};
}

void DemSimulator::labsphere_forces() {
    if (!labsphere_)
        return;
    const auto buffers = labsphere_buffers();
    const auto p = params();
    labsphere_->double_sphere_boundary(buffers, p);
    labsphere_->wedge_collisions(buffers, p);
    labsphere_->apply_sinks(buffers, p);
}

// The contact kernels of kernels/dem/dem.cl take the sphere state first, then their own
// arguments (`middle`), then the pair table, force, torque, max_overlap and the parameters.
template <class... Middle>
void DemSimulator::set_contact_args(KernelId kernel, const Middle&... middle) {
    const auto& b = *bound_;
    context().kernels().set_args(kernel, b.translation.position, b.translation.position_low,
                                 b.velocity, b.angular_velocity, b.radius, b.material, middle...,
                                 pair_table_, b.translation.force, b.rotation.torque, b.max_overlap,
                                 params());
}

void DemSimulator::sphere_collisions() {
    const auto& b = *bound_;
    if (b.spheres == 0)
        return;
    const auto& lists = search().lists();
    set_contact_args(sphere_kernel_, lists.counts, lists.neighbours, lists.capacity);
    context().kernels().enqueue_elements(sphere_kernel_, b.spheres, VP_PARTICLE_LOCAL_SIZE);
}

void DemSimulator::boundary_collisions() {
    const auto& b = *bound_;
    if (b.walls == 0 || b.spheres == 0)
        return;
    set_contact_args(wall_kernel_, b.wall_point, b.wall_normal, b.wall_material);
    context().kernels().enqueue_elements(wall_kernel_, b.spheres, VP_PARTICLE_LOCAL_SIZE);
}

void DemSimulator::forces() {
    const auto& b = *bound_;
    if (b.spheres == 0)
        return;
    const auto& lists = search().lists();
    set_contact_args(forces_kernel_, lists.counts, lists.neighbours, lists.capacity, b.wall_point,
                     b.wall_normal, b.wall_material, b.translation.mass);
    context().kernels().enqueue_elements(forces_kernel_, b.spheres, VP_PARTICLE_LOCAL_SIZE);
}

void DemSimulator::gravity() {
    const auto& b = *bound_;
    auto& kernels = context().kernels();
    kernels.set_args(gravity_kernel_, b.translation.mass, b.translation.force, params());
    kernels.enqueue_elements(gravity_kernel_, b.spheres, VP_PARTICLE_LOCAL_SIZE);
}

void DemSimulator::advance_velocities() {
    const float dt = this->dt();
    integrator().advance_velocities(bound_->translation, bound_->spheres, dt);
    integrator().advance_angular_velocities(bound_->rotation, bound_->spheres, dt);
}

void DemSimulator::check_for_failures() {
    auto& buffers = context().buffers();
    auto& kernels = context().kernels();
    const auto& b = *bound_;
    if (b.spheres == 0)
        return;
    const vp_uint no_failure = kNoFailure, zero = 0;  // enqueued fills: no wait before the kernel
    buffers.fill(check_status_, &no_failure, sizeof(vp_uint), 0, sizeof(vp_uint));
    buffers.fill(check_status_, &zero, sizeof(vp_uint), sizeof(vp_uint), 2 * sizeof(vp_uint));
    // Without sinks no sphere is captured; any buffer stands in for the unread argument.
    const BufferId captured = b.captured != kNoBuffer ? b.captured : check_status_;
    const auto [domain_min, domain_max] = domain();
    kernels.set_args(check_kernel_, b.translation.position, b.translation.position_low, b.velocity,
                     b.max_overlap, captured, vp_uint(b.captured != kNoBuffer), check_status_,
                     to_cl(domain_min), to_cl(domain_max), kMaxOverlapRatio, b.spheres);
    kernels.enqueue_elements(check_kernel_, b.spheres, VP_PARTICLE_LOCAL_SIZE);
    vp_uint status[3];
    buffers.read(check_status_, 0, status, sizeof(status));
    spheres_outside_ = status[2];
    if (status[0] != kNoFailure)
        report_failure(status[0], status[1]);
}

// Names the sphere and what is wrong with it, from its current device state.
void DemSimulator::report_failure(std::uint32_t i, std::uint32_t failure) {
    copy_to_host();
    const auto& spheres = data_sets().active().group(options_.spheres);
    std::string what;
    if (failure & 1u) {
        what = "non-finite position " + spheres.attribute("position").print(i) + " or velocity " +
               spheres.attribute("velocity").print(i);
    } else {
        what = "overlap of " +
               std::to_string(spheres.attribute("max_overlap").at<float>(i) * 100.f) +
               "% of a radius (limit " + std::to_string(kMaxOverlapRatio * 100.f) +
               "%); dt is probably too large for the stiffness";
    }
    throw Error("step " + std::to_string(steps()) + ": sphere " + std::to_string(i) + " of '" +
                options_.spheres + "': " + what);
}

// ---- the fast program (dem_fast_step.hpp) ---------------------------------------------------

DemFastBinding DemSimulator::fast_binding() const {
    const auto& b = *bound_;
    DemFastBinding f;
    f.spheres = b.spheres;
    f.walls = b.walls;
    f.position = b.translation.position;
    f.position_low = b.translation.position_low;
    f.velocity = b.velocity;
    f.angular_velocity = b.angular_velocity;
    f.orientation = b.rotation.orientation;
    f.force = b.translation.force;
    f.torque = b.rotation.torque;
    f.mass = b.translation.mass;
    f.radius = b.radius;
    f.material = b.material;
    f.max_overlap = b.max_overlap;
    f.wall_point = b.wall_point;
    f.wall_normal = b.wall_normal;
    f.wall_material = b.wall_material;
    f.pair_table = pair_table_;
    f.settings = b.settings;
    // The fast step evaluates the displacement rule in its kernel at no cost, so it applies it
    // for fixed_skip too (never later than the thesis rule would, docs/dem.md).
    f.rebuild_every_step = rebuild_schedule().policy().rule == RebuildRule::every_step;
    f.spatial_order = options_.fast_spatial_order;
    return f;
}

void DemSimulator::fast_step() {
    const auto& set = data_sets().active();
    if (labsphere_)
        throw Error(fast_refusal(set.name()));
    if (!fast_)
        fast_ = std::make_unique<DemFastStep>(context(), options_.fast_step_width);
    const auto binding = fast_binding();
    // The step's forces are those of step n+1 (dem_fast_step.hpp): the boundary of n+1.
    advance_moving_boundary(dt());
    const auto p = params();
    if (!fast_->entered())
        fast_->enter(binding, p);
    const auto [domain_min, domain_max] = domain();
    const DemFastLimits limits{domain_min, domain_max, kMaxOverlapRatio};
    const auto status = fast_->step(binding, p, limits, search());
    if (status.rebuilt_lists)
        count_neighbour_build();
    advance_clock(static_cast<double>(p.dt));
    spheres_outside_ = status.outside_domain;
    if (status.failed_sphere != DemFastStatus::kNoFailure)
        report_failure(status.failed_sphere, status.failure);
}

void DemSimulator::leave_fast_program() {
    if (fast_)
        fast_->leave(fast_binding());
}

void DemSimulator::discard_fast_program() {
    if (fast_)
        fast_->discard();
}

void DemSimulator::stop_fast_step() {
    if (!fast_ || !fast_->entered())
        return;
    fast_->leave(fast_binding());
    fast_->discard();
    rebuild().invalidate();  // the fast step built the lists for other positions
}

}  // namespace viper::dem

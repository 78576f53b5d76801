#include "libcompute/simulators/sph/sph_simulator.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include "libcompute/runtime/data/device_sync.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper::sph {

namespace {

constexpr const char* kAdvancePositions = "advance positions";
constexpr const char* kUpdateNeighbours = "update neighbour lists";
constexpr const char* kDensity = "density and pressure";
constexpr const char* kForces = "forces";
constexpr const char* kAdvanceVelocities = "advance velocities";
constexpr const char* kCheck = "check";
constexpr const char* kFastStep = "fast step";  // a whole step, sph_fast_step.hpp

constexpr vp_uint kNoFailure = 0xffffffffu;

std::uint32_t checked_count(std::size_t count, const std::string& what) {
    if (count > std::numeric_limits<std::uint32_t>::max() / 4)
        throw Error(what + ": too many particles (" + std::to_string(count) + ")");
    return static_cast<std::uint32_t>(count);
}

}  // namespace

struct SphSimulator::Bound {
    std::uint32_t particles = 0;
    TranslationBuffers translation;
    BufferId velocity, density, pressure, radius;
    ParticleBuffers search;
    BroadphaseSettings settings;
    vp_sph_params parameters{};
};

SphSimulator::SphSimulator(ComputeContext& context, DataSets data_sets, SphOptions options)
    : ParticleSimulator("sph", "SPH", context, std::move(data_sets), options, named_programs()),
      options_(std::move(options)) {
    if (options_.check_interval == 0)
        throw Error("SphOptions::check_interval must be >= 1");
    auto& kernels = context.kernels();
    const auto program = kernels.build_program("sph/sph.cl");
    density_kernel_ = kernels.create_kernel(program, "sph_density");
    forces_kernel_ = kernels.create_kernel(program, "sph_forces");
    check_kernel_ = kernels.create_kernel(program, "sph_check");
    auto& buffers = context.buffers();
    parameters_ = buffers.create("sph parameters", sizeof(vp_sph_params));
    check_status_ = buffers.create("sph check status", 4 * sizeof(vp_uint));

    auto& sequence = control_sequence();
    sequence.register_step(kAdvancePositions, [this] { advance_positions(); });
    sequence.register_step(kUpdateNeighbours, [this] { update_neighbour_lists(); });
    sequence.register_step(kDensity, [this] { density_and_pressure(); });
    sequence.register_step(kForces, [this] { forces(); });
    sequence.register_step(kAdvanceVelocities, [this] {
        advance_velocities();
        advance_clock(static_cast<double>(bound_->parameters.dt));
    });
    sequence.register_step(kCheck, [this] { check(); });
    sequence.register_step(kFastStep, [this] { fast_step(); });
    start(options_);
}

SphSimulator::~SphSimulator() {
    shutdown();
    auto& buffers = context().buffers();
    buffers.destroy(parameters_);
    buffers.destroy(check_status_);
}

std::vector<std::string> SphSimulator::readable_program() {
    return {kAdvancePositions, kUpdateNeighbours, kDensity, kForces, kAdvanceVelocities, kCheck};
}

std::vector<std::string> SphSimulator::fast_program() {
    return {kFastStep, kCheck};
}

const std::vector<NamedProgram>& SphSimulator::named_programs() {
    static const std::vector<NamedProgram> programs = {
        {"readable", SphSimulator::readable_program()}, {"fast", SphSimulator::fast_program()}};
    return programs;
}

std::vector<std::string> SphSimulator::program_named(const std::string& name) {
    return program_steps(named_programs(), name, "SPH");
}

std::uint32_t SphSimulator::particle_count() const {
    return bound_ ? bound_->particles : 0;
}

void SphSimulator::bind() {
    auto& buffers = context().buffers();
    allocate_device_buffers(data_sets(), buffers, BufferRole::Simulation);
    auto& set = data_sets().active();
    push_dirty(set, buffers, BufferRole::Simulation);
    auto& fluid = set.group(options_.fluid);
    if (fluid.type() != ObjectType::SphParticle)
        throw Error("data set '" + set.name() + "': group '" + options_.fluid + "' is a " +
                    std::string(to_string(fluid.type())) + " group, not sph_particle");
    auto id = [&fluid](const char* attribute) {
        return fluid.attribute(attribute).simulation_buffer();
    };
    auto b = std::make_unique<Bound>();
    b->particles = checked_count(fluid.size(), "group '" + options_.fluid + "'");
    b->translation = {id("position"), id("position_low"), id("velocity"), id("force"), id("mass")};
    b->velocity = id("velocity");
    b->density = id("density");
    b->pressure = id("pressure");
    b->radius = id("radius");
    b->search = {b->translation.position, b->translation.position_low, b->radius, b->particles};
    const auto fluid_parameters_now = fluid_parameters(set);
    const float h = static_cast<float>(fluid_parameters_now.smoothing_length);
    // The broad phase finds |x_i − x_j| < R_i + R_j + skin: R = h/2 for every particle.
    const auto& radius = fluid.attribute("radius");
    for (std::size_t i = 0; i < fluid.size(); ++i)
        if (radius.at<float>(i) != 0.5f * h)
            throw Error(
                "group '" + options_.fluid + "': particle " + std::to_string(i) + " has radius " +
                std::to_string(radius.at<float>(i)) +
                "; SPH particles need radius = smoothing_length/2 = " + std::to_string(0.5f * h));
    b->settings.max_radius = 0.5f * h;
    b->settings.skin = rebuild().policy().offset_fraction * b->settings.max_radius;
    bound_ = std::move(b);
    rebuild().invalidate();
    upload_parameters();  // the bounds of the broad phase too
}

void SphSimulator::upload_parameters() {
    const auto& set = data_sets().active();
    fluid_ = fluid_parameters(set);
    place_tank();
}

void SphSimulator::place_tank() {
    auto& b = *bound_;
    b.parameters = device_parameters(fluid_, b.particles, moving_boundary());
    // The search grid covers the tank where it is now (particles outside it are still found,
    // only less efficiently; the readable lists are canonical, so this changes no bits).
    const auto& lo = b.parameters.domain_min.s;
    const auto& hi = b.parameters.domain_max.s;
    b.settings.bounds_min = Float3{lo[0], lo[1], lo[2]};
    b.settings.bounds_max = Float3{hi[0], hi[1], hi[2]};
    context().buffers().write(parameters_, 0, &b.parameters, sizeof(b.parameters));
}

// One step of the spring (host arithmetic, the same in every program and in the CPU reference);
// a boundary at rest on its target costs nothing and leaves the parameters as they were.
void SphSimulator::advance_boundary() {
    if (advance_moving_boundary(bound_->parameters.dt))
        place_tank();
}

// Every particle has the radius h/2 (the broad phase searches with R = h/2) and the mass m of the
// parameters (the kernels use m, the integrator the attribute): after a command changed h or
// m, or added particles, or set a particle's mass or radius (steering, thesis §6.5, §6.6), the
// attributes follow the parameters again. One pass over the particles per batch of commands.
void SphSimulator::prepare_upload() {
    auto& set = data_sets().active();
    const float half_h = 0.5f * set.parameters().as<float>("smoothing_length");
    const float m = set.parameters().as<float>("particle_mass");
    auto& fluid = set.group(options_.fluid);
    auto radius = fluid.attribute("radius").values<float>();
    auto mass = fluid.attribute("mass").values<float>();
    bool radius_changed = false, mass_changed = false;
    for (std::size_t i = 0; i < radius.size(); ++i) {
        radius_changed = radius_changed || radius[i] != half_h;
        mass_changed = mass_changed || mass[i] != m;
        radius[i] = half_h;
        mass[i] = m;
    }
    if (mass_changed)
        fluid.attribute("mass").mark_all_dirty();
    if (radius_changed)
        fluid.attribute("radius").mark_all_dirty();
    if (radius_changed || half_h != bound_->settings.max_radius)
        request_rebind();
}

void SphSimulator::upload_dirty() {
    push_dirty(data_sets().active(), context().buffers(), BufferRole::Simulation);
    upload_parameters();
}

// ---- the control sequence --------------------------------------------------------------------

void SphSimulator::evaluate_forces() {
    update_neighbour_lists();
    density_and_pressure();
    forces();
}

void SphSimulator::advance_positions() {
    leave_fast_program();  // a switch from the fast program: its state moves to the data model
    fast_current_ = false;
    integrator().advance_positions(bound_->translation, bound_->particles, bound_->parameters.dt);
    advance_boundary();
}

void SphSimulator::update_neighbour_lists() {
    const auto& b = *bound_;
    ParticleSimulator::update_neighbour_lists(b.search, b.settings, b.parameters.dt);
}

void SphSimulator::density_and_pressure() {
    const auto& b = *bound_;
    if (b.particles == 0)
        return;
    const auto& lists = search().lists();
    auto& kernels = context().kernels();
    kernels.set_args(density_kernel_, b.translation.position, b.translation.position_low, b.density,
                     b.pressure, lists.counts, lists.neighbours, lists.capacity, parameters_);
    kernels.enqueue_elements(density_kernel_, b.particles, VP_PARTICLE_LOCAL_SIZE);
}

void SphSimulator::forces() {
    const auto& b = *bound_;
    if (b.particles == 0)
        return;
    const auto& lists = search().lists();
    auto& kernels = context().kernels();
    kernels.set_args(forces_kernel_, b.translation.position, b.translation.position_low, b.velocity,
                     b.density, b.pressure, b.translation.force, lists.counts, lists.neighbours,
                     lists.capacity, parameters_);
    kernels.enqueue_elements(forces_kernel_, b.particles, VP_PARTICLE_LOCAL_SIZE);
}

void SphSimulator::advance_velocities() {
    integrator().advance_velocities(bound_->translation, bound_->particles, bound_->parameters.dt);
}

// The guards, every step (one mechanism with DEM's, docs/sph.md "Guards"): a device flag, the
// lowest particle with a non-finite position, velocity or force, read back at once, so that no
// frame or checkpoint is written from a broken state. Every check_interval steps the same pass
// also measures |v|, |a| and the particles outside the tank for the time-step limits. The fast
// program flags non-finite states in its own kernel (fast_step()): it is left for the data
// model only when measuring.
void SphSimulator::check() {
    const auto& b = *bound_;
    if (b.particles == 0)
        return;
    const bool measure = steps() % options_.check_interval == 0;
    if (fast_current_ && !measure)
        return;
    leave_fast_program();
    const auto status = run_check(measure);
    if (status[0] != kNoFailure)
        report_non_finite(status[0]);
    if (measure)
        record_measurement(status);
}

// A run's last steps since the last measuring check are measured too (a run shorter than
// check_interval would otherwise never be).
void SphSimulator::check_final_state() {
    if (!bound_ || bound_->particles == 0 || measured_at_ == steps())
        return;
    leave_fast_program();
    const auto status = run_check(true);
    if (status[0] != kNoFailure)
        report_non_finite(status[0]);
    record_measurement(status);
}

void SphSimulator::record_measurement(const std::array<vp_uint, 4>& status) {
    const auto& b = *bound_;
    measured_at_ = steps();
    auto& d = diagnostics_;
    d.particles_outside = status[1];
    d.max_speed = std::bit_cast<float>(status[2]);
    d.max_acceleration = std::bit_cast<float>(status[3]);
    d.peak_speed = std::max(d.peak_speed, d.max_speed);
    d.last_limits =
        time_step_limits(fluid_parameters(data_sets().active()), d.max_speed, d.max_acceleration);
    ++d.checks;
    // dt is stored as float: a dt set to a limit exceeds it by up to half an ulp.
    if (double(b.parameters.dt) > d.last_limits.smallest() * (1 + 1e-6))
        ++d.checks_over_limit;
}

std::array<vp_uint, 4> SphSimulator::run_check(bool measure) {
    const auto& b = *bound_;
    auto& buffers = context().buffers();
    auto& kernels = context().kernels();
    const vp_uint no_failure = kNoFailure, zero = 0;  // enqueued fills: no wait before the kernel
    buffers.fill(check_status_, &no_failure, sizeof(vp_uint), 0, sizeof(vp_uint));
    if (measure)
        buffers.fill(check_status_, &zero, sizeof(vp_uint), sizeof(vp_uint), 3 * sizeof(vp_uint));
    kernels.set_args(check_kernel_, b.translation.position, b.velocity, b.translation.force,
                     check_status_, parameters_, cl_int(measure ? 1 : 0));
    kernels.enqueue_elements(check_kernel_, b.particles, VP_PARTICLE_LOCAL_SIZE);
    std::array<vp_uint, 4> status{};
    buffers.read(check_status_, 0, status.data(), (measure ? 4 : 1) * sizeof(vp_uint));
    return status;
}

void SphSimulator::report_non_finite(std::uint32_t particle) const {
    throw Error("SPH: particle " + std::to_string(particle) + " of group '" + options_.fluid +
                "' has a non-finite position, velocity or force after step " +
                std::to_string(steps()) + " (t = " + std::to_string(time()) +
                " s); the time step " + std::to_string(bound_->parameters.dt) +
                " s may be too large for the fluid's stiffness (docs/sph.md, time step)");
}

std::string SphSimulator::failed_checks() const {
    const auto& d = diagnostics_;
    if (d.checks_over_limit == 0)
        return {};
    const auto& l = d.last_limits;
    return "SPH: " + std::to_string(d.checks_over_limit) + " of " + std::to_string(d.checks) +
           " checks found the time step dt = " + std::to_string(bound_->parameters.dt) +
           " s above a stability limit (at the last check: CFL " + std::to_string(l.cfl) +
           ", force " + std::to_string(l.force) + ", viscous " + std::to_string(l.viscous) +
           ", walls " + std::to_string(l.wall) +
           " s); the results are not to be trusted: lower dt (docs/sph.md, time step)";
}

// ---- the fast program (sph_fast_step.hpp) ---------------------------------------------------

void SphSimulator::fast_step() {
    const auto& b = *bound_;
    // The drift of this step: its kernel moved the particles at the end of the last step (or
    // enter() does), so the boundary moves now, before the forces at x(n+1) see it.
    advance_boundary();
    if (b.particles > 0) {
        if (!fast_)
            fast_ = std::make_unique<SphFastStep>(context());
        if (!fast_current_) {
            // The data model's state, its forces included (primed or left by the readable steps).
            fast_->enter({b.translation.position, b.translation.position_low, b.velocity,
                          b.translation.force, b.density, b.pressure, b.particles},
                         b.parameters);
            fast_current_ = true;
        }
        const std::uint32_t broken = fast_->step(b.parameters);
        if (broken != 0) {
            // Name the particle as the readable program does, from the data model's state.
            advance_clock(static_cast<double>(b.parameters.dt));
            leave_fast_program();
            const auto status = run_check(false);
            if (status[0] != kNoFailure)
                report_non_finite(status[0]);
            // The state after this step is finite, but the fast step's flag also covers the
            // next half kick and drift, which it has already computed (no particle ids there).
            throw Error("SPH: " + std::to_string(broken) + " cluster(s) of group '" +
                        options_.fluid +
                        "' turn non-finite in the half kick and drift that follow step " +
                        std::to_string(steps()) + " (t = " + std::to_string(time()) +
                        " s); the time step " + std::to_string(b.parameters.dt) +
                        " s may be too large for the fluid's stiffness (docs/sph.md, time step)");
        }
    }
    advance_clock(static_cast<double>(b.parameters.dt));
}

// Writes the fast state to the data model's buffers; the fast state stays valid, so the fast
// program goes on without entering again unless the data model's state is changed.
void SphSimulator::leave_fast_program() {
    if (fast_ && fast_current_)
        fast_->leave();
}

void SphSimulator::discard_fast_program() {
    fast_current_ = false;  // the data model holds the state now: the fast step enters again
}

}  // namespace viper::sph

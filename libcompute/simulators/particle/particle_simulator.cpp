#include "libcompute/simulators/particle/particle_simulator.hpp"

#include "libcompute/runtime/data/device_sync.hpp"

namespace viper {

ParticleSimulator::ParticleSimulator(std::string name, std::string label, ComputeContext& context,
                                     DataSets data_sets, const ParticleOptions& options,
                                     std::vector<NamedProgram> programs)
    : Simulator(std::move(name), std::move(programs)),
      context_(context),
      label_(std::move(label)),
      integrator_(context),
      broadphase_(make_broadphase(options.broadphase, context)),
      rebuild_(context, options.rebuild.value_or(default_rebuild_policy(options.broadphase))) {
    this->data_sets() = std::move(data_sets);
}

ParticleSimulator::~ParticleSimulator() {
    shutdown();
    release_device_buffers(data_sets(), context_.buffers(), BufferRole::Simulation);
}

void ParticleSimulator::start(const ParticleOptions& options) {
    control_sequence().program(options.program.empty()
                                   ? programs().front().steps
                                   : program_steps(programs(), options.program, label_));
    bind();
    if (options.prime_forces)
        evaluate_forces();
    context_.finish();
}

void ParticleSimulator::copy_to_host() {
    leave_fast_program();
    context_.finish();
    pull_all(data_sets().active(), context_.buffers(), BufferRole::Simulation);
    copy_host_state();
}

void ParticleSimulator::update_neighbour_lists(const ParticleBuffers& particles,
                                               const BroadphaseSettings& settings, float dt) {
    if (!rebuild_.due(particles, settings.skin, dt))
        return;
    broadphase_->build(particles, settings);
    rebuild_.built(particles);
    ++neighbour_builds_;
}

// ---- hooks (Simulator) -------------------------------------------------------------------------

void ParticleSimulator::finish_device_work() {
    context_.finish();
}

void ParticleSimulator::before_commands() {
    copy_to_host();
}

void ParticleSimulator::after_commands() {
    discard_fast_program();  // before_commands wrote its state back; the commands may change it
    rebuild_.invalidate();   // commands may have moved particles: rebuild the lists once
    prepare_upload();
    if (rebind_) {
        bind();  // allocates what grew, uploads everything that is dirty
        rebind_ = false;
    } else {
        upload_dirty();
    }
    if (reprime_) {
        evaluate_forces();
        reprime_ = false;
    }
}

// New objects need F before the next half kick; evaluating all forces again is the simple,
// correct answer (existing objects see their damping with v(n) instead of v(n - 1/2) once).
void ParticleSimulator::on_objects_changed(ObjectGroup&) {
    request_rebind();
}
void ParticleSimulator::on_data_set_switched() {
    request_rebind();
}
void ParticleSimulator::on_reset() {
    request_rebind();
}

}  // namespace viper

// particle_simulator.hpp — the shell the device particle simulators (DEM, SPH) share: a
// Simulator whose state lives in device buffers, mirrored by the attributes of its data sets.
//
// What it does for every particle simulator (thesis §3.1, docs/architecture.md):
//   - the host/device protocol: before a batch of commands the device state is copied to the
//     host attributes (copy_to_host), after it what the commands changed is uploaded; added or
//     removed objects, a data set switch or a reset bind the buffers again and evaluate the forces
//     again (new objects need F before their next half kick);
//   - the neighbour search: the broad phase, its rebuild schedule, the count of list builds;
//   - the velocity-Verlet integrator, the compute context, the clock and the named programs
//     (Simulator);
//   - the moving boundary (moving_boundary.hpp): its state between steps, read from the
//     parameters before the first step and after every batch of commands, written back to them
//     with the device state.
// What each simulator supplies: its steps and programs, and the five functions under "what a
// particle simulator supplies" below.
//
// Why a base class rather than parts to compose: what the simulators shared *is* the Simulator
// hooks (before and after commands, objects changed, data set switched, reset, device work),
// which are virtual functions of Simulator; composed parts would have to be forwarded hook by
// hook in every simulator, which is the repetition this removes. One level: DemSimulator and
// SphSimulator derive from it and are final.
//
//   class MySimulator final : public ParticleSimulator {
//     public:
//       MySimulator(ComputeContext& c, DataSets d, const MyOptions& o)
//           : ParticleSimulator("mine", c, std::move(d), o, my_programs()) {
//           control_sequence().register_step("integrate", [this] { ... });
//           start(o);  // programs o.program, binds, evaluates the initial forces
//       }
//       ~MySimulator() override { shutdown(); }
//   };
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "broadphase/broadphase.hpp"
#include "broadphase/rebuild_policy.hpp"
#include "integrators/velocity_verlet.hpp"
#include "libcompute/runtime/opencl/context.hpp"
#include "libcompute/runtime/simulator/simulator.hpp"
#include "libcompute/simulators/particle/moving_boundary.hpp"

namespace viper {

// The choices every particle simulator takes (DemOptions and SphOptions add their own).
struct ParticleOptions {
    std::string broadphase = "hash_grid";  // the fastest on the default scenes (docs/broadphase.md)
    // When the neighbour search is rebuilt and with which offset (Verlet skin, a fraction of the
    // largest radius); unset: the method's default_rebuild_policy (broadphase/rebuild_policy.hpp).
    std::optional<RebuildPolicy> rebuild;
    // Evaluate forces at the initial state before the first step. A restart from a checkpoint
    // turns this off: the checkpoint holds the forces of the interrupted run.
    bool prime_forces = true;
    // The control sequence to start with: one of the simulator's programs(); empty: the first.
    std::string program;
};

class ParticleSimulator : public Simulator {
  public:
    ~ParticleSimulator() override;  // releases the data sets' device buffers

    ComputeContext& context() { return context_; }
    const Broadphase& broadphase() const { return *broadphase_; }
    const RebuildSchedule& rebuild_schedule() const { return rebuild_; }
    // Neighbour-list builds so far (with a skin, far fewer than steps).
    std::uint64_t neighbour_builds() const { return neighbour_builds_; }

    // The fast program's state (if it runs) goes to the data model's buffers, and those to the
    // host attributes of the active data set.
    void copy_to_host() final;

    // Why the run so far is not to be trusted although no step failed (a check that does not
    // stop the run found a limit exceeded, e.g. SPH's time-step limits), with the figures; empty
    // when every check passed. `viper run` exits non-zero with it.
    virtual std::string failed_checks() const { return {}; }
    // Runs on the current state the checks that are due only every few steps (SPH's time-step
    // measurement), so that the end of a run is checked too; the default has none. Error as the
    // check step's.
    virtual void check_final_state() {}

    // The walls' displacement and velocity now (moving_boundary.hpp; the parameters have it
    // after copy_to_host).
    const MovingBoundary& moving_boundary() const { return boundary_; }

  protected:
    // `label` names the simulator in messages ("DEM"); `programs` as for Simulator.
    ParticleSimulator(std::string name, std::string label, ComputeContext& context,
                      DataSets data_sets, const ParticleOptions& options,
                      std::vector<NamedProgram> programs);
    // The derived constructor's last call, once its steps are registered: programs
    // options.program, binds the active data set and evaluates the initial forces.
    void start(const ParticleOptions& options);

    // ---- what a particle simulator supplies ----
    // Allocates the device buffers of the active data set, uploads what is dirty, and takes
    // the buffer ids and counts its steps use; Error for data it cannot simulate.
    virtual void bind() = 0;
    // Uploads what commands changed when no new bind() is needed.
    virtual void upload_dirty() = 0;
    // Forces (and whatever the first half kick needs) at the current state.
    virtual void evaluate_forces() = 0;
    // The fast program's device state to the data model's buffers; it stays valid.
    virtual void leave_fast_program() = 0;
    // Forget the fast program's device state: the data model changed.
    virtual void discard_fast_program() = 0;
    // Before an upload: derive host data from changed parameters (the default does nothing).
    virtual void prepare_upload() {}
    // Bind again and evaluate the forces again at the next upload.
    void request_rebind() { rebind_ = reprime_ = true; }

    // ---- shared parts for the steps ----
    // Rebuilds the neighbour lists when the rebuild schedule says they are due.
    void update_neighbour_lists(const ParticleBuffers& particles,
                                const BroadphaseSettings& settings, float dt);
    void count_neighbour_build() { ++neighbour_builds_; }  // a fast step rebuilt them itself
    Broadphase& search() { return *broadphase_; }
    RebuildSchedule& rebuild() { return rebuild_; }
    VelocityVerlet& integrator() { return integrator_; }
    // One step of the boundary's spring: the drift of every program calls it once (the
    // contacts of step n+1 see the boundary of step n+1). False when it rests on its target,
    // where nothing changes.
    bool advance_moving_boundary(float dt) {
        if (at_rest(boundary_, spring_))
            return false;
        advance(boundary_, spring_, dt);
        return true;
    }

  private:
    void finish_device_work() final;
    void before_commands() final;
    void after_commands() final;
    void on_objects_changed(ObjectGroup& group) final;
    void on_data_set_switched() final;
    void on_reset() final;
    void read_moving_boundary();

    ComputeContext& context_;
    std::string label_;
    VelocityVerlet integrator_;
    std::unique_ptr<Broadphase> broadphase_;
    RebuildSchedule rebuild_;
    std::uint64_t neighbour_builds_ = 0;
    bool rebind_ = false;   // groups resized, data set switched or reset
    bool reprime_ = false;  // forces must be evaluated again
    MovingBoundary boundary_;
    BoundarySpring spring_;
};

}  // namespace viper

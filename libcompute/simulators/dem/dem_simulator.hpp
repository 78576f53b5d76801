// dem_simulator.hpp — the OpenCL DEM simulator of spheres (thesis §3.2; docs/dem.md).
//
// Owns its data sets (thesis §3.1) and runs the control sequence of §3.2 on the device:
//
//   "advance positions and rotations"   integrators: v += dt/2 F/m, x += dt v; w, q likewise
//   "update neighbour lists"            the broad phase (broadphase/), canonical lists
//   "reset forces and torques"          F = T = 0
//   "sphere collisions"                 kernels/dem/dem.cl, per-sphere gather
//   "boundary collisions"               walls (planes)
//   "gravity"                           F += m g + F_ext
//   "advance velocities"                v += dt/2 F/m, w += dt/2 T/I
//   "forces"                            the four force steps above in one kernel, same bits
//   "double sphere boundary", "wedge collisions", "sinks"
//                                       LabSphere objects (thesis §7.1, docs/labsphere.md), after
//                                       gravity; launched only when the data set has them
//   "check for failures"                stops with step and sphere id on NaN/Inf or an overlap
//                                       above 50% of a radius; counts spheres outside the domain
//   "copy to host"                      (not programmed by default; see copy_to_host())
//
// Host data and device buffers follow thesis §3.1 (data/device_sync.hpp): commands act on the
// host attributes — the simulator copies the device state to the host before a batch of
// commands and uploads what they changed after it — so steering works while the device holds
// the state. Forces are evaluated once before the first step (docs/dem.md).
//
// thesis_program() is the sequence exactly as §3.2 lists it, and what a simulator runs unless
// reprogrammed; fused_program() runs "forces" in place of the four force steps (fewer launches
// and memory passes — on PoCL it measured ~8% slower at 64k spheres, docs/benchmarks.md, so it
// is not the default). Both give identical bits (tests/simulators/dem/dem_simulator_test.cpp).
// fast_program() runs the whole step as one vectorised kernel over a structure-of-arrays state
// (dem_fast_step.hpp, docs/dem.md "The fast program"); same bits as the thesis program on PoCL
// (tests/simulators/dem/dem_fast_step_test.cpp), several times the throughput.
//
// CPU reference: dem_reference.hpp. Kernels: kernels/dem/dem.cl,
// kernels/integrators/velocity_verlet.cl, kernels/broadphase/uniform_grid.cl.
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
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/dem/dem_fast_step.hpp"
#include "libcompute/simulators/labsphere/labsphere.hpp"

namespace viper::dem {

struct DemOptions {
    std::string broadphase = "hash_grid";  // the fastest on the default scene (docs/broadphase.md)
    std::string spheres = kSpheres;        // group names in every data set
    std::string walls = kWalls;
    // When the neighbour search is rebuilt and with which offset (Verlet skin, a fraction of the
    // largest radius); unset: the method's default_rebuild_policy (broadphase/rebuild_policy.hpp).
    std::optional<RebuildPolicy> rebuild;
    // Evaluate forces at the initial state before the first step. A restart from a checkpoint
    // turns this off: the checkpoint holds the forces of the interrupted run.
    bool prime_forces = true;
    // The control sequence to start with: "thesis", "fused" or "fast" (program_named()), and
    // the spheres per work-item of the fast program (8 or 16).
    std::string program = "thesis";
    unsigned fast_step_width = 16;
};

class DemSimulator final : public Simulator {
  public:
    DemSimulator(ComputeContext& context, DataSets data_sets, DemOptions options = {});
    ~DemSimulator() override;

    // The control sequences (names of registered steps) this simulator can run.
    static std::vector<std::string> fused_program();
    static std::vector<std::string> thesis_program();
    static std::vector<std::string> fast_program();
    // "thesis", "fused" or "fast"; anything else throws Error naming the known programs.
    static std::vector<std::string> program_named(const std::string& name);

    // Copies the active data set's device state into its host attributes. From the simulator
    // thread, or while no thread runs.
    void copy_to_host();

    // Steps completed since the start of the run (a restart continues the count) and the
    // simulated time, sum of dt over them.
    std::uint64_t steps() const { return steps_; }
    double time() const { return time_; }
    void set_clock(std::uint64_t steps, double time);

    const Broadphase& broadphase() const { return *broadphase_; }
    // Neighbour-list builds so far (with a skin, far fewer than steps).
    std::uint64_t neighbour_builds() const { return neighbour_builds_; }
    const RebuildSchedule& rebuild_schedule() const { return rebuild_; }
    // The fast program's driver once it has run (else null), for its diagnostics.
    const DemFastStep* fast_step_driver() const { return fast_.get(); }
    // The LabSphere steps of the active data set (wedges, sinks, double-sphere boundary), or
    // null when it has none (then nothing of them runs). Its captured_counts() reads the sinks'
    // counters from the device.
    const labsphere::LabSphereSteps* labsphere() const { return labsphere_.get(); }
    // Spheres whose centre was outside [domain_min, domain_max] at the last check.
    std::uint32_t spheres_outside_domain() const { return spheres_outside_; }
    ComputeContext& context() { return context_; }

  protected:
    void finish_device_work() override;
    void before_commands() override;
    void after_commands() override;
    void on_objects_changed(ObjectGroup& group) override;
    void on_data_set_switched() override;
    void on_reset() override;

  private:
    struct Bound;  // device buffer ids and counts of the active data set
    void bind();
    void upload_changes();
    void upload_pair_table();
    void evaluate_forces();

    void advance_positions_and_rotations();
    void update_neighbour_lists();
    void reset_forces_and_torques();
    void set_contact_args(KernelId kernel, unsigned first_tail);
    void sphere_collisions();
    void boundary_collisions();
    void gravity();
    void forces();
    void advance_velocities();
    void check_for_failures();
    void labsphere_forces();  // the three LabSphere steps, for the force evaluation before a step
    labsphere::SphereBuffers labsphere_buffers() const;
    vp_dem_params labsphere_params() const;
    [[noreturn]] void report_failure(std::uint32_t sphere, std::uint32_t failure);
    FastStepBinding fast_binding() const;
    void fast_step();
    void leave_fast_step();  // the data model gets the fast step's state, other steps may run

    ComputeContext& context_;
    DemOptions options_;
    VelocityVerlet integrator_;
    std::unique_ptr<Broadphase> broadphase_;
    RebuildSchedule rebuild_;
    std::uint64_t neighbour_builds_ = 0;
    KernelId sphere_kernel_, wall_kernel_, gravity_kernel_, check_kernel_, forces_kernel_;
    BufferId check_status_ = kNoBuffer;
    std::uint32_t spheres_outside_ = 0;
    BufferId pair_table_ = kNoBuffer;
    std::unique_ptr<Bound> bound_;
    std::unique_ptr<DemFastStep> fast_;                     // built on the first fast step
    std::unique_ptr<labsphere::LabSphereSteps> labsphere_;  // only for data sets with such objects
    bool rebind_ = false;   // groups resized, data set switched or reset
    bool reprime_ = false;  // forces must be evaluated again (switch, reset)
    std::uint64_t steps_ = 0;
    double time_ = 0;
};

}  // namespace viper::dem

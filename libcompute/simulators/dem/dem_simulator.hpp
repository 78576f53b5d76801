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
// Host data and device buffers follow thesis §3.1 through the particle simulator's shell
// (particle/particle_simulator.hpp): commands act on the host attributes — the device state is
// copied to the host before a batch of commands and what they changed is uploaded after it — so
// steering works while the device holds the state. Forces are evaluated once before the first
// step (docs/dem.md).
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
#include <string>
#include <utility>
#include <vector>

#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/dem/dem_fast_step.hpp"
#include "libcompute/simulators/labsphere/labsphere.hpp"
#include "libcompute/simulators/particle/particle_simulator.hpp"

namespace viper::dem {

struct DemOptions : ParticleOptions {
    // Declared, so that `= {}` default arguments value-initialise instead of aggregate-initialising
    // the base (GCC 12 then reports its strings as maybe uninitialised).
    DemOptions() = default;
    std::string spheres = kSpheres;  // group names in every data set
    std::string walls = kWalls;
    // ParticleOptions::program: "thesis" (the default), "fused" or "fast" (programs()).
    unsigned fast_step_width = 16;  // spheres per work-item of the fast program (8 or 16)
    // The fast program re-sorts its state into spatial order at every list build (same bits;
    // off: it keeps the data model's order, for comparisons).
    bool fast_spatial_order = true;
};

class DemSimulator final : public ParticleSimulator {
  public:
    DemSimulator(ComputeContext& context, DataSets data_sets, DemOptions options = {});
    ~DemSimulator() override;

    // The control sequences (names of registered steps) this simulator can run; programs()
    // offers them as "thesis" (the default), "fused" and "fast".
    static std::vector<std::string> fused_program();
    static std::vector<std::string> thesis_program();
    static std::vector<std::string> fast_program();
    // "thesis", "fused" or "fast"; anything else throws Error naming the known programs.
    static std::vector<std::string> program_named(const std::string& name);
    // The programs by name, the default first (what programs() offers).
    static const std::vector<NamedProgram>& named_programs();

    // The fast program's driver once it has run (else null), for its diagnostics.
    const DemFastStep* fast_step_driver() const { return fast_.get(); }
    // The LabSphere steps of the active data set (wedges, sinks, double-sphere boundary), or
    // null when it has none (then nothing of them runs). Its captured_counts() reads the sinks'
    // counters from the device.
    const labsphere::LabSphereSteps* labsphere() const { return labsphere_.get(); }
    // Spheres whose centre was outside [domain_min, domain_max] at the last check.
    std::uint32_t spheres_outside_domain() const { return spheres_outside_; }

  private:
    struct Bound;  // device buffer ids and counts of the active data set
    void bind() override;
    void upload_dirty() override;
    void evaluate_forces() override;
    void leave_fast_program() override;
    void discard_fast_program() override;
    void upload_pair_table();

    void advance_positions_and_rotations();
    void update_neighbour_lists();
    void reset_forces_and_torques();
    template <class... Middle>
    void set_contact_args(KernelId kernel, const Middle&... middle);
    void sphere_collisions();
    void boundary_collisions();
    void gravity();
    void forces();
    void advance_velocities();
    void check_for_failures();
    void labsphere_forces();  // the three LabSphere steps, for the force evaluation before a step
    labsphere::SphereBuffers labsphere_buffers() const;
    vp_dem_params params() const;
    std::pair<Float3, Float3> domain() const;  // domain_min, domain_max with the boundary moved
    float dt() const;  // the active data set's step, without building all of params()
    [[noreturn]] void report_failure(std::uint32_t sphere, std::uint32_t failure);
    DemFastBinding fast_binding() const;
    void fast_step();
    void stop_fast_step();  // the data model gets the fast step's state, other steps may run

    DemOptions options_;
    KernelId sphere_kernel_, wall_kernel_, gravity_kernel_, check_kernel_, forces_kernel_;
    BufferId check_status_ = kNoBuffer;
    std::uint32_t spheres_outside_ = 0;
    BufferId pair_table_ = kNoBuffer;
    std::unique_ptr<Bound> bound_;
    std::unique_ptr<DemFastStep> fast_;                     // built on the first fast step
    std::unique_ptr<labsphere::LabSphereSteps> labsphere_;  // only for data sets with such objects
};

}  // namespace viper::dem

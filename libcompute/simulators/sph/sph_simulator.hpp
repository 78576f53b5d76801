// sph_simulator.hpp — the OpenCL SPH fluid simulator (thesis §7.2; docs/sph.md).
//
// Built the way §7.2 describes: a new object type (sph_particle, sph_data.hpp), a new simulator
// that reuses the DEM simulator's parts — the broad phase, the velocity-Verlet integrator, the
// data model and its device sync, the command queue — and new kernels (kernels/sph/sph.cl).
// Its control sequence ("readable" program):
//
//   "advance positions"      v += dt/2 F/m; x += dt v          (integrators/, compensated x)
//   "update neighbour lists" the broad phase with R = h/2 (+ skin), canonical ascending lists
//   "density and pressure"   ρ_i = Σ m W_poly6, p = EOS(ρ)
//   "forces"                 pressure, viscosity, surface tension, gravity, walls, push
//   "advance velocities"     v += dt/2 F/m
//   "check"                  NaN/Inf (every step, fatal, naming the particle); every
//                            check_interval steps: particles outside the tank, peak |v| and |a|
//                            against the time-step limits (time_step_limits)
//
// The "fast" program is {"fast step", "check"}: the whole step as two vectorised kernels over
// cell-sorted structure-of-arrays state (sph_fast_step.hpp, docs/sph.md "The fast program"),
// the same physics summed in cell order (agrees with the readable program to float rounding),
// 5–6× its throughput. Programs may be switched between runs; the state moves along.
//
// The moving boundary (particle/moving_boundary.hpp, thesis §6.4) advances in the drift of every
// program ("advance positions", or at the start of the "fast step", whose kernel drifted the
// particles already): the tank's walls move with it and damp velocities relative to it. Its state
// lives here between steps, is read from the parameters at each upload and written back to them
// by copy_to_host, so checkpoints, `print` and commands see it.
//
// Forces are evaluated once before the first step. Steering works as in DEM, through the same
// shell (particle/particle_simulator.hpp): commands act on the host attributes, the device state
// is copied to the host before a batch of commands and what they changed is uploaded after it.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "libcompute/simulators/particle/particle_simulator.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"
#include "libcompute/simulators/sph/sph_fast_step.hpp"

namespace viper::sph {

struct SphOptions : ParticleOptions {
    // Declared, so that `= {}` default arguments value-initialise instead of aggregate-initialising
    // the base (GCC 12 then reports its strings as maybe uninitialised).
    SphOptions() = default;
    std::string fluid = kFluid;  // the particle group simulated
    // ParticleOptions::program: "readable" (the default) or "fast" (programs()); the
    // ParticleOptions::rebuild offset is a fraction of h/2.
    // The check step measures |v|, |a| and the time-step limits every this many steps (1: every
    // step); non-finite states are looked for at every step whatever this is.
    std::uint32_t check_interval = 10;
};

// What the check step measured so far.
struct SphDiagnostics {
    double max_speed = 0;                 // largest |v| at the last check
    double max_acceleration = 0;          // largest |F|/m at the last check
    double peak_speed = 0;                // largest |v| over the run
    std::uint32_t particles_outside = 0;  // outside [domain_min, domain_max] at the last check
    std::uint64_t checks = 0;
    std::uint64_t checks_over_limit = 0;  // checks at which dt exceeded time_step_limits
    TimeStepLimits last_limits;           // at the last check
};

class SphSimulator final : public ParticleSimulator {
  public:
    SphSimulator(ComputeContext& context, DataSets data_sets, SphOptions options = {});
    ~SphSimulator() override;

    // The control sequences this simulator can run; programs() offers them as "readable" (the
    // default) and "fast".
    static std::vector<std::string> readable_program();
    static std::vector<std::string> fast_program();
    // "readable" or "fast"; anything else throws Error naming the known programs.
    static std::vector<std::string> program_named(const std::string& name);
    // The programs by name, the default first (what programs() offers).
    static const std::vector<NamedProgram>& named_programs();

    const SphDiagnostics& diagnostics() const { return diagnostics_; }
    // Checks that found dt above a time-step limit, with the limits; empty when none did.
    std::string failed_checks() const override;
    // Measures the current state unless the last check did (the end of a run).
    void check_final_state() override;
    // The fast program's driver once it has run (else null), for its statistics.
    const SphFastStep* fast_step_driver() const { return fast_.get(); }
    std::uint32_t particle_count() const;

  private:
    struct Bound;
    void bind() override;
    void upload_dirty() override;
    void evaluate_forces() override;
    void leave_fast_program() override;
    void discard_fast_program() override;
    void prepare_upload() override;
    void upload_parameters();
    // The device parameters, their buffer and the broad phase's bounds for the current tank.
    void place_tank();
    void advance_boundary();  // one dt of the boundary's spring, in the drift

    void advance_positions();
    void update_neighbour_lists();
    void density_and_pressure();
    void forces();
    void advance_velocities();
    void check();
    // Launches sph_check (measure: also |v|, |a|, outside) and reads its status back.
    std::array<vp_uint, 4> run_check(bool measure);
    [[noreturn]] void report_non_finite(std::uint32_t particle) const;
    void record_measurement(const std::array<vp_uint, 4>& status);  // into diagnostics_
    void fast_step();

    SphOptions options_;
    KernelId density_kernel_, forces_kernel_, check_kernel_;
    BufferId parameters_ = kNoBuffer;
    BufferId check_status_ = kNoBuffer;
    std::unique_ptr<Bound> bound_;
    std::unique_ptr<SphFastStep> fast_;  // built on the first fast step
    bool fast_current_ = false;          // fast_ holds the current state (the AoS may be stale)
    SphDiagnostics diagnostics_;
    FluidParameters fluid_;                   // of the last upload
    std::uint64_t measured_at_ = UINT64_MAX;  // step of the last measuring check
};

}  // namespace viper::sph

// velocity_verlet.hpp — host driver of kernels/integrators/velocity_verlet.cl.
//
// Explicit velocity Verlet (docs/dem.md, "Time integration"): forces are evaluated at x(n+1)
// with the half-step velocities, as LAMMPS nve/sphere does. Positions are compensated pairs.
// The translation kernels serve any particle method (DEM, SPH); the rotation kernels assume
// solid spheres (I = 2/5 m R²). CPU reference: velocity_verlet_reference.hpp.
#pragma once

#include <cstdint>

#include "libcompute/runtime/ids.hpp"
#include "libcompute/runtime/opencl/context.hpp"

namespace viper {

// Device buffers of the particles being integrated (float4 per vector, float per scalar).
struct TranslationBuffers {
    BufferId position, position_low, velocity, force, mass;
};
struct RotationBuffers {
    BufferId angular_velocity, orientation, torque, mass, radius;
};

class VelocityVerlet {
  public:
    explicit VelocityVerlet(ComputeContext& context);

    // v += dt/2 F/m; x += dt v.
    void advance_positions(const TranslationBuffers& buffers, std::uint32_t count, float dt);
    // w += dt/2 T/I; q = rot(w dt) ⊗ q.
    void advance_rotations(const RotationBuffers& buffers, std::uint32_t count, float dt);
    // v += dt/2 F/m.
    void advance_velocities(const TranslationBuffers& buffers, std::uint32_t count, float dt);
    // w += dt/2 T/I.
    void advance_angular_velocities(const RotationBuffers& buffers, std::uint32_t count, float dt);

  private:
    ComputeContext& context_;
    KernelId positions_, rotations_, velocities_, angular_velocities_;
};

}  // namespace viper

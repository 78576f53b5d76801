#include "integrators/velocity_verlet.hpp"

#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper {

namespace {
constexpr const char* kSource = "integrators/velocity_verlet.cl";
}  // namespace

VelocityVerlet::VelocityVerlet(ComputeContext& context) : context_(context) {
    auto& kernels = context.kernels();
    const auto program = kernels.build_program(kSource);
    positions_ = kernels.create_kernel(program, "verlet_advance_positions");
    rotations_ = kernels.create_kernel(program, "verlet_advance_rotations");
    velocities_ = kernels.create_kernel(program, "verlet_advance_velocities");
    angular_velocities_ = kernels.create_kernel(program, "verlet_advance_angular_velocities");
}

void VelocityVerlet::advance_positions(const TranslationBuffers& b, std::uint32_t count, float dt) {
    auto& kernels = context_.kernels();
    kernels.set_args(positions_, b.position, b.position_low, b.velocity, b.force, b.mass, dt,
                     count);
    kernels.enqueue_elements(positions_, count, VP_PARTICLE_LOCAL_SIZE);
}

void VelocityVerlet::advance_rotations(const RotationBuffers& b, std::uint32_t count, float dt) {
    auto& kernels = context_.kernels();
    kernels.set_args(rotations_, b.angular_velocity, b.orientation, b.torque, b.mass, b.radius, dt,
                     count);
    kernels.enqueue_elements(rotations_, count, VP_PARTICLE_LOCAL_SIZE);
}

void VelocityVerlet::advance_velocities(const TranslationBuffers& b, std::uint32_t count,
                                        float dt) {
    auto& kernels = context_.kernels();
    kernels.set_args(velocities_, b.velocity, b.force, b.mass, dt, count);
    kernels.enqueue_elements(velocities_, count, VP_PARTICLE_LOCAL_SIZE);
}

void VelocityVerlet::advance_angular_velocities(const RotationBuffers& b, std::uint32_t count,
                                                float dt) {
    auto& kernels = context_.kernels();
    kernels.set_args(angular_velocities_, b.angular_velocity, b.torque, b.mass, b.radius, dt,
                     count);
    kernels.enqueue_elements(angular_velocities_, count, VP_PARTICLE_LOCAL_SIZE);
}

}  // namespace viper

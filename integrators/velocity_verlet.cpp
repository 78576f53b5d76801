#include "integrators/velocity_verlet.hpp"

#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper {

namespace {
constexpr const char* kSource = "integrators/velocity_verlet.cl";

void launch(KernelManager& kernels, KernelId kernel, std::uint32_t count) {
    if (count == 0)
        return;
    kernels.enqueue(kernel, round_up(count, VP_PARTICLE_LOCAL_SIZE), VP_PARTICLE_LOCAL_SIZE);
}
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
    kernels.set_arg(positions_, 0, b.position);
    kernels.set_arg(positions_, 1, b.position_low);
    kernels.set_arg(positions_, 2, b.velocity);
    kernels.set_arg(positions_, 3, b.force);
    kernels.set_arg(positions_, 4, b.mass);
    kernels.set_arg(positions_, 5, dt);
    kernels.set_arg(positions_, 6, count);
    launch(kernels, positions_, count);
}

void VelocityVerlet::advance_rotations(const RotationBuffers& b, std::uint32_t count, float dt) {
    auto& kernels = context_.kernels();
    kernels.set_arg(rotations_, 0, b.angular_velocity);
    kernels.set_arg(rotations_, 1, b.orientation);
    kernels.set_arg(rotations_, 2, b.torque);
    kernels.set_arg(rotations_, 3, b.mass);
    kernels.set_arg(rotations_, 4, b.radius);
    kernels.set_arg(rotations_, 5, dt);
    kernels.set_arg(rotations_, 6, count);
    launch(kernels, rotations_, count);
}

void VelocityVerlet::advance_velocities(const TranslationBuffers& b, std::uint32_t count,
                                        float dt) {
    auto& kernels = context_.kernels();
    kernels.set_arg(velocities_, 0, b.velocity);
    kernels.set_arg(velocities_, 1, b.force);
    kernels.set_arg(velocities_, 2, b.mass);
    kernels.set_arg(velocities_, 3, dt);
    kernels.set_arg(velocities_, 4, count);
    launch(kernels, velocities_, count);
}

void VelocityVerlet::advance_angular_velocities(const RotationBuffers& b, std::uint32_t count,
                                                float dt) {
    auto& kernels = context_.kernels();
    kernels.set_arg(angular_velocities_, 0, b.angular_velocity);
    kernels.set_arg(angular_velocities_, 1, b.torque);
    kernels.set_arg(angular_velocities_, 2, b.mass);
    kernels.set_arg(angular_velocities_, 3, b.radius);
    kernels.set_arg(angular_velocities_, 4, dt);
    kernels.set_arg(angular_velocities_, 5, count);
    launch(kernels, angular_velocities_, count);
}

}  // namespace viper

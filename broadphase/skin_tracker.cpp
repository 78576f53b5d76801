#include "broadphase/skin_tracker.hpp"

#include "broadphase/grid_cells.hpp"
#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper {

SkinTracker::SkinTracker(ComputeContext& context) : context_(context) {
    auto& kernels = context.kernels();
    const auto program = kernels.build_program("broadphase/skin.cl");
    check_ = kernels.create_kernel(program, "skin_check");
    remember_ = kernels.create_kernel(program, "skin_remember");
    flag_ = context.buffers().create("skin rebuild flag", sizeof(vp_uint));
}

SkinTracker::~SkinTracker() {
    release_buffers(context_.buffers(), {built_position_, built_position_low_, flag_});
}

bool SkinTracker::needs_rebuild(const ParticleBuffers& particles, float skin) {
    ++checks_;
    if (skin <= 0.f || particles.count != remembered_count_)
        return true;
    if (particles.count == 0)
        return false;
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    buffers.fill(flag_, vp_uint{0});  // enqueued: no wait before the kernel
    kernels.set_args(check_, particles.position, particles.position_low, built_position_,
                     built_position_low_, flag_, 0.5f * skin, particles.count);
    kernels.enqueue_elements(check_, particles.count, VP_PARTICLE_LOCAL_SIZE);
    vp_uint rebuild = 0;
    buffers.read(flag_, 0, &rebuild, sizeof(rebuild));
    return rebuild != 0;
}

void SkinTracker::remember(const ParticleBuffers& particles) {
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    const auto bytes = std::size_t{particles.count} * sizeof(cl_float4);
    ensure_buffer(buffers, built_position_, "skin", "built positions", bytes);
    ensure_buffer(buffers, built_position_low_, "skin", "built positions (low)", bytes);
    remembered_count_ = particles.count;
    if (particles.count == 0)
        return;
    kernels.set_args(remember_, particles.position, particles.position_low, built_position_,
                     built_position_low_, particles.count);
    kernels.enqueue_elements(remember_, particles.count, VP_PARTICLE_LOCAL_SIZE);
}

}  // namespace viper

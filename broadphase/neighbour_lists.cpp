#include "broadphase/neighbour_lists.hpp"

#include "broadphase/grid_cells.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper {

namespace {
constexpr std::uint32_t kInitialNeighbourCapacity = 32;
}

AllPairsLists::AllPairsLists(ComputeContext& context) : context_(context) {
    auto& kernels = context.kernels();
    const auto program = kernels.build_program("broadphase/neighbour_lists.cl");
    lists_kernel_ = kernels.create_kernel(program, "all_pairs_build_neighbour_lists");
    lists_.capacity = kInitialNeighbourCapacity;
}

AllPairsLists::~AllPairsLists() {
    release_buffers(context_.buffers(), {status_, lists_.counts, lists_.neighbours});
}

void AllPairsLists::build(const ParticleBuffers& particles, const BroadphaseSettings& settings) {
    if (!(settings.skin >= 0))
        throw Error("neighbour_lists: skin must be >= 0 (got " + std::to_string(settings.skin) +
                    ")");
    ++stats_.builds;
    if (particles.count == 0) {
        stats_.max_neighbours = 0;
        return;
    }
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    ensure_buffer(buffers, status_, name(), "status", sizeof(vp_grid_status));
    build_lists_until_complete(buffers, lists_, particles.count, name(), stats_, [&] {
        buffers.fill(status_, vp_grid_status{});
        kernels.set_args(lists_kernel_, particles.position, particles.position_low,
                         particles.radius, lists_.counts, lists_.neighbours, status_,
                         particles.count, lists_.capacity, settings.skin);
        // The tiles need whole work-groups of VP_PARTICLE_LOCAL_SIZE (reqd_work_group_size).
        kernels.enqueue_elements(lists_kernel_, particles.count, VP_PARTICLE_LOCAL_SIZE);
        return read_status(buffers, status_);
    });
}

BroadphaseStats AllPairsLists::stats() const {
    auto stats = stats_;
    stats.device_bytes =
        buffer_bytes(context_.buffers(), {status_, lists_.counts, lists_.neighbours});
    return stats;
}

}  // namespace viper

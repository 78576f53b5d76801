#include "broadphase/uniform_grid.hpp"

#include "broadphase/grid_cells.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper {

namespace {
constexpr std::uint32_t kInitialCellCapacity = 8;
constexpr std::uint32_t kInitialNeighbourCapacity = 32;
}  // namespace

UniformGrid::UniformGrid(ComputeContext& context) : context_(context) {
    auto& kernels = context.kernels();
    const auto program = kernels.build_program("broadphase/uniform_grid.cl");
    bin_ = kernels.create_kernel(program, "grid_bin");
    lists_kernel_ = kernels.create_kernel(program, "grid_build_neighbour_lists");
    grid_.cell_capacity = kInitialCellCapacity;
    lists_.capacity = kInitialNeighbourCapacity;
}

UniformGrid::~UniformGrid() {
    release_buffers(context_.buffers(),
                    {cell_counts_, cell_entries_, status_, lists_.counts, lists_.neighbours});
}

void UniformGrid::ensure(BufferId& id, const char* what, std::size_t bytes) {
    ensure_buffer(context_.buffers(), id, name(), what, bytes);
}

void UniformGrid::layout(const ParticleBuffers& particles, const BroadphaseSettings& settings) {
    const auto cell_capacity = grid_.cell_capacity;
    grid_ = grid_layout(particles.count, settings, name());
    grid_.cell_capacity = cell_capacity;  // the capacity learnt from earlier builds stays
    ensure(status_, "status", sizeof(vp_grid_status));
}

vp_grid_status UniformGrid::run_bin(const ParticleBuffers& particles) {
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    const std::size_t cells = cell_count(grid_);
    ensure(cell_counts_, "cell counts", cells * sizeof(vp_uint));
    ensure(cell_entries_, "cell entries", cells * grid_.cell_capacity * sizeof(vp_uint));
    const vp_uint zero = 0;
    buffers.fill(cell_counts_, &zero, sizeof(zero), 0, cells * sizeof(vp_uint));
    buffers.fill(status_, vp_grid_status{});
    kernels.set_args(bin_, particles.position, cell_counts_, cell_entries_, status_, grid_);
    kernels.enqueue_elements(bin_, particles.count, VP_PARTICLE_LOCAL_SIZE);
    return read_status(buffers, status_);
}

void UniformGrid::build(const ParticleBuffers& particles, const BroadphaseSettings& settings) {
    layout(particles, settings);
    ++stats_.builds;
    if (particles.count == 0) {
        stats_.max_neighbours = 0;
        return;
    }
    // Overflow is detected by the device and answered with a rebuild with more room; lists are
    // never truncated (broadphase.hpp).
    auto status = run_bin(particles);
    while (status.max_cell_fill > grid_.cell_capacity) {
        grid_.cell_capacity = grown_capacity(status.max_cell_fill);
        ++stats_.overflow_rebuilds;
        status = run_bin(particles);
    }
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    build_lists_until_complete(buffers, lists_, particles.count, name(), stats_, [&] {
        grid_.neighbour_capacity = lists_.capacity;
        buffers.fill(status_, vp_grid_status{});
        kernels.set_args(lists_kernel_, particles.position, particles.position_low,
                         particles.radius, cell_counts_, cell_entries_, lists_.counts,
                         lists_.neighbours, status_, grid_);
        kernels.enqueue_elements(lists_kernel_, particles.count, VP_PARTICLE_LOCAL_SIZE);
        return read_status(buffers, status_);
    });
}

BroadphaseStats UniformGrid::stats() const {
    auto stats = stats_;
    stats.device_bytes = buffer_bytes(context_.buffers(), {cell_counts_, cell_entries_, status_,
                                                           lists_.counts, lists_.neighbours});
    return stats;
}

}  // namespace viper

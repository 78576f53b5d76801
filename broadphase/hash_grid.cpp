#include "broadphase/hash_grid.hpp"

#include <algorithm>
#include <bit>

#include "broadphase/grid_cells.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper {

namespace {
constexpr std::uint32_t kInitialNeighbourCapacity = 32;
// hash_grid_max_count: one atomic per work-item, each over this many counts.
constexpr std::uint32_t kCountsPerMaxItem = 4096;
}  // namespace

HashGrid::HashGrid(ComputeContext& context) : context_(context), sort_(context) {
    auto& kernels = context.kernels();
    const auto program = kernels.build_program("broadphase/hash_grid.cl");
    cells_kernel_ = kernels.create_kernel(program, "hash_grid_cells");
    reorder_ = kernels.create_kernel(program, "hash_grid_reorder");
    lists_kernel_ = kernels.create_kernel(program, "hash_grid_build_neighbour_lists");
    max_count_ = kernels.create_kernel(program, "hash_grid_max_count");
    lists_.capacity = kInitialNeighbourCapacity;
}

HashGrid::~HashGrid() {
    release_buffers(context_.buffers(),
                    {cell_keys_, ids_, cell_start_, sorted_position_, sorted_position_low_,
                     sorted_radius_, status_, lists_.counts, lists_.neighbours});
}

void HashGrid::ensure(BufferId& id, const char* what, std::size_t bytes) {
    // A build of 0 particles still binds every buffer: BufferManager never allocates 0 bytes.
    ensure_buffer(context_.buffers(), id, name(), what, bytes);
}

ParticleBuffers HashGrid::sorted_particles() const {
    return {sorted_position_, sorted_position_low_, sorted_radius_, grid_.particle_count};
}

void HashGrid::build_cells(const ParticleBuffers& particles, const BroadphaseSettings& settings) {
    grid_ = grid_layout(particles.count, settings, name());
    grid_.neighbour_capacity = lists_.capacity;
    const std::size_t n = particles.count;
    const std::size_t cells = cell_count(grid_);
    ensure(cell_keys_, "sorted cells", n * sizeof(vp_uint));
    ensure(ids_, "sorted ids", n * sizeof(vp_uint));
    ensure(cell_start_, "cell start", (cells + 1) * sizeof(vp_uint));
    ensure(sorted_position_, "sorted position", n * sizeof(cl_float4));
    ensure(sorted_position_low_, "sorted position_low", n * sizeof(cl_float4));
    ensure(sorted_radius_, "sorted radius", n * sizeof(vp_float));
    if (n == 0)
        return;
    auto& kernels = context_.kernels();
    kernels.set_args(cells_kernel_, particles.position, cell_keys_, ids_, grid_);
    kernels.enqueue_elements(cells_kernel_, n, VP_PARTICLE_LOCAL_SIZE);
    // Cells are < 2^24 (grid_layout), so the sort needs only the bits of the largest index.
    sort_.sort(cell_keys_, ids_, particles.count,
               static_cast<std::uint32_t>(std::bit_width(cells - 1)));
    kernels.set_args(reorder_, cell_keys_, ids_, particles.position, particles.position_low,
                     particles.radius, cell_start_, sorted_position_, sorted_position_low_,
                     sorted_radius_, grid_);
    kernels.enqueue_elements(reorder_, n, VP_PARTICLE_LOCAL_SIZE);
}

vp_grid_status HashGrid::run_lists() {
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    grid_.neighbour_capacity = lists_.capacity;
    buffers.fill(status_, vp_grid_status{});
    kernels.set_args(lists_kernel_, sorted_position_, sorted_position_low_, sorted_radius_, ids_,
                     cell_keys_, cell_start_, lists_.counts, lists_.neighbours, grid_);
    kernels.enqueue_elements(lists_kernel_, grid_.particle_count, VP_PARTICLE_LOCAL_SIZE);
    const std::uint32_t items = (grid_.particle_count + kCountsPerMaxItem - 1) / kCountsPerMaxItem;
    kernels.set_args(max_count_, lists_.counts, grid_.particle_count, kCountsPerMaxItem, status_);
    kernels.enqueue_elements(max_count_, items, VP_PARTICLE_LOCAL_SIZE);
    return read_status(buffers, status_);
}

void HashGrid::build(const ParticleBuffers& particles, const BroadphaseSettings& settings) {
    build_cells(particles, settings);
    ensure(status_, "status", sizeof(vp_grid_status));
    ++stats_.builds;
    if (particles.count == 0) {
        ensure(lists_.counts, "neighbour counts", 0);
        ensure(lists_.neighbours, "neighbours", 0);
        stats_.max_neighbours = 0;
        return;
    }
    // Overflow is answered with a rebuild of the lists only: cells have no capacity to outgrow.
    build_lists_until_complete(context_.buffers(), lists_, particles.count, name(), stats_,
                               [&] { return run_lists(); });
}

BroadphaseStats HashGrid::stats() const {
    auto stats = stats_;
    stats.device_bytes =
        buffer_bytes(context_.buffers(),
                     {cell_keys_, ids_, cell_start_, sorted_position_, sorted_position_low_,
                      sorted_radius_, status_, lists_.counts, lists_.neighbours}) +
        sort_.device_bytes();
    return stats;
}

}  // namespace viper

#include "broadphase/uniform_grid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper {

namespace {

constexpr std::uint32_t kInitialCellCapacity = 8;
constexpr std::uint32_t kInitialNeighbourCapacity = 32;
// The grid never has more cells than this; larger regions get larger cells.
constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 24;
// Cells are a little larger than the largest cutoff so float rounding of a centre can never
// move a neighbour two cells away.
constexpr float kCellMargin = 1.0f + 1e-5f;

std::uint32_t grown(std::uint32_t needed) {
    return std::bit_ceil(std::max(needed, 1u));
}

}  // namespace

UniformGrid::UniformGrid(ComputeContext& context) : context_(context) {
    auto& kernels = context.kernels();
    const auto program = kernels.build_program("broadphase/uniform_grid.cl");
    bin_ = kernels.create_kernel(program, "grid_bin");
    lists_kernel_ = kernels.create_kernel(program, "grid_build_neighbour_lists");
    grid_.cell_capacity = kInitialCellCapacity;
    grid_.neighbour_capacity = kInitialNeighbourCapacity;
}

UniformGrid::~UniformGrid() {
    auto& buffers = context_.buffers();
    for (const auto id : {cell_counts_, cell_entries_, status_, lists_.counts, lists_.neighbours})
        if (id != kNoBuffer && buffers.exists(id))
            buffers.destroy(id);
}

void UniformGrid::ensure(BufferId& id, const char* name, std::size_t bytes) {
    auto& buffers = context_.buffers();
    if (id == kNoBuffer)
        id = buffers.create(std::string("uniform_grid ") + name, bytes);
    else if (buffers.size(id) < bytes)
        buffers.resize(id, bytes, /*preserve=*/false);
}

void UniformGrid::layout(const ParticleBuffers& particles, const BroadphaseSettings& settings) {
    if (!(settings.max_radius > 0) || !(settings.skin >= 0))
        throw Error("uniform_grid: max_radius must be > 0 and skin >= 0");
    float cell = (2.f * settings.max_radius + settings.skin) * kCellMargin;
    const float extent[3] = {settings.bounds_max.x - settings.bounds_min.x,
                             settings.bounds_max.y - settings.bounds_min.y,
                             settings.bounds_max.z - settings.bounds_min.z};
    std::uint64_t cells[3];
    for (;;) {
        for (int a = 0; a < 3; ++a)
            cells[a] = std::max<std::uint64_t>(
                1, static_cast<std::uint64_t>(std::ceil(std::max(extent[a], 0.f) / cell)));
        if (cells[0] * cells[1] * cells[2] <= kMaxCells)
            break;
        cell *= 1.25f;
    }
    grid_.origin =
        cl_float4{{settings.bounds_min.x, settings.bounds_min.y, settings.bounds_min.z, 0}};
    grid_.cell_size = cell;
    grid_.inverse_cell_size = 1.f / cell;
    grid_.cells_x = static_cast<vp_uint>(cells[0]);
    grid_.cells_y = static_cast<vp_uint>(cells[1]);
    grid_.cells_z = static_cast<vp_uint>(cells[2]);
    grid_.particle_count = particles.count;
    grid_.skin = settings.skin;
    ensure(status_, "status", sizeof(vp_grid_status));
    ensure(lists_.counts, "neighbour counts", std::size_t{particles.count} * sizeof(vp_uint));
}

vp_grid_status UniformGrid::run_bin(const ParticleBuffers& particles) {
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    const std::size_t cell_count = std::size_t{grid_.cells_x} * grid_.cells_y * grid_.cells_z;
    ensure(cell_counts_, "cell counts", cell_count * sizeof(vp_uint));
    ensure(cell_entries_, "cell entries", cell_count * grid_.cell_capacity * sizeof(vp_uint));
    const vp_uint zero = 0;
    buffers.fill(cell_counts_, &zero, sizeof(zero), 0, cell_count * sizeof(vp_uint));
    buffers.fill(status_, vp_grid_status{});
    kernels.set_args(bin_, particles.position, cell_counts_, cell_entries_, status_, grid_);
    kernels.enqueue_elements(bin_, particles.count, VP_PARTICLE_LOCAL_SIZE);
    vp_grid_status status{};
    buffers.read(status_, 0, &status, sizeof(status));
    return status;
}

vp_grid_status UniformGrid::run_lists(const ParticleBuffers& particles) {
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    ensure(lists_.neighbours, "neighbours",
           std::size_t{particles.count} * grid_.neighbour_capacity * sizeof(vp_uint));
    lists_.capacity = grid_.neighbour_capacity;
    buffers.fill(status_, vp_grid_status{});
    kernels.set_args(lists_kernel_, particles.position, particles.position_low, particles.radius,
                     cell_counts_, cell_entries_, lists_.counts, lists_.neighbours, status_, grid_);
    kernels.enqueue_elements(lists_kernel_, particles.count, VP_PARTICLE_LOCAL_SIZE);
    vp_grid_status status{};
    buffers.read(status_, 0, &status, sizeof(status));
    return status;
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
        grid_.cell_capacity = grown(status.max_cell_fill);
        ++stats_.overflow_rebuilds;
        status = run_bin(particles);
    }
    status = run_lists(particles);
    while (status.max_neighbour_count > grid_.neighbour_capacity) {
        grid_.neighbour_capacity = grown(status.max_neighbour_count);
        ++stats_.overflow_rebuilds;
        status = run_lists(particles);
    }
    stats_.max_neighbours = status.max_neighbour_count;
}

BroadphaseStats UniformGrid::stats() const {
    auto stats = stats_;
    auto& buffers = context_.buffers();
    stats.device_bytes = 0;
    for (const auto id : {cell_counts_, cell_entries_, status_, lists_.counts, lists_.neighbours})
        if (id != kNoBuffer)
            stats.device_bytes += buffers.size(id);
    return stats;
}

}  // namespace viper

#include "broadphase/grid_cells.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"

namespace viper {

namespace {
constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 24;
constexpr float kCellMargin = 1.0f + 1e-5f;
}  // namespace

vp_grid_params grid_layout(std::uint32_t particle_count, const BroadphaseSettings& settings,
                           std::string_view method) {
    if (!(settings.max_radius > 0) || !(settings.skin >= 0))
        throw Error(std::string(method) + ": max_radius must be > 0 and skin >= 0 (got " +
                    std::to_string(settings.max_radius) + ", " + std::to_string(settings.skin) +
                    ")");
    float cell = (2.f * settings.max_radius + settings.skin) * kCellMargin;
    const float extent[3] = {settings.bounds_max.x - settings.bounds_min.x,
                             settings.bounds_max.y - settings.bounds_min.y,
                             settings.bounds_max.z - settings.bounds_min.z};
    // An infinite extent (bounds beyond ±3.4e38, or a difference that overflows) has no cell
    // count: refuse it here rather than let the radix sort see 64-bit keys.
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(extent[a]) || !std::isfinite(cell))
            throw Error(std::string(method) + ": the bounds (" +
                        std::to_string(settings.bounds_min.x) + ", " +
                        std::to_string(settings.bounds_min.y) + ", " +
                        std::to_string(settings.bounds_min.z) + ") – (" +
                        std::to_string(settings.bounds_max.x) + ", " +
                        std::to_string(settings.bounds_max.y) + ", " +
                        std::to_string(settings.bounds_max.z) + ") and radius " +
                        std::to_string(settings.max_radius) +
                        " do not give a finite grid in 32-bit floats (extents up to 3.4e38 fit)");
    // Counted in double: a huge extent over tiny cells (3e38 / 1e-30) overflows a float and an
    // integer conversion of it would be undefined.
    std::uint64_t cells[3];
    for (;;) {
        double counts[3];
        for (int a = 0; a < 3; ++a)
            counts[a] = std::max(
                1.0, std::ceil(static_cast<double>(std::max(extent[a], 0.f)) / double(cell)));
        if (counts[0] * counts[1] * counts[2] <= double(kMaxCells)) {
            for (int a = 0; a < 3; ++a)
                cells[a] = static_cast<std::uint64_t>(counts[a]);
            break;
        }
        cell *= 1.25f;
    }
    vp_grid_params grid{};
    grid.origin =
        cl_float4{{settings.bounds_min.x, settings.bounds_min.y, settings.bounds_min.z, 0}};
    grid.cell_size = cell;
    grid.inverse_cell_size = 1.f / cell;
    grid.cells_x = static_cast<vp_uint>(cells[0]);
    grid.cells_y = static_cast<vp_uint>(cells[1]);
    grid.cells_z = static_cast<vp_uint>(cells[2]);
    grid.particle_count = particle_count;
    grid.skin = settings.skin;
    return grid;
}

std::uint32_t grown_capacity(std::uint32_t needed) {
    return std::bit_ceil(std::max(needed, 1u));
}

void ensure_buffer(BufferManager& buffers, BufferId& id, std::string_view owner,
                   std::string_view what, std::size_t bytes) {
    if (id == kNoBuffer)
        id = buffers.create(std::string(owner) + " " + std::string(what), bytes);
    else if (buffers.size(id) < bytes)
        buffers.resize(id, bytes, /*preserve=*/false);
}

vp_grid_status build_lists_until_complete(BufferManager& buffers, NeighbourLists& lists,
                                          std::uint32_t particles, std::string_view owner,
                                          BroadphaseStats& stats,
                                          const std::function<vp_grid_status()>& run) {
    lists.capacity = std::max(lists.capacity, 1u);
    ensure_buffer(buffers, lists.counts, owner, "neighbour counts",
                  std::size_t{particles} * sizeof(vp_uint));
    for (;;) {
        ensure_buffer(buffers, lists.neighbours, owner, "neighbours",
                      std::size_t{particles} * lists.capacity * sizeof(vp_uint));
        const auto status = run();
        if (status.max_neighbour_count <= lists.capacity) {
            stats.max_neighbours = status.max_neighbour_count;
            return status;
        }
        lists.capacity = grown_capacity(status.max_neighbour_count);
        ++stats.overflow_rebuilds;
    }
}

vp_grid_status read_status(BufferManager& buffers, BufferId status) {
    vp_grid_status report{};
    buffers.read(status, 0, &report, sizeof(report));
    return report;
}

void release_buffers(BufferManager& buffers, std::initializer_list<BufferId> ids) {
    for (const auto id : ids)
        if (id != kNoBuffer && buffers.exists(id))
            buffers.destroy(id);
}

std::size_t buffer_bytes(const BufferManager& buffers, std::initializer_list<BufferId> ids) {
    std::size_t bytes = 0;
    for (const auto id : ids)
        if (id != kNoBuffer)
            bytes += buffers.size(id);
    return bytes;
}

}  // namespace viper

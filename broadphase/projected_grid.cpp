#include "broadphase/projected_grid.hpp"

#include <algorithm>
#include <sstream>
#include <string>

#include "broadphase/grid_cells.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper {

namespace {

constexpr std::uint32_t kInitialNeighbourCapacity = 32;

std::string describe_bytes(std::uint64_t bytes) {
    std::ostringstream out;
    out << bytes << " bytes (" << std::fixed;
    out.precision(1);
    out << double(bytes) / double(1 << 20) << " MiB)";
    return out.str();
}

bool same_grid(const vp_grid_params& a, const vp_grid_params& b) {
    return a.origin.s[0] == b.origin.s[0] && a.origin.s[1] == b.origin.s[1] &&
           a.origin.s[2] == b.origin.s[2] && a.cell_size == b.cell_size && a.cells_x == b.cells_x &&
           a.cells_y == b.cells_y && a.cells_z == b.cells_z && a.particle_count == b.particle_count;
}

}  // namespace

std::uint64_t ProjectedGridFootprint::largest_buffer() const {
    return std::max({xy_bits, xz_bits, xy_counters, xz_counters, yz_counters, cells});
}

std::uint64_t ProjectedGridFootprint::total() const {
    return xy_bits + xz_bits + xy_counters + xz_counters + yz_counters + cells;
}

ProjectedGridFootprint projected_grid_footprint(const vp_grid_params& grid) {
    ProjectedGridFootprint f;
    const std::uint64_t x = grid.cells_x, y = grid.cells_y, z = grid.cells_z;
    f.words_per_cell = (std::uint64_t{grid.particle_count} + 31) / 32;
    f.groups_per_cell =
        (f.words_per_cell + ProjectedGrid::kGroupWords - 1) / ProjectedGrid::kGroupWords;
    constexpr std::uint64_t word = sizeof(vp_uint);
    f.xy_bits = x * y * f.words_per_cell * word;
    f.xz_bits = x * z * f.words_per_cell * word;
    f.xy_counters = x * y * f.groups_per_cell * word;
    f.xz_counters = x * z * f.groups_per_cell * word;
    f.yz_counters = y * z * f.groups_per_cell * word;
    f.cells = std::uint64_t{grid.particle_count} * 4 * word;
    return f;
}

ProjectedGrid::ProjectedGrid(ComputeContext& context) : context_(context) {
    auto& kernels = context.kernels();
    BuildOptions options;
    options.defines.emplace_back("PG_GROUP_WORDS", std::to_string(kGroupWords) + "u");
    const auto program = kernels.build_program("broadphase/projected_grid.cl", options);
    update_ = kernels.create_kernel(program, "pg_update");
    lists_kernel_ = kernels.create_kernel(program, "pg_build_neighbour_lists");
    lists_.capacity = kInitialNeighbourCapacity;
}

ProjectedGrid::~ProjectedGrid() {
    release_buffers(context_.buffers(),
                    {xy_bits_, xz_bits_, xy_counters_, xz_counters_, yz_counters_, cells_, moved_,
                     status_, lists_.counts, lists_.neighbours});
}

// Unlike ensure_buffer (grid_cells.hpp) this also shrinks: the bit fields can take GiBs, and a
// smaller grid should give them back.
void ProjectedGrid::ensure(BufferId& id, const char* name, std::size_t bytes) {
    auto& buffers = context_.buffers();
    if (id == kNoBuffer)
        id = buffers.create(std::string("projected_grid ") + name, bytes);
    else if (buffers.size(id) != bytes)
        buffers.resize(id, bytes, /*preserve=*/false);
}

// Sets grid_ for these particles and settings; returns whether the grid (or particle count)
// differs from the one the structure was built for. Throws before allocating anything when the
// structure would not fit the device.
bool ProjectedGrid::layout(const ParticleBuffers& particles, const BroadphaseSettings& settings) {
    // The cells of every grid method (grid_cells.hpp): larger regions get larger cells, which
    // keeps the 27-cell search complete. Cells are not enlarged further to save memory: the
    // structure would stay correct but degrade towards all pairs, so an oversized one is refused.
    vp_grid_params grid = grid_layout(particles.count, settings, name());
    grid.cell_capacity = 0;  // unused: a plane cell has room for every particle
    grid.neighbour_capacity = lists_.capacity;
    const std::uint64_t cells[3] = {grid.cells_x, grid.cells_y, grid.cells_z};
    const bool changed = !same_grid(grid, grid_);

    if (changed) {
        // The refusal the thesis's 4 GB example calls for: check before allocating. Memory this
        // method already holds will be freed or reused, so it counts as available.
        const auto need = projected_grid_footprint(grid);
        const auto& device = context_.device();
        const std::uint64_t held = memory_bytes();
        const std::uint64_t others = context_.buffers().allocated_bytes() - held;
        const std::uint64_t lists = std::uint64_t{particles.count} * sizeof(vp_uint) *
                                    (1 + std::uint64_t{grid.neighbour_capacity});
        const std::uint64_t available =
            device.global_memory_bytes > others ? device.global_memory_bytes - others : 0;
        if (need.largest_buffer() > device.max_allocation_bytes ||
            need.total() + lists > available) {
            std::ostringstream message;
            message << "projected_grid: a grid of " << cells[0] << " x " << cells[1] << " x "
                    << cells[2] << " cells for " << particles.count << " particles needs "
                    << describe_bytes(need.total()) << " of bit fields and counters ("
                    << need.words_per_cell << " words per plane cell; largest buffer "
                    << describe_bytes(need.largest_buffer()) << ") plus " << describe_bytes(lists)
                    << " of lists, but device '" << device.name << "' has "
                    << describe_bytes(available) << " of global memory available and "
                    << "allows " << describe_bytes(device.max_allocation_bytes)
                    << " per allocation. Use smaller bounds or fewer particles, or another "
                       "broad-phase method (uniform_grid needs no per-particle bits per cell).";
            throw Error(message.str());
        }
        structure_valid_ = false;
    }
    grid_ = grid;
    return changed;
}

void ProjectedGrid::update_structure(const ParticleBuffers& particles, bool full) {
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    const auto need = projected_grid_footprint(grid_);
    ensure(moved_, "moved count", sizeof(vp_uint));
    ensure(xy_bits_, "xy bits", need.xy_bits);
    ensure(xz_bits_, "xz bits", need.xz_bits);
    ensure(xy_counters_, "xy counters", need.xy_counters);
    ensure(xz_counters_, "xz counters", need.xz_counters);
    ensure(yz_counters_, "yz counters", need.yz_counters);
    ensure(cells_, "cells", need.cells);
    const vp_uint zero = 0;
    if (full) {
        for (const auto id : {xy_bits_, xz_bits_, xy_counters_, xz_counters_, yz_counters_})
            buffers.fill(id, zero);
    }
    buffers.fill(moved_, zero);
    // Until the update has finished the planes match neither the old nor the new cells.
    structure_valid_ = false;
    kernels.set_args(update_, particles.position, cells_, xy_bits_, xz_bits_, xy_counters_,
                     xz_counters_, yz_counters_, moved_, grid_, vp_uint{full ? 1u : 0u});
    kernels.enqueue_elements(update_, particles.count, VP_PARTICLE_LOCAL_SIZE);
    vp_uint moved = 0;
    buffers.read(moved_, 0, &moved, sizeof(moved));
    structure_valid_ = true;
    last_moved_ = full ? particles.count : moved;
    if (!full)
        ++incremental_updates_;
}

void ProjectedGrid::build_impl(const ParticleBuffers& particles, const BroadphaseSettings& settings,
                               bool force_full) {
    layout(particles, settings);
    ++stats_.builds;
    if (particles.count == 0) {
        stats_.max_neighbours = 0;
        structure_valid_ = false;
        last_moved_ = 0;
        return;
    }
    update_structure(particles, force_full || !structure_valid_);
    // Lists that do not fit are rebuilt with more room, never truncated (broadphase.hpp); the
    // bit fields themselves cannot overflow.
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    ensure(status_, "status", sizeof(vp_grid_status));
    build_lists_until_complete(buffers, lists_, particles.count, name(), stats_, [&] {
        grid_.neighbour_capacity = lists_.capacity;
        buffers.fill(status_, vp_grid_status{});
        kernels.set_args(lists_kernel_, particles.position, particles.position_low,
                         particles.radius, cells_, xy_bits_, xz_bits_, xy_counters_, xz_counters_,
                         yz_counters_, lists_.counts, lists_.neighbours, status_, grid_);
        kernels.enqueue_elements(lists_kernel_, particles.count, VP_PARTICLE_LOCAL_SIZE);
        return read_status(buffers, status_);
    });
}

void ProjectedGrid::build(const ParticleBuffers& particles, const BroadphaseSettings& settings) {
    build_impl(particles, settings, /*force_full=*/false);
}

void ProjectedGrid::rebuild_from_scratch(const ParticleBuffers& particles,
                                         const BroadphaseSettings& settings) {
    build_impl(particles, settings, /*force_full=*/true);
}

std::size_t ProjectedGrid::memory_bytes() const {
    return buffer_bytes(context_.buffers(),
                        {xy_bits_, xz_bits_, xy_counters_, xz_counters_, yz_counters_, cells_,
                         moved_, status_, lists_.counts, lists_.neighbours});
}

BroadphaseStats ProjectedGrid::stats() const {
    auto stats = stats_;
    stats.device_bytes = memory_bytes();
    return stats;
}

std::vector<std::uint32_t> ProjectedGrid::download_plane_bits(ProjectedPlane plane) const {
    if (plane == ProjectedPlane::yz)
        throw Error("projected_grid: the yz plane keeps counters only, no bit field");
    const auto id = plane == ProjectedPlane::xy ? xy_bits_ : xz_bits_;
    if (id == kNoBuffer)
        return {};
    return context_.buffers().read_all<std::uint32_t>(id);
}

std::vector<std::uint32_t> ProjectedGrid::download_cells() const {
    if (cells_ == kNoBuffer)
        return {};
    return context_.buffers().read_all<std::uint32_t>(cells_);
}

std::vector<std::uint32_t> ProjectedGrid::download_plane_counters(ProjectedPlane plane) const {
    const auto id = plane == ProjectedPlane::xy   ? xy_counters_
                    : plane == ProjectedPlane::xz ? xz_counters_
                                                  : yz_counters_;
    if (id == kNoBuffer)
        return {};
    return context_.buffers().read_all<std::uint32_t>(id);
}

}  // namespace viper

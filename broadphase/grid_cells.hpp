// grid_cells.hpp — host side of kernels/broadphase/grid_cells.h: the uniform grid of cells the
// grid-based broad phases share, and the small buffer/capacity rules every method follows.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string_view>

#include "broadphase/broadphase.hpp"
#include "kernels/common/viper_shared.h"

namespace viper {

class BufferManager;

// Cells of side (2 r_max + skin) plus a hair (so float rounding of a centre can never put a
// neighbour two cells away) over the settings' bounds; past 2^24 cells the cells grow instead.
// Throws Error naming `method` for a non-positive radius or negative skin. Capacities are 0.
vp_grid_params grid_layout(std::uint32_t particle_count, const BroadphaseSettings& settings,
                           std::string_view method);

inline std::size_t cell_count(const vp_grid_params& grid) {
    return std::size_t{grid.cells_x} * grid.cells_y * grid.cells_z;
}

// The capacity to rebuild with after the device reported `needed` (next power of two).
std::uint32_t grown_capacity(std::uint32_t needed);

// Creates `id` (named "<owner> <what>") or grows it to at least `bytes`; contents not kept.
void ensure_buffer(BufferManager& buffers, BufferId& id, std::string_view owner,
                   std::string_view what, std::size_t bytes);

// Runs a list-building kernel until every list fits: `run()` enqueues it for lists of
// lists.capacity entries and returns the device's report (read_status). The lists grow — never
// truncate (broadphase.hpp) — until max_neighbour_count <= capacity; the capacity learnt is kept
// for the next build. Allocates lists.counts and lists.neighbours for `particles`.
vp_grid_status build_lists_until_complete(BufferManager& buffers, NeighbourLists& lists,
                                          std::uint32_t particles, std::string_view owner,
                                          BroadphaseStats& stats,
                                          const std::function<vp_grid_status()>& run);

// Reads a method's device report (a blocking read: the build has finished after it).
vp_grid_status read_status(BufferManager& buffers, BufferId status);

// Destroys the buffers that exist (a method's destructor); kNoBuffer entries are skipped.
void release_buffers(BufferManager& buffers, std::initializer_list<BufferId> ids);
// Bytes the given buffers hold on the device (BroadphaseStats::device_bytes).
std::size_t buffer_bytes(const BufferManager& buffers, std::initializer_list<BufferId> ids);

}  // namespace viper

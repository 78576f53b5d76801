// hash_grid.hpp — host driver of kernels/broadphase/hash_grid.cl: the sorted hash grid GPU codes
// use (NVIDIA `particles` sample, Bullet3 b3GpuGridBroadphase). Each build gives every particle
// the index of its grid cell, sorts (cell, id) pairs on the device (radix_sort.hpp), finds where
// each cell starts, gathers centres and radii into cell order for memory locality, and searches
// the 27 cells around each particle into the canonical neighbour lists (broadphase.hpp) — in the
// particles' own ids. CPU reference: neighbour_reference.hpp.
//
// Unlike UniformGrid, cells have no capacity: any number of particles may share one cell.
#pragma once

#include "broadphase/broadphase.hpp"
#include "broadphase/radix_sort.hpp"
#include "kernels/common/viper_shared.h"

namespace viper {

class HashGrid final : public Broadphase {
  public:
    explicit HashGrid(ComputeContext& context);
    ~HashGrid() override;
    HashGrid(const HashGrid&) = delete;
    HashGrid& operator=(const HashGrid&) = delete;

    std::string_view name() const override { return "hash_grid"; }
    // build_cells, then the neighbour lists (rebuilt with more room until none overflows).
    void build(const ParticleBuffers& particles, const BroadphaseSettings& settings) override;
    const NeighbourLists& lists() const override { return lists_; }
    BroadphaseStats stats() const override;

    // The rebuild without the lists: cell per particle, sort, cell starts, reorder. Enqueues
    // only (nothing is read back); the buffers below are valid once the queue has run.
    void build_cells(const ParticleBuffers& particles, const BroadphaseSettings& settings);

    const vp_grid_params& grid() const { return grid_; }
    // uint[count]: the original id of the particle at each sorted position, ascending within a
    // cell. A simulator can reorder its own data with it; user-visible ids never change.
    BufferId sorted_ids() const { return ids_; }
    // uint[count]: the cell of each sorted position (ascending).
    BufferId sorted_cells() const { return cell_keys_; }
    // uint[cells + 1]: cell c holds sorted positions [cell_start[c], cell_start[c + 1]).
    BufferId cell_start() const { return cell_start_; }
    // position, position_low and radius gathered into sorted order.
    ParticleBuffers sorted_particles() const;

  private:
    void ensure(BufferId& id, const char* what, std::size_t bytes);
    vp_grid_status run_lists();

    ComputeContext& context_;
    RadixSort sort_;
    KernelId cells_kernel_, reorder_, lists_kernel_, max_count_;
    vp_grid_params grid_{};
    BufferId cell_keys_ = kNoBuffer, ids_ = kNoBuffer, cell_start_ = kNoBuffer;
    BufferId sorted_position_ = kNoBuffer, sorted_position_low_ = kNoBuffer,
             sorted_radius_ = kNoBuffer, status_ = kNoBuffer;
    NeighbourLists lists_;
    BroadphaseStats stats_;
};

}  // namespace viper

// projected_grid.hpp — host driver of kernels/broadphase/projected_grid.cl: the thesis's own
// broad phase (§3.2, "projected grid technique"). Centres are binned into a uniform grid
// projected onto the planes xy, xz and yz; the xy and xz planes hold one bit per particle and
// plane cell, all three planes hold set-bit counters per group of 128 particles. The structure
// is updated incrementally (only particles that changed cell touch it) and yields the canonical
// neighbour lists of broadphase.hpp. CPU reference: neighbour_reference.hpp.
//
// Memory grows as (plane cells) x N / 8 bytes; build() refuses with viper::Error, before
// allocating, when the structure would not fit the device.
#pragma once

#include <cstdint>
#include <vector>

#include "broadphase/broadphase.hpp"
#include "kernels/common/viper_shared.h"

namespace viper {

enum class ProjectedPlane { xy, xz, yz };

// What a projected grid for `particle_count` particles over a grid of cells_x x cells_y x cells_z
// cells holds, in bytes (bit fields of xy and xz, counters of all three planes, last cells).
struct ProjectedGridFootprint {
    std::uint64_t words_per_cell = 0;   // ceil(N / 32)
    std::uint64_t groups_per_cell = 0;  // ceil(words / 4)
    std::uint64_t xy_bits = 0, xz_bits = 0;
    std::uint64_t xy_counters = 0, xz_counters = 0, yz_counters = 0;
    std::uint64_t cells = 0;  // one uint4 per particle
    std::uint64_t largest_buffer() const;
    std::uint64_t total() const;
};
ProjectedGridFootprint projected_grid_footprint(const vp_grid_params& grid);

class ProjectedGrid final : public Broadphase {
  public:
    static constexpr std::uint32_t kGroupWords = 4;  // thesis: groups of about 4 x 32 objects

    explicit ProjectedGrid(ComputeContext& context);
    ~ProjectedGrid() override;
    ProjectedGrid(const ProjectedGrid&) = delete;
    ProjectedGrid& operator=(const ProjectedGrid&) = delete;

    std::string_view name() const override { return "projected_grid"; }
    // Updates the structure incrementally when the grid and particle count are unchanged since
    // the last build, else rebuilds it; then builds the lists.
    void build(const ParticleBuffers& particles, const BroadphaseSettings& settings) override;
    // As build(), but always rebuilds the structure from zero.
    void rebuild_from_scratch(const ParticleBuffers& particles, const BroadphaseSettings& settings);
    const NeighbourLists& lists() const override { return lists_; }
    BroadphaseStats stats() const override;

    const vp_grid_params& grid() const { return grid_; }
    std::size_t memory_bytes() const;  // all device memory this method holds
    std::uint64_t incremental_updates() const { return incremental_updates_; }
    std::uint32_t last_moved() const { return last_moved_; }  // particles that changed cell

    // For verification: the bit fields (xy, xz) and group counters (all planes) as stored.
    std::vector<std::uint32_t> download_plane_bits(ProjectedPlane plane) const;
    std::vector<std::uint32_t> download_plane_counters(ProjectedPlane plane) const;
    // The cell each particle is inserted with: x, y, z, 0 per particle.
    std::vector<std::uint32_t> download_cells() const;

  private:
    bool layout(const ParticleBuffers& particles, const BroadphaseSettings& settings);
    void ensure(BufferId& id, const char* name, std::size_t bytes);
    void update_structure(const ParticleBuffers& particles, bool full);
    void build_impl(const ParticleBuffers& particles, const BroadphaseSettings& settings,
                    bool force_full);

    ComputeContext& context_;
    KernelId update_, lists_kernel_;
    vp_grid_params grid_{};
    bool structure_valid_ = false;  // the planes describe grid_ and the stored cells
    BufferId xy_bits_ = kNoBuffer, xz_bits_ = kNoBuffer;
    BufferId xy_counters_ = kNoBuffer, xz_counters_ = kNoBuffer, yz_counters_ = kNoBuffer;
    BufferId cells_ = kNoBuffer, moved_ = kNoBuffer, status_ = kNoBuffer;
    NeighbourLists lists_;
    BroadphaseStats stats_;
    std::uint64_t incremental_updates_ = 0;
    std::uint32_t last_moved_ = 0;
};

}  // namespace viper

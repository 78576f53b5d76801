// uniform_grid.hpp — host driver of kernels/broadphase/uniform_grid.cl: binning into a uniform
// grid (fixed-capacity cells, one atomic counter each) and 27-cell search into canonical
// neighbour lists (broadphase.hpp). CPU reference: neighbour_reference.hpp.
#pragma once

#include "broadphase/broadphase.hpp"
#include "kernels/common/viper_shared.h"

namespace viper {

class UniformGrid final : public Broadphase {
  public:
    explicit UniformGrid(ComputeContext& context);
    ~UniformGrid() override;
    UniformGrid(const UniformGrid&) = delete;
    UniformGrid& operator=(const UniformGrid&) = delete;

    std::string_view name() const override { return "uniform_grid"; }
    void build(const ParticleBuffers& particles, const BroadphaseSettings& settings) override;
    const NeighbourLists& lists() const override { return lists_; }
    BroadphaseStats stats() const override;

    const vp_grid_params& grid() const { return grid_; }

  private:
    void layout(const ParticleBuffers& particles, const BroadphaseSettings& settings);
    void ensure(BufferId& id, const char* name, std::size_t bytes);
    vp_grid_status run_bin(const ParticleBuffers& particles);

    ComputeContext& context_;
    KernelId bin_, lists_kernel_;
    vp_grid_params grid_{};
    BufferId cell_counts_ = kNoBuffer, cell_entries_ = kNoBuffer, status_ = kNoBuffer;
    NeighbourLists lists_;
    BroadphaseStats stats_;
};

}  // namespace viper

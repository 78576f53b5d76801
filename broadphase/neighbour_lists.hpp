// neighbour_lists.hpp — host driver of kernels/broadphase/neighbour_lists.cl: neighbour lists
// built by testing all pairs on the device (thesis §3.2, figure 6), O(n²) per build and no grid,
// so no bounds and no cell size matter. Meant to be kept for many steps with an offset
// (rebuild_policy.hpp). CPU reference: neighbour_reference.hpp.
#pragma once

#include "broadphase/broadphase.hpp"

namespace viper {

class AllPairsLists final : public Broadphase {
  public:
    explicit AllPairsLists(ComputeContext& context);
    ~AllPairsLists() override;
    AllPairsLists(const AllPairsLists&) = delete;
    AllPairsLists& operator=(const AllPairsLists&) = delete;

    std::string_view name() const override { return "neighbour_lists"; }
    void build(const ParticleBuffers& particles, const BroadphaseSettings& settings) override;
    const NeighbourLists& lists() const override { return lists_; }
    BroadphaseStats stats() const override;

  private:
    ComputeContext& context_;
    KernelId lists_kernel_;
    BufferId status_ = kNoBuffer;
    NeighbourLists lists_;
    BroadphaseStats stats_;
};

}  // namespace viper

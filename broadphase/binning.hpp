// binning.hpp — host driver of kernels/broadphase/binning.cl: binning with linked lists (cell
// heads + next indices built with atomics, thesis §3.2) and a 27-cell search into canonical
// neighbour lists. CPU reference: neighbour_reference.hpp.
//
// Two of the thesis's methods share this structure and differ in how often it is used
// (rebuild_policy.hpp): "binning" bins every step and resolves the contacts of that step
// (no offset), "compound" bins to build lists with an offset that are kept for many steps.
#pragma once

#include <string>

#include "broadphase/broadphase.hpp"
#include "kernels/common/viper_shared.h"

namespace viper {

class Binning final : public Broadphase {
  public:
    // `name` is "binning" or "compound" (the same builder, a different default policy).
    explicit Binning(ComputeContext& context, std::string_view name = "binning");
    ~Binning() override;
    Binning(const Binning&) = delete;
    Binning& operator=(const Binning&) = delete;

    std::string_view name() const override { return name_; }
    void build(const ParticleBuffers& particles, const BroadphaseSettings& settings) override;
    const NeighbourLists& lists() const override { return lists_; }
    BroadphaseStats stats() const override;

    const vp_grid_params& grid() const { return grid_; }

  private:
    ComputeContext& context_;
    std::string name_;
    KernelId link_, lists_kernel_;
    vp_grid_params grid_{};
    BufferId heads_ = kNoBuffer, next_ = kNoBuffer, status_ = kNoBuffer;
    NeighbourLists lists_;
    BroadphaseStats stats_;
};

}  // namespace viper

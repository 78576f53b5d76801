// skin_tracker.hpp — host driver of kernels/broadphase/skin.cl: decides when neighbour lists
// built with a skin (Verlet lists) must be rebuilt, by the largest displacement since the last
// build (the safe variant of the thesis's offset/skip rule, §3.2). Works with every method.
#pragma once

#include <cstdint>

#include "broadphase/broadphase.hpp"

namespace viper {

class SkinTracker {
  public:
    explicit SkinTracker(ComputeContext& context);
    ~SkinTracker();
    SkinTracker(const SkinTracker&) = delete;
    SkinTracker& operator=(const SkinTracker&) = delete;

    // True when some particle moved more than skin/2 since remember(), or remember() was never
    // called for this many particles. Reads one flag back from the device.
    bool needs_rebuild(const ParticleBuffers& particles, float skin);
    // Stores the current positions as those of the last build.
    void remember(const ParticleBuffers& particles);
    // Forget the stored positions (the next needs_rebuild() answers true).
    void invalidate() { remembered_count_ = 0; }

    std::uint64_t checks() const { return checks_; }

  private:
    ComputeContext& context_;
    KernelId check_, remember_;
    BufferId built_position_ = kNoBuffer, built_position_low_ = kNoBuffer, flag_ = kNoBuffer;
    std::uint32_t remembered_count_ = 0;
    std::uint64_t checks_ = 0;
};

}  // namespace viper

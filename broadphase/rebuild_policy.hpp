// rebuild_policy.hpp — when a simulator rebuilds its neighbour search (thesis §3.2, offset/skip).
//
// Lists are built with an offset r_offset added to every pair's cutoff R_i + R_j (a Verlet
// skin). They stay complete while no particle has moved more than r_offset / 2 since the build.
// Three rules decide when to rebuild:
//   every_step    rebuild before every force evaluation (binning as the thesis uses it)
//   displacement  rebuild when some particle has moved more than r_offset / 2: the safe variant,
//                 one flag read back per step (skin_tracker.hpp)
//   fixed_skip    the thesis's rule: with speeds bounded by v_max, skip
//                 n_skip = ⌊(r_offset / (2 v_max)) / Δt⌋ steps between rebuilds. At each rebuild
//                 (and every 50 steps of a longer skip) the displacement is checked; a rebuild
//                 that came too late is counted (late_rebuilds: v_max was exceeded and contacts
//                 may have been missed) and, between scheduled ones, done at once.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "broadphase/broadphase.hpp"
#include "broadphase/skin_tracker.hpp"

namespace viper {

enum class RebuildRule { every_step, displacement, fixed_skip };

struct RebuildPolicy {
    RebuildRule rule = RebuildRule::displacement;
    float offset_fraction = 0.2f;  // r_offset as a fraction of the largest radius r_max
    float max_speed = 0.f;         // v_max [m/s], fixed_skip only
};

// What a scene or the command line changes of a method's default policy.
struct RebuildOverrides {
    std::optional<RebuildRule> rule;
    std::optional<float> offset_fraction;
    std::optional<float> max_speed;
};
// `policy` with the given overrides applied.
RebuildPolicy with_overrides(RebuildPolicy policy, const RebuildOverrides& overrides);

// The measured best use of each method (docs/broadphase.md): binning and projected_grid rebuild
// every step without offset, the list methods keep their lists with an offset of 0.2 r_max.
RebuildPolicy default_rebuild_policy(std::string_view method);

// "every_step", "displacement", "fixed_skip"; anything else throws Error listing these.
RebuildRule parse_rebuild_rule(std::string_view name);
std::string_view rebuild_rule_name(RebuildRule rule);

// n_skip = ⌊(r_offset / (2 v_max)) / Δt⌋ (thesis §3.2); at least 1, so a step is never skipped
// without a rebuild in between when the formula gives 0. Throws Error unless offset >= 0,
// v_max > 0 and dt > 0.
std::uint64_t skip_steps(double offset, double max_speed, double dt);

class RebuildSchedule {
  public:
    RebuildSchedule(ComputeContext& context, RebuildPolicy policy);

    const RebuildPolicy& policy() const { return policy_; }
    // True when the lists must be rebuilt before this step's forces; `offset` is r_offset.
    bool due(const ParticleBuffers& particles, float offset, float dt);
    // The lists were just rebuilt for these positions.
    void built(const ParticleBuffers& particles);
    // Positions changed on the host: the next due() answers true.
    void invalidate();

    std::uint64_t late_rebuilds() const { return late_rebuilds_; }

  private:
    RebuildPolicy policy_;
    SkinTracker skin_;
    bool valid_ = false;
    std::uint64_t steps_since_build_ = 0;
    std::uint64_t late_rebuilds_ = 0;
};

}  // namespace viper

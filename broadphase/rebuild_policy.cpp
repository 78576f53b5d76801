#include "broadphase/rebuild_policy.hpp"

#include <cmath>

#include "libcompute/runtime/error.hpp"

namespace viper {

namespace {
constexpr std::uint64_t kLateCheckSteps = 50;
}

RebuildPolicy default_rebuild_policy(std::string_view method) {
    if (method == "binning" || method == "projected_grid")
        return {RebuildRule::every_step, 0.f, 0.f};
    return {RebuildRule::displacement, 0.2f, 0.f};
}

RebuildPolicy with_overrides(RebuildPolicy policy, const RebuildOverrides& overrides) {
    policy.rule = overrides.rule.value_or(policy.rule);
    policy.offset_fraction = overrides.offset_fraction.value_or(policy.offset_fraction);
    policy.max_speed = overrides.max_speed.value_or(policy.max_speed);
    return policy;
}

RebuildRule parse_rebuild_rule(std::string_view name) {
    for (const auto rule :
         {RebuildRule::every_step, RebuildRule::displacement, RebuildRule::fixed_skip})
        if (name == rebuild_rule_name(rule))
            return rule;
    throw Error("unknown rebuild rule '" + std::string(name) +
                "' (known: every_step, displacement, fixed_skip)");
}

std::string_view rebuild_rule_name(RebuildRule rule) {
    switch (rule) {
        case RebuildRule::every_step:
            return "every_step";
        case RebuildRule::displacement:
            return "displacement";
        case RebuildRule::fixed_skip:
            return "fixed_skip";
    }
    return "?";
}

std::uint64_t skip_steps(double offset, double max_speed, double dt) {
    if (!(offset >= 0) || !(max_speed > 0) || !(dt > 0))
        throw Error("fixed_skip rebuilds need offset >= 0, max_speed > 0 and dt > 0 (got offset " +
                    std::to_string(offset) + ", max_speed " + std::to_string(max_speed) + ", dt " +
                    std::to_string(dt) + ")");
    const double steps = std::floor((offset / (2.0 * max_speed)) / dt);
    return steps < 1 ? 1 : static_cast<std::uint64_t>(std::min(steps, 1e18));
}

RebuildSchedule::RebuildSchedule(ComputeContext& context, RebuildPolicy policy)
    : policy_(policy), skin_(context) {
    if (!(policy.offset_fraction >= 0))
        throw Error("rebuild policy: offset_fraction must be >= 0 (got " +
                    std::to_string(policy.offset_fraction) + ")");
    if (policy.rule == RebuildRule::fixed_skip && !(policy.max_speed > 0))
        throw Error("rebuild policy fixed_skip: max_speed must be > 0 (got " +
                    std::to_string(policy.max_speed) + ")");
}

bool RebuildSchedule::due(const ParticleBuffers& particles, float offset, float dt) {
    if (!valid_)
        return true;
    switch (policy_.rule) {
        case RebuildRule::every_step:
            return true;
        case RebuildRule::displacement:
            return skin_.needs_rebuild(particles, offset);
        case RebuildRule::fixed_skip: {
            const bool scheduled =
                ++steps_since_build_ >= skip_steps(offset, policy_.max_speed, dt);
            // Checked at each scheduled rebuild and, for long skips, every kLateCheckSteps
            // steps in between (then rebuilt at once): a v_max that does not hold is reported
            // rather than silently missing contacts for thousands of steps.
            if (!scheduled && steps_since_build_ % kLateCheckSteps != 0)
                return false;
            const bool late = offset > 0 && skin_.needs_rebuild(particles, offset);
            late_rebuilds_ += late;
            return scheduled || late;
        }
    }
    return true;
}

void RebuildSchedule::built(const ParticleBuffers& particles) {
    valid_ = true;
    steps_since_build_ = 0;
    if (policy_.rule != RebuildRule::every_step)
        skin_.remember(particles);
}

void RebuildSchedule::invalidate() {
    valid_ = false;
    skin_.invalidate();
}

}  // namespace viper

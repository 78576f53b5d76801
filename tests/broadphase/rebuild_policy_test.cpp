// Specification: the offset/skip rules of thesis §3.2. With an offset r_offset, lists rebuilt
// every n_skip = ⌊(r_offset / (2 v_max)) / Δt⌋ steps (or when some particle has moved more than
// r_offset / 2) still contain every contact of every step while speeds stay below v_max, for
// every method; a speed above v_max is reported as a late rebuild.
#include "broadphase/rebuild_policy.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "broadphase_fixtures.hpp"
#include "libcompute/runtime/error.hpp"

namespace viper {
namespace {

using namespace viper::testing;

TEST(RebuildPolicy, SkipStepsFollowTheThesisFormula) {
    // (0.1 / (2 * 2)) / 1e-3 = 25 steps; a fraction of a step rounds down; never below 1.
    EXPECT_EQ(skip_steps(0.1, 2.0, 1e-3), 25u);
    EXPECT_EQ(skip_steps(0.1, 2.0, 1.1e-3), 22u);
    EXPECT_EQ(skip_steps(0.0, 2.0, 1e-3), 1u);
    EXPECT_THROW(skip_steps(0.1, 0.0, 1e-3), Error);
    EXPECT_THROW(skip_steps(0.1, 1.0, 0.0), Error);
}

TEST(RebuildPolicy, RulesHaveNamesAndMethodsHaveDefaults) {
    for (const auto rule :
         {RebuildRule::every_step, RebuildRule::displacement, RebuildRule::fixed_skip})
        EXPECT_EQ(parse_rebuild_rule(rebuild_rule_name(rule)), rule);
    EXPECT_THAT([] { (void)parse_rebuild_rule("sometimes"); },
                ::testing::ThrowsMessage<Error>(::testing::HasSubstr("fixed_skip")));
    EXPECT_EQ(default_rebuild_policy("binning").rule, RebuildRule::every_step);
    EXPECT_EQ(default_rebuild_policy("binning").offset_fraction, 0.f);
    EXPECT_EQ(default_rebuild_policy("compound").rule, RebuildRule::displacement);
    EXPECT_GT(default_rebuild_policy("compound").offset_fraction, 0.f);
    EXPECT_THROW(RebuildSchedule(test_context(), {RebuildRule::fixed_skip, 0.2f, 0.f}), Error);
}

// Particles fly straight with speeds up to `fastest` (one of them exactly at it) through a
// periodic-free box; the lists of each step's schedule must hold every contact of that step.
struct Flight {
    Cloud cloud;
    std::vector<reference::Centre> velocity;

    Flight(std::size_t n, double fastest, std::uint64_t seed) {
        cloud = random_cloud(n, side_for_packing(n, 0.5, 0.3), 0.5, 0.5, seed);
        std::mt19937_64 random(seed + 1);
        for (std::size_t i = 0; i < n; ++i) {
            reference::Centre v{uniform01(random) - 0.5, uniform01(random) - 0.5,
                                uniform01(random) - 0.5};
            const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            const double speed = i == 0 ? fastest : fastest * uniform01(random);
            for (auto& c : v)
                c *= speed / length;
            velocity.push_back(v);
        }
    }
    void advance(double dt) {
        for (std::size_t i = 0; i < cloud.size(); ++i)
            for (int c = 0; c < 3; ++c)
                cloud.centres[i][c] += velocity[i][c] * dt;
    }
};

struct FlightResult {
    std::uint64_t builds = 0;
    std::uint64_t late = 0;
    std::size_t contacts = 0;
    std::size_t missed = 0;  // contacts not in the lists of their step
};

// Flies `steps` steps under `policy`, counting after every step the contacts (not on the
// float/double border, 1e-5 relative) that are missing from the lists of the current build.
FlightResult fly(const std::string& method, RebuildPolicy policy, double fastest, int steps) {
    constexpr double kDt = 0.01, kRadius = 0.5;
    Flight flight(1500, fastest, 77);
    const float offset = policy.offset_fraction * static_cast<float>(kRadius);
    const auto side = static_cast<float>(side_for_packing(1500, kRadius, 0.3));
    auto broadphase = make_broadphase(method, test_context());
    RebuildSchedule schedule(test_context(), policy);
    DeviceCloud device(flight.cloud);
    FlightResult result;
    for (int step = 0; step < steps; ++step) {
        device.upload(flight.cloud);
        if (schedule.due(device.particles(), offset, static_cast<float>(kDt))) {
            broadphase->build(device.particles(),
                              settings_for(flight.cloud, offset, {0, 0, 0}, {side, side, side}));
            schedule.built(device.particles());
            ++result.builds;
        }
        const auto lists = read_lists(*broadphase, flight.cloud.size());
        const auto contacts =
            reference::cell_list_neighbours(flight.cloud.centres, flight.cloud.radii, 0.0);
        for (std::size_t i = 0; i < contacts.size(); ++i) {
            for (const auto j : contacts[i]) {
                const double cutoff = 2 * kRadius * (1 - 1e-5);
                if (!reference::within_cutoff(flight.cloud.centres[i], flight.cloud.centres[j],
                                              cutoff))
                    continue;  // on the border: float and double may disagree
                ++result.contacts;
                result.missed += !std::binary_search(lists[i].begin(), lists[i].end(), j);
            }
        }
        flight.advance(kDt);
    }
    result.late = schedule.late_rebuilds();
    return result;
}

class EveryListMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryListMethod, FixedSkipFindsEveryContactWhileSpeedsStayBelowTheLimit) {
    // Offset 0.2 R = 0.1, v_max = 1, dt = 0.01: n_skip = ⌊0.05 / 0.01⌋ = 5.
    const auto result = fly(GetParam(), {RebuildRule::fixed_skip, 0.2f, 1.0f}, 1.0, 40);
    EXPECT_EQ(result.builds, 8u);
    EXPECT_EQ(result.late, 0u);
    EXPECT_EQ(result.missed, 0u);
    EXPECT_GT(result.contacts, 1000u);
}

TEST_P(EveryListMethod, DisplacementRuleFindsEveryContactWithFewerBuilds) {
    const auto result = fly(GetParam(), {RebuildRule::displacement, 0.2f, 0.f}, 1.0, 40);
    EXPECT_LE(result.builds, 8u);  // the fastest particle needs 5 steps to move 0.05
    EXPECT_GE(result.builds, 2u);
    EXPECT_EQ(result.missed, 0u);
    EXPECT_GT(result.contacts, 1000u);
}

TEST_P(EveryListMethod, EveryStepWithoutOffsetFindsEveryContact) {
    const auto result = fly(GetParam(), {RebuildRule::every_step, 0.f, 0.f}, 1.0, 10);
    EXPECT_EQ(result.builds, 10u);
    EXPECT_EQ(result.missed, 0u);
}

INSTANTIATE_TEST_SUITE_P(Broadphase, EveryListMethod, ::testing::ValuesIn(broadphase_names()),
                         [](const auto& test) { return test.param; });

TEST(RebuildSchedule, ASpeedAboveTheLimitMissesContactsAndIsReportedAsLate) {
    // Every particle flies at up to 4 v_max: in the 5 skipped steps some close gaps wider than
    // the offset, so contacts are missed — and the schedule says so. (Also shows the flight
    // check above can fail.)
    const auto result = fly("binning", {RebuildRule::fixed_skip, 0.2f, 1.0f}, 4.0, 40);
    EXPECT_GT(result.missed, 0u);
    EXPECT_GE(result.late, 3u);
}

TEST(RebuildSchedule, ALongSkipIsCheckedEveryFiftyStepsAndRebuiltWhenLate) {
    // v_max = 1 mm/s claims n_skip = 5000 steps, but particles fly at up to 1 m/s: the check
    // every 50 steps finds them beyond r_offset / 2 and rebuilds then, instead of in step 5000.
    const auto result = fly("binning", {RebuildRule::fixed_skip, 0.2f, 0.001f}, 1.0, 120);
    EXPECT_EQ(result.builds, 3u);  // the first, then at steps 50 and 100
    EXPECT_EQ(result.late, 2u);
}

}  // namespace
}  // namespace viper

// language_parse_test.cpp — phrases of the command language and the commands they mean
// (thesis §5.3, §6; issue 15 §1), parsed against a real DEM data set's vocabulary.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "language_vocabularies.hpp"
#include "libcompute/steering/language.hpp"

namespace viper::steering {
namespace {

constexpr std::uint64_t kSeed = 7;

struct Case {
    std::string phrase;
    Command expected;
};

std::string show(const ParseResult& r) {
    return r.command ? describe(*r.command) : "error: " + r.error;
}

const std::vector<Case>& dem_cases() {
    static const std::vector<Case> cases = {
        {"start", Start{}},
        {"pause", Pause{}},
        {"step", Step{1}},
        {"step 10", Step{10}},
        {"double the time step", Modify{Target::Parameter, "dt", Op::Mul, {2}}},
        {"select sixteen of the spheres with radius larger than one",
         Select{"sphere", 16, false, 0,
                Filter{Target::Attribute, "radius", -1, Comparison::Larger, 1}}},
        {"increase dt by 10 percent", Modify{Target::Parameter, "dt", Op::Mul, {1.1}}},
        {"add 2 to velocity dot y", Modify{Target::Attribute, "velocity.y", Op::Add, {2}}},
        {"set gravity to 0, -9.81, 0",
         Modify{Target::Parameter, "gravity", Op::Assign, {0, -9.81, 0}}},
    };
    return cases;
}

TEST(LanguageParse, DemPhrasesMeanTheirCommands) {
    const Vocabulary words = vocabularies::dem_words();
    for (const Case& c : dem_cases()) {
        const ParseResult r = parse(c.phrase, words, {.seed = kSeed});
        ASSERT_TRUE(r.command) << c.phrase << ": " << r.error;
        EXPECT_EQ(*r.command, c.expected) << c.phrase << " → " << show(r);
    }
}

TEST(LanguageParse, DescribeParsesBackToTheSameCommand) {
    const Vocabulary words = vocabularies::dem_words();
    for (const Case& c : dem_cases()) {
        const std::string phrase = describe(c.expected);
        const ParseResult r = parse(phrase, words, {.seed = kSeed});
        ASSERT_TRUE(r.command) << phrase << ": " << r.error;
        EXPECT_EQ(*r.command, c.expected) << phrase << " → " << show(r);
    }
}

}  // namespace
}  // namespace viper::steering

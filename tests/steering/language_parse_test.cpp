// language_parse_test.cpp — phrases of the command language and the commands they mean
// (thesis §5.3, §6; issue 15 §1): the table of language_cases.hpp, describe() round trips, and
// the properties the grammar promises (filler, case, seeds, hostile input).
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "language_cases.hpp"
#include "libcompute/steering/language.hpp"

namespace viper::steering {
namespace {

using cases::kSeed;

std::string show(const ParseResult& r) {
    return r.command ? describe(*r.command) : "error: " + r.error;
}

TEST(LanguageParse, TheTableHoldsAtLeast150Phrases) {
    std::size_t n = 0;
    for (const auto& table : cases::tables())
        n += table.cases().size();
    EXPECT_GE(n, 150u);
    EXPECT_GE(cases::dem_cases().size(), 150u);
}

TEST(LanguageParse, EveryPhraseMeansItsCommand) {
    for (const auto& table : cases::tables()) {
        const Vocabulary words = table.words();
        for (const cases::Case& c : table.cases()) {
            const ParseResult r = parse(c.phrase, words, {.seed = kSeed});
            ASSERT_TRUE(r.command) << table.name << ": '" << c.phrase << "': " << r.error;
            EXPECT_TRUE(r.error.empty()) << c.phrase;
            EXPECT_EQ(*r.command, c.expected) << table.name << ": '" << c.phrase << "' → "
                                              << show(r) << ", expected " << describe(c.expected);
        }
    }
}

// parse(describe(c)) == c with the seed the command was parsed with (describe.hpp).
TEST(LanguageParse, DescribeParsesBackToTheSameCommand) {
    for (const auto& table : cases::tables()) {
        const Vocabulary words = table.words();
        for (const cases::Case& c : table.cases()) {
            const std::string phrase = describe(c.expected);
            const ParseResult r = parse(phrase, words, {.seed = kSeed});
            ASSERT_TRUE(r.command) << table.name << ": '" << phrase << "': " << r.error;
            EXPECT_EQ(*r.command, c.expected) << table.name << ": '" << phrase << "' → " << show(r);
        }
    }
}

TEST(LanguageParse, DescribeCarriesNonDefaultTriesAndEveryOp) {
    const Vocabulary words = vocabularies::dem_words();
    const std::vector<Command> commands = {
        AddObjects{"sphere", 3, kSeed, 5},
        AddObjects{"", 1, kSeed, 32},
        Modify{Target::Attribute, "velocity.z", Op::Sub, {0.125}},
        Modify{Target::MaterialAttribute, "friction", Op::Add, {1e-7}},
        Modify{Target::Parameter, "dt", Op::Assign, {1.0 / 3}},  // digits of any length
        Visualize{Target::MaterialAttribute, "density", -1e6, 1e6},
        Step{1'000'000'000},
        Select{"sphere", std::nullopt, false, 0,
               Filter{Target::MaterialAttribute, "stiffness", -1, Comparison::Smaller, 2.5e5}},
    };
    for (const Command& c : commands) {
        const ParseResult r = parse(describe(c), words, {.seed = kSeed});
        ASSERT_TRUE(r.command) << describe(c) << ": " << r.error;
        EXPECT_EQ(*r.command, c) << describe(c);
    }
}

// The seed of random selections and added objects comes from the options, not the phrase.
TEST(LanguageParse, SeedsComeFromTheOptionsForRandomSelectionsAndAdds) {
    const Vocabulary words = vocabularies::dem_words();
    const auto seed_of_select = [&](std::string_view phrase, std::uint64_t seed) {
        return std::get<Select>(*parse(phrase, words, {.seed = seed}).command).seed;
    };
    EXPECT_EQ(seed_of_select("select 4 random spheres", 123), 123u);
    EXPECT_EQ(seed_of_select("select 4 spheres", 123), 0u);  // not random: no seed
    EXPECT_EQ(std::get<AddObjects>(*parse("add 4 spheres", words, {.seed = 99}).command).seed, 99u);
}

TEST(LanguageParse, ParametersAnswerToKeysAndSpokenNames) {
    const Vocabulary words = vocabularies::dem_words();
    for (const char* phrase : {"double dt", "double the time step", "double delta t"}) {
        const ParseResult r = parse(phrase, words);
        ASSERT_TRUE(r.command) << phrase << ": " << r.error;
        EXPECT_EQ(*r.command, Command(Modify{Target::Parameter, "dt", Op::Mul, {2}})) << phrase;
    }
}

TEST(LanguageParse, HostileInputNeverThrowsAndAppliesNothing) {
    const Vocabulary words = vocabularies::dem_words();
    std::mt19937 random(5);
    const std::string alphabet = "abcdefghijklmnopqrstuvwxyz0123456789 .,-_%()!?'\"\t\n\x01\xff";
    std::size_t refused = 0;
    for (int i = 0; i < 2000; ++i) {
        std::string phrase;
        const std::size_t length = random() % 80;
        for (std::size_t j = 0; j < length; ++j)
            phrase += alphabet[random() % alphabet.size()];
        ParseResult r;
        ASSERT_NO_THROW(r = parse(phrase, words)) << phrase;
        if (!r.command) {
            ++refused;
            EXPECT_FALSE(r.error.empty()) << phrase;
            EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;  // one line
        }
    }
    EXPECT_GT(refused, 1900u);  // random letters are almost never a command
}

TEST(LanguageParse, WordsOfEveryTableAreMixedIntoRandomPhrasesWithoutThrowing) {
    // Shuffled words of real phrases come near the grammar: every outcome is a command or one
    // line of error, never an exception.
    const Vocabulary words = vocabularies::dem_words();
    std::vector<std::string> vocabulary;
    for (const cases::Case& c : cases::dem_cases()) {
        std::string word;
        for (const char ch : c.phrase + " ") {
            if (ch == ' ') {
                if (!word.empty())
                    vocabulary.push_back(word);
                word.clear();
            } else {
                word += ch;
            }
        }
    }
    std::mt19937 random(11);
    for (int i = 0; i < 3000; ++i) {
        std::string phrase;
        const std::size_t length = 1 + random() % 10;
        for (std::size_t j = 0; j < length; ++j)
            phrase += vocabulary[random() % vocabulary.size()] + " ";
        ParseResult r;
        ASSERT_NO_THROW(r = parse(phrase, words)) << phrase;
        EXPECT_NE(r.command.has_value(), !r.error.empty()) << phrase;
        EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
    }
}

TEST(LanguageParse, AnEmptyVocabularyStillKnowsTheLifecycle) {
    const Vocabulary none;
    EXPECT_EQ(*parse("start", none).command, Command(Start{}));
    EXPECT_EQ(*parse("step 3", none).command, Command(Step{3}));
    EXPECT_FALSE(parse("select all spheres", none).command);
    EXPECT_FALSE(parse("double the time step", none).command);
}

}  // namespace
}  // namespace viper::steering

// language_numbers_test.cpp — English number words both ways (thesis §5.3: numbers as words,
// at most six decimals): parse_number_words and number_words.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <random>
#include <string>

#include "libcompute/steering/language.hpp"

namespace viper::steering {
namespace {

// The double that the decimal text reads as (the parser goes through the same digits).
double decimal(const std::string& text) {
    double value = 0;
    std::from_chars(text.data(), text.data() + text.size(), value);
    return value;
}

TEST(LanguageNumbers, WordsReadAsTheirValue) {
    const std::pair<const char*, double> cases[] = {
        {"zero", 0},
        {"one", 1},
        {"sixteen", 16},
        {"twenty", 20},
        {"twenty one", 21},
        {"twenty-one", 21},
        {"ninety nine", 99},
        {"one hundred", 100},
        {"one hundred and five", 105},
        {"one hundred five", 105},
        {"two thousand and twelve", 2012},
        {"minus two thousand and twelve", -2012},
        {"minus two thousand and twelve point five", -2012.5},
        {"negative three", -3},
        {"zero point five", 0.5},
        {"point two five", 0.25},
        {"zero point zero zero one", 0.001},
        {"three point one four one five nine three", decimal("3.141593")},
        {"nine hundred ninety nine thousand nine hundred ninety nine", 999999},
        {"one million two hundred thousand", 1200000},
        {"one million and one", 1000001},
        {"seven hundred billion", 7e11},
        {"nine hundred ninety nine billion nine hundred ninety nine million nine hundred ninety "
         "nine thousand nine hundred ninety nine",
         999999999999},
        {"One Hundred", 100},
    };
    for (const auto& [words, value] : cases) {
        const auto parsed = parse_number_words(words);
        ASSERT_TRUE(parsed) << words;
        EXPECT_EQ(*parsed, value) << words;  // exact: decimal digits read like from_chars
    }
}

TEST(LanguageNumbers, WordsThatAreNoNumberReadAsNone) {
    for (const char* words : {"", "point", "minus", "one two", "hundred", "seven point", "thousand",
                              "and one", "one thousand thousand", "ten hundred", "twenty ten",
                              "zero zero", "16", "sixteen spheres", "one hundred and",
                              "minus minus one", "zero point one two three four five six seven",
                              "point point five", "one million billion"})
        EXPECT_FALSE(parse_number_words(words)) << words;
}

TEST(LanguageNumbers, NumbersAsWords) {
    const std::pair<double, const char*> cases[] = {
        {0, "zero"},
        {16, "sixteen"},
        {21, "twenty one"},
        {105, "one hundred and five"},
        {2012, "two thousand and twelve"},
        {-2012.5, "minus two thousand and twelve point five"},
        {0.5, "zero point five"},
        {1000000, "one million"},
        {1000001, "one million and one"},
        {1200000, "one million two hundred thousand"},
        {1205, "one thousand two hundred and five"},
        {0.000001, "zero point zero zero zero zero zero one"},
        {1e-7, "zero"},                   // below the sixth decimal: rounds to zero
        {-1e-7, "zero"},                  // without a sign
        {999999.9999999, "one million"},  // the rounding carries into the integer part
        {-9.81, "minus nine point eight one"},
    };
    for (const auto& [value, words] : cases)
        EXPECT_EQ(number_words(value), words) << value;
    // Outside the words (non-finite, a trillion and more): the digits.
    EXPECT_EQ(number_words(1e12), "1e+12");
    EXPECT_EQ(number_words(INFINITY), "inf");
}

// number_words then parse_number_words gives the value rounded to six decimals, for every
// integer below 100 000 and for random values with up to six decimals below a trillion.
TEST(LanguageNumbers, WordsRoundTripAgainstBruteForce) {
    for (int i = -1000; i < 100000; ++i) {
        const auto back = parse_number_words(number_words(i));
        ASSERT_TRUE(back) << i << ": " << number_words(i);
        ASSERT_EQ(*back, i) << number_words(i);
    }
    std::mt19937_64 random(3);
    for (int i = 0; i < 20000; ++i) {
        const std::uint64_t integer = random() % 1'000'000'000'000ull;
        const std::uint64_t micro = random() % 1'000'000;
        std::string text =
            std::to_string(integer) + "." + std::to_string(1'000'000 + micro).substr(1);
        if (i % 2)
            text.insert(0, "-");
        const double value = decimal(text);
        const auto back = parse_number_words(number_words(value));
        ASSERT_TRUE(back) << text << ": " << number_words(value);
        // Large integers leave fewer bits for the decimals: compare to the double's precision.
        EXPECT_NEAR(*back, value, std::fabs(value) * 4e-16 + 1e-9)
            << text << ": " << number_words(value);
        if (integer < 1'000'000) {
            EXPECT_EQ(*back, value) << text << ": " << number_words(value);
        }
    }
}

}  // namespace
}  // namespace viper::steering

// language_numbers.cpp — English number words (thesis §5.3): "minus two thousand and twelve
// point five". One set of word tables drives the parser, number_words() and the JSGF rules, so
// the recogniser hears exactly the numbers the parser reads.
//
// Grammar (an integer part below one trillion, at most six decimals as §5.3 allows):
//   number    = [minus | negative] (integer [point digit{1,6}] | point digit{1,6})
//   integer   = zero | below1e12
//   below1e12 = below1000 billion [[and] below1e9] | below1e9     (and so on for million,
//   below1e6  = below1000 thousand [[and] below1000] | below1000    thousand)
//   below1000 = unit hundred [[and] below100] | below100
//   below100  = tens [unit] | teen | unit
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>

#include "libcompute/steering/language.hpp"
#include "libcompute/steering/language_detail.hpp"

namespace viper::steering {
namespace detail {
namespace {

constexpr std::array<std::string_view, 10> kDigits = {"zero", "one", "two",   "three", "four",
                                                      "five", "six", "seven", "eight", "nine"};
constexpr std::array<std::string_view, 10> kTeens = {"ten",      "eleven",  "twelve",  "thirteen",
                                                     "fourteen", "fifteen", "sixteen", "seventeen",
                                                     "eighteen", "nineteen"};
constexpr std::array<std::string_view, 10> kTens = {
    "", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"};
struct Scale {
    std::string_view word;
    std::uint64_t value;
    std::string_view rule;   // the JSGF rule of the numbers below the next scale
    std::string_view lower;  // the rule of the numbers below this scale
};
// Largest first; each scale's rule is below1000 <scale> [[and] <lower>] | <lower>.
constexpr std::array<Scale, 3> kScales = {
    {{"billion", 1'000'000'000ull, "belowtrillion", "belowbillion"},
     {"million", 1'000'000ull, "belowbillion", "belowmillion"},
     {"thousand", 1'000ull, "belowmillion", "belowthousand"}}};
constexpr std::size_t kMaxDecimals = 6;  // §5.3

int index_in(const auto& table, std::string_view word) {
    for (std::size_t i = 0; i < table.size(); ++i)
        if (!table[i].empty() && table[i] == word)
            return static_cast<int>(i);
    return -1;
}

// Recursive descent over words[pos, last) with the grammar above; each returns false without
// moving `pos` when its rule does not start here.
struct NumberReader {
    const std::vector<std::string>& words;
    std::size_t pos;
    std::size_t last;

    bool at(std::string_view word) const { return pos < last && words[pos] == word; }
    int unit() const { return pos < last ? index_in(kDigits, words[pos]) : -1; }

    bool below100(std::uint64_t& value) {
        if (pos >= last)
            return false;
        if (const int t = index_in(kTens, words[pos]); t >= 2) {
            ++pos;
            value = 10u * static_cast<unsigned>(t);
            if (const int u = unit(); u >= 1) {
                value += static_cast<unsigned>(u);
                ++pos;
            }
            return true;
        }
        if (const int t = index_in(kTeens, words[pos]); t >= 0) {
            ++pos;
            value = 10u + static_cast<unsigned>(t);
            return true;
        }
        if (const int u = unit(); u >= 1) {
            ++pos;
            value = static_cast<unsigned>(u);
            return true;
        }
        return false;
    }
    bool below1000(std::uint64_t& value) {
        if (const int u = unit(); u >= 1 && pos + 1 < last && words[pos + 1] == "hundred") {
            pos += 2;
            value = 100u * static_cast<unsigned>(u);
            const std::size_t keep = pos;
            if (at("and"))
                ++pos;
            std::uint64_t rest = 0;
            if (below100(rest))
                value += rest;
            else
                pos = keep;
            return true;
        }
        return below100(value);
    }
    // below(scale index s): the numbers below kScales[s - 1] (s == 0: below a trillion).
    bool below_scale(std::size_t s, std::uint64_t& value) {
        if (s == kScales.size())
            return below1000(value);
        const std::size_t start = pos;
        std::uint64_t high = 0;
        if (below1000(high) && at(kScales[s].word)) {
            ++pos;
            value = high * kScales[s].value;
            const std::size_t keep = pos;
            if (at("and"))
                ++pos;
            std::uint64_t rest = 0;
            if (below_scale(s + 1, rest))
                value += rest;
            else
                pos = keep;
            return true;
        }
        pos = start;
        return below_scale(s + 1, value);
    }
};

}  // namespace

bool is_number_word(std::string_view word) {
    return index_in(kDigits, word) >= 0 || index_in(kTeens, word) >= 0 ||
           index_in(kTens, word) >= 0 || word == "hundred" || word == "and" || word == "point" ||
           word == "minus" || word == "negative" || word == "thousand" || word == "million" ||
           word == "billion";
}

std::optional<double> number_from_words(const std::vector<std::string>& words, std::size_t first,
                                        std::size_t last) {
    NumberReader in{words, first, last};
    bool negative = false;
    if (in.at("minus") || in.at("negative")) {
        negative = true;
        ++in.pos;
    }
    std::uint64_t integer = 0;
    bool has_integer = false;
    if (in.at("zero")) {
        ++in.pos;
        has_integer = true;
    } else {
        has_integer = in.below_scale(0, integer);
    }
    std::string decimals;
    if (in.at("point")) {
        ++in.pos;
        while (in.pos < last && decimals.size() <= kMaxDecimals) {
            const int d = in.unit();
            if (d < 0)
                break;
            decimals += static_cast<char>('0' + d);
            ++in.pos;
        }
        if (decimals.empty() || decimals.size() > kMaxDecimals)
            return std::nullopt;
    }
    if ((!has_integer && decimals.empty()) || in.pos != last)
        return std::nullopt;
    // Through the digits, so "zero point one" is exactly the double 0.1 reads as.
    std::string text;
    if (negative)
        text.push_back('-');
    text.append(std::to_string(integer));
    if (!decimals.empty()) {
        text.push_back('.');
        text.append(decimals);
    }
    double value = 0;
    std::from_chars(text.data(), text.data() + text.size(), value);
    return value;
}

std::string number_jsgf_rules() {
    std::string digit_rule, unit_rule, teen_rule, tens_rule;
    for (std::size_t i = 0; i < kDigits.size(); ++i) {
        digit_rule += (i ? " | " : "") + std::string(kDigits[i]);
        if (i >= 1)
            unit_rule += (i > 1 ? " | " : "") + std::string(kDigits[i]);
        teen_rule += (i ? " | " : "") + std::string(kTeens[i]);
        if (i >= 2)
            tens_rule += (i > 2 ? " | " : "") + std::string(kTens[i]);
    }
    std::string decimals = "<digit>";
    for (std::size_t i = 1; i < kMaxDecimals; ++i)
        decimals = "<digit> [" + decimals + "]";
    std::string rules;
    rules += "<number> = [minus | negative] (<integer> [point " + decimals + "] | point " +
             decimals + ");\n";
    rules += "<integer> = zero | <belowtrillion>;\n";
    for (const Scale& s : kScales)
        rules += "<" + std::string(s.rule) + "> = <belowthousand> " + std::string(s.word) +
                 " [[and] <" + std::string(s.lower) + ">] | <" + std::string(s.lower) + ">;\n";
    rules += "<belowthousand> = <unit> hundred [[and] <belowhundred>] | <belowhundred>;\n";
    rules += "<belowhundred> = <tens> [<unit>] | <teen> | <unit>;\n";
    rules += "<tens> = " + tens_rule + ";\n";
    rules += "<teen> = " + teen_rule + ";\n";
    rules += "<unit> = " + unit_rule + ";\n";
    rules += "<digit> = " + digit_rule + ";\n";
    return rules;
}

std::vector<std::string> number_grammar_lines() {
    return {
        "<number> = [minus | negative] (<integer> [point <digit>{1,6}] | point <digit>{1,6}) "
        "(at most six decimals), or digits: 16, -9.81, 1e-4",
        "<integer> = zero | <below1000> (billion | million | thousand) [[and] <the rest>] | "
        "<below1000>",
        "<below1000> = <one..nine> hundred [[and] <below100>] | <below100>",
        "<below100> = <twenty..ninety> [<one..nine>] | <ten..nineteen> | <one..nine>",
        "<digit> = zero | one | ... | nine",
    };
}

std::string digits(double value) {
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

}  // namespace detail

std::optional<double> parse_number_words(std::string_view text) {
    std::vector<std::string> words;
    for (const detail::Token& token : detail::tokenize(text)) {
        if (token.number || token.non_finite)
            return std::nullopt;
        words.push_back(token.text);
    }
    if (words.empty())
        return std::nullopt;
    return detail::number_from_words(words, 0, words.size());
}

namespace {

void add_word(std::string& out, std::string_view word) {
    if (!out.empty())
        out.push_back(' ');
    out.append(word);
}

// Words of 0 < n < 1000, with "and" after "hundred" (§5.3's spoken form).
std::string below1000_words(std::uint64_t n) {
    std::string out;
    const auto below100 = [](std::uint64_t m) {
        if (m < 10)
            return std::string(detail::kDigits[m]);
        if (m < 20)
            return std::string(detail::kTeens[m - 10]);
        std::string w(detail::kTens[m / 10]);
        if (m % 10) {
            w.push_back(' ');
            w.append(detail::kDigits[m % 10]);
        }
        return w;
    };
    if (n >= 100) {
        add_word(out, detail::kDigits[n / 100]);
        add_word(out, "hundred");
        if (n % 100) {
            add_word(out, "and");
            add_word(out, below100(n % 100));
        }
        return out;
    }
    return below100(n);
}

}  // namespace

std::string number_words(double value) {
    if (!std::isfinite(value))
        return detail::digits(value);
    double magnitude = std::fabs(value);
    double whole = std::floor(magnitude);
    auto micro = static_cast<std::uint64_t>(std::llround((magnitude - whole) * 1e6));
    if (micro >= 1'000'000) {
        whole += 1;
        micro -= 1'000'000;
    }
    if (whole >= 1e12)
        return detail::digits(value);
    auto integer = static_cast<std::uint64_t>(whole);
    std::string out;
    if (integer == 0) {
        out = "zero";
    } else {
        for (const auto& scale : detail::kScales) {
            if (integer >= scale.value) {
                add_word(out, below1000_words(integer / scale.value));
                add_word(out, scale.word);
                integer %= scale.value;
            }
        }
        if (integer > 0) {
            // "two thousand and twelve": "and" before a last group below a hundred.
            if (!out.empty() && integer < 100)
                add_word(out, "and");
            add_word(out, below1000_words(integer));
        }
    }
    if (micro > 0) {
        std::string decimals = std::to_string(micro);
        decimals.insert(0, 6 - decimals.size(), '0');
        while (decimals.back() == '0')
            decimals.pop_back();
        add_word(out, "point");
        for (const char d : decimals)
            add_word(out, detail::kDigits[static_cast<std::size_t>(d - '0')]);
    }
    if (value < 0 && out != "zero")
        out.insert(0, "minus ");
    return out;
}

}  // namespace viper::steering

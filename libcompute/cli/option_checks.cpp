#include "libcompute/cli/option_checks.hpp"

#include <CLI/CLI.hpp>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

namespace viper::cli {

namespace {

std::string number_text(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

// Every option of these checks is stored in a float: a double beyond its range would become inf.
constexpr double kLargestFloat = std::numeric_limits<float>::max();

enum class Bound { None, AtLeast, Above };

CLI::Validator finite(Bound bound, double min) {
    std::string range;
    if (bound == Bound::AtLeast)
        range = " ≥ " + number_text(min);
    if (bound == Bound::Above)
        range = " > " + number_text(min);
    const std::string expected = "a finite number" + range;
    return CLI::Validator(
        [bound, min, expected](std::string& text) -> std::string {
            const char* begin = text.c_str();
            char* end = nullptr;
            errno = 0;
            const double value = std::strtod(begin, &end);
            const bool overflow = errno == ERANGE && std::abs(value) > 1;  // not underflow
            if (text.empty() || end != begin + text.size() || overflow || !std::isfinite(value) ||
                std::abs(value) > kLargestFloat)
                return text + ": expected " + expected;
            if ((bound == Bound::AtLeast && value < min) || (bound == Bound::Above && value <= min))
                return text + ": expected " + expected;
            return {};
        },
        "finite" + range);
}

}  // namespace

CLI::Validator count_in(std::uint64_t min, std::uint64_t max) {
    const std::string expected =
        "a whole number from " + std::to_string(min) + " to " + std::to_string(max);
    return CLI::Validator(
        [min, max, expected](std::string& text) -> std::string {
            std::uint64_t value = 0;
            const char* begin = text.data();
            const char* end = begin + text.size();
            const bool digits_only =
                !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
            const auto [stop, error] = std::from_chars(begin, end, value);
            if (!digits_only || error != std::errc{} || stop != end || value < min || value > max)
                return text + ": expected " + expected;
            return {};
        },
        std::to_string(min) + " to " + std::to_string(max));
}

CLI::Validator finite_number() {
    return finite(Bound::None, 0);
}
CLI::Validator finite_number_at_least(double min) {
    return finite(Bound::AtLeast, min);
}
CLI::Validator finite_number_above(double min) {
    return finite(Bound::Above, min);
}

}  // namespace viper::cli

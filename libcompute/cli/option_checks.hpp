// option_checks.hpp — the checks every number on the `viper` command line passes.
//
// CLI11 alone is too lenient for them: it reads unsigned options with strtoull, which turns
// "-1" into 2^64 - 1 and "99999999999999999999" into the largest value, and reads "010" as octal;
// its NonNegativeNumber and PositiveNumber let "nan" and "inf" through. These validators see the
// text before CLI11 converts it, so the refusal quotes what was typed:
//
//   command->add_option("--steps", steps, "...")->check(count_in(0, kMaxCount));
//   command->add_option("--offset", offset, "...")->check(finite_number_at_least(0));
#pragma once

#include <cstdint>

namespace CLI {
class Validator;
}

namespace viper::cli {

// The largest step, frame or interval count any option takes: 2^53. The simulator's clock and
// the progress line count in double, whose integers are exact up to 2^53; at a million steps a
// second that is 285 years, so nothing a run can reach is refused.
constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 53;

// A whole number in [min, max], written in decimal digits only (no sign, exponent or base
// prefix): "-1: expected a whole number from 0 to 9007199254740992".
CLI::Validator count_in(std::uint64_t min, std::uint64_t max);

// A finite number (no nan, inf, or value beyond the float the option is stored in), optionally
// bounded below: "nan: expected a finite number ≥ 0".
CLI::Validator finite_number();
CLI::Validator finite_number_at_least(double min);
CLI::Validator finite_number_above(double min);

}  // namespace viper::cli

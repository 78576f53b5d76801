// neighbour_reference.hpp — brute-force CPU reference of the broad phase: every pair with
// |x_i - x_j| < R_i + R_j + skin, in double, O(n²). For verification only.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace viper::reference {

using Centre = std::array<double, 3>;

// lists[i] = ascending j != i within the cutoff.
std::vector<std::vector<std::uint32_t>> brute_force_neighbours(const std::vector<Centre>& centres,
                                                               const std::vector<double>& radii,
                                                               double skin);

}  // namespace viper::reference

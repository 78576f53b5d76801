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

// The same lists from a hash of cells of side max(R_i + R_j) + skin, O(n): for large clouds.
// Tested equal to brute_force_neighbours.
std::vector<std::vector<std::uint32_t>> cell_list_neighbours(const std::vector<Centre>& centres,
                                                             const std::vector<double>& radii,
                                                             double skin);

// True when |x_i - x_j| < R_i + R_j + skin (the rule both references apply).
bool within_cutoff(const Centre& a, const Centre& b, double cutoff);

}  // namespace viper::reference

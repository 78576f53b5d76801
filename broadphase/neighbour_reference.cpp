#include "broadphase/neighbour_reference.hpp"

namespace viper::reference {

std::vector<std::vector<std::uint32_t>> brute_force_neighbours(const std::vector<Centre>& centres,
                                                               const std::vector<double>& radii,
                                                               double skin) {
    const auto n = centres.size();
    std::vector<std::vector<std::uint32_t>> lists(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
            if (i == j)
                continue;
            double squared = 0;
            for (int c = 0; c < 3; ++c) {
                const double d = centres[i][c] - centres[j][c];
                squared += d * d;
            }
            const double cutoff = radii[i] + radii[j] + skin;
            if (squared < cutoff * cutoff)
                lists[i].push_back(static_cast<std::uint32_t>(j));
        }
    }
    return lists;
}

}  // namespace viper::reference

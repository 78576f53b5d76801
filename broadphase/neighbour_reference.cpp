#include "broadphase/neighbour_reference.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace viper::reference {

bool within_cutoff(const Centre& a, const Centre& b, double cutoff) {
    double squared = 0;
    for (int c = 0; c < 3; ++c) {
        const double d = a[c] - b[c];
        squared += d * d;
    }
    return squared < cutoff * cutoff;
}

std::vector<std::vector<std::uint32_t>> brute_force_neighbours(const std::vector<Centre>& centres,
                                                               const std::vector<double>& radii,
                                                               double skin) {
    const auto n = centres.size();
    std::vector<std::vector<std::uint32_t>> lists(n);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            if (i != j && within_cutoff(centres[i], centres[j], radii[i] + radii[j] + skin))
                lists[i].push_back(static_cast<std::uint32_t>(j));
    return lists;
}

std::vector<std::vector<std::uint32_t>> cell_list_neighbours(const std::vector<Centre>& centres,
                                                             const std::vector<double>& radii,
                                                             double skin) {
    const auto n = centres.size();
    std::vector<std::vector<std::uint32_t>> lists(n);
    if (n == 0)
        return lists;
    const double cell = 2.0 * *std::max_element(radii.begin(), radii.end()) + skin;
    using Key = std::array<long long, 3>;
    auto key_of = [&](const Centre& c) {
        return Key{static_cast<long long>(std::floor(c[0] / cell)),
                   static_cast<long long>(std::floor(c[1] / cell)),
                   static_cast<long long>(std::floor(c[2] / cell))};
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            return std::hash<long long>()(k[0] * 73856093LL ^ k[1] * 19349663LL ^
                                          k[2] * 83492791LL);
        }
    };
    std::unordered_map<Key, std::vector<std::uint32_t>, KeyHash> cells;
    for (std::size_t i = 0; i < n; ++i)
        cells[key_of(centres[i])].push_back(static_cast<std::uint32_t>(i));
    for (std::size_t i = 0; i < n; ++i) {
        const auto home = key_of(centres[i]);
        for (long long dz = -1; dz <= 1; ++dz)
            for (long long dy = -1; dy <= 1; ++dy)
                for (long long dx = -1; dx <= 1; ++dx) {
                    const auto found = cells.find({home[0] + dx, home[1] + dy, home[2] + dz});
                    if (found == cells.end())
                        continue;
                    for (const auto j : found->second)
                        if (j != i &&
                            within_cutoff(centres[i], centres[j], radii[i] + radii[j] + skin))
                            lists[i].push_back(j);
                }
        std::sort(lists[i].begin(), lists[i].end());
    }
    return lists;
}

}  // namespace viper::reference

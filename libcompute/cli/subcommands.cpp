#include "libcompute/cli/subcommands.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace viper::cli {

namespace {

// Built during static initialisation, in whatever order the files' registrations run: a
// function-local static is constructed on first use, so it exists before the first of them.
std::vector<std::pair<int, Subcommand::Add>>& registry() {
    static std::vector<std::pair<int, Subcommand::Add>> subcommands;
    return subcommands;
}

}  // namespace

Subcommand::Subcommand(int order, Add add) {
    registry().emplace_back(order, add);
}

void add_subcommands(CLI::App& app) {
    auto subcommands = registry();
    std::stable_sort(subcommands.begin(), subcommands.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [order, add] : subcommands)
        add(app);
}

}  // namespace viper::cli

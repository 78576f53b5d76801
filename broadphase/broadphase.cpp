#include "broadphase/broadphase.hpp"

#include "broadphase/binning.hpp"
#include "broadphase/hash_grid.hpp"
#include "broadphase/neighbour_lists.hpp"
#include "broadphase/projected_grid.hpp"
#include "broadphase/uniform_grid.hpp"
#include "libcompute/runtime/error.hpp"

namespace viper {

std::vector<std::string> broadphase_names() {
    return {"binning",      "neighbour_lists", "compound",
            "uniform_grid", "hash_grid",       "projected_grid"};
}

std::string broadphase_name_list() {
    std::string list;
    for (const auto& name : broadphase_names())
        list += (list.empty() ? "" : ", ") + name;
    return list;
}

std::unique_ptr<Broadphase> make_broadphase(std::string_view name, ComputeContext& context) {
    if (name == "binning" || name == "compound")
        return std::make_unique<Binning>(context, name);
    if (name == "neighbour_lists")
        return std::make_unique<AllPairsLists>(context);
    if (name == "uniform_grid")
        return std::make_unique<UniformGrid>(context);
    if (name == "hash_grid")
        return std::make_unique<HashGrid>(context);
    if (name == "projected_grid")
        return std::make_unique<ProjectedGrid>(context);
    throw Error("unknown broad phase '" + std::string(name) +
                "' (known: " + broadphase_name_list() + ")");
}

}  // namespace viper

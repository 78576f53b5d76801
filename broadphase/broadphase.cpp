#include "broadphase/broadphase.hpp"

#include "broadphase/uniform_grid.hpp"
#include "libcompute/runtime/error.hpp"

namespace viper {

std::vector<std::string> broadphase_names() {
    return {"uniform_grid"};
}

std::unique_ptr<Broadphase> make_broadphase(std::string_view name, ComputeContext& context) {
    if (name == "uniform_grid")
        return std::make_unique<UniformGrid>(context);
    std::string known;
    for (const auto& n : broadphase_names())
        known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown broad phase '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace viper

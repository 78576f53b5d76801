// view_cache.hpp — component views ("velocity.y") resolved by name and kept for later lookups.
//
// Object groups and parameters resolve "velocity.y" to a view of the base attribute (thesis
// §2.3, §6.5) and hand out references to it, so the view has to outlive the lookup. The cache
// creates each view on first use and keeps it as long as its owner lives. Lookups can come from
// several threads (simulator, renderer, steering), so the cache has its own lock.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "libcompute/runtime/data/attribute.hpp"

namespace viper {

class ViewCache {
  public:
    // Finds a base attribute by its exact name, or returns nullptr.
    using BaseLookup = std::function<Attribute*(std::string_view)>;

    // The view of `component` of `base`, created on first use. Throws what Attribute::view throws.
    Attribute& view(Attribute& base, std::size_t component);

    // Resolves `name` as a base attribute or as a component view of one ("velocity.y").
    // Returns nullptr when neither exists; throws Error, naming `owner` and `noun`
    // ("group 'spheres'", "attribute"), when the base exists but has no such component.
    Attribute* resolve(std::string_view name, const BaseLookup& find_base, std::string_view owner,
                       std::string_view noun);

    // True when resolve() would find something.
    static bool resolvable(std::string_view name, const BaseLookup& find_base);

  private:
    std::mutex mutex_;
    std::map<std::string, std::unique_ptr<Attribute>, std::less<>> views_;  // by view name
};

}  // namespace viper

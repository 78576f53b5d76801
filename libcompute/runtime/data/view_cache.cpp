// view_cache.cpp — see view_cache.hpp.
#include "libcompute/runtime/data/view_cache.hpp"

namespace viper {

Attribute& ViewCache::view(Attribute& base, std::size_t component) {
    const std::string name = base.name() + "." + component_letter(component);
    std::lock_guard<std::mutex> guard(mutex_);
    if (auto found = views_.find(name); found != views_.end()) {
        return *found->second;
    }
    auto created = std::make_unique<Attribute>(base.view(component));
    Attribute& result = *created;
    views_.emplace(name, std::move(created));
    return result;
}

}  // namespace viper

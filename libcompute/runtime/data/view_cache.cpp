// view_cache.cpp — see view_cache.hpp.
#include "libcompute/runtime/data/view_cache.hpp"

#include "libcompute/runtime/error.hpp"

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

Attribute* ViewCache::resolve(std::string_view name, const BaseLookup& find_base,
                              std::string_view owner, std::string_view noun) {
    if (Attribute* base = find_base(name)) {
        return base;
    }
    const auto view_name = split_view_name(name);
    if (!view_name) {
        return nullptr;
    }
    Attribute* base = find_base(view_name->base);
    if (base == nullptr) {
        return nullptr;
    }
    if (view_name->component >= component_count(base->type())) {
        throw Error(std::string(owner) + ": " + std::string(noun) + " '" + base->name() + "' is " +
                    std::string(to_string(base->type())) + ", it has no component '" +
                    std::string(name.substr(view_name->base.size() + 1)) + "'");
    }
    return &view(*base, view_name->component);
}

bool ViewCache::resolvable(std::string_view name, const BaseLookup& find_base) {
    if (find_base(name) != nullptr) {
        return true;
    }
    const auto view_name = split_view_name(name);
    if (!view_name) {
        return false;
    }
    const Attribute* base = find_base(view_name->base);
    return base != nullptr && view_name->component < component_count(base->type());
}

}  // namespace viper

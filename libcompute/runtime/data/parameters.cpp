// parameters.cpp — see parameters.hpp (thesis §2.3, §6.5).
#include "libcompute/runtime/data/parameters.hpp"

#include <utility>

#include "libcompute/runtime/data/names.hpp"
#include "libcompute/runtime/data/view_cache.hpp"
#include "libcompute/runtime/error.hpp"

namespace viper {

Parameters::Parameters() : views_(std::make_unique<ViewCache>()) {}
Parameters::~Parameters() = default;
Parameters::Parameters(Parameters&&) noexcept = default;
Parameters& Parameters::operator=(Parameters&&) noexcept = default;

Parameters Parameters::deep_copy() const {
    Parameters copy;
    std::map<const std::recursive_mutex*, std::shared_ptr<std::recursive_mutex>> new_mutexes;
    for (const auto& [name, parameter] : parameters_) {
        auto copied = std::make_unique<Attribute>(parameter->deep_copy());
        auto [entry, first_use] =
            new_mutexes.try_emplace(parameter->mutex().get(), copied->mutex());
        if (!first_use) {
            copied->set_mutex(entry->second);
        }
        copy.parameters_.emplace(name, std::move(copied));
    }
    return copy;
}

Attribute& Parameters::add(std::string name, const Value& initial, BufferFlags flags) {
    if (name.empty() || name.find('.') != std::string::npos) {
        throw Error("parameters: invalid parameter name '" + name +
                    "' (must be non-empty and without '.', which names views)");
    }
    if (find_base(name) != nullptr) {
        throw Error("parameters: parameter '" + name + "' already exists");
    }
    auto parameter = std::make_unique<Attribute>(name, type_of(initial), 1, initial, flags);
    Attribute& result = *parameter;
    parameters_.emplace(std::move(name), std::move(parameter));
    return result;
}

Attribute* Parameters::find_base(std::string_view name) const {
    const auto found = parameters_.find(name);
    return found == parameters_.end() ? nullptr : found->second.get();
}

bool Parameters::has(std::string_view name) const {
    return ViewCache::resolvable(name, [this](std::string_view n) { return find_base(n); });
}

Attribute& Parameters::get(std::string_view name) {
    const auto find = [this](std::string_view n) { return find_base(n); };
    if (Attribute* found = views_->resolve(name, find, "parameters", "parameter")) {
        return *found;
    }
    throw Error("parameters: no parameter '" + std::string(name) +
                "' (parameters: " + join_names(names()) + ")");
}

const Attribute& Parameters::get(std::string_view name) const {
    // Only the (internally locked) view cache changes; the parameters stay as they are.
    return const_cast<Parameters&>(*this).get(name);
}

std::vector<std::string> Parameters::names() const {
    std::vector<std::string> result;
    for (const auto& entry : parameters_) {
        result.push_back(entry.first);
    }
    return result;
}

void Parameters::capture_initial() {
    for (auto& entry : parameters_) {
        entry.second->capture_initial();
    }
}

bool Parameters::has_initial() const {
    for (const auto& entry : parameters_) {
        if (!entry.second->has_initial()) {
            return false;
        }
    }
    return true;
}

void Parameters::reset_to_initial() {
    for (const auto& [name, parameter] : parameters_) {
        if (!parameter->has_initial()) {
            throw Error("parameters: parameter '" + name +
                        "' has no initial state (added after capture_initial)");
        }
    }
    for (auto& entry : parameters_) {
        entry.second->reset_to_initial();
    }
}

void Parameters::mark_all_dirty() {
    for (auto& entry : parameters_) {
        entry.second->mark_all_dirty();
    }
}

void Parameters::clear_dirty() {
    for (auto& entry : parameters_) {
        entry.second->clear_dirty();
    }
}

}  // namespace viper

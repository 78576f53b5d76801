// object_group.cpp — see object_group.hpp (thesis §2.3, §6.6).
#include "libcompute/runtime/data/object_group.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <utility>

#include "libcompute/runtime/data/names.hpp"
#include "libcompute/runtime/data/view_cache.hpp"
#include "libcompute/runtime/error.hpp"

namespace viper {

namespace {

constexpr std::array kObjectTypes = {
    ObjectType::Sphere,  ObjectType::Box,      ObjectType::Capsule, ObjectType::Cylinder,
    ObjectType::Plane,   ObjectType::Wedge,    ObjectType::Sink,    ObjectType::SphParticle,
    ObjectType::LbmCell, ObjectType::Material, ObjectType::Custom,
};

bool equal_ignoring_case(std::string_view a, std::string_view b) {
    return std::ranges::equal(a, b, [](char x, char y) {
        return std::tolower(static_cast<unsigned char>(x)) ==
               std::tolower(static_cast<unsigned char>(y));
    });
}

}  // namespace

std::string_view to_string(ObjectType type) {
    switch (type) {
        case ObjectType::Sphere:
            return "sphere";
        case ObjectType::Box:
            return "box";
        case ObjectType::Capsule:
            return "capsule";
        case ObjectType::Cylinder:
            return "cylinder";
        case ObjectType::Plane:
            return "plane";
        case ObjectType::Wedge:
            return "wedge";
        case ObjectType::Sink:
            return "sink";
        case ObjectType::SphParticle:
            return "sph_particle";
        case ObjectType::LbmCell:
            return "lbm_cell";
        case ObjectType::Material:
            return "material";
        case ObjectType::Custom:
            return "custom";
    }
    return "invalid ObjectType";
}

ObjectType object_type_from_string(std::string_view name) {
    std::vector<std::string> valid;
    for (ObjectType type : kObjectTypes) {
        if (equal_ignoring_case(name, to_string(type))) {
            return type;
        }
        valid.emplace_back(to_string(type));
    }
    throw Error("unknown object type '" + std::string(name) + "' (valid: " + join_names(valid) +
                ")");
}

// ---- ObjectGroup ----

ObjectGroup::ObjectGroup(std::string name, ObjectType type, std::size_t size)
    : name_(std::move(name)), type_(type), size_(size), views_(std::make_unique<ViewCache>()) {}

ObjectGroup::~ObjectGroup() = default;
ObjectGroup::ObjectGroup(ObjectGroup&&) noexcept = default;
ObjectGroup& ObjectGroup::operator=(ObjectGroup&&) noexcept = default;

ObjectGroup ObjectGroup::deep_copy() const {
    ObjectGroup copy(name_, type_, size_);
    copy.initial_size_ = initial_size_;
    std::map<const std::recursive_mutex*, std::shared_ptr<std::recursive_mutex>> new_mutexes;
    for (const auto& attribute : attributes_) {
        auto copied = std::make_unique<Attribute>(attribute->deep_copy());
        auto [entry, first_use] =
            new_mutexes.try_emplace(attribute->mutex().get(), copied->mutex());
        if (!first_use) {
            copied->set_mutex(entry->second);
        }
        copy.attributes_.push_back(std::move(copied));
    }
    return copy;
}

// ---- attributes ----

Attribute& ObjectGroup::add_attribute(std::string name, ElementType type,
                                      const Value& default_value, BufferFlags flags) {
    if (name.empty() || name.find('.') != std::string::npos) {
        throw Error("group '" + name_ + "': invalid attribute name '" + name +
                    "' (must be non-empty and without '.', which names views)");
    }
    if (find_base(name) != nullptr) {
        throw Error("group '" + name_ + "': attribute '" + name + "' already exists");
    }
    attributes_.push_back(
        std::make_unique<Attribute>(std::move(name), type, size_, default_value, flags));
    return *attributes_.back();
}

Attribute* ObjectGroup::find_base(std::string_view name) const {
    for (const auto& attribute : attributes_) {
        if (attribute->name() == name) {
            return attribute.get();
        }
    }
    return nullptr;
}

bool ObjectGroup::has_attribute(std::string_view name) const {
    return ViewCache::resolvable(name, [this](std::string_view n) { return find_base(n); });
}

Attribute& ObjectGroup::attribute(std::string_view name) {
    const auto find = [this](std::string_view n) { return find_base(n); };
    if (Attribute* found = views_->resolve(name, find, "group '" + name_ + "'", "attribute")) {
        return *found;
    }
    throw Error("group '" + name_ + "': no attribute '" + std::string(name) +
                "' (attributes: " + join_names(attribute_names()) + ")");
}

const Attribute& ObjectGroup::attribute(std::string_view name) const {
    // Only the (internally locked) view cache changes; the group's own state stays as it is.
    return const_cast<ObjectGroup&>(*this).attribute(name);
}

std::vector<std::string> ObjectGroup::attribute_names() const {
    std::vector<std::string> names;
    for (const auto& attribute : attributes_) {
        names.push_back(attribute->name());
    }
    return names;
}

// ---- objects ----

void ObjectGroup::require_object(std::size_t index, std::string_view what) const {
    if (index >= size_) {
        throw Error("group '" + name_ + "': " + std::string(what) + ": object index " +
                    std::to_string(index) + " out of range (size " + std::to_string(size_) + ")");
    }
}

std::size_t ObjectGroup::add_objects(std::size_t n) {
    const std::size_t first = size_;
    for (auto& attribute : attributes_) {
        attribute->add_elements(n);
    }
    size_ += n;
    return first;
}

void ObjectGroup::remove_object(std::size_t index) {
    require_object(index, "remove_object");
    for (auto& attribute : attributes_) {
        attribute->remove(index);
    }
    size_ -= 1;
}

void ObjectGroup::remove_objects(std::vector<std::size_t> indices) {
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    if (indices.empty()) {
        return;
    }
    require_object(indices.back(), "remove_objects");
    for (auto& attribute : attributes_) {
        attribute->remove(indices);
    }
    size_ -= indices.size();
}

std::size_t ObjectGroup::clone_object(std::size_t index) {
    require_object(index, "clone_object");
    for (auto& attribute : attributes_) {
        attribute->clone(index);
    }
    return size_++;
}

void ObjectGroup::swap_objects(std::size_t a, std::size_t b) {
    require_object(a, "swap_objects");
    require_object(b, "swap_objects");
    for (auto& attribute : attributes_) {
        attribute->swap(a, b);
    }
}

// ---- resets ----

void ObjectGroup::reset_to_default(const std::vector<std::string_view>& attribute_names) {
    std::vector<Attribute*> targets;
    for (std::string_view name : attribute_names) {
        targets.push_back(&attribute(name));
    }
    for (Attribute* target : targets) {
        target->reset_to_default();
    }
}

void ObjectGroup::capture_initial() {
    for (auto& attribute : attributes_) {
        attribute->capture_initial();
    }
    initial_size_ = size_;
}

bool ObjectGroup::has_initial() const {
    return initial_size_.has_value() &&
           std::ranges::all_of(attributes_, [](const auto& a) { return a->has_initial(); });
}

void ObjectGroup::reset_to_initial() {
    if (!initial_size_) {
        throw Error("group '" + name_ + "': reset_to_initial without capture_initial");
    }
    for (const auto& attribute : attributes_) {
        if (!attribute->has_initial()) {
            throw Error("group '" + name_ + "': attribute '" + attribute->name() +
                        "' has no initial state (added after capture_initial)");
        }
    }
    for (auto& attribute : attributes_) {
        attribute->reset_to_initial();
    }
    size_ = *initial_size_;
}

// ---- locking and dirty state ----

std::shared_ptr<std::recursive_mutex> ObjectGroup::share_mutex(
    const std::vector<std::string_view>& attribute_names) {
    std::vector<Attribute*> members;
    for (std::string_view name : attribute_names) {
        Attribute* base = find_base(name);
        if (base == nullptr) {
            if (has_attribute(name)) {
                throw Error("group '" + name_ + "': share_mutex takes base attributes, '" +
                            std::string(name) + "' is a view (views use their base's mutex)");
            }
            attribute(name);  // throws the lookup error listing the attributes
        }
        members.push_back(base);
    }
    if (members.empty()) {
        throw Error("group '" + name_ + "': share_mutex needs at least one attribute");
    }
    std::shared_ptr<std::recursive_mutex> shared = members.front()->mutex();
    for (Attribute* member : members) {
        member->set_mutex(shared);
    }
    return shared;
}

void ObjectGroup::mark_all_dirty() {
    for (auto& attribute : attributes_) {
        attribute->mark_all_dirty();
    }
}

void ObjectGroup::clear_dirty() {
    for (auto& attribute : attributes_) {
        attribute->clear_dirty();
    }
}

}  // namespace viper

// data_set.cpp — see data_set.hpp (thesis §2.3, §6.6).
#include "libcompute/runtime/data/data_set.hpp"

#include <utility>

#include "libcompute/runtime/data/names.hpp"
#include "libcompute/runtime/error.hpp"

namespace viper {

namespace {

constexpr std::string_view kMaterials = "materials";

}  // namespace

// ---- DataSet ----

DataSet::DataSet(std::string name)
    : name_(std::move(name)), materials_(std::string(kMaterials), ObjectType::Material) {}

DataSet::DataSet(DataSet&&) noexcept = default;
DataSet& DataSet::operator=(DataSet&&) noexcept = default;
DataSet::~DataSet() = default;

DataSet DataSet::deep_copy(std::string new_name) const {
    DataSet copy(std::move(new_name));
    copy.parameters_ = parameters_.deep_copy();
    copy.materials_ = materials_.deep_copy();
    for (const auto& g : groups_) {
        copy.groups_.push_back(std::make_unique<ObjectGroup>(g->deep_copy()));
    }
    return copy;
}

ObjectGroup* DataSet::find_group(std::string_view name) const {
    for (const auto& g : groups_) {
        if (g->name() == name) {
            return g.get();
        }
    }
    return nullptr;
}

ObjectGroup& DataSet::add_group(std::string name, ObjectType type, std::size_t size) {
    if (name.empty()) {
        throw Error("data set '" + name_ + "': group names must not be empty");
    }
    if (name == kMaterials) {
        throw Error("data set '" + name_ +
                    "': the group name 'materials' is taken by the material group (materials())");
    }
    if (find_group(name) != nullptr) {
        throw Error("data set '" + name_ + "': group '" + name + "' already exists");
    }
    groups_.push_back(std::make_unique<ObjectGroup>(std::move(name), type, size));
    return *groups_.back();
}

bool DataSet::has_group(std::string_view name) const {
    return find_group(name) != nullptr;
}

ObjectGroup& DataSet::group(std::string_view name) {
    if (ObjectGroup* found = find_group(name)) {
        return *found;
    }
    throw Error("data set '" + name_ + "': no group '" + std::string(name) +
                "' (groups: " + join_names(group_names()) + ")");
}

const ObjectGroup& DataSet::group(std::string_view name) const {
    return const_cast<DataSet&>(*this).group(name);
}

std::vector<ObjectGroup*> DataSet::groups_of_type(ObjectType type) {
    std::vector<ObjectGroup*> result;
    for (auto& g : groups_) {
        if (g->type() == type) {
            result.push_back(g.get());
        }
    }
    return result;
}

std::vector<std::string> DataSet::group_names() const {
    std::vector<std::string> result;
    for (const auto& g : groups_) {
        result.push_back(g->name());
    }
    return result;
}

void DataSet::capture_initial() {
    parameters_.capture_initial();
    materials_.capture_initial();
    for (auto& g : groups_) {
        g->capture_initial();
    }
}

void DataSet::reset_to_initial() {
    try {
        // Check everything first so a failed reset changes nothing.
        if (!materials_.has_initial()) {
            throw Error("reset_to_initial without capture_initial");
        }
        if (!parameters_.has_initial()) {
            parameters_.reset_to_initial();  // throws naming the parameter without a snapshot
        }
        for (const auto& g : groups_) {
            if (!g->has_initial()) {
                throw Error("group '" + g->name() +
                            "' has no initial state (added after capture_initial)");
            }
        }
        parameters_.reset_to_initial();
        materials_.reset_to_initial();
        for (auto& g : groups_) {
            g->reset_to_initial();
        }
    } catch (const Error& error) {
        throw Error("data set '" + name_ + "': " + error.what());
    }
}

void DataSet::mark_all_dirty() {
    parameters_.mark_all_dirty();
    materials_.mark_all_dirty();
    for (auto& g : groups_) {
        g->mark_all_dirty();
    }
}

void DataSet::clear_dirty() {
    parameters_.clear_dirty();
    materials_.clear_dirty();
    for (auto& g : groups_) {
        g->clear_dirty();
    }
}

// ---- DataSets ----

DataSet& DataSets::add(std::string name) {
    return add(DataSet(std::move(name)));
}

DataSet& DataSets::add(DataSet data_set) {
    if (has(data_set.name())) {
        throw Error("data sets: data set '" + data_set.name() + "' already exists");
    }
    sets_.push_back(std::make_unique<DataSet>(std::move(data_set)));
    return *sets_.back();
}

std::size_t DataSets::index_of(std::string_view name) const {
    for (std::size_t i = 0; i < sets_.size(); ++i) {
        if (sets_[i]->name() == name) {
            return i;
        }
    }
    throw Error("data sets: no data set '" + std::string(name) +
                "' (data sets: " + join_names(names()) + ")");
}

bool DataSets::has(std::string_view name) const {
    for (const auto& set : sets_) {
        if (set->name() == name) {
            return true;
        }
    }
    return false;
}

DataSet& DataSets::get(std::string_view name) {
    return *sets_[index_of(name)];
}
const DataSet& DataSets::get(std::string_view name) const {
    return *sets_[index_of(name)];
}

DataSet& DataSets::get(std::size_t index) {
    if (index >= sets_.size()) {
        throw Error("data sets: index " + std::to_string(index) + " out of range (" +
                    std::to_string(sets_.size()) + " data sets: " + join_names(names()) + ")");
    }
    return *sets_[index];
}

std::vector<std::string> DataSets::names() const {
    std::vector<std::string> result;
    for (const auto& set : sets_) {
        result.push_back(set->name());
    }
    return result;
}

DataSet& DataSets::active() {
    return *sets_[active_index()];
}

const DataSet& DataSets::active() const {
    return *sets_[active_index()];
}

std::size_t DataSets::active_index() const {
    if (sets_.empty()) {
        throw Error("data sets: there is no data set, so none is active");
    }
    return active_;
}

DataSet& DataSets::switch_to(std::string_view name) {
    return switch_to(index_of(name));
}

DataSet& DataSets::switch_to(std::size_t index) {
    DataSet& target = get(index);
    active_ = index;
    target.mark_all_dirty();
    return target;
}

void DataSets::reset_active() {
    DataSet& set = active();
    set.reset_to_initial();
    set.mark_all_dirty();
}

}  // namespace viper

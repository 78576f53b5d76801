// data_set.hpp — one simulation setup, and the several setups of a simulation.
//
// A data set (thesis §2.3) holds everything that describes one simulation setup: its parameters,
// its materials and its object groups (spheres, boxes, SPH particles, ...). A simulation keeps
// several data sets (DataSets) and switches between them at run time without a restart; each can
// be reset to the initial state captured when it was set up (thesis §2.3, §6.6).
//
// Materials are an ObjectGroup of type Material named "materials", created with the set. Each
// material is one element of its attributes (density, restitution, friction, ...); bodies refer
// to their material through a UInt attribute named "material" holding the material's index.
// The material group is not one of groups(); reach it through materials().
//
// Device buffers are shared between data sets (one set is simulated at a time), so switching
// marks every attribute of the newly active set fully dirty to have it uploaded again.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/indirect_range.hpp"
#include "libcompute/runtime/data/object_group.hpp"
#include "libcompute/runtime/data/parameters.hpp"

namespace viper {

class DataSet {
  public:
    explicit DataSet(std::string name);
    DataSet(DataSet&&) noexcept;
    DataSet& operator=(DataSet&&) noexcept;
    ~DataSet();
    DataSet(const DataSet&) = delete;
    DataSet& operator=(const DataSet&) = delete;

    // Independent copy of parameters, materials and groups under a new name (buffer ids and
    // initial snapshots included, see Attribute::deep_copy).
    DataSet deep_copy(std::string new_name) const;

    const std::string& name() const { return name_; }
    Parameters& parameters() { return parameters_; }
    const Parameters& parameters() const { return parameters_; }
    ObjectGroup& materials() { return materials_; }
    const ObjectGroup& materials() const { return materials_; }

    // ---- object groups (references stay valid for the set's lifetime) ----
    // Names are unique; "materials" is taken by the material group.
    ObjectGroup& add_group(std::string name, ObjectType type, std::size_t size = 0);
    bool has_group(std::string_view name) const;
    // Throws Error naming the set and listing its groups.
    ObjectGroup& group(std::string_view name);
    const ObjectGroup& group(std::string_view name) const;
    // Object groups in insertion order (not the material group).
    auto groups() { return indirect<ObjectGroup>(groups_); }
    auto groups() const { return indirect<const ObjectGroup>(groups_); }
    std::vector<ObjectGroup*> groups_of_type(ObjectType type);
    std::vector<std::string> group_names() const;

    // ---- whole-set state (parameters, materials and every group) ----
    void capture_initial();
    void reset_to_initial();  // restores sizes and data; every attribute is then fully dirty
    void mark_all_dirty();
    void clear_dirty();

  private:
    ObjectGroup* find_group(std::string_view name) const;

    std::string name_;
    Parameters parameters_;
    ObjectGroup materials_;
    std::vector<std::unique_ptr<ObjectGroup>> groups_;  // unique_ptr: stable references
};

// The data sets of one simulation; exactly one is active once any exists (the first added).
// Switching and resetting are structural changes for the simulator between iterations.
class DataSets {
  public:
    // A new empty data set; names are unique.
    DataSet& add(std::string name);
    // Takes a set built elsewhere, e.g. sets.add(sets.get("lab").deep_copy("lab, wet")).
    DataSet& add(DataSet data_set);

    bool has(std::string_view name) const;
    DataSet& get(std::string_view name);  // Error listing the known sets
    const DataSet& get(std::string_view name) const;
    DataSet& get(std::size_t index);
    std::size_t size() const { return sets_.size(); }
    auto all() { return indirect<DataSet>(sets_); }
    auto all() const { return indirect<const DataSet>(sets_); }
    std::vector<std::string> names() const;

    DataSet& active();  // Error when there is no data set
    const DataSet& active() const;
    std::size_t active_index() const;  // Error when there is no data set
    // Makes the set active and marks all its attributes dirty (device buffers are shared).
    DataSet& switch_to(std::string_view name);
    DataSet& switch_to(std::size_t index);
    // Resets the active set to its initial state and marks it fully dirty.
    void reset_active();

  private:
    std::size_t index_of(std::string_view name) const;

    std::vector<std::unique_ptr<DataSet>> sets_;
    std::size_t active_ = 0;
};

}  // namespace viper

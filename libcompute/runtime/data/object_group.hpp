// object_group.hpp — all objects of one type in a data set, as a collection of attributes.
//
// An object group (thesis §2.3) holds the objects of one ObjectType — spheres, boxes, SPH
// particles, LBM cells, materials — with one Attribute per property (radius, position, ...), all
// of the group's size. Object i is element i of every attribute. Element operations on the group
// (add, remove, clone, swap) apply to every attribute, so the attributes stay aligned; removing
// fills the hole with the last object (thesis §6.6), so indices of moved objects change.
//
// Lookup by name also resolves component views: attribute("velocity.y") or ("velocity.1") is a
// Float view of the Float3 attribute "velocity" (thesis §2.3, §6.5), cached for later lookups.
//
// Convention: bodies refer to their material by a UInt attribute named "material", an index into
// the data set's material group (thesis §2.3, §6.5).
//
// Structural changes (add_attribute, add/remove objects, resets) belong to the simulator between
// iterations (thesis §3.1); like Attribute, the group does not lock for the caller.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/attribute.hpp"
#include "libcompute/runtime/data/indirect_range.hpp"
#include "libcompute/runtime/data/value.hpp"

namespace viper {

enum class ObjectType : std::uint8_t {
    Sphere,
    Box,
    Capsule,
    Cylinder,
    Plane,
    Wedge,        // LabSphere labyrinth walls (thesis §7.1)
    Sink,         // LabSphere goals (thesis §7.1)
    SphParticle,  // thesis §7.2
    LbmCell,      // Lattice-Boltzmann cells (thesis §2.3)
    Material,
    Custom,
};

// "sphere", "box", "capsule", "cylinder", "plane", "wedge", "sink", "sph_particle", "lbm_cell",
// "material", "custom".
std::string_view to_string(ObjectType type);
// Inverse of to_string, ignoring case; throws Error listing the valid names.
ObjectType object_type_from_string(std::string_view name);

class ViewCache;

class ObjectGroup {
  public:
    ObjectGroup(std::string name, ObjectType type, std::size_t size = 0);
    ~ObjectGroup();
    ObjectGroup(ObjectGroup&&) noexcept;
    ObjectGroup& operator=(ObjectGroup&&) noexcept;
    ObjectGroup(const ObjectGroup&) = delete;
    ObjectGroup& operator=(const ObjectGroup&) = delete;

    // Independent copy of every attribute (Attribute::deep_copy). Attributes that shared a mutex
    // here share one new mutex in the copy.
    ObjectGroup deep_copy() const;

    const std::string& name() const { return name_; }
    ObjectType type() const { return type_; }
    std::size_t size() const { return size_; }

    // ---- attributes ----
    // A new attribute of size() default elements. Names must be unique, non-empty and without
    // '.' (reserved for views). The reference stays valid for the group's lifetime.
    Attribute& add_attribute(std::string name, ElementType type, const Value& default_value,
                             BufferFlags flags = BufferFlags::None);
    // True for base attributes and for valid views of them ("velocity.y").
    bool has_attribute(std::string_view name) const;
    // A base attribute or a cached view; throws Error naming the group and the attribute and
    // listing the existing attributes.
    Attribute& attribute(std::string_view name);
    const Attribute& attribute(std::string_view name) const;
    // Base attributes in insertion order (views are not listed).
    auto attributes() { return indirect<Attribute>(attributes_); }
    auto attributes() const { return indirect<const Attribute>(attributes_); }
    std::vector<std::string> attribute_names() const;

    // ---- objects (every base attribute; see Attribute for the dirty ranges) ----
    std::size_t add_objects(std::size_t n);  // returns the index of the first new object
    void remove_object(std::size_t index);   // the last object moves into the hole
    void remove_objects(std::vector<std::size_t> indices);  // duplicates allowed
    std::size_t clone_object(std::size_t index);            // returns the index of the copy
    void swap_objects(std::size_t a, std::size_t b);

    // ---- resets (thesis §2.3) ----
    // Sets the named attributes (or views) to their defaults, e.g. {"force", "torque"}. All names
    // are checked before anything changes.
    void reset_to_default(const std::vector<std::string_view>& attribute_names);
    // Snapshot of the size and of every attribute.
    void capture_initial();
    // True when captured and every attribute has an initial state.
    bool has_initial() const;
    // Restores size and data; Error if never captured or an attribute was added after capturing.
    void reset_to_initial();

    // ---- locking and dirty state ----
    // Makes the named base attributes share the first one's mutex (a logical attribute group,
    // thesis §2.3) and returns that mutex.
    std::shared_ptr<std::recursive_mutex> share_mutex(
        const std::vector<std::string_view>& attribute_names);
    void mark_all_dirty();
    void clear_dirty();

  private:
    Attribute* find_base(std::string_view name) const;
    void require_object(std::size_t index, std::string_view what) const;

    std::string name_;
    ObjectType type_;
    std::size_t size_ = 0;
    std::optional<std::size_t> initial_size_;
    std::vector<std::unique_ptr<Attribute>> attributes_;  // unique_ptr: stable references
    std::unique_ptr<ViewCache> views_;
};

}  // namespace viper

// detail/operations.hpp — what the steering operations (operations.cpp, selection.cpp,
// materials.cpp, placement.cpp) share; not installed, not for library users.
#pragma once

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/steering/command.hpp"
#include "libcompute/steering/operations.hpp"

namespace viper::steering::detail {

// Groups that carry the UInt selection attribute, in group order.
std::vector<ObjectGroup*> selectable_groups(DataSet& data_set);
bool has_selection(const ObjectGroup& group);
// Indices of the selected objects (selection value != 0), ascending.
std::vector<std::size_t> selected_indices(const ObjectGroup& group);

// "spheres", "sph_particles", "boxes": the plural of a type name for replies.
std::string plural(ObjectType type);
std::string plural(ObjectType type, std::size_t count);  // "1 sphere", "16 spheres"
// "1.5", "0.0001", "(1, 2, 3)": a number as a reply shows it (6 significant digits).
std::string number(double value);

// The distinct types of `groups` in the order of their first group, with their groups.
struct TypeGroups {
    ObjectType type;
    std::vector<ObjectGroup*> groups;
};
std::vector<TypeGroups> by_type(const std::vector<ObjectGroup*>& groups);
// The groups of `groups` of the named type ("sphere", case ignored, or a group's name); empty
// `name`: all of them. Error naming the word and the valid types (`what` names the operation).
std::vector<TypeGroups> resolve_type(const std::vector<ObjectGroup*>& groups, std::string_view name,
                                     std::string_view what);
// `total` spread over `capacity.size()` types in order: an equal share each, the remainder to
// the first ones, and what a type cannot take (capacity) passed on to the others.
std::vector<std::uint64_t> spread(std::uint64_t total, const std::vector<std::uint64_t>& capacity);

// Locks every base attribute of a group (shared mutexes once is enough: they are recursive).
std::vector<std::unique_lock<std::recursive_mutex>> lock_all(const ObjectGroup& group);

// A modifier as the attribute's operations take it (thesis §6.5): one scalar converted for the
// component type of `type` (integers stay exact; a fraction for an integer type truncates as
// Attribute::apply documents), or a whole vector of `type` for Assign. Error naming `name` when
// it does not fit: non-finite, negative for UInt, a vector of the wrong size, integer / 0.
Value modifier_value(const Modify& modify, ElementType type, std::string_view name);

// Adds the components of element i to `sum` (resized to the component count), as doubles.
void add_components(const Attribute& attribute, std::size_t i, std::vector<double>& sum);
// "0.5" or "(1, 2, 3)": sum / count.
std::string mean_text(const std::vector<double>& sum, std::size_t count);

// The operations, each checking the whole command before it changes anything.
Applied select(DataSet& data_set, const Select& select);
Applied select_none(DataSet& data_set);
Applied modify_material(DataSet& data_set, const Modify& modify);
Applied print_material(DataSet& data_set, const std::string& name);
Applied summarize_materials(DataSet& data_set);
Applied add_objects(DataSet& data_set, const AddObjects& add);

}  // namespace viper::steering::detail

// operations.hpp — what the steering commands do to a data set (thesis §6.1, §6.4–§6.6).
//
// Free functions on the data model, so that whoever holds a copy of the data applies a command
// the same way: the local simulator between iterations (Session wraps them in a command), a
// remote rank receiving the command (§6.5), a test on a plain DataSet. Each checks the whole
// command first and throws viper::Error naming the type, attribute or parameter before
// changing anything.
//
// Selection: every object group that can be selected carries a UInt attribute "selected"
// (kSelectionAttribute; 0 or 1), which the viewer's halo shows. Attribute and material
// modifications act on the selected objects only; material changes split materials shared with
// unselected objects first (§6.5).
//
// What each command does (the .cpp files say why):
//   Select      the selection becomes exactly the chosen objects, in every group (a new select
//               replaces the old one). `type`: an object type ("sphere"; its plural and a group's
//               name work too); empty: every type with a selection. The filter takes part only
//               where it applies (groups with the attribute, or with a "material" index when it
//               names a material attribute). `count` n: the first n matching in group order;
//               with an empty type n is spread over the types in the order of their first group
//               (n / k each, the remainder to the first types, a type with too few matching
//               passes its share on); `random`: n drawn without replacement (std::mt19937_64
//               seeded with Select::seed, so replays agree). Values compare as §6.1 says (scalars
//               cast, vectors by magnitude unless a component is named); float values compare in
//               float with the number rounded to float once, so "radius equal to 0.1" finds the
//               radii set to 0.1 (selection.cpp).
//   Modify      Parameter: parameters().apply (a full vector for Assign with n numbers); Error if
//               the result is not finite. Attribute: the selected objects of every group that has
//               the attribute (§6.5 listing). MaterialAttribute: §6.5's split; a new "density"
//               scales the mass of the objects of that material (m = volume · ρ). "no objects
//               selected" is an Error, so nothing applies.
//   Print       a parameter; an attribute's mean over the selection; a material attribute's mean
//               over the selected objects (one value per object).
//   SummarizeMaterials  fuses materials equal in every attribute, drops unused ones (a group's
//               default "material" counts as used), keeps the order and remaps every "material".
//   AddObjects  spheres and SPH particles (groups with "position" and "radius"): a random centre
//               in [domain_min + r, domain_max − r] (unbounded axes: the box of the existing
//               objects), free of every bounding sphere or, after max_tries, the least
//               intersecting try; the group's defaults otherwise, a sphere's mass 4/3 π r³ ρ of
//               its default material; `count` spread over the types as for Select.
//   RemoveSelected  every selected object of every group; holes filled from the end.
//   Gravity     Disable keeps "gravity" in the state and sets it to 0, Enable restores it (Error
//               when not disabled / disabled already); Freeze and Unfreeze are the viewer's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/steering/command.hpp"

namespace viper::steering {

inline constexpr const char* kSelectionAttribute = "selected";

// Adds the selection attribute to every object group of the set that lacks it (the scenes call
// this before capturing the initial state).
void add_selection_attributes(DataSet& data_set);

// What the operations keep between commands; applied in order it evolves the same way on
// every rank and in every replay.
struct OperationState {
    std::optional<Float3> gravity_before_disable;  // "disable gravity" keeps it for "enable"
};

// What applying a command did, for the simulator's hooks and the user.
struct Applied {
    std::string reply;                        // "selected 16 of 1000 spheres", "dt = 0.002"
    std::vector<std::string> resized_groups;  // objects added or removed: bind again
    std::vector<std::string> changed_parameters;
    bool materials_changed = false;  // material values or ids changed
};

// The simulation side of Select, SelectNone, Modify, Print, SummarizeMaterials, AddObjects,
// RemoveSelected and Gravity on the set. Other commands: Error (they are the front end's or the
// simulator's lifecycle).
Applied apply_to_data(DataSet& data_set, const Command& command, OperationState& state);

}  // namespace viper::steering

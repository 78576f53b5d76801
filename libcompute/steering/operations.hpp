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

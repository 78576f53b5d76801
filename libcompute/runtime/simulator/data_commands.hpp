// data_commands.hpp — applying the data commands to a simulator's data sets (thesis §2.3, §6.5).
//
// Free functions so that whoever owns a copy of the data applies a command the same way: the
// Simulator between iterations, later a remote rank receiving the serialised command (§6.5).
//
// Each function checks the whole command (names, indices, types) before changing anything, so a
// command that throws viper::Error leaves the data unchanged, and holds the locks of the
// attributes it changes while it changes them, since other threads (the viewer) may read them.
// Groups are looked up in the active data set; "materials" names its material group.
//
// Values: a scalar value or modifier works with any attribute (converted to its component type;
// thesis §6.5: "the modifier is treated as a vector of appropriate size"); a vector value must
// have the attribute's type.
#pragma once

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/runtime/simulator/command.hpp"

namespace viper {

void apply_command(DataSets& data_sets, const commands::Reset& reset);
void apply_command(DataSets& data_sets, const commands::SwitchDataSet& switch_data_set);
void apply_command(DataSets& data_sets, const commands::SetParameter& set);
void apply_command(DataSets& data_sets, const commands::ModifyParameter& modify);
void apply_command(DataSets& data_sets, const commands::ModifyAttribute& modify);
void apply_command(DataSets& data_sets, const commands::SetAttributeElement& set);
// Return the changed group, for Simulator::on_objects_changed.
ObjectGroup& apply_command(DataSets& data_sets, const commands::AddObjects& add);
ObjectGroup& apply_command(DataSets& data_sets, const commands::RemoveObjects& remove);

}  // namespace viper

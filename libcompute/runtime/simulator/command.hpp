// command.hpp — the commands a simulator accepts at run time (thesis §3.1, §6.5).
//
// "Every simulator provides an interface through which commands can be issued at runtime. These
// commands include the modification of attributes or parameters, adding or deleting simulation
// objects, and starting or pausing the simulation itself" (§3.1). Commands are buffered in a
// CommandQueue and applied by the simulator between iterations, in its own thread.
//
// Each command is a small plain struct so it can be serialised for remote ranks: "the only data
// that has to be transferred is a representation of the operation and the indices of all
// selected objects" (§6.5). Only Custom, the application's escape hatch, carries code.
//
// Names of parameters and attributes may be views resolved by the data model: "gravity.y",
// "velocity.x".
//
//   simulator.submit(commands::ModifyParameter{"time_step", Op::Mul, 2.0f});  // §6.5 example
//   simulator.submit(commands::Step{10});
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "libcompute/runtime/data/value.hpp"

namespace viper {

class Simulator;

namespace commands {

// Lifecycle (applied by the Simulator base itself).
struct Start {};  // simulate continuously
struct Pause {};  // stop simulating after the current iteration; the thread keeps waiting
struct Step {     // run exactly `count` more iterations, then pause (0: pause now)
    std::uint64_t count = 1;
};
struct Stop {};  // end the main loop; the simulator thread exits (Simulator::stop() joins it)
struct ProgramSequence {  // reprogram the control sequence from the next iteration on
    std::vector<std::string> steps;
};

// Data sets (thesis §2.3: "several data sets, switch and reset at run time").
struct Reset {};  // the active data set back to its initial state
struct SwitchDataSet {
    std::string name;
};

// Parameters and attributes, v = v (op) m (thesis §6.5).
struct SetParameter {
    std::string name;  // "time_step", "gravity.y"
    Value value;
};
struct ModifyParameter {
    std::string name;
    Op op = Op::Assign;
    Value modifier;
};
struct ModifyAttribute {
    std::string group;      // object group name in the active data set
    std::string attribute;  // "velocity", "velocity.x"
    Op op = Op::Assign;
    Value modifier;
    std::vector<std::size_t> indices;  // the selected objects; empty = all objects
};
struct SetAttributeElement {
    std::string group;
    std::string attribute;
    std::size_t index = 0;
    Value value;
};

// Objects (new objects take the attributes' default values).
struct AddObjects {
    std::string group;
    std::size_t count = 1;
};
struct RemoveObjects {
    std::string group;
    std::vector<std::size_t> indices;
};

// Application-specific work, run in the simulator thread between iterations.
struct Custom {
    std::string description;  // for logs and error messages
    std::function<void(Simulator&)> apply;
};
// Application work that only reads (the viewer's snapshots): it sees the simulator const. A
// batch of Read and lifecycle commands only copies the device state to the host
// (Simulator::before_commands) and uploads nothing (no after_commands), so the device state goes
// on as if nothing happened: no neighbour-list rebuild, no re-sort (DEM, SPH).
struct Read {
    std::string description;  // for logs and error messages
    std::function<void(const Simulator&)> apply;
};

}  // namespace commands

using Command =
    std::variant<commands::Start, commands::Pause, commands::Step, commands::Stop,
                 commands::ProgramSequence, commands::Reset, commands::SwitchDataSet,
                 commands::SetParameter, commands::ModifyParameter, commands::ModifyAttribute,
                 commands::SetAttributeElement, commands::AddObjects, commands::RemoveObjects,
                 commands::Custom, commands::Read>;

// One line for logs and error messages: "Step 10", "ModifyParameter time_step *= 2",
// "ModifyAttribute spheres.velocity.x += 1 on 3 objects".
std::string describe(const Command& command);

}  // namespace viper

// command.hpp — the steering commands: what a typed or spoken phrase means (thesis §5.3, §6).
//
// "We decided to use an abstract compound structure rather than a simple enumeration" (§5.3):
// each phrase of the command language (language.hpp) parses into one of these plain structs.
// They hold no code and no pointers, so they can be logged (record.hpp), replayed and sent to
// remote ranks (§6.5: "the only data that has to be transferred is a representation of the
// operation"). Whoever owns the data applies them: operations.hpp in the simulator thread for
// the simulation's part, the viewer for camera, colouring and pointer modes.
//
//   "select sixteen of the spheres with radius larger than one"
//       → Select{.type = "sphere", .count = 16, .filter = Filter{"radius", ..., Larger, 1}}
//   "double the time step" → Modify{Target::Parameter, "dt", Op::Mul, {2}}
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "libcompute/runtime/data/value.hpp"

namespace viper::steering {

// What a name refers to (§6.5): a parameter of the data set, an attribute of the selected
// objects, or a material attribute of the selected objects' materials.
enum class Target : std::uint8_t { Parameter, Attribute, MaterialAttribute };

// Lifecycle (§5.3: "basic speech commands like start, reset or exit").
struct Start {
    friend bool operator==(const Start&, const Start&) = default;
};
struct Pause {
    friend bool operator==(const Pause&, const Pause&) = default;
};
struct Step {
    std::uint64_t count = 1;
    friend bool operator==(const Step&, const Step&) = default;
};
struct Reset {
    friend bool operator==(const Reset&, const Reset&) = default;
};
struct Exit {
    friend bool operator==(const Exit&, const Exit&) = default;
};
struct SwitchDataSet {
    std::string name;  // empty: the next data set (wrapping around)
    friend bool operator==(const SwitchDataSet&, const SwitchDataSet&) = default;
};

// Selection (§6.1). Vectors compare by magnitude unless a component is named.
enum class Comparison : std::uint8_t { Smaller, Larger, Equal };
struct Filter {
    Target target = Target::Attribute;  // Attribute or MaterialAttribute
    std::string name;                   // "radius", "position"; a material attribute: "density"
    int component = -1;                 // -1: magnitude; 0, 1, 2: x, y, z
    Comparison comparison = Comparison::Larger;
    double value = 0;
    friend bool operator==(const Filter&, const Filter&) = default;
};
struct Select {
    std::string type;                    // an object type ("sphere"); empty: every supported type
    std::optional<std::uint64_t> count;  // the first `count` matching; none: all matching
    bool random = false;                 // `count` random ones of the matching, drawn with `seed`
    std::uint64_t seed = 0;              // chosen when the phrase is parsed, so replays agree
    std::optional<Filter> filter;
    friend bool operator==(const Select&, const Select&) = default;
};
struct SelectNone {
    friend bool operator==(const SelectNone&, const SelectNone&) = default;
};

// v = v (op) m (§6.5) on a parameter, or on the selected objects' (material) attributes.
// Percentages are turned into Mul when parsed ("increase dt by 10 percent": Mul 1.1).
struct Modify {
    Target target = Target::Parameter;
    std::string name;  // the data model's key, views included: "dt", "gravity.y", "velocity.x"
    Op op = Op::Assign;
    std::vector<double> modifier;  // one scalar (§6.5), or a whole vector for Assign
    friend bool operator==(const Modify&, const Modify&) = default;
};
// print: a parameter's value, or the mean of an attribute over the selection (§6.5).
struct Print {
    Target target = Target::Parameter;
    std::string name;
    friend bool operator==(const Print&, const Print&) = default;
};
// Fuse identical materials, drop unused ones, keep the group linear and remap ids (§6.5).
struct SummarizeMaterials {
    friend bool operator==(const SummarizeMaterials&, const SummarizeMaterials&) = default;
};

// Objects (§6.6).
struct AddObjects {
    std::string type;  // an object type; empty: spread over every supported type
    std::uint64_t count = 1;
    std::uint64_t seed = 0;        // the random positions; chosen when parsed
    std::uint32_t max_tries = 32;  // then the least-intersecting position tried is taken
    friend bool operator==(const AddObjects&, const AddObjects&) = default;
};
struct RemoveSelected {
    friend bool operator==(const RemoveSelected&, const RemoveSelected&) = default;
};

// Colouring (§6.2).
struct Visualize {
    Target target = Target::Attribute;  // Attribute or MaterialAttribute
    std::string name;                   // empty: nothing
    std::optional<double> from, to;     // the range mapped onto the hues; none: the data's range
    friend bool operator==(const Visualize&, const Visualize&) = default;
};

// Gravity and the pointer (§6.4, §6.5).
enum class GravityChange : std::uint8_t { Enable, Disable, Freeze, Unfreeze };
struct Gravity {
    GravityChange change = GravityChange::Enable;
    friend bool operator==(const Gravity&, const Gravity&) = default;
};
struct GravityFollowsCamera {
    bool on = true;
    friend bool operator==(const GravityFollowsCamera&, const GravityFollowsCamera&) = default;
};
// The pointer (mouse, gamepad, tracked hand) drives a mode until `stop` / the next mode.
enum class PointerMode : std::uint8_t {
    None,          // "stop": the pointer only moves the camera again
    Push,          // external force along the hand's offset from the chest (§6.4)
    MoveBoundary,  // the boundary pulled by a spring to the hand's target (§6.4)
    FineTune,      // the hand's delta since the command adjusts `name` (§6.5, figure 25)
    CameraTwoHands,
    CameraOneHand,
    CameraShoulders,  // the three camera modes of §6.3
};
struct Pointer {
    PointerMode mode = PointerMode::None;
    Target target = Target::Parameter;  // FineTune only
    std::string name;                   // FineTune only
    friend bool operator==(const Pointer&, const Pointer&) = default;
};
struct Help {
    friend bool operator==(const Help&, const Help&) = default;
};

using Command = std::variant<Start, Pause, Step, Reset, Exit, SwitchDataSet, Select, SelectNone,
                             Modify, Print, SummarizeMaterials, AddObjects, RemoveSelected,
                             Visualize, Gravity, GravityFollowsCamera, Pointer, Help>;

// A phrase of the language that means `command` again: parse(describe(c)) == c
// ("select 16 sphere with radius larger than 1"). Used in logs, error messages and `help`.
std::string describe(const Command& command);

}  // namespace viper::steering

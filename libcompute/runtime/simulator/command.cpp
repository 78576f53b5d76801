// command.cpp — one-line descriptions of simulator commands (thesis §3.1, §6.5).
#include "libcompute/runtime/simulator/command.hpp"

#include <type_traits>

namespace viper {

namespace {

// "v = v (op) m" written the way a log reader expects it.
std::string_view op_symbol(Op op) {
    switch (op) {
        case Op::Assign:
            return "=";
        case Op::Add:
            return "+=";
        case Op::Sub:
            return "-=";
        case Op::Mul:
            return "*=";
        case Op::Div:
            return "/=";
    }
    return "(op?)";
}

std::string object_count(std::size_t count) {
    return std::to_string(count) + (count == 1 ? " object" : " objects");
}

std::string list(const std::vector<std::string>& names) {
    std::string joined;
    for (const auto& name : names) {
        joined += (joined.empty() ? "" : ", ") + name;
    }
    return "[" + joined + "]";
}

}  // namespace

std::string describe(const Command& command) {
    return std::visit(
        [](const auto& c) -> std::string {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, commands::Start>) {
                return "Start";
            } else if constexpr (std::is_same_v<T, commands::Pause>) {
                return "Pause";
            } else if constexpr (std::is_same_v<T, commands::Step>) {
                return "Step " + std::to_string(c.count);
            } else if constexpr (std::is_same_v<T, commands::Stop>) {
                return "Stop";
            } else if constexpr (std::is_same_v<T, commands::ProgramSequence>) {
                return "ProgramSequence " + list(c.steps);
            } else if constexpr (std::is_same_v<T, commands::Reset>) {
                return "Reset";
            } else if constexpr (std::is_same_v<T, commands::SwitchDataSet>) {
                return "SwitchDataSet " + c.name;
            } else if constexpr (std::is_same_v<T, commands::SetParameter>) {
                return "SetParameter " + c.name + " = " + to_string(c.value);
            } else if constexpr (std::is_same_v<T, commands::ModifyParameter>) {
                return "ModifyParameter " + c.name + " " + std::string(op_symbol(c.op)) + " " +
                       to_string(c.modifier);
            } else if constexpr (std::is_same_v<T, commands::ModifyAttribute>) {
                return "ModifyAttribute " + c.group + "." + c.attribute + " " +
                       std::string(op_symbol(c.op)) + " " + to_string(c.modifier) + " on " +
                       (c.indices.empty() ? std::string("all objects")
                                          : object_count(c.indices.size()));
            } else if constexpr (std::is_same_v<T, commands::SetAttributeElement>) {
                return "SetAttributeElement " + c.group + "." + c.attribute + "[" +
                       std::to_string(c.index) + "] = " + to_string(c.value);
            } else if constexpr (std::is_same_v<T, commands::AddObjects>) {
                return "AddObjects " + object_count(c.count) + " to " + c.group;
            } else if constexpr (std::is_same_v<T, commands::RemoveObjects>) {
                return "RemoveObjects " + object_count(c.indices.size()) + " from " + c.group;
            } else if constexpr (std::is_same_v<T, commands::Custom>) {
                return "Custom " + (c.description.empty() ? "(no description)" : c.description);
            } else {
                static_assert(std::is_same_v<T, commands::Read>);
                return "Read " + (c.description.empty() ? "(no description)" : c.description);
            }
        },
        command);
}

}  // namespace viper

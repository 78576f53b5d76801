// command.cpp — describe(): a phrase of the command language for each command (thesis §5.3).
//
// The phrase is the typed form (digits, keys): parse(describe(c), words, {.seed = s}) == c for
// every command parse() yields with seed s and the same vocabulary (the seed of a random
// selection or of added objects is chosen when a phrase is parsed, so it is not part of the
// phrase; a replay keeps the command itself, record.hpp). Parameters and attributes appear by
// key ("set gravity.y to -5"), material attributes after "material".
#include <string>
#include <type_traits>

#include "libcompute/steering/command.hpp"
#include "libcompute/steering/language_detail.hpp"

namespace viper::steering {
namespace {

using detail::digits;

std::string thing(Target target, const std::string& name) {
    return (target == Target::MaterialAttribute ? "material " : "") + name;
}
std::string type_phrase(const std::string& type) {
    return type.empty() ? "objects" : detail::plural(detail::join(detail::name_words(type)));
}
std::string count_phrase(std::uint64_t n) {
    return std::to_string(n);
}

std::string describe_modify(const Modify& m) {
    const std::string t = thing(m.target, m.name);
    if (m.modifier.empty())
        return "set " + t;  // no modifier: not a command parse() yields
    const std::string v = digits(m.modifier.front());
    switch (m.op) {
        case Op::Assign: {
            std::string values;
            for (std::size_t i = 0; i < m.modifier.size(); ++i)
                values += (i ? ", " : "") + digits(m.modifier[i]);
            return "set " + t + " to " + values;
        }
        case Op::Add:
            return "add " + v + " to " + t;
        case Op::Sub:
            return "subtract " + v + " from " + t;
        case Op::Mul:
            return "multiply " + t + " by " + v;
        case Op::Div:
            return "divide " + t + " by " + v;
    }
    return "set " + t;
}

std::string describe_select(const Select& s) {
    std::string out = "select ";
    if (s.count)
        out += count_phrase(*s.count) + (s.random ? " random " : " ");
    else
        out += "all ";
    out += type_phrase(s.type);
    if (s.filter) {
        const Filter& f = *s.filter;
        out += " with " + thing(f.target, f.name);
        if (f.component >= 0 && f.component < 4)
            out += std::string(" dot ") + "xyzw"[f.component];
        out += f.comparison == Comparison::Smaller ? " smaller than "
               : f.comparison == Comparison::Equal ? " equal to "
                                                   : " larger than ";
        out += digits(f.value);
    }
    return out;
}

std::string describe_pointer(const Pointer& p) {
    switch (p.mode) {
        case PointerMode::None:
            return "stop";
        case PointerMode::Push:
            return "push";
        case PointerMode::MoveBoundary:
            return "move boundary";
        case PointerMode::FineTune:
            return "fine tune " + thing(p.target, p.name);
        case PointerMode::CameraTwoHands:
            return "camera two hands";
        case PointerMode::CameraOneHand:
            return "camera one hand";
        case PointerMode::CameraShoulders:
            return "camera shoulders";
    }
    return "stop";
}

}  // namespace

std::string describe(const Command& command) {
    return std::visit(
        [](const auto& c) -> std::string {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, Start>) {
                return "start";
            } else if constexpr (std::is_same_v<T, Pause>) {
                return "pause";
            } else if constexpr (std::is_same_v<T, Step>) {
                return c.count == 1 ? "step" : "step " + count_phrase(c.count);
            } else if constexpr (std::is_same_v<T, Reset>) {
                return "reset";
            } else if constexpr (std::is_same_v<T, Exit>) {
                return "exit";
            } else if constexpr (std::is_same_v<T, SwitchDataSet>) {
                return c.name.empty() ? "switch to next data set" : "switch to data set " + c.name;
            } else if constexpr (std::is_same_v<T, Select>) {
                return describe_select(c);
            } else if constexpr (std::is_same_v<T, SelectNone>) {
                return "select none";
            } else if constexpr (std::is_same_v<T, Modify>) {
                return describe_modify(c);
            } else if constexpr (std::is_same_v<T, Print>) {
                return "print " + thing(c.target, c.name);
            } else if constexpr (std::is_same_v<T, SummarizeMaterials>) {
                return "summarize materials";
            } else if constexpr (std::is_same_v<T, AddObjects>) {
                std::string out = "add " + count_phrase(c.count) + " " + type_phrase(c.type);
                if (c.max_tries != AddObjects{}.max_tries)
                    out += " with at most " + std::to_string(c.max_tries) + " tries";
                return out;
            } else if constexpr (std::is_same_v<T, RemoveSelected>) {
                return "remove selected";
            } else if constexpr (std::is_same_v<T, Visualize>) {
                if (c.name.empty())
                    return "visualize nothing";
                std::string out = "visualize " + thing(c.target, c.name);
                if (c.from)
                    out += " from " + digits(*c.from);
                if (c.to)
                    out += " to " + digits(*c.to);
                return out;
            } else if constexpr (std::is_same_v<T, Gravity>) {
                switch (c.change) {
                    case GravityChange::Enable:
                        return "enable gravity";
                    case GravityChange::Disable:
                        return "disable gravity";
                    case GravityChange::Freeze:
                        return "freeze gravity";
                    case GravityChange::Unfreeze:
                        return "unfreeze gravity";
                }
                return "enable gravity";
            } else if constexpr (std::is_same_v<T, GravityFollowsCamera>) {
                return c.on ? "gravity follows camera on" : "gravity follows camera off";
            } else if constexpr (std::is_same_v<T, Pointer>) {
                return describe_pointer(c);
            } else {
                static_assert(std::is_same_v<T, Help>);
                return "help";
            }
        },
        command);
}

}  // namespace viper::steering

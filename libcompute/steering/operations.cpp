// operations.cpp — apply_to_data and the operations on parameters, attributes, gravity and
// removal (thesis §6.4–§6.6); selection.cpp, materials.cpp and placement.cpp hold the rest.
#include "libcompute/steering/operations.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <type_traits>

#include "libcompute/runtime/data/names.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/steering/detail/operations.hpp"

namespace viper::steering {

namespace detail {

// ---- shared helpers -------------------------------------------------------------------------

bool has_selection(const ObjectGroup& group) {
    return group.has_attribute(kSelectionAttribute) &&
           group.attribute(kSelectionAttribute).type() == ElementType::UInt &&
           !group.attribute(kSelectionAttribute).is_view();
}

std::vector<ObjectGroup*> selectable_groups(DataSet& data_set) {
    std::vector<ObjectGroup*> groups;
    for (ObjectGroup& group : data_set.groups())
        if (has_selection(group))
            groups.push_back(&group);
    return groups;
}

std::vector<std::size_t> selected_indices(const ObjectGroup& group) {
    std::vector<std::size_t> indices;
    const auto values = group.attribute(kSelectionAttribute).values<std::uint32_t>();
    for (std::size_t i = 0; i < values.size(); ++i)
        if (values[i] != 0)
            indices.push_back(i);
    return indices;
}

std::string plural(ObjectType type) {
    const std::string name(to_string(type));
    return name + (name.ends_with('x') || name.ends_with('s') ? "es" : "s");
}

std::string plural(ObjectType type, std::size_t count) {
    return std::to_string(count) + " " + (count == 1 ? std::string(to_string(type)) : plural(type));
}

std::string number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

std::vector<TypeGroups> by_type(const std::vector<ObjectGroup*>& groups) {
    std::vector<TypeGroups> types;
    for (ObjectGroup* group : groups) {
        auto it = std::find_if(types.begin(), types.end(),
                               [group](const TypeGroups& t) { return t.type == group->type(); });
        if (it == types.end())
            types.push_back({group->type(), {group}});
        else
            it->groups.push_back(group);
    }
    return types;
}

std::vector<TypeGroups> resolve_type(const std::vector<ObjectGroup*>& groups, std::string_view name,
                                     std::string_view what) {
    auto types = by_type(groups);
    const auto lower = [](std::string_view s) {
        std::string out(s);
        for (char& c : out)
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return out;
    };
    const std::string word = lower(name);
    if (word.empty() || word == "objects" || word == "object") {  // §6.1: "select all objects"
        if (types.empty())
            throw Error(std::string(what) + ": no object type of this data set supports it");
        return types;
    }
    std::vector<std::string> valid;
    for (TypeGroups& t : types) {
        if (word == to_string(t.type) || word == plural(t.type))
            return {t};
        valid.emplace_back(to_string(t.type));
    }
    for (ObjectGroup* group : groups)  // a group's own name ("spheres", "fluid")
        if (word == lower(group->name()))
            return {TypeGroups{group->type(), {group}}};
    throw Error(std::string(what) + ": no type '" + std::string(name) + "' here (" +
                (valid.empty() ? std::string("none can") : join_names(valid)) + ")");
}

std::vector<std::uint64_t> spread(std::uint64_t total, const std::vector<std::uint64_t>& capacity) {
    std::vector<std::uint64_t> share(capacity.size(), 0);
    std::vector<std::size_t> open;
    for (std::size_t t = 0; t < capacity.size(); ++t)
        if (capacity[t] > 0)
            open.push_back(t);
    // Each round either places everything or fills at least one type: at most one round per type.
    while (total > 0 && !open.empty()) {
        const std::uint64_t base = total / open.size(), extra = total % open.size();
        std::vector<std::size_t> still_open;
        for (std::size_t k = 0; k < open.size(); ++k) {
            const std::size_t t = open[k];
            const std::uint64_t want = base + (k < extra ? 1 : 0);
            const std::uint64_t give = std::min(want, capacity[t] - share[t]);
            share[t] += give;
            total -= give;
            if (share[t] < capacity[t])
                still_open.push_back(t);
        }
        open = std::move(still_open);
    }
    return share;
}

std::vector<std::unique_lock<std::recursive_mutex>> lock_all(const ObjectGroup& group) {
    std::vector<std::unique_lock<std::recursive_mutex>> locks;
    for (const Attribute& attribute : group.attributes())
        locks.push_back(attribute.lock());
    return locks;
}

Value modifier_value(const Modify& modify, ElementType type, std::string_view name) {
    const auto& m = modify.modifier;
    std::string where = "'";  // (not "'" + name: GCC 12 -O3 warns -Wrestrict on that)
    where.append(name).append("'");
    if (m.empty())
        throw Error(std::string(to_string(modify.op)) + " " + where + ": no number given");
    for (double v : m)
        if (!std::isfinite(v))
            throw Error(std::string(to_string(modify.op)) + " " + where +
                        ": the number must be finite");
    const std::size_t components = component_count(type);
    if (m.size() > 1) {
        if (modify.op != Op::Assign || m.size() != components)
            throw Error(where + " is " + std::string(to_string(type)) + ": give one number, or " +
                        std::to_string(components) + " numbers to set it to a vector" +
                        (components == 1 ? std::string(" (it is a scalar)") : std::string()));
        const auto f = [&m](std::size_t k) { return static_cast<float>(m[k]); };
        switch (type) {
            case ElementType::Float2:
                return Float2{f(0), f(1)};
            case ElementType::Float3:
                return Float3{f(0), f(1), f(2)};
            case ElementType::Float4:
                return Float4{f(0), f(1), f(2), f(3)};
            case ElementType::Quaternion:
                return Quaternion{f(0), f(1), f(2), f(3)};
            default:
                break;
        }
        throw Error(where + ": no vector value for " + std::string(to_string(type)));
    }
    const double v = m.front();
    const ElementType component = component_type(type);
    const bool integral = std::trunc(v) == v;
    if (component == ElementType::Float)
        return static_cast<float>(v);
    if ((modify.op == Op::Div) && std::trunc(v) == 0)
        throw Error("divide " + where + " (an integer) by " + number(v) +
                    ": the divisor truncates to 0");
    if (component == ElementType::UInt) {
        if (v < 0 && (modify.op == Op::Assign || modify.op == Op::Mul || modify.op == Op::Div))
            throw Error(where + " holds non-negative integers: " + number(v) + " does not fit");
        if (std::abs(v) > double(std::numeric_limits<std::uint32_t>::max()))
            throw Error(where + ": " + number(v) + " is out of range for a UInt");
        if (v < 0)  // add -2 is subtract 2 (effective_op; both wrap modulo 2^32 like OpenCL C)
            return static_cast<std::uint32_t>(std::trunc(-v));
        return integral ? Value{static_cast<std::uint32_t>(v)} : Value{static_cast<float>(v)};
    }
    if (std::abs(v) > double(std::numeric_limits<std::int32_t>::max()))
        throw Error(where + ": " + number(v) + " is out of range for an Int");
    return integral ? Value{static_cast<std::int32_t>(v)} : Value{static_cast<float>(v)};
}

// "(1, 2, 3)" or "0.5": the mean of a sum of components.
std::string mean_text(const std::vector<double>& sum, std::size_t count) {
    if (sum.size() == 1)
        return number(sum[0] / double(count));
    std::string out = "(";
    for (std::size_t c = 0; c < sum.size(); ++c)
        out += (c == 0 ? "" : ", ") + number(sum[c] / double(count));
    return out + ")";
}

// Adds the components of element i of `attribute` to `sum` (sized to the component count).
void add_components(const Attribute& attribute, std::size_t i, std::vector<double>& sum) {
    const std::size_t n = component_count(attribute.type());
    sum.resize(n, 0.0);
    std::visit(
        [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_arithmetic_v<T>) {
                sum[0] += double(v);
            } else if constexpr (std::is_same_v<T, Float2>) {
                sum[0] += v.x, sum[1] += v.y;
            } else if constexpr (std::is_same_v<T, Float3>) {
                sum[0] += v.x, sum[1] += v.y, sum[2] += v.z;
            } else {
                sum[0] += v.x, sum[1] += v.y, sum[2] += v.z, sum[3] += v.w;
            }
        },
        attribute.get(i));
}

}  // namespace detail

namespace {

using namespace detail;

// A UInt "add -2" arrives as UInt 2: the operation turns into its inverse.
Op effective_op(const Modify& modify, ElementType type) {
    if (component_type(type) == ElementType::UInt && modify.modifier.size() == 1 &&
        modify.modifier.front() < 0) {
        if (modify.op == Op::Add)
            return Op::Sub;
        if (modify.op == Op::Sub)
            return Op::Add;
    }
    return modify.op;
}

// The result of `op` on a copy, to refuse a parameter that would become non-finite.
bool finite_after(const Attribute& attribute, Op op, const Value& modifier) {
    Attribute copy = attribute.deep_copy();
    copy.apply(op, modifier, 0, 1);
    std::vector<double> components;
    add_components(copy, 0, components);
    return std::all_of(components.begin(), components.end(),
                       [](double c) { return std::isfinite(c); });
}

void apply_modifier(Attribute& attribute, const Modify& modify, const Value& modifier,
                    const std::vector<std::size_t>& indices) {
    if (modify.modifier.size() > 1)
        attribute.assign(indices, modifier);
    else
        attribute.apply(effective_op(modify, attribute.type()), modifier, indices);
}

std::string base_name(std::string_view name) {
    const auto view = split_view_name(name);
    return std::string(view ? view->base : name);
}

Applied modify_parameter(DataSet& set, const Modify& modify) {
    auto& parameters = set.parameters();
    if (!parameters.has(modify.name))
        throw Error("no parameter '" + modify.name +
                    "' (parameters: " + join_names(parameters.names()) + ")");
    Attribute& parameter = parameters.get(modify.name);
    const Value modifier = modifier_value(modify, parameter.type(), modify.name);
    const Op op = effective_op(modify, parameter.type());
    if (component_type(parameter.type()) == ElementType::Float && modify.modifier.size() == 1 &&
        !finite_after(parameter, op, modifier))
        throw Error(std::string(to_string(modify.op)) + " '" + modify.name + "' by " +
                    number(modify.modifier.front()) + ": the result would not be finite");
    {
        const auto lock = parameter.lock();
        if (modify.modifier.size() > 1)
            parameter.assign(0, 1, modifier);
        else
            parameter.apply(op, modifier, 0, 1);
    }
    Applied applied;
    applied.reply = modify.name + " = " + parameter.print(0);
    applied.changed_parameters.push_back(base_name(modify.name));
    return applied;
}

// The new UInt material ids `op` would give, checked against the material count.
void check_material_ids(const DataSet& set, const Attribute& material, Op op, const Value& modifier,
                        const std::vector<std::size_t>& indices, const std::string& owner) {
    const std::uint32_t m = std::holds_alternative<std::uint32_t>(modifier)
                                ? std::get<std::uint32_t>(modifier)
                                : static_cast<std::uint32_t>(std::get<float>(modifier));
    const std::size_t count = set.materials().size();
    for (std::size_t i : indices) {
        const std::uint32_t v = material.at<std::uint32_t>(i);
        std::uint32_t r = m;
        switch (op) {
            case Op::Assign:
                r = m;
                break;
            case Op::Add:
                r = v + m;
                break;
            case Op::Sub:
                r = v - m;
                break;
            case Op::Mul:
                r = v * m;
                break;
            case Op::Div:
                r = m == 0 ? v : v / m;
                break;
        }
        if (r >= count)
            throw Error(owner + " " + std::to_string(i) + " would get material " +
                        std::to_string(r) + " but there are " + std::to_string(count) +
                        " materials (0 to " + std::to_string(count == 0 ? 0 : count - 1) + ")");
    }
}

// The thesis's listing (§6.5): every group with the selection and the attribute, the selected
// objects of it.
Applied modify_attribute(DataSet& set, const Modify& modify) {
    struct Part {
        ObjectGroup* group;
        std::vector<std::size_t> indices;
    };
    std::vector<Part> parts;
    std::size_t selected = 0;
    std::string known;
    for (ObjectGroup* group : selectable_groups(set)) {
        auto indices = selected_indices(*group);
        selected += indices.size();
        if (indices.empty())
            continue;
        if (!group->has_attribute(modify.name)) {
            known += std::string(known.empty() ? "" : "; ") + plural(group->type()) + ": " +
                     join_names(group->attribute_names());
            continue;
        }
        parts.push_back({group, std::move(indices)});
    }
    if (selected == 0)
        throw Error("no objects selected: select some before changing '" + modify.name + "'");
    if (parts.empty())
        throw Error("no attribute '" + modify.name + "' on the selected objects (" + known + ")");
    // Every part checked before any changes.
    std::vector<Value> modifiers;
    for (const Part& part : parts) {
        Attribute& attribute = part.group->attribute(modify.name);
        modifiers.push_back(modifier_value(modify, attribute.type(), modify.name));
        if (base_name(modify.name) == "material" && attribute.type() == ElementType::UInt)
            check_material_ids(set, attribute, effective_op(modify, attribute.type()),
                               modifiers.back(), part.indices, plural(part.group->type()));
    }
    std::size_t changed = 0;
    std::vector<std::string> groups;
    for (std::size_t p = 0; p < parts.size(); ++p) {
        Attribute& attribute = parts[p].group->attribute(modify.name);
        const auto lock = attribute.lock();
        apply_modifier(attribute, modify, modifiers[p], parts[p].indices);
        changed += parts[p].indices.size();
        groups.push_back(plural(parts[p].group->type(), parts[p].indices.size()));
    }
    Applied applied;
    applied.reply =
        std::string(to_string(modify.op)) + " " + modify.name + " of " + join_names(groups) +
        (changed < selected ? " (the others have no '" + modify.name + "')" : std::string());
    applied.materials_changed = base_name(modify.name) == "material";
    return applied;
}

Applied print(DataSet& set, const Print& command) {
    if (command.target == Target::Parameter) {
        if (!set.parameters().has(command.name))
            throw Error("no parameter '" + command.name +
                        "' (parameters: " + join_names(set.parameters().names()) + ")");
        return {command.name + " = " + set.parameters().get(command.name).print(0), {}, {}, false};
    }
    if (command.target == Target::MaterialAttribute)
        return print_material(set, command.name);
    // The mean over the selection (§6.5: added up and divided by their count).
    std::vector<double> sum;
    std::size_t count = 0, selected = 0;
    std::string known;
    for (ObjectGroup* group : selectable_groups(set)) {
        const auto indices = selected_indices(*group);
        selected += indices.size();
        if (indices.empty())
            continue;
        if (!group->has_attribute(command.name)) {
            known += std::string(known.empty() ? "" : "; ") + plural(group->type()) + ": " +
                     join_names(group->attribute_names());
            continue;
        }
        const Attribute& attribute = group->attribute(command.name);
        if (!sum.empty() && sum.size() != component_count(attribute.type()))
            throw Error("'" + command.name + "' has different types in the selected groups");
        const auto lock = attribute.lock();
        for (std::size_t i : indices)
            add_components(attribute, i, sum);
        count += indices.size();
    }
    if (selected == 0)
        throw Error("no objects selected: select some to print the mean of '" + command.name + "'");
    if (count == 0)
        throw Error("no attribute '" + command.name + "' on the selected objects (" + known + ")");
    return {"mean " + command.name + " of " + std::to_string(count) +
                " selected: " + mean_text(sum, count),
            {},
            {},
            false};
}

Applied gravity(DataSet& set, const Gravity& command, OperationState& state) {
    if (command.change == GravityChange::Freeze || command.change == GravityChange::Unfreeze)
        throw Error(
            "freeze and unfreeze gravity belong to the viewer (gravity following the "
            "camera), not to the data");
    auto& parameters = set.parameters();
    if (!parameters.has("gravity") || parameters.get("gravity").type() != ElementType::Float3)
        throw Error("this data set has no Float3 parameter 'gravity' (parameters: " +
                    join_names(parameters.names()) + ")");
    Attribute& g = parameters.get("gravity");
    Applied applied;
    applied.changed_parameters = {"gravity"};
    const auto lock = g.lock();
    if (command.change == GravityChange::Disable) {
        if (state.gravity_before_disable)
            throw Error("gravity is disabled already (enable gravity restores " +
                        to_string(Value{*state.gravity_before_disable}) + ")");
        state.gravity_before_disable = g.at<Float3>(0);
        g.set(0, Float3{});
        applied.reply =
            "gravity disabled (was " + to_string(Value{*state.gravity_before_disable}) + ")";
    } else {
        if (!state.gravity_before_disable)
            throw Error("gravity is not disabled (it is " + g.print(0) + ")");
        g.set(0, *state.gravity_before_disable);
        state.gravity_before_disable.reset();
        applied.reply = "gravity enabled: " + g.print(0);
    }
    return applied;
}

// Where remove_objects(indices) moves each object of a group of `size`: it removes in
// descending order, the last object filling each hole. kGone for the removed ones.
constexpr std::size_t kGone = static_cast<std::size_t>(-1);
std::vector<std::size_t> new_indices(std::size_t size, std::vector<std::size_t> removed) {
    std::vector<std::size_t> at(size);  // at[position] = the old index now there
    for (std::size_t i = 0; i < size; ++i)
        at[i] = i;
    std::sort(removed.rbegin(), removed.rend());
    for (std::size_t r : removed) {
        at[r] = at.back();
        at.pop_back();
    }
    std::vector<std::size_t> moved(size, kGone);
    for (std::size_t p = 0; p < at.size(); ++p)
        moved[at[p]] = p;
    return moved;
}

// §6.6: holes filled from the end (ObjectGroup::remove_objects), so the moved objects' indices
// change; the caller binds the resized groups again. References by index follow: "material"
// points into the material group (untouched here); LabSphere's sphere attribute "captured"
// (k + 1: captured by sink k, docs/labsphere.md) follows the sinks, and a sphere whose sink is
// removed is free again.
Applied remove_selected(DataSet& set) {
    std::vector<std::pair<ObjectGroup*, std::vector<std::size_t>>> removals;
    for (ObjectGroup* group : selectable_groups(set))
        if (auto indices = selected_indices(*group); !indices.empty())
            removals.emplace_back(group, std::move(indices));
    if (removals.empty())
        throw Error("no objects selected: select the objects to remove first");
    Applied applied;
    std::vector<std::string> parts;
    for (auto& [group, indices] : removals) {
        const auto moved = group->type() == ObjectType::Sink ? new_indices(group->size(), indices)
                                                             : std::vector<std::size_t>{};
        {
            const auto locks = lock_all(*group);
            parts.push_back(plural(group->type(), indices.size()));
            group->remove_objects(indices);
        }
        applied.resized_groups.push_back(group->name());
        if (moved.empty())
            continue;
        for (ObjectGroup& other : set.groups()) {
            if (!other.has_attribute("captured") || other.attribute("captured").is_view() ||
                other.attribute("captured").type() != ElementType::UInt)
                continue;
            Attribute& captured = other.attribute("captured");
            const auto lock = captured.lock();
            for (std::uint32_t& c : captured.values<std::uint32_t>())
                if (c > 0 && c - 1 < moved.size())
                    c = moved[c - 1] == kGone ? 0u : static_cast<std::uint32_t>(moved[c - 1] + 1);
            captured.mark_all_dirty();
        }
    }
    applied.reply = "removed " + join_names(parts);
    return applied;
}

template <class... T>
struct Overloaded : T... {
    using T::operator()...;
};
template <class... T>
Overloaded(T...) -> Overloaded<T...>;

}  // namespace

void add_selection_attributes(DataSet& data_set) {
    for (ObjectGroup& group : data_set.groups()) {
        switch (group.type()) {
            case ObjectType::Sphere:
            case ObjectType::Box:
            case ObjectType::Capsule:
            case ObjectType::Cylinder:
            case ObjectType::Wedge:
            case ObjectType::Sink:
            case ObjectType::SphParticle:
                if (!group.has_attribute(kSelectionAttribute))
                    group.add_attribute(kSelectionAttribute, ElementType::UInt, 0u,
                                        BufferFlags::Visualization);
                break;
            default:  // planes (boundaries), LBM cells, materials, custom groups: not objects
                break;
        }
    }
}

Applied apply_to_data(DataSet& data_set, const Command& command, OperationState& state) {
    return std::visit(
        Overloaded{
            [&](const Select& c) { return select(data_set, c); },
            [&](const SelectNone&) { return select_none(data_set); },
            [&](const Modify& c) {
                switch (c.target) {
                    case Target::Parameter:
                        return modify_parameter(data_set, c);
                    case Target::Attribute:
                        return modify_attribute(data_set, c);
                    case Target::MaterialAttribute:
                        break;
                }
                return modify_material(data_set, c);
            },
            [&](const Print& c) { return print(data_set, c); },
            [&](const SummarizeMaterials&) { return summarize_materials(data_set); },
            [&](const AddObjects& c) { return add_objects(data_set, c); },
            [&](const RemoveSelected&) { return remove_selected(data_set); },
            [&](const Gravity& c) { return gravity(data_set, c, state); },
            [&](const auto&) -> Applied {
                static constexpr const char* kNames[] = {"start",
                                                         "pause",
                                                         "step",
                                                         "reset",
                                                         "exit",
                                                         "switch to data set",
                                                         "select",
                                                         "select none",
                                                         "modify",
                                                         "print",
                                                         "summarize materials",
                                                         "add",
                                                         "remove selected",
                                                         "visualize",
                                                         "gravity",
                                                         "gravity follows camera",
                                                         "pointer mode",
                                                         "help"};
                static_assert(std::size(kNames) == std::variant_size_v<Command>);
                throw Error("'" + std::string(kNames[command.index()]) +
                            "' is not an operation on the data (the session or the viewer "
                            "carries it out)");
            },
        },
        command);
}

}  // namespace viper::steering

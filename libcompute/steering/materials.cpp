// materials.cpp — material attributes of the selected objects, and summarize materials
// (thesis §6.5).
//
// Objects refer to their material by the UInt attribute "material", an index into the data
// set's material group (data_set.hpp); every group with such an attribute uses materials,
// selectable or not (walls do), so every one of them counts when deciding what a material
// change touches and when remapping ids.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "libcompute/runtime/data/names.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/steering/detail/operations.hpp"

namespace viper::steering::detail {

namespace {

// Groups whose objects have a material (a base UInt attribute "material").
std::vector<ObjectGroup*> material_users(DataSet& set) {
    std::vector<ObjectGroup*> users;
    for (ObjectGroup& group : set.groups())
        if (group.has_attribute("material") && !group.attribute("material").is_view() &&
            group.attribute("material").type() == ElementType::UInt)
            users.push_back(&group);
    return users;
}

// Error naming the object whose material index is out of range.
void check_ids(const ObjectGroup& group, std::size_t materials) {
    const auto ids = group.attribute("material").values<std::uint32_t>();
    for (std::size_t i = 0; i < ids.size(); ++i)
        if (ids[i] >= materials)
            throw Error("group '" + group.name() + "': object " + std::to_string(i) +
                        " has material " + std::to_string(ids[i]) + " but there are " +
                        std::to_string(materials) + " materials");
}

const Attribute& material_attribute(const DataSet& set, const std::string& name) {
    const ObjectGroup& materials = set.materials();
    if (!materials.has_attribute(name))
        throw Error("no material attribute '" + name +
                    "' (material attributes: " + join_names(materials.attribute_names()) + ")");
    return materials.attribute(name);
}

std::size_t selected_count(DataSet& set) {
    std::size_t n = 0;
    for (ObjectGroup* group : selectable_groups(set))
        n += selected_indices(*group).size();
    return n;
}

// Material a and b have the same bytes in every material attribute.
bool identical(const ObjectGroup& materials, std::size_t a, std::size_t b) {
    for (const Attribute& attribute : materials.attributes()) {
        const std::byte* bytes = attribute.bytes();
        const std::size_t stride = attribute.stride(), size = attribute.element_size();
        if (std::memcmp(bytes + a * stride, bytes + b * stride, size) != 0)
            return false;
    }
    return true;
}

}  // namespace

// §6.5: materials used only by unselected objects stay, those used only by selected objects
// change in place, those used by both are split first (a copy for the selected objects, whose
// ids are remapped to it).
Applied modify_material(DataSet& set, const Modify& modify) {
    ObjectGroup& materials = set.materials();
    const Attribute& checked = material_attribute(set, modify.name);
    const Value modifier = modifier_value(modify, checked.type(), modify.name);
    if (component_type(checked.type()) == ElementType::Float && modify.op == Op::Div &&
        modify.modifier.size() == 1 && modify.modifier.front() == 0)
        throw Error("divide '" + modify.name + "' by 0: the materials would become infinite");
    if (selected_count(set) == 0)
        throw Error("no objects selected: select some before changing the material attribute '" +
                    modify.name + "'");

    // Who uses which material (every id checked before anything changes).
    const std::size_t count = materials.size();
    std::vector<std::uint8_t> by_selected(count, 0), by_unselected(count, 0);
    const auto users = material_users(set);
    std::size_t selected_users = 0;
    for (ObjectGroup* group : users) {
        check_ids(*group, count);
        const auto ids = group->attribute("material").values<std::uint32_t>();
        const bool selectable = has_selection(*group);
        const auto selection = selectable
                                   ? group->attribute(kSelectionAttribute).values<std::uint32_t>()
                                   : std::span<const std::uint32_t>{};
        for (std::size_t i = 0; i < ids.size(); ++i) {
            if (selectable && selection[i] != 0) {
                by_selected[ids[i]] = 1;
                ++selected_users;
            } else {
                by_unselected[ids[i]] = 1;
            }
        }
    }
    if (selected_users == 0)
        throw Error("the selected objects have no material (no 'material' attribute)");

    auto locks = lock_all(materials);
    std::vector<std::uint32_t> remap(count);
    std::iota(remap.begin(), remap.end(), 0u);
    std::vector<std::size_t> affected;
    std::size_t split = 0;
    for (std::size_t m = 0; m < count; ++m) {
        if (!by_selected[m])
            continue;
        if (by_unselected[m]) {
            remap[m] = static_cast<std::uint32_t>(materials.clone_object(m));
            affected.push_back(remap[m]);
            ++split;
        } else {
            affected.push_back(m);
        }
    }
    if (split > 0) {
        for (ObjectGroup* group : users) {
            if (!has_selection(*group))
                continue;
            Attribute& material = group->attribute("material");
            const auto lock = material.lock();
            auto ids = material.values<std::uint32_t>();
            const auto selection = group->attribute(kSelectionAttribute).values<std::uint32_t>();
            for (std::size_t i = 0; i < ids.size(); ++i)
                if (selection[i] != 0)
                    ids[i] = remap[ids[i]];
            material.mark_all_dirty();
        }
    }

    Attribute& target = materials.attribute(modify.name);
    const bool density = modify.name == "density" && target.type() == ElementType::Float;
    std::vector<float> before;
    if (density)
        for (std::size_t m : affected)
            before.push_back(target.at<float>(m));
    if (modify.modifier.size() > 1) {
        target.assign(affected, modifier);
    } else {
        // A UInt "add -2" arrives as UInt 2 (modifier_value): subtract it.
        Op op = modify.op;
        if (component_type(target.type()) == ElementType::UInt && modify.modifier.front() < 0)
            op = op == Op::Add ? Op::Sub : op == Op::Sub ? Op::Add : op;
        target.apply(op, modifier, affected);
    }

    // A body's mass is its volume times its material's density (docs/dem.md, m = 4/3 π R³ ρ):
    // a new density scales the mass of the objects of that material, else it would change
    // nothing the simulation sees. They are all selected (the split saw to that).
    if (density) {
        std::vector<double> ratio(materials.size(), 1.0);
        for (std::size_t k = 0; k < affected.size(); ++k)
            if (before[k] != 0)
                ratio[affected[k]] = double(target.at<float>(affected[k])) / double(before[k]);
        for (ObjectGroup* group : users) {
            if (!has_selection(*group) || !group->has_attribute("mass") ||
                group->attribute("mass").type() != ElementType::Float)
                continue;
            Attribute& mass = group->attribute("mass");
            const auto lock = mass.lock();
            auto masses = mass.values<float>();
            const auto ids = group->attribute("material").values<std::uint32_t>();
            const auto selection = group->attribute(kSelectionAttribute).values<std::uint32_t>();
            for (std::size_t i = 0; i < masses.size(); ++i)
                if (selection[i] != 0)
                    masses[i] = static_cast<float>(double(masses[i]) * ratio[ids[i]]);
            mass.mark_all_dirty();
        }
    }

    Applied applied;
    applied.reply = std::string(to_string(modify.op)) + " " + modify.name + " of " +
                    std::to_string(affected.size()) +
                    (affected.size() == 1 ? " material" : " materials") + " of " +
                    std::to_string(selected_users) + " selected objects" +
                    (split > 0 ? " (" + std::to_string(split) + " split from unselected objects)"
                               : std::string());
    applied.materials_changed = true;
    return applied;
}

// The mean over the selected objects of their material's value (§6.5: one value per selected
// object, so a material used by more of them weighs more).
Applied print_material(DataSet& set, const std::string& name) {
    const Attribute& attribute = material_attribute(set, name);
    if (selected_count(set) == 0)
        throw Error(
            "no objects selected: select some to print the mean of the material "
            "attribute '" +
            name + "'");
    std::vector<double> sum;
    std::size_t count = 0;
    for (ObjectGroup* group : material_users(set)) {
        if (!has_selection(*group))
            continue;
        check_ids(*group, set.materials().size());
        const auto ids = group->attribute("material").values<std::uint32_t>();
        for (std::size_t i : selected_indices(*group)) {
            add_components(attribute, ids[i], sum);
            ++count;
        }
    }
    if (count == 0)
        throw Error("the selected objects have no material (no 'material' attribute)");
    return {"mean material " + name + " of " + std::to_string(count) +
                " selected: " + mean_text(sum, count),
            {},
            {},
            false};
}

// Fuses identical materials (equal bytes in every material attribute) into the first of them,
// drops the unused ones and closes the gaps keeping the order, then remaps every id. A group's
// default "material" (what a new object gets) counts as a use, so it stays valid.
Applied summarize_materials(DataSet& set) {
    ObjectGroup& materials = set.materials();
    const std::size_t count = materials.size();
    const auto users = material_users(set);
    std::vector<std::uint8_t> used(count, 0);
    for (ObjectGroup* group : users) {
        check_ids(*group, count);
        for (std::uint32_t id : group->attribute("material").values<std::uint32_t>())
            used[id] = 1;
        const Value fallback = group->attribute("material").default_value();
        if (const auto id = std::get<std::uint32_t>(fallback); id < count)
            used[id] = 1;
    }
    // The first identical material of each used one (quadratic in the materials: they are few,
    // the objects many).
    constexpr std::uint32_t kDropped = 0xFFFFFFFFu;
    std::vector<std::uint32_t> remap(count, kDropped);
    std::vector<std::size_t> kept;  // old indices, in order: new index = position
    std::size_t fused = 0, dropped = 0;
    for (std::size_t m = 0; m < count; ++m) {
        if (!used[m]) {
            ++dropped;
            continue;
        }
        const auto same = std::find_if(kept.begin(), kept.end(),
                                       [&](std::size_t k) { return identical(materials, k, m); });
        if (same != kept.end()) {
            remap[m] = static_cast<std::uint32_t>(same - kept.begin());
            ++fused;
        } else {
            remap[m] = static_cast<std::uint32_t>(kept.size());
            kept.push_back(m);
        }
    }
    Applied applied;
    applied.reply = "materials: " + std::to_string(count) + " -> " + std::to_string(kept.size()) +
                    " (" + std::to_string(fused) + " fused, " + std::to_string(dropped) +
                    " unused dropped)";
    if (kept.size() == count)
        return applied;  // nothing fused or dropped: the ids stay as they are

    {
        auto locks = lock_all(materials);
        // kept is increasing and kept[k] >= k: copying forward never overwrites a source still
        // to be read. Then the tail goes (removing from the end moves nothing).
        for (std::size_t k = 0; k < kept.size(); ++k)
            if (kept[k] != k)
                for (Attribute& attribute : materials.attributes())
                    attribute.set(k, attribute.get(kept[k]));
        std::vector<std::size_t> tail(count - kept.size());
        std::iota(tail.begin(), tail.end(), kept.size());
        materials.remove_objects(std::move(tail));
        materials.mark_all_dirty();
    }
    for (ObjectGroup* group : users) {
        Attribute& material = group->attribute("material");
        const auto lock = material.lock();
        for (std::uint32_t& id : material.values<std::uint32_t>())
            id = remap[id];
        material.mark_all_dirty();
    }
    applied.materials_changed = true;
    return applied;
}

}  // namespace viper::steering::detail

// data_commands.cpp — parameter, attribute, object and data set commands applied to the data
// model (thesis §2.3, §6.5), each validated first and applied under the attributes' locks.
#include "libcompute/runtime/simulator/data_commands.hpp"

#include <algorithm>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "libcompute/runtime/error.hpp"

namespace viper {

namespace {

using Locks = std::vector<std::unique_lock<std::recursive_mutex>>;

// Locks every distinct mutex without deadlocking against another thread that locks some of them
// in another order: lock one, try the others, on failure release all and start with the busy one
// (the algorithm of std::lock, for a run-time number of mutexes).
Locks lock_all(std::vector<std::recursive_mutex*> mutexes) {
    std::sort(mutexes.begin(), mutexes.end());
    mutexes.erase(std::unique(mutexes.begin(), mutexes.end()), mutexes.end());
    Locks locks;
    locks.reserve(mutexes.size());
    for (auto* mutex : mutexes) {
        locks.emplace_back(*mutex, std::defer_lock);
    }
    if (locks.empty()) {
        return locks;
    }
    std::size_t first = 0;
    for (;;) {
        locks[first].lock();
        std::size_t busy = locks.size();
        for (std::size_t k = 1; k < locks.size(); ++k) {
            const std::size_t i = (first + k) % locks.size();
            if (!locks[i].try_lock()) {
                busy = i;
                break;
            }
        }
        if (busy == locks.size()) {
            return locks;
        }
        for (auto& lock : locks) {
            if (lock.owns_lock()) {
                lock.unlock();
            }
        }
        first = busy;
        std::this_thread::yield();
    }
}

void collect_mutexes(ObjectGroup& group, std::vector<std::recursive_mutex*>& mutexes) {
    for (Attribute& attribute : group.attributes()) {
        mutexes.push_back(attribute.mutex().get());
    }
}

Locks lock_group(ObjectGroup& group) {
    std::vector<std::recursive_mutex*> mutexes;
    collect_mutexes(group, mutexes);
    return lock_all(std::move(mutexes));
}

Locks lock_data_set(DataSet& set) {
    std::vector<std::recursive_mutex*> mutexes;
    for (Attribute& parameter : set.parameters().all()) {
        mutexes.push_back(parameter.mutex().get());
    }
    collect_mutexes(set.materials(), mutexes);
    for (ObjectGroup& group : set.groups()) {
        collect_mutexes(group, mutexes);
    }
    return lock_all(std::move(mutexes));
}

ObjectGroup& find_group(DataSets& data_sets, const std::string& name) {
    DataSet& set = data_sets.active();
    if (name == set.materials().name()) {
        return set.materials();
    }
    return set.group(name);  // Error naming the set and listing its groups
}

void require_index(const ObjectGroup& group, const Attribute& attribute, std::size_t index) {
    if (index >= attribute.size()) {
        throw Error("group '" + group.name() + "', attribute '" + attribute.name() + "': index " +
                    std::to_string(index) + " out of range (size " +
                    std::to_string(attribute.size()) + ")");
    }
}

bool is_scalar(const Value& value) {
    return !is_vector(type_of(value));
}

// Stores `value` into elements [first, first + count): scalars are converted (Op::Assign of
// thesis §6.5), vectors must match the attribute's type.
void store(Attribute& attribute, std::size_t first, std::size_t count, const Value& value) {
    if (is_scalar(value) && type_of(value) != attribute.type()) {
        attribute.apply(Op::Assign, value, first, count);
    } else {
        attribute.assign(first, count, value);
    }
}

// Modifications whose modifier is a vector of the attribute's type are done element-wise for
// Assign (a plain store); other ops take scalar modifiers (thesis §6.5: "Modifiers are ...
// required to be scalar values").
void require_scalar_modifier(const Attribute& attribute, Op op, const Value& modifier) {
    if (!is_scalar(modifier) && op != Op::Assign) {
        throw Error("attribute '" + attribute.name() + "': " + std::string(to_string(op)) +
                    " needs a scalar modifier, got " + to_string(modifier));
    }
}

}  // namespace

void apply_command(DataSets& data_sets, const commands::Reset&) {
    DataSet& set = data_sets.active();
    const Locks locks = lock_data_set(set);
    data_sets.reset_active();
}

void apply_command(DataSets& data_sets, const commands::SwitchDataSet& switch_data_set) {
    DataSet& target = data_sets.get(switch_data_set.name);  // Error listing the known sets
    const Locks locks = lock_data_set(target);
    data_sets.switch_to(switch_data_set.name);
}

void apply_command(DataSets& data_sets, const commands::SetParameter& set) {
    Attribute& parameter = data_sets.active().parameters().get(set.name);
    const auto lock = parameter.lock();
    store(parameter, 0, 1, set.value);
}

void apply_command(DataSets& data_sets, const commands::ModifyParameter& modify) {
    Attribute& parameter = data_sets.active().parameters().get(modify.name);
    require_scalar_modifier(parameter, modify.op, modify.modifier);
    const auto lock = parameter.lock();
    if (is_scalar(modify.modifier)) {
        parameter.apply(modify.op, modify.modifier, 0, 1);
    } else {
        parameter.set(0, modify.modifier);
    }
}

void apply_command(DataSets& data_sets, const commands::ModifyAttribute& modify) {
    ObjectGroup& group = find_group(data_sets, modify.group);
    Attribute& attribute = group.attribute(modify.attribute);
    require_scalar_modifier(attribute, modify.op, modify.modifier);
    const auto lock = attribute.lock();
    for (const std::size_t index : modify.indices) {
        require_index(group, attribute, index);
    }
    if (!is_scalar(modify.modifier)) {
        if (modify.indices.empty()) {
            attribute.assign(0, attribute.size(), modify.modifier);
        } else {
            attribute.assign(modify.indices, modify.modifier);
        }
    } else if (modify.indices.empty()) {
        attribute.apply(modify.op, modify.modifier, 0, attribute.size());
    } else {
        attribute.apply(modify.op, modify.modifier, modify.indices);
    }
}

void apply_command(DataSets& data_sets, const commands::SetAttributeElement& set) {
    ObjectGroup& group = find_group(data_sets, set.group);
    Attribute& attribute = group.attribute(set.attribute);
    const auto lock = attribute.lock();
    require_index(group, attribute, set.index);
    store(attribute, set.index, 1, set.value);
}

ObjectGroup& apply_command(DataSets& data_sets, const commands::AddObjects& add) {
    ObjectGroup& group = find_group(data_sets, add.group);
    const Locks locks = lock_group(group);
    group.add_objects(add.count);
    return group;
}

ObjectGroup& apply_command(DataSets& data_sets, const commands::RemoveObjects& remove) {
    ObjectGroup& group = find_group(data_sets, remove.group);
    const Locks locks = lock_group(group);
    for (const std::size_t index : remove.indices) {
        if (index >= group.size()) {
            throw Error("group '" + group.name() + "': cannot remove object " +
                        std::to_string(index) + ", out of range (size " +
                        std::to_string(group.size()) + ")");
        }
    }
    group.remove_objects(remove.indices);
    return group;
}

}  // namespace viper

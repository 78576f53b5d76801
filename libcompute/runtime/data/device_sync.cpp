#include "libcompute/runtime/data/device_sync.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <tuple>

#include "libcompute/runtime/error.hpp"

namespace viper {

namespace {

bool needs_buffer(const Attribute& attribute, BufferRole role) {
    return role == BufferRole::Simulation ? attribute.needs_simulation_buffer()
                                          : attribute.needs_visualization_buffer();
}

BufferId buffer_of(const Attribute& attribute, BufferRole role) {
    return role == BufferRole::Simulation ? attribute.simulation_buffer()
                                          : attribute.visualization_buffer();
}

void set_buffer(Attribute& attribute, BufferRole role, BufferId id) {
    if (role == BufferRole::Simulation)
        attribute.set_simulation_buffer(id);
    else
        attribute.set_visualization_buffer(id);
}

// Calls visit(key, attribute) for every base attribute of the data set, groups and materials
// first, then parameters. The key names the attribute type ("sphere:grains.position").
void for_each_attribute(DataSet& data_set,
                        const std::function<void(const std::string&, Attribute&)>& visit) {
    auto visit_group = [&](ObjectGroup& group) {
        const auto prefix = std::string(to_string(group.type())) + ":" + group.name() + ".";
        for (Attribute& attribute : group.attributes())
            visit(prefix + attribute.name(), attribute);
    };
    visit_group(data_set.materials());
    for (ObjectGroup& group : data_set.groups())
        visit_group(group);
    for (Attribute& parameter : data_set.parameters().all())
        visit("parameters." + parameter.name(), parameter);
}

std::string role_name(BufferRole role) {
    return role == BufferRole::Simulation ? "simulation" : "visualization";
}

}  // namespace

void allocate_device_buffers(DataSets& data_sets, BufferManager& buffers, BufferRole role) {
    struct Need {
        std::size_t bytes = 0;
        BufferId existing = kNoBuffer;
        std::vector<Attribute*> attributes;
    };
    std::map<std::string, Need> needs;
    for (DataSet& data_set : data_sets.all()) {
        for_each_attribute(data_set, [&](const std::string& key, Attribute& attribute) {
            if (!needs_buffer(attribute, role))
                return;
            auto& need = needs[key];
            need.bytes = std::max(need.bytes, attribute.byte_size());
            if (const auto id = buffer_of(attribute, role); id != kNoBuffer && buffers.exists(id))
                need.existing = id;
            need.attributes.push_back(&attribute);
        });
    }
    for (auto& [key, need] : needs) {
        BufferId id = need.existing;
        if (id == kNoBuffer) {
            id = buffers.create(role_name(role) + " " + key, need.bytes);
        } else if (buffers.size(id) < need.bytes) {
            buffers.resize(id, need.bytes, /*preserve=*/false);
        }
        for (Attribute* attribute : need.attributes) {
            set_buffer(*attribute, role, id);
            attribute->mark_all_dirty();  // the buffer is new or shared: its content is unknown
        }
    }
}

SyncStats push_dirty(DataSet& data_set, BufferManager& buffers, BufferRole role) {
    SyncStats stats;
    for_each_attribute(data_set, [&](const std::string& key, Attribute& attribute) {
        if (!needs_buffer(attribute, role))
            return;
        const auto id = buffer_of(attribute, role);
        if (id == kNoBuffer)
            throw Error("attribute '" + key + "' of data set '" + data_set.name() + "' needs a " +
                        role_name(role) +
                        " buffer but has none: call allocate_device_buffers after adding it");
        const auto lock = attribute.lock();
        if (buffers.size(id) < attribute.byte_size()) {
            // The attribute outgrew the buffer shared by its type: grow and upload everything.
            buffers.resize(id, attribute.byte_size(), /*preserve=*/false);
            attribute.mark_all_dirty();
        }
        const auto dirty = attribute.dirty();
        if (dirty.empty())
            return;
        const auto offset = dirty.begin * attribute.stride();
        const auto bytes = dirty.count() * attribute.stride();
        buffers.write(id, offset, attribute.bytes() + offset, bytes);
        attribute.clear_dirty();
        stats.bytes += bytes;
        ++stats.transfers;
    });
    return stats;
}

SyncStats pull(Attribute& attribute, BufferManager& buffers, BufferRole role, std::size_t first,
               std::size_t count) {
    if (attribute.is_view())
        throw Error("pull '" + attribute.name() + "': pull the base attribute, not a view");
    const auto id = buffer_of(attribute, role);
    if (id == kNoBuffer)
        throw Error("pull '" + attribute.name() + "': the attribute has no " + role_name(role) +
                    " buffer");
    const auto lock = attribute.lock();
    const auto size = attribute.size();
    if (first > size)
        first = size;
    count = std::min(count, size - first);
    const auto offset = first * attribute.stride();
    const auto bytes = count * attribute.stride();
    if (bytes == 0)
        return {};
    buffers.read(id, offset, attribute.bytes() + offset, bytes);
    return {bytes, 1};
}

SyncStats pull_all(DataSet& data_set, BufferManager& buffers, BufferRole role) {
    SyncStats total;
    for_each_attribute(data_set, [&](const std::string&, Attribute& attribute) {
        if (!needs_buffer(attribute, role) || buffer_of(attribute, role) == kNoBuffer)
            return;
        const auto stats = pull(attribute, buffers, role);
        total.bytes += stats.bytes;
        total.transfers += stats.transfers;
    });
    return total;
}

void release_device_buffers(DataSets& data_sets, BufferManager& buffers, BufferRole role) {
    for (DataSet& data_set : data_sets.all()) {
        for_each_attribute(data_set, [&](const std::string&, Attribute& attribute) {
            const auto id = buffer_of(attribute, role);
            if (id == kNoBuffer)
                return;
            if (buffers.exists(id))
                buffers.destroy(id);
            set_buffer(attribute, role, kNoBuffer);
        });
    }
}

}  // namespace viper

// checkpoint.cpp — see checkpoint.hpp for the format.
//
// Reading is two-phase: the payload is first parsed into records that point into the file's
// bytes, checking every length against what is there (so a damaged file can never make us
// allocate or read beyond it), and only then are the data sets built from the records.
#include "libcompute/simulators/output/checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <type_traits>
#include <utility>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/simulators/output/atomic_file.hpp"
#include "libcompute/simulators/particle/moving_boundary.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"

namespace viper::output {

namespace {

constexpr char kMagic[8] = {'V', 'I', 'P', 'E', 'R', 'C', 'K', 'P'};
constexpr std::uint32_t kByteOrderMarker = 0x01020304;
constexpr std::uint32_t kSwappedByteOrderMarker = 0x04030201;
constexpr std::uint32_t kNoActiveSet = 0xffffffff;
constexpr std::size_t kValueBytes = 16;

std::uint64_t fnv1a64(std::span<const std::byte> bytes) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (const std::byte b : bytes) {
        hash = (hash ^ static_cast<std::uint8_t>(b)) * 0x100000001b3ULL;
    }
    return hash;
}

std::string hex(std::uint64_t value) {
    char buffer[24];
    std::snprintf(buffer, sizeof buffer, "0x%016llx", static_cast<unsigned long long>(value));
    return buffer;
}

// ---- writing ----

class Writer {
  public:
    template <class T>
    void pod(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        raw(&value, sizeof(T));
    }
    void raw(const void* data, std::size_t n) {
        const auto* bytes = static_cast<const std::byte*>(data);
        out_.insert(out_.end(), bytes, bytes + n);
    }
    void string(std::string_view text) {
        pod(static_cast<std::uint32_t>(text.size()));
        raw(text.data(), text.size());
    }
    void value(const Value& v) {
        std::byte buffer[kValueBytes] = {};
        std::visit(
            [&buffer](const auto& element) { std::memcpy(buffer, &element, sizeof element); }, v);
        raw(buffer, kValueBytes);
    }
    std::vector<std::byte>& bytes() { return out_; }

  private:
    std::vector<std::byte> out_;
};

// Index of the first attribute of `list` that shares the mutex of list[index].
template <class List>
std::uint32_t mutex_leader(const List& list, std::size_t index) {
    for (std::size_t i = 0; i < index; ++i) {
        if (list[i]->mutex() == list[index]->mutex()) {
            return static_cast<std::uint32_t>(i);
        }
    }
    return static_cast<std::uint32_t>(index);
}

// `initial`: the attribute reset to its initial state (a copy), or null when there is none.
void write_attribute(Writer& w, const Attribute& attribute, std::uint32_t leader,
                     const Attribute* initial) {
    w.string(attribute.name());
    w.pod(static_cast<std::uint8_t>(attribute.type()));
    w.pod(static_cast<std::uint8_t>(attribute.flags()));
    w.value(attribute.default_value());
    w.pod(leader);
    w.pod(static_cast<std::uint64_t>(attribute.size()));
    w.pod(static_cast<std::uint64_t>(attribute.byte_size()));
    w.raw(attribute.bytes(), attribute.byte_size());
    w.pod(static_cast<std::uint8_t>(initial != nullptr));
    if (initial != nullptr) {
        w.pod(static_cast<std::uint64_t>(initial->size()));
        w.pod(static_cast<std::uint64_t>(initial->byte_size()));
        w.raw(initial->bytes(), initial->byte_size());
    }
}

void write_group(Writer& w, const ObjectGroup& group) {
    std::vector<const Attribute*> attributes;
    for (const Attribute& attribute : group.attributes()) {
        attributes.push_back(&attribute);
    }
    // The initial state, as a copy of the group reset to it (one group copy at a time).
    std::optional<ObjectGroup> initial;
    if (group.has_initial()) {
        initial.emplace(group.deep_copy());
        initial->reset_to_initial();
    }
    w.string(group.name());
    w.pod(static_cast<std::uint8_t>(group.type()));
    w.pod(static_cast<std::uint64_t>(group.size()));
    w.pod(static_cast<std::uint8_t>(initial.has_value()));
    w.pod(static_cast<std::uint64_t>(initial ? initial->size() : 0));
    w.pod(static_cast<std::uint32_t>(attributes.size()));
    for (std::size_t i = 0; i < attributes.size(); ++i) {
        const Attribute* initial_attribute =
            initial ? &initial->attribute(attributes[i]->name()) : nullptr;
        write_attribute(w, *attributes[i], mutex_leader(attributes, i), initial_attribute);
    }
}

void write_parameters(Writer& w, const Parameters& parameters) {
    std::vector<const Attribute*> list;
    for (const Attribute& parameter : parameters.all()) {
        list.push_back(&parameter);
    }
    w.pod(static_cast<std::uint32_t>(list.size()));
    for (std::size_t i = 0; i < list.size(); ++i) {
        std::optional<Attribute> initial;
        if (list[i]->has_initial()) {
            initial.emplace(list[i]->deep_copy());
            initial->reset_to_initial();
        }
        write_attribute(w, *list[i], mutex_leader(list, i), initial ? &*initial : nullptr);
    }
}

// ---- reading ----

struct AttributeRecord {
    std::string name;
    ElementType type = ElementType::Float;
    BufferFlags flags = BufferFlags::None;
    Value default_value;
    std::uint32_t leader = 0;
    std::uint64_t count = 0;
    std::span<const std::byte> bytes;
    bool has_initial = false;
    std::uint64_t initial_count = 0;
    std::span<const std::byte> initial_bytes;
};

struct GroupRecord {
    std::string name;
    ObjectType type = ObjectType::Custom;
    std::uint64_t size = 0;
    bool has_initial = false;
    std::uint64_t initial_size = 0;
    std::vector<AttributeRecord> attributes;
};

struct DataSetRecord {
    std::string name;
    std::vector<AttributeRecord> parameters;
    GroupRecord materials;
    std::vector<GroupRecord> groups;
};

class Reader {
  public:
    Reader(std::span<const std::byte> data, const std::string& source)
        : data_(data), source_(source) {}

    std::size_t position() const { return position_; }
    std::size_t remaining() const { return data_.size() - position_; }

    [[noreturn]] void corrupt(const std::string& what) const {
        throw Error(source_ + ": corrupted checkpoint: " + what + " (at payload byte " +
                    std::to_string(position_) + ")");
    }

    std::span<const std::byte> take(std::uint64_t n, const std::string& what) {
        if (n > remaining()) {
            throw Error(source_ + ": truncated: expected " + std::to_string(n) + " bytes of " +
                        what + ", found " + std::to_string(remaining()));
        }
        const auto bytes = data_.subspan(position_, static_cast<std::size_t>(n));
        position_ += static_cast<std::size_t>(n);
        return bytes;
    }

    template <class T>
    T pod(const std::string& what) {
        T value;
        std::memcpy(&value, take(sizeof(T), what).data(), sizeof(T));
        return value;
    }

    std::string string(const std::string& what) {
        const auto length = pod<std::uint32_t>("the length of " + what);
        const auto bytes = take(length, what);
        return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    }

  private:
    std::span<const std::byte> data_;
    const std::string& source_;
    std::size_t position_ = 0;
};

Value read_value(std::span<const std::byte> bytes, ElementType type) {
    const auto load = [&bytes]<class T>(std::type_identity<T>) {
        T value;
        std::memcpy(&value, bytes.data(), sizeof(T));
        return Value{value};
    };
    switch (type) {
        case ElementType::Int:
            return load(std::type_identity<std::int32_t>{});
        case ElementType::UInt:
            return load(std::type_identity<std::uint32_t>{});
        case ElementType::Float:
            return load(std::type_identity<float>{});
        case ElementType::Float2:
            return load(std::type_identity<Float2>{});
        case ElementType::Float3:
            return load(std::type_identity<Float3>{});
        case ElementType::Float4:
            return load(std::type_identity<Float4>{});
        case ElementType::Quaternion:
            return load(std::type_identity<Quaternion>{});
    }
    return Value{};
}

// `owner` names where the attribute lives ("spheres" or "parameters"), `set` the data set.
AttributeRecord read_attribute(Reader& r, const std::string& owner, const std::string& set,
                               std::size_t index, std::uint64_t expected_count) {
    AttributeRecord a;
    const std::string where = " of data set '" + set + "'";
    a.name =
        r.string("the name of attribute " + std::to_string(index) + " of '" + owner + "'" + where);
    const std::string label = "attribute '" + owner + "." + a.name + "'" + where;
    const auto type = r.pod<std::uint8_t>("the element type of " + label);
    if (type > static_cast<std::uint8_t>(ElementType::Quaternion)) {
        r.corrupt(label + " has unknown element type " + std::to_string(type));
    }
    a.type = static_cast<ElementType>(type);
    const auto flags = r.pod<std::uint8_t>("the flags of " + label);
    if (flags > 3) {
        r.corrupt(label + " has unknown buffer flags " + std::to_string(flags));
    }
    a.flags = static_cast<BufferFlags>(flags);
    a.default_value = read_value(r.take(kValueBytes, "the default value of " + label), a.type);
    a.leader = r.pod<std::uint32_t>("the mutex group of " + label);
    if (a.leader > index) {
        r.corrupt(label + " shares the mutex of a later attribute");
    }
    const std::size_t element_bytes = element_size(a.type);
    const auto read_elements = [&](std::uint64_t& count, std::span<const std::byte>& bytes,
                                   const std::string& what) {
        count = r.pod<std::uint64_t>("the element count of " + what);
        const auto byte_count = r.pod<std::uint64_t>("the byte count of " + what);
        if (count > byte_count / element_bytes + 1 || byte_count != count * element_bytes) {
            r.corrupt(what + ": " + std::to_string(byte_count) + " bytes for " +
                      std::to_string(count) + " elements of " + std::string(to_string(a.type)) +
                      " (" + std::to_string(element_bytes) + " bytes each)");
        }
        bytes = r.take(byte_count, what);
    };
    read_elements(a.count, a.bytes, label);
    if (a.count != expected_count) {
        r.corrupt(label + " has " + std::to_string(a.count) + " elements, its group " +
                  std::to_string(expected_count));
    }
    const auto has_initial = r.pod<std::uint8_t>("the initial-state flag of " + label);
    if (has_initial > 1) {
        r.corrupt(label + ": invalid initial-state flag");
    }
    a.has_initial = has_initial == 1;
    if (a.has_initial) {
        read_elements(a.initial_count, a.initial_bytes, "the initial state of " + label);
    }
    return a;
}

GroupRecord read_group(Reader& r, const std::string& set, const std::string& what) {
    GroupRecord g;
    g.name = r.string("the name of " + what + " of data set '" + set + "'");
    const std::string label = "group '" + g.name + "' of data set '" + set + "'";
    const auto type = r.pod<std::uint8_t>("the object type of " + label);
    if (type > static_cast<std::uint8_t>(ObjectType::Custom)) {
        r.corrupt(label + " has unknown object type " + std::to_string(type));
    }
    g.type = static_cast<ObjectType>(type);
    g.size = r.pod<std::uint64_t>("the size of " + label);
    const auto has_initial = r.pod<std::uint8_t>("the initial-state flag of " + label);
    if (has_initial > 1) {
        r.corrupt(label + ": invalid initial-state flag");
    }
    g.has_initial = has_initial == 1;
    g.initial_size = r.pod<std::uint64_t>("the initial size of " + label);
    const auto count = r.pod<std::uint32_t>("the attribute count of " + label);
    for (std::uint32_t i = 0; i < count; ++i) {
        AttributeRecord a = read_attribute(r, g.name, set, i, g.size);
        if (a.has_initial != g.has_initial) {
            r.corrupt("attribute '" + g.name + "." + a.name + "' of data set '" + set +
                      "': initial state does not match its group's");
        }
        g.attributes.push_back(std::move(a));
    }
    // The sizes are only backed by bytes through the attributes: a group restores by adding
    // that many objects, so a size no attribute holds would allocate (or loop) for nothing.
    std::uint64_t largest_initial = 0;
    for (const AttributeRecord& a : g.attributes) {
        largest_initial = std::max(largest_initial, a.initial_count);
    }
    if (g.attributes.empty() && (g.size != 0 || g.initial_size != 0)) {
        r.corrupt(label + " has " + std::to_string(g.size) + " objects but no attribute");
    }
    if (g.has_initial && g.initial_size > largest_initial) {
        r.corrupt(label + " has an initial size of " + std::to_string(g.initial_size) +
                  " objects but its attributes hold at most " + std::to_string(largest_initial));
    }
    return g;
}

DataSetRecord read_data_set(Reader& r, std::size_t index) {
    DataSetRecord d;
    d.name = r.string("the name of data set " + std::to_string(index));
    const auto parameters =
        r.pod<std::uint32_t>("the parameter count of data set '" + d.name + "'");
    for (std::uint32_t i = 0; i < parameters; ++i) {
        AttributeRecord p = read_attribute(r, "parameters", d.name, i, 1);
        if (p.has_initial && p.initial_count != 1) {
            r.corrupt("parameter '" + p.name + "' of data set '" + d.name +
                      "' has an initial state of " + std::to_string(p.initial_count) + " elements");
        }
        d.parameters.push_back(std::move(p));
    }
    d.materials = read_group(r, d.name, "the material group");
    if (d.materials.name != "materials" || d.materials.type != ObjectType::Material) {
        r.corrupt("data set '" + d.name + "': the material group is '" + d.materials.name + "'");
    }
    const auto groups = r.pod<std::uint32_t>("the group count of data set '" + d.name + "'");
    for (std::uint32_t i = 0; i < groups; ++i) {
        d.groups.push_back(read_group(r, d.name, "group " + std::to_string(i)));
    }
    return d;
}

void copy_bytes(Attribute& attribute, std::span<const std::byte> bytes) {
    if (!bytes.empty()) {
        std::memcpy(attribute.bytes(), bytes.data(), bytes.size());
    }
}

void share_mutexes(const std::vector<AttributeRecord>& records,
                   const std::vector<Attribute*>& attributes) {
    for (std::size_t i = 0; i < records.size(); ++i) {
        if (records[i].leader != i) {
            attributes[i]->set_mutex(attributes[records[i].leader]->mutex());
        }
    }
}

void restore_group(ObjectGroup& group, const GroupRecord& record) {
    std::vector<Attribute*> attributes;
    for (const AttributeRecord& a : record.attributes) {
        attributes.push_back(&group.add_attribute(a.name, a.type, a.default_value, a.flags));
    }
    if (record.has_initial) {
        const auto initial_size = static_cast<std::size_t>(record.initial_size);
        group.add_objects(initial_size);
        for (std::size_t i = 0; i < attributes.size(); ++i) {
            // An attribute captured on its own may have an initial size of its own.
            attributes[i]->resize(static_cast<std::size_t>(record.attributes[i].initial_count));
            copy_bytes(*attributes[i], record.attributes[i].initial_bytes);
        }
        group.capture_initial();
        for (Attribute* attribute : attributes) {
            attribute->resize(initial_size);
        }
        const auto size = static_cast<std::size_t>(record.size);
        if (size > initial_size) {
            group.add_objects(size - initial_size);
        } else if (size < initial_size) {
            std::vector<std::size_t> tail;
            for (std::size_t i = size; i < initial_size; ++i) {
                tail.push_back(i);
            }
            group.remove_objects(std::move(tail));
        }
    } else {
        group.add_objects(static_cast<std::size_t>(record.size));
    }
    for (std::size_t i = 0; i < attributes.size(); ++i) {
        copy_bytes(*attributes[i], record.attributes[i].bytes);
    }
    share_mutexes(record.attributes, attributes);
    // Checkpoints written before steering existed have no selection: nothing is selected, now
    // and in the initial state a reset restores (dem_data.hpp, kSelected).
    if (dem::is_selectable(group.type()) && !group.has_attribute(dem::kSelected)) {
        Attribute& selected = dem::add_selection_attribute(group);
        if (record.has_initial) {
            selected.resize(static_cast<std::size_t>(record.initial_size));
            selected.capture_initial();
            selected.resize(group.size());
        }
    }
}

DataSet restore_data_set(const DataSetRecord& record) {
    DataSet data_set(record.name);
    std::vector<Attribute*> parameters;
    for (const AttributeRecord& p : record.parameters) {
        Attribute& parameter = data_set.parameters().add(p.name, p.default_value, p.flags);
        if (p.has_initial) {
            copy_bytes(parameter, p.initial_bytes);
            parameter.capture_initial();
        }
        copy_bytes(parameter, p.bytes);
        parameters.push_back(&parameter);
    }
    share_mutexes(record.parameters, parameters);
    // Particle data sets (they have a domain) written before the boundary moved: at rest.
    if (data_set.parameters().has("domain_min"))
        add_moving_boundary_parameters(data_set.parameters());
    restore_group(data_set.materials(), record.materials);
    for (const GroupRecord& g : record.groups) {
        restore_group(data_set.add_group(g.name, g.type), g);
    }
    data_set.mark_all_dirty();
    return data_set;
}

Checkpoint parse_payload(Reader& r) {
    Checkpoint checkpoint;
    checkpoint.meta.step = r.pod<std::uint64_t>("the step count");
    checkpoint.meta.time = r.pod<double>("the simulated time");
    const auto values = r.pod<std::uint32_t>("the number of metadata values");
    for (std::uint32_t i = 0; i < values; ++i) {
        std::string key = r.string("metadata key " + std::to_string(i));
        std::string value = r.string("metadata value '" + key + "'");
        checkpoint.meta.values[std::move(key)] = std::move(value);
    }
    const auto sets = r.pod<std::uint32_t>("the number of data sets");
    const auto active = r.pod<std::uint32_t>("the active data set index");
    if (sets == 0 ? active != kNoActiveSet : active >= sets) {
        r.corrupt("active data set " + std::to_string(active) + " of " + std::to_string(sets));
    }
    std::vector<DataSetRecord> records;
    for (std::uint32_t i = 0; i < sets; ++i) {
        records.push_back(read_data_set(r, i));
    }
    if (r.remaining() != 0) {
        r.corrupt(std::to_string(r.remaining()) + " bytes left over after the last data set");
    }
    try {
        for (const DataSetRecord& record : records) {
            checkpoint.data_sets.add(restore_data_set(record));
        }
    } catch (const Error& error) {
        r.corrupt(error.what());
    }
    if (sets > 0) {
        checkpoint.data_sets.switch_to(active);
    }
    return checkpoint;
}

}  // namespace

std::vector<std::byte> serialize_checkpoint(const DataSets& data_sets, const CheckpointMeta& meta) {
    Writer w;
    w.raw(kMagic, sizeof kMagic);
    w.pod(kCheckpointVersion);
    w.pod(kByteOrderMarker);
    w.pod(std::uint64_t{0});  // payload size, patched below
    w.pod(std::uint64_t{0});  // checksum, patched below

    w.pod(meta.step);
    w.pod(meta.time);
    w.pod(static_cast<std::uint32_t>(meta.values.size()));
    for (const auto& [key, value] : meta.values) {
        w.string(key);
        w.string(value);
    }
    w.pod(static_cast<std::uint32_t>(data_sets.size()));
    w.pod(data_sets.size() == 0 ? kNoActiveSet
                                : static_cast<std::uint32_t>(data_sets.active_index()));
    for (const DataSet& data_set : data_sets.all()) {
        w.string(data_set.name());
        write_parameters(w, data_set.parameters());
        write_group(w, data_set.materials());
        w.pod(static_cast<std::uint32_t>(data_set.groups().size()));
        for (const ObjectGroup& group : data_set.groups()) {
            write_group(w, group);
        }
    }

    std::vector<std::byte>& bytes = w.bytes();
    const std::span<const std::byte> payload(bytes.data() + kCheckpointHeaderSize,
                                             bytes.size() - kCheckpointHeaderSize);
    const std::uint64_t size = payload.size();
    const std::uint64_t checksum = fnv1a64(payload);
    std::memcpy(bytes.data() + 16, &size, sizeof size);
    std::memcpy(bytes.data() + 24, &checksum, sizeof checksum);
    return std::move(bytes);
}

Checkpoint deserialize_checkpoint(std::span<const std::byte> bytes, std::string_view source_name) {
    const std::string source(source_name);
    const auto fail = [&source](const std::string& what) { return Error(source + ": " + what); };
    const std::size_t magic_bytes = std::min(bytes.size(), sizeof kMagic);
    if (bytes.empty() || std::memcmp(bytes.data(), kMagic, magic_bytes) != 0) {
        throw fail("not a viper checkpoint (it does not start with \"VIPERCKP\")");
    }
    if (bytes.size() < kCheckpointHeaderSize) {
        throw fail("truncated: expected " + std::to_string(kCheckpointHeaderSize) +
                   " bytes of header, found " + std::to_string(bytes.size()));
    }
    const auto header = [&bytes](std::size_t offset, auto value) {
        std::memcpy(&value, bytes.data() + offset, sizeof value);
        return value;
    };
    const auto marker = header(12, std::uint32_t{});
    if (marker == kSwappedByteOrderMarker) {
        throw fail(
            "written on a machine of the other byte order, which this viper does not "
            "convert");
    }
    if (marker != kByteOrderMarker) {
        throw fail("corrupted header: byte-order marker " + hex(marker) + ", expected " +
                   hex(kByteOrderMarker));
    }
    const auto version = header(8, std::uint32_t{});
    if (version > kCheckpointVersion) {
        throw fail("version " + std::to_string(version) + " is newer than this viper (" +
                   std::to_string(kCheckpointVersion) + "); load it with a newer viper");
    }
    if (version == 0) {
        throw fail("corrupted header: format version 0");
    }
    const auto payload_size = header(16, std::uint64_t{});
    const auto stored_checksum = header(24, std::uint64_t{});
    const auto payload = bytes.subspan(kCheckpointHeaderSize);
    if (payload.size() < payload_size) {
        // Name what the file ends in: parse what is there (it stops at the first missing byte).
        Reader reader(payload, source);
        try {
            parse_payload(reader);
        } catch (const Error& error) {
            const std::string what = error.what();
            if (what.find(": truncated: ") != std::string::npos) {
                throw Error(what + " (the file has " + std::to_string(payload.size()) + " of " +
                            std::to_string(payload_size) + " payload bytes)");
            }
        }
        throw fail("truncated: the header announces " + std::to_string(payload_size) +
                   " payload bytes, the file has " + std::to_string(payload.size()));
    }
    if (payload.size() > payload_size) {
        throw fail(std::to_string(payload.size() - payload_size) +
                   " unexpected bytes after the payload of " + std::to_string(payload_size) +
                   " bytes (corrupted, or not written by viper)");
    }
    const std::uint64_t checksum = fnv1a64(payload);
    if (checksum != stored_checksum) {
        throw fail("checksum mismatch (stored " + hex(stored_checksum) + ", computed " +
                   hex(checksum) + "): the file is corrupted");
    }
    Reader reader(payload, source);
    return parse_payload(reader);
}

void save_checkpoint(const std::filesystem::path& path, const DataSets& data_sets,
                     const CheckpointMeta& meta) {
    const std::vector<std::byte> bytes = serialize_checkpoint(data_sets, meta);
    write_file_atomically(path, bytes, Durability::Sync);
}

Checkpoint load_checkpoint(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        throw Error(
            "cannot read checkpoint '" + path.string() + "': " +
            (std::filesystem::exists(path) ? "permission denied or not a file" : "no such file"));
    }
    std::vector<char> content((std::istreambuf_iterator<char>(file)),
                              std::istreambuf_iterator<char>());
    if (file.bad()) {
        throw Error("cannot read checkpoint '" + path.string() + "': read error");
    }
    return deserialize_checkpoint(
        std::span<const std::byte>(reinterpret_cast<const std::byte*>(content.data()),
                                   content.size()),
        path.string());
}

std::string scene_content_hash(const DataSets& data_sets) {
    const std::vector<std::byte> bytes = serialize_checkpoint(data_sets, {});
    return hex(fnv1a64(std::span<const std::byte>(bytes).subspan(kCheckpointHeaderSize)));
}

void validate_checkpoint(const Checkpoint& checkpoint, std::string_view source_name) {
    const std::string source(source_name);
    const auto& meta = checkpoint.meta;
    // Beyond 2^53 the double clock cannot tell steps apart, and no run gets near it.
    constexpr std::uint64_t kLastStep = std::uint64_t{1} << 53;
    if (meta.step > kLastStep)
        throw Error(source + ": meta: step " + std::to_string(meta.step) +
                    " is beyond 2^53, which no run reaches (a damaged or forged checkpoint)");
    if (!std::isfinite(meta.time) || meta.time < 0)
        throw Error(source + ": meta: time must be finite and >= 0 (got " +
                    std::to_string(meta.time) + ")");
    const auto record = meta.values.find(kMetaSimulator);
    const std::string simulator = record == meta.values.end() ? "dem" : record->second;
    for (const DataSet& set : checkpoint.data_sets.all()) {
        try {
            if (simulator == "dem") {
                dem::validate_dem_data_set(set);
                labsphere::validate_labsphere(set);
            } else if (simulator == "sph")
                sph::validate_sph_data_set(set);
            else
                throw Error("meta: simulator '" + simulator +
                            "' is none this viper knows (dem, sph)");
        } catch (const Error& error) {
            throw Error(source + ": " + error.what());
        }
    }
}

}  // namespace viper::output

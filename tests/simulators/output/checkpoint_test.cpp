// checkpoint_test.cpp — checkpoints restore every byte of every attribute, the initial states,
// the shared mutexes and the metadata; damaged or foreign files are refused with a clear reason.
#include "libcompute/simulators/output/checkpoint.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"
#include "simulators/output/output_test_support.hpp"

namespace viper::output {
namespace {

using test::TemporaryDirectory;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

// Every element type with non-default defaults and flags, Float3 padding that is not zero,
// views in use, a group whose size changed after its initial state was captured, and a
// parameter changed after capture.
DataSet make_custom_set() {
    DataSet set("lab");
    set.parameters().add("time_step", Value{0.01f}, BufferFlags::Simulation);
    set.parameters().add("bins", Value{std::uint32_t{16}}, BufferFlags::Visualization);
    set.parameters().add("offset", Value{Float2{1, 2}});
    set.materials().add_attribute("restitution", ElementType::Float, Value{0.5f});
    set.materials().add_objects(2);
    set.materials().attribute("restitution").set(1, Value{0.9f});

    ObjectGroup& boxes = set.add_group("boxes", ObjectType::Box, 4);
    boxes.add_attribute("id", ElementType::Int, Value{std::int32_t{-7}}, BufferFlags::Simulation);
    boxes.add_attribute("material", ElementType::UInt, Value{std::uint32_t{1}});
    boxes.add_attribute("extent", ElementType::Float3, Value{Float3{1, 2, 3}},
                        BufferFlags::Simulation | BufferFlags::Visualization);
    boxes.add_attribute("uv", ElementType::Float2, Value{Float2{0.25f, 0.75f}});
    boxes.add_attribute("colour", ElementType::Float4, Value{Float4{1, 0, 0, 1}},
                        BufferFlags::Visualization);
    boxes.add_attribute("rotation", ElementType::Quaternion, Value{Quaternion{0, 0, 1, 0}});
    boxes.share_mutex({"extent", "rotation"});
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        boxes.attribute("id").set(i, Value{static_cast<std::int32_t>(i * 1000 - 1)});
        boxes.attribute("extent").set(i,
                                      Value{Float3{0.1f * static_cast<float>(i), -1e-38f, 3e38f}});
        boxes.attribute("colour").set(i, Value{Float4{0.5f, 0.25f, 0.125f, static_cast<float>(i)}});
    }
    boxes.attribute("uv.y").set(2, Value{-0.0f});  // through a view
    // Bytes no typed write makes: padding of a Float3 and a NaN payload.
    std::memset(boxes.attribute("extent").bytes() + 12, 0xab, 4);
    const std::uint32_t nan_bits = 0x7fc01234;
    std::memcpy(boxes.attribute("extent").bytes() + std::size_t{48}, &nan_bits,
                4);  // element 3's x
    set.capture_initial();
    // Changes after the capture: a parameter, element values, and the group's size.
    set.parameters().set("time_step", Value{0.02f});
    boxes.attribute("id").set(0, Value{std::int32_t{42}});
    boxes.add_objects(3);
    boxes.remove_object(1);
    set.add_group("empty", ObjectType::Custom);
    return set;
}

DataSets make_state() {
    DataSets sets;
    sets.add(test::make_spheres());
    sets.get("pour").capture_initial();
    dem::add_sphere(sets.get("pour"), {.position = {5, 5, 5}, .radius = 0.7});  // after capture
    sets.add(make_custom_set());
    sets.switch_to("lab");
    return sets;
}

CheckpointMeta make_meta() {
    CheckpointMeta meta;
    meta.step = 123456789012ULL;
    meta.time = 12.345678901234567;
    meta.values = {{"simulator", "dem"}, {"broadphase", "sorted_hash_grid"}, {"empty", ""}};
    return meta;
}

bool same_bytes(const Attribute& a, const Attribute& b) {
    return a.byte_size() == b.byte_size() &&
           (a.byte_size() == 0 || std::memcmp(a.bytes(), b.bytes(), a.byte_size()) == 0);
}

void expect_same_attribute(const Attribute& a, const Attribute& b, const std::string& where) {
    EXPECT_EQ(a.name(), b.name()) << where;
    EXPECT_EQ(a.type(), b.type()) << where;
    EXPECT_EQ(a.flags(), b.flags()) << where;
    EXPECT_EQ(a.default_value(), b.default_value()) << where;
    EXPECT_EQ(a.size(), b.size()) << where;
    EXPECT_TRUE(same_bytes(a, b)) << where << ": bytes differ";
    EXPECT_FALSE(b.is_view()) << where;
    ASSERT_EQ(a.has_initial(), b.has_initial()) << where;
    if (a.has_initial()) {
        Attribute ia = a.deep_copy();
        Attribute ib = b.deep_copy();
        ia.reset_to_initial();
        ib.reset_to_initial();
        EXPECT_TRUE(same_bytes(ia, ib)) << where << ": initial bytes differ";
    }
}

void expect_same_group(const ObjectGroup& a, const ObjectGroup& b, const std::string& where) {
    EXPECT_EQ(a.name(), b.name()) << where;
    EXPECT_EQ(a.type(), b.type()) << where;
    ASSERT_EQ(a.size(), b.size()) << where;
    ASSERT_EQ(a.attribute_names(), b.attribute_names()) << where;
    EXPECT_EQ(a.has_initial(), b.has_initial()) << where;
    std::vector<const Attribute*> as, bs;
    for (const Attribute& x : a.attributes()) {
        as.push_back(&x);
    }
    for (const Attribute& x : b.attributes()) {
        bs.push_back(&x);
    }
    for (std::size_t i = 0; i < as.size(); ++i) {
        expect_same_attribute(*as[i], *bs[i], where + "." + as[i]->name());
        for (std::size_t j = 0; j < i; ++j) {
            EXPECT_EQ(as[i]->mutex() == as[j]->mutex(), bs[i]->mutex() == bs[j]->mutex())
                << where << ": mutex sharing of " << as[i]->name() << " and " << as[j]->name();
        }
    }
    if (a.has_initial()) {
        ObjectGroup ra = a.deep_copy();
        ObjectGroup rb = b.deep_copy();
        ra.reset_to_initial();
        rb.reset_to_initial();
        ASSERT_EQ(ra.size(), rb.size()) << where << ": initial size";
        auto ib = rb.attributes().begin();
        for (const Attribute& x : ra.attributes()) {
            EXPECT_TRUE(same_bytes(x, *ib)) << where << "." << x.name() << ": initial state";
            ++ib;
        }
    }
}

void expect_same_state(const DataSets& a, const DataSets& b) {
    ASSERT_EQ(a.names(), b.names());
    EXPECT_EQ(a.active_index(), b.active_index());
    auto set_b = b.all().begin();
    for (const DataSet& set_a : a.all()) {
        const DataSet& other = *set_b++;
        const std::string& where = set_a.name();
        ASSERT_EQ(set_a.parameters().names(), other.parameters().names()) << where;
        for (const std::string& name : set_a.parameters().names()) {
            expect_same_attribute(set_a.parameters().get(name), other.parameters().get(name),
                                  where + ": parameter " + name);
        }
        expect_same_group(set_a.materials(), other.materials(), where + ": materials");
        ASSERT_EQ(set_a.group_names(), other.group_names()) << where;
        for (const std::string& name : set_a.group_names()) {
            expect_same_group(set_a.group(name), other.group(name), where + ": " + name);
        }
    }
}

Checkpoint load_bytes(const std::vector<std::byte>& bytes) {
    return deserialize_checkpoint(bytes, "state.ckp");
}

std::string error_of(const std::vector<std::byte>& bytes) {
    try {
        load_bytes(bytes);
    } catch (const Error& error) {
        return error.what();
    }
    return "(no error)";
}

// ---- round trips ----

TEST(Checkpoint, RoundTripRestoresEveryByte) {
    const DataSets state = make_state();
    const CheckpointMeta meta = make_meta();
    const Checkpoint restored = load_bytes(serialize_checkpoint(state, meta));
    expect_same_state(state, restored.data_sets);
    EXPECT_EQ(restored.meta, meta);
    EXPECT_EQ(restored.data_sets.active().name(), "lab");
    // The padding bytes and the NaN payload came back too.
    const Attribute& extent = restored.data_sets.get("lab").group("boxes").attribute("extent");
    EXPECT_EQ(std::to_integer<int>(extent.bytes()[12]), 0xab);
    std::uint32_t bits = 0;
    std::memcpy(&bits, extent.bytes() + std::size_t{48}, 4);
    EXPECT_EQ(bits, 0x7fc01234u);
}

TEST(Checkpoint, SavingTwiceGivesTheSameBytes) {
    const DataSets state = make_state();
    const auto first = serialize_checkpoint(state, make_meta());
    const Checkpoint restored = load_bytes(first);
    EXPECT_EQ(serialize_checkpoint(restored.data_sets, restored.meta), first);
}

TEST(Checkpoint, RestoredDataSetsResetToTheirInitialState) {
    const DataSets state = make_state();
    Checkpoint restored = load_bytes(serialize_checkpoint(state, make_meta()));
    DataSet& lab = restored.data_sets.get("lab");
    ObjectGroup& boxes = lab.group("boxes");
    EXPECT_EQ(boxes.size(), 6u);
    EXPECT_EQ(lab.parameters().as<float>("time_step"), 0.02f);
    // "empty" was added after capture_initial, so the whole set cannot reset; the group can.
    boxes.reset_to_initial();
    EXPECT_EQ(boxes.size(), 4u);
    EXPECT_EQ(boxes.attribute("id").at<std::int32_t>(0), -1);
    lab.parameters().reset_to_initial();
    EXPECT_EQ(lab.parameters().as<float>("time_step"), 0.01f);
    // The DEM set: the sphere added after capture disappears on reset.
    DataSet& pour = restored.data_sets.get("pour");
    EXPECT_EQ(pour.group("spheres").size(), 4u);
    pour.reset_to_initial();
    EXPECT_EQ(pour.group("spheres").size(), 3u);
}

TEST(Checkpoint, SharedMutexesAndViewsOfTheDemLayout) {
    const DataSets state = make_state();
    const Checkpoint restored = load_bytes(serialize_checkpoint(state, {}));
    const ObjectGroup& spheres = restored.data_sets.get("pour").group("spheres");
    EXPECT_EQ(spheres.attribute("position").mutex(), spheres.attribute("position_low").mutex());
    EXPECT_NE(spheres.attribute("position").mutex(), spheres.attribute("velocity").mutex());
    // Views are rebuilt on demand from the base attributes.
    EXPECT_EQ(spheres.attribute("velocity.y").at<float>(0), static_cast<float>(-1.0 / 3.0));
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        EXPECT_EQ(dem::centre(spheres, i), dem::centre(state.get("pour").group("spheres"), i));
    }
}

TEST(Checkpoint, RestoredAttributesAreFullyDirtyAndHaveNoDeviceBuffers) {
    DataSets state = make_state();
    state.get("pour").group("spheres").attribute("velocity").set_simulation_buffer(BufferId{3});
    const Checkpoint restored = load_bytes(serialize_checkpoint(state, {}));
    const Attribute& velocity =
        restored.data_sets.get("pour").group("spheres").attribute("velocity");
    EXPECT_EQ(velocity.dirty(), (DirtyRange{0, 4}));
    EXPECT_EQ(velocity.simulation_buffer(), kNoBuffer);
}

TEST(Checkpoint, EmptyStateRoundTrips) {
    const DataSets none;
    const Checkpoint restored = load_bytes(serialize_checkpoint(none, {}));
    EXPECT_EQ(restored.data_sets.size(), 0u);
    EXPECT_EQ(restored.meta, CheckpointMeta{});
}

TEST(Checkpoint, SaveReplacesAtomicallyAndLoads) {
    TemporaryDirectory dir("checkpoint_file");
    const auto path = dir / "state.ckp";
    DataSets state = make_state();
    save_checkpoint(path, state, make_meta());
    state.get("pour").group("spheres").attribute("velocity").set(0, Value{Float3{7, 7, 7}});
    CheckpointMeta later = make_meta();
    later.step += 1;
    save_checkpoint(path, state, later);
    const Checkpoint restored = load_checkpoint(path);
    expect_same_state(state, restored.data_sets);
    EXPECT_EQ(restored.meta.step, later.step);
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        ++files;
    }
    EXPECT_EQ(files, 1u);  // no temporaries
    // A failed save (here: the folder does not exist) leaves nothing half-written.
    EXPECT_THAT([&] { save_checkpoint(dir / "missing/state.ckp", state, later); },
                ThrowsMessage<Error>(HasSubstr("missing/state.ckp")));
    EXPECT_THAT([&] { load_checkpoint(dir / "nothing.ckp"); },
                ThrowsMessage<Error>(AllOf(HasSubstr("nothing.ckp"), HasSubstr("no such file"))));
}

// ---- refusing damaged or foreign files ----

TEST(CheckpointErrors, ATruncatedFileIsRefusedAtEveryLength) {
    const auto bytes = serialize_checkpoint(make_state(), make_meta());
    ASSERT_GT(bytes.size(), 1000u);
    for (std::size_t length = 0; length < bytes.size(); ++length) {
        const std::vector<std::byte> cut(bytes.begin(),
                                         bytes.begin() + static_cast<std::ptrdiff_t>(length));
        const std::string message = error_of(cut);
        if (length == 0) {
            EXPECT_THAT(message, HasSubstr("not a viper checkpoint")) << length;
        } else {
            EXPECT_THAT(message, StartsWith("state.ckp: truncated: expected ")) << length;
        }
    }
}

TEST(CheckpointErrors, TruncationNamesWhatIsMissing) {
    DataSets sets;
    sets.add(test::make_spheres());
    const auto bytes = serialize_checkpoint(sets, {});
    // Cut inside the spheres' velocity bytes: find them after the attribute's name (which
    // follows position_low; the parameter boundary_velocity comes earlier).
    const std::string text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    const auto name = text.find("velocity", text.find("position_low"));
    ASSERT_NE(name, std::string::npos);
    // name, u8 type, u8 flags, 16 default, u32 leader, u64 count, u64 byte count, then bytes.
    const std::size_t data = name + 8 + 1 + 1 + 16 + 4 + 8 + 8;
    const std::vector<std::byte> cut(bytes.begin(),
                                     bytes.begin() + static_cast<std::ptrdiff_t>(data + 10));
    EXPECT_EQ(error_of(cut),
              "state.ckp: truncated: expected 48 bytes of attribute 'spheres.velocity' of data "
              "set 'pour', found 10 (the file has " +
                  std::to_string(data + 10 - kCheckpointHeaderSize) + " of " +
                  std::to_string(bytes.size() - kCheckpointHeaderSize) + " payload bytes)");
}

// The header's checksum for `bytes` after an edit: what a hostile writer would do, so that a
// damaged value reaches the payload checks (FNV-1a 64, the format's checksum).
void reseal(std::vector<std::byte>& bytes) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (std::size_t i = kCheckpointHeaderSize; i < bytes.size(); ++i) {
        hash = (hash ^ std::to_integer<std::uint64_t>(bytes[i])) * 0x100000001b3ULL;
    }
    std::memcpy(bytes.data() + 24, &hash, sizeof hash);
}

TEST(CheckpointErrors, GroupSizesNoAttributeHoldsAreRefusedBeforeAllocating) {
    // A found-by-fuzzing case: the initial size of a group is a u64 of its own, and restoring
    // added that many objects (2^40: an allocation beyond the machine; 4 M: seconds of work).
    DataSets sets;
    sets.add(test::make_spheres());
    sets.get("pour").capture_initial();
    const auto bytes = serialize_checkpoint(sets, {});
    const std::string text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    // u32 length, "spheres", u8 object type, u64 size, u8 initial flag, u64 initial size.
    const auto name = text.find(std::string("\x07\0\0\0spheres", 11));
    ASSERT_NE(name, std::string::npos);
    const std::size_t initial_size = name + 4 + 7 + 1 + 8 + 1;
    for (const std::uint64_t absurd : {std::uint64_t{1} << 40, std::uint64_t{4194305}}) {
        auto damaged = bytes;
        std::memcpy(damaged.data() + initial_size, &absurd, sizeof absurd);
        reseal(damaged);
        EXPECT_THAT(
            error_of(damaged),
            HasSubstr("state.ckp: corrupted checkpoint: group 'spheres' of data set "
                      "'pour' has an initial size of " +
                      std::to_string(absurd) + " objects but its attributes hold at most 3"));
    }
}

TEST(CheckpointErrors, EveryFlippedByteIsRefused) {
    const auto bytes = serialize_checkpoint(make_state(), make_meta());
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        auto damaged = bytes;
        damaged[i] ^= std::byte{0x10};
        const std::string message = error_of(damaged);
        EXPECT_THAT(message, StartsWith("state.ckp: ")) << i;
        if (i >= kCheckpointHeaderSize) {
            EXPECT_THAT(message, HasSubstr("checksum mismatch")) << i;
        } else if (i < 8) {
            EXPECT_THAT(message, HasSubstr("not a viper checkpoint")) << i;
        } else {
            EXPECT_NE(message, "(no error)") << i;
        }
    }
}

TEST(CheckpointErrors, ForeignFilesNewerVersionsAndOtherByteOrders) {
    const std::string text = "{ \"version\": 1 } is a scene, not a checkpoint";
    std::vector<std::byte> foreign(text.size());
    std::memcpy(foreign.data(), text.data(), text.size());
    EXPECT_EQ(error_of(foreign),
              "state.ckp: not a viper checkpoint (it does not start with \"VIPERCKP\")");

    auto newer = serialize_checkpoint(make_state(), {});
    const std::uint32_t version = 2;
    std::memcpy(newer.data() + 8, &version, 4);
    EXPECT_EQ(error_of(newer),
              "state.ckp: version 2 is newer than this viper (1); load it with a newer viper");

    auto swapped = serialize_checkpoint(make_state(), {});
    const std::uint32_t marker = 0x04030201;
    std::memcpy(swapped.data() + 12, &marker, 4);
    EXPECT_THAT(error_of(swapped), HasSubstr("other byte order"));

    auto longer = serialize_checkpoint(make_state(), {});
    longer.push_back(std::byte{0});
    EXPECT_THAT(error_of(longer), HasSubstr("1 unexpected bytes after the payload"));
}

// ---- values: a valid checksum does not make a state possible (validate_checkpoint) ----

// What validate_checkpoint says of `sets` written and read back (a checksummed, well-formed
// file), or "(no error)".
std::string validation_error(const DataSets& sets, const CheckpointMeta& meta) {
    const Checkpoint checkpoint = load_bytes(serialize_checkpoint(sets, meta));
    try {
        validate_checkpoint(checkpoint, "state.ckp");
    } catch (const Error& error) {
        return error.what();
    }
    return "(no error)";
}

CheckpointMeta meta_of(const char* simulator) {
    CheckpointMeta meta;
    meta.step = 1000;
    meta.time = 0.1;
    meta.values = {{kMetaSimulator, simulator}};
    return meta;
}

// make_spheres (3 spheres, 2 materials, 6 box walls) with one thing damaged.
std::string dem_error(const std::function<void(DataSet&)>& damage,
                      CheckpointMeta meta = meta_of("dem")) {
    DataSets sets;
    damage(sets.add(test::make_spheres()));
    return validation_error(sets, meta);
}

DataSets small_tank() {
    DataSets sets;
    auto& set = sets.add("tank");
    sph::make_sph_data_set(set, sph::fluid_for_spacing(0.01, 20.0));
    sph::add_lattice_block(set, {0, 0, 0}, {0.03, 0.03, 0.03}, 0.01);  // 27 particles
    return sets;
}

TEST(CheckpointValues, ValidDemAndSphStatesAreAccepted) {
    EXPECT_EQ(dem_error([](DataSet&) {}), "(no error)");
    EXPECT_EQ(validation_error(small_tank(), meta_of("sph")), "(no error)");
}

TEST(CheckpointValues, ImpossibleDemValuesAreRefusedNamingTheAttributeAndElement) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const auto sphere = [](DataSet& set, const char* attribute, std::size_t i, Value value) {
        set.group(dem::kSpheres).attribute(attribute).set(i, value);
    };
    EXPECT_EQ(dem_error([](DataSet& set) { set.parameters().set("dt", 0.f); }),
              "state.ckp: data set 'pour', parameters, attribute 'dt': must be > 0 (got 0)");
    EXPECT_EQ(dem_error([&](DataSet& set) { set.parameters().set("dt", nan); }),
              "state.ckp: data set 'pour', parameters, attribute 'dt': must be > 0 (got nan)");
    EXPECT_EQ(dem_error([&](DataSet& set) { sphere(set, "radius", 1, -0.5f); }),
              "state.ckp: data set 'pour', group 'spheres', attribute 'radius', element 1: must "
              "be > 0 (got -0.5)");
    EXPECT_EQ(dem_error([&](DataSet& set) { sphere(set, "radius", 2, 0.f); }),
              "state.ckp: data set 'pour', group 'spheres', attribute 'radius', element 2: must "
              "be > 0 (got 0)");
    EXPECT_EQ(dem_error([&](DataSet& set) { sphere(set, "mass", 0, -1.f); }),
              "state.ckp: data set 'pour', group 'spheres', attribute 'mass', element 0: must be "
              "> 0 (got -1)");
    EXPECT_EQ(dem_error([&](DataSet& set) {
                  sphere(set, "position", 0, Float3{inf, 2000, -0.1f});
              }),
              "state.ckp: data set 'pour', group 'spheres', attribute 'position', element 0: must "
              "be finite (got [inf, 2000, -0.1]) (position + position_low)");
    EXPECT_EQ(dem_error([&](DataSet& set) {
                  sphere(set, "velocity", 2, Float3{0, nan, 0});
              }),
              "state.ckp: data set 'pour', group 'spheres', attribute 'velocity', element 2: must "
              "be finite (got [0, nan, 0])");
    EXPECT_EQ(dem_error([&](DataSet& set) { sphere(set, "material", 1, std::uint32_t{7}); }),
              "state.ckp: data set 'pour', group 'spheres', attribute 'material', element 1: "
              "material 7 does not exist (2 materials)");
    EXPECT_EQ(dem_error([](DataSet& set) {
                  set.group(dem::kWalls).attribute("material").set(4, Value{std::uint32_t{2}});
              }),
              "state.ckp: data set 'pour', group 'walls', attribute 'material', element 4: "
              "material 2 does not exist (2 materials)");
    EXPECT_EQ(dem_error([](DataSet& set) { set.materials().attribute("density").set(1, -1.f); }),
              "state.ckp: data set 'pour', group 'materials', attribute 'density', element 1: "
              "must be > 0 (got -1)");
}

TEST(CheckpointValues, ImpossibleLabSphereObjectsAreRefusedNamingTheObject) {
    // make_spheres plus a wedge, a sink and the double-sphere boundary, all valid; then one
    // value each that add_wedge, add_sink or set_double_sphere_boundary would have refused.
    const auto with_objects = [](DataSet& set) {
        labsphere::add_wedge(set, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1});
        labsphere::add_sink(set, {{1000, 2000, 0}, 0.5, 1.0, 2.0});
        labsphere::set_double_sphere_boundary(set, {{1000, 2000, 0}, 0, 50, 0});
    };
    const auto damaged = [&](const std::function<void(DataSet&)>& damage) {
        return dem_error([&](DataSet& set) {
            with_objects(set);
            damage(set);
        });
    };
    EXPECT_EQ(damaged([](DataSet&) {}), "(no error)");
    EXPECT_EQ(damaged([](DataSet& set) {
                  set.group(labsphere::kSinks).attribute("radius").set(0, Value{-1.f});
              }),
              "state.ckp: data set 'pour': group 'sinks': sink 0: radius must be > 0");
    EXPECT_EQ(damaged([](DataSet& set) {
                  set.group(labsphere::kWedges).attribute("corner_c").set(0, Float3{2, 0, 0});
              }),
              "state.ckp: data set 'pour': group 'wedges': wedge 0: corners are collinear "
              "(degenerate triangle)");
    EXPECT_EQ(damaged([](DataSet& set) {
                  set.group(labsphere::kWedges).attribute("normal").set(0, Float3{1, 0, 0});
              }),
              "state.ckp: data set 'pour': group 'wedges': wedge 0: normal is not the unit "
              "normal of its corners");
    EXPECT_EQ(damaged([](DataSet& set) {
                  set.group(labsphere::kWedges).attribute("material").set(0, std::uint32_t{5});
              }),
              "state.ckp: data set 'pour': group 'wedges': wedge 0: material 5 does not exist "
              "(2 materials)");
    EXPECT_EQ(
        damaged([](DataSet& set) { set.parameters().set(labsphere::kBoundaryOuter, Value{-3.f}); }),
        "state.ckp: data set 'pour': double-sphere boundary: radii must satisfy 0 <= "
        "inner_radius < outer_radius (got 0.000000, -3.000000)");
    EXPECT_EQ(damaged([](DataSet& set) {
                  set.group(dem::kSpheres).attribute(labsphere::kCaptured).set(2, std::uint32_t{4});
              }),
              "state.ckp: data set 'pour': group 'spheres': element 2: captured 4 names sink 3 "
              "of 1");
}

TEST(CheckpointValues, ImpossibleStepCountsAndTimesAreRefused) {
    auto meta = meta_of("dem");
    meta.step = std::numeric_limits<std::uint64_t>::max() - 3;  // "near 2^64": a forged counter
    EXPECT_EQ(dem_error([](DataSet&) {}, meta),
              "state.ckp: meta: step 18446744073709551612 is beyond 2^53, which no run reaches (a "
              "damaged or forged checkpoint)");
    meta = meta_of("dem");
    meta.time = std::nan("");
    EXPECT_THAT(dem_error([](DataSet&) {}, meta),
                StartsWith("state.ckp: meta: time must be finite and >= 0 (got "));
    meta.time = -1;
    EXPECT_THAT(dem_error([](DataSet&) {}, meta),
                StartsWith("state.ckp: meta: time must be finite and >= 0 (got -1"));
    meta = meta_of("lbm");
    EXPECT_EQ(dem_error([](DataSet&) {}, meta),
              "state.ckp: meta: simulator 'lbm' is none this viper knows (dem, sph)");
}

TEST(CheckpointValues, ImpossibleSphValuesAreRefusedNamingTheAttributeAndElement) {
    auto sets = small_tank();
    sets.active().parameters().set("dt", -1e-3f);
    EXPECT_EQ(validation_error(sets, meta_of("sph")),
              "state.ckp: data set 'tank', parameters: SPH parameter 'dt' must be > 0 (got "
              "-0.001000)");
    sets = small_tank();
    sets.active()
        .group(sph::kFluid)
        .attribute("velocity")
        .set(26, Value{Float3{0, 0, -std::numeric_limits<float>::infinity()}});
    EXPECT_EQ(validation_error(sets, meta_of("sph")),
              "state.ckp: data set 'tank', group 'fluid', attribute 'velocity', element 26: must "
              "be finite (got [0, 0, -inf])");
    sets = small_tank();
    sets.active().group(sph::kFluid).attribute("density").set(3, Value{std::nanf("")});
    EXPECT_EQ(validation_error(sets, meta_of("sph")),
              "state.ckp: data set 'tank', group 'fluid', attribute 'density', element 3: must "
              "be finite (got [nan])");
}

// The scene identity a run records: the same content gives the same hash, any change another.
TEST(CheckpointValues, TheSceneContentHashFollowsTheContent) {
    DataSets a, b, c;
    a.add(test::make_spheres());
    b.add(test::make_spheres());
    c.add(test::make_spheres());
    c.active().group(dem::kSpheres).attribute("radius").set(0, Value{0.51f});
    EXPECT_EQ(scene_content_hash(a), scene_content_hash(b));
    EXPECT_NE(scene_content_hash(a), scene_content_hash(c));
    EXPECT_THAT(scene_content_hash(a), ::testing::MatchesRegex("0x[0-9a-f]{16}"));
}

}  // namespace
}  // namespace viper::output

// data_set_test.cpp — data sets (parameters, materials, groups) and switching between several
// of them at run time (thesis §2.3, §6.6).
#include "libcompute/runtime/data/data_set.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "runtime/data/element_samples.hpp"

namespace viper {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A set with a time step, two materials (densities 1000 and 2500), two spheres using material 1
// and one plane.
void fill(DataSet& set) {
    set.parameters().add("time_step", Value{0.01f});
    ObjectGroup& materials = set.materials();
    materials.add_attribute("density", ElementType::Float, Value{1000.0f});
    materials.add_objects(2);
    materials.attribute("density").set(1, Value{2500.0f});
    ObjectGroup& spheres = set.add_group("spheres", ObjectType::Sphere, 2);
    spheres.add_attribute("radius", ElementType::Float, Value{0.5f});
    spheres.add_attribute("material", ElementType::UInt, Value{std::uint32_t{1}});
    ObjectGroup& walls = set.add_group("walls", ObjectType::Plane, 1);
    walls.add_attribute("normal", ElementType::Float3, (Value{Float3{0, 1, 0}}));
    set.clear_dirty();
}

// Checks that every attribute of the set, parameters and materials included, is fully dirty.
void expect_all_dirty(const DataSet& set) {
    for (const Attribute& parameter : set.parameters().all()) {
        EXPECT_EQ(parameter.dirty(), (DirtyRange{0, 1})) << parameter.name();
    }
    for (const Attribute& attribute : set.materials().attributes()) {
        EXPECT_EQ(attribute.dirty(), (DirtyRange{0, set.materials().size()})) << attribute.name();
    }
    for (const ObjectGroup& group : set.groups()) {
        for (const Attribute& attribute : group.attributes()) {
            EXPECT_EQ(attribute.dirty(), (DirtyRange{0, group.size()}))
                << group.name() << "." << attribute.name();
        }
    }
}

void expect_all_clean(const DataSet& set) {
    for (const Attribute& parameter : set.parameters().all()) {
        EXPECT_TRUE(parameter.dirty().empty()) << parameter.name();
    }
    for (const Attribute& attribute : set.materials().attributes()) {
        EXPECT_TRUE(attribute.dirty().empty()) << attribute.name();
    }
    for (const ObjectGroup& group : set.groups()) {
        for (const Attribute& attribute : group.attributes()) {
            EXPECT_TRUE(attribute.dirty().empty()) << group.name() << "." << attribute.name();
        }
    }
}

// ---- DataSet ----

TEST(DataSet, StartsWithAnEmptyMaterialGroupAndNoParameters) {
    const DataSet set("lab");
    EXPECT_EQ(set.name(), "lab");
    EXPECT_EQ(set.materials().name(), "materials");
    EXPECT_EQ(set.materials().type(), ObjectType::Material);
    EXPECT_EQ(set.materials().size(), 0u);
    EXPECT_EQ(set.parameters().size(), 0u);
    EXPECT_TRUE(set.group_names().empty());
}

TEST(DataSet, GroupsAreFoundByNameAndStayPut) {
    DataSet set("lab");
    ObjectGroup& spheres = set.add_group("spheres", ObjectType::Sphere, 4);
    for (int i = 0; i < 32; ++i) {
        set.add_group("boxes" + std::to_string(i), ObjectType::Box);
    }
    EXPECT_EQ(&set.group("spheres"), &spheres);
    EXPECT_EQ(spheres.size(), 4u);
    EXPECT_TRUE(set.has_group("boxes31"));
    EXPECT_FALSE(set.has_group("capsules"));
    EXPECT_FALSE(set.has_group("materials"));  // reached through materials()
}

TEST(DataSet, GroupNamesAreUniqueAndMaterialsIsTaken) {
    DataSet set("lab");
    fill(set);
    EXPECT_THAT([&] { set.add_group("spheres", ObjectType::Capsule); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'lab'"), HasSubstr("'spheres'"),
                                           HasSubstr("already exists"))));
    EXPECT_THAT([&] { set.add_group("materials", ObjectType::Material); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'lab'"), HasSubstr("materials()"))));
}

TEST(DataSet, UnknownGroupsNameTheSetAndListItsGroups) {
    DataSet set("lab");
    fill(set);
    EXPECT_THAT([&] { set.group("capsules"); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'lab'"), HasSubstr("'capsules'"),
                                           HasSubstr("spheres, walls"))));
}

TEST(DataSet, IteratesGroupsInInsertionOrderAndFiltersByType) {
    DataSet set("lab");
    fill(set);
    set.add_group("floor", ObjectType::Plane);
    std::vector<std::string> names;
    for (const ObjectGroup& group : set.groups()) {
        names.push_back(group.name());
    }
    EXPECT_THAT(names, ElementsAre("spheres", "walls", "floor"));
    const auto planes = set.groups_of_type(ObjectType::Plane);
    ASSERT_EQ(planes.size(), 2u);
    EXPECT_EQ(planes[0], &set.group("walls"));
    EXPECT_EQ(planes[1], &set.group("floor"));
    EXPECT_TRUE(set.groups_of_type(ObjectType::Wedge).empty());
}

TEST(DataSet, BodiesReferToMaterialsByIndex) {
    DataSet set("lab");
    fill(set);
    const ObjectGroup& spheres = set.group("spheres");
    const auto material = spheres.attribute("material").at<std::uint32_t>(1);
    EXPECT_EQ(set.materials().attribute("density").get(material), Value{2500.0f});
}

TEST(DataSet, ResetToInitialRestoresParametersMaterialsAndGroups) {
    DataSet set("lab");
    fill(set);
    set.capture_initial();
    set.parameters().apply("time_step", Op::Mul, Value{std::int32_t{2}});
    set.materials().clone_object(1);
    set.group("spheres").remove_object(0);
    set.group("walls").attribute("normal.y").set(0, Value{-1.0f});
    set.clear_dirty();

    set.reset_to_initial();
    EXPECT_EQ(set.parameters().as<float>("time_step"), 0.01f);
    EXPECT_EQ(set.materials().size(), 2u);
    EXPECT_EQ(set.group("spheres").size(), 2u);
    EXPECT_EQ(set.group("walls").attribute("normal").get(0), (Value{Float3{0, 1, 0}}));
    expect_all_dirty(set);
}

TEST(DataSet, ResetToInitialWithoutCaptureNamesTheSetAndChangesNothing) {
    DataSet set("lab");
    fill(set);
    set.capture_initial();
    set.add_group("sinks", ObjectType::Sink, 1);
    set.parameters().set("time_step", Value{1.0f});
    EXPECT_THAT([&] { set.reset_to_initial(); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'lab'"), HasSubstr("'sinks'"))));
    EXPECT_EQ(set.parameters().as<float>("time_step"), 1.0f);

    DataSet fresh("fresh");
    EXPECT_THAT([&] { fresh.reset_to_initial(); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'fresh'"), HasSubstr("capture_initial"))));
}

TEST(DataSet, MarkAllDirtyCoversParametersMaterialsAndGroups) {
    DataSet set("lab");
    fill(set);
    expect_all_clean(set);
    set.mark_all_dirty();
    expect_all_dirty(set);
}

TEST(DataSet, DeepCopyIsAnIndependentSetUnderANewName) {
    DataSet set("lab");
    fill(set);
    DataSet copy = set.deep_copy("lab, heavy");
    EXPECT_EQ(copy.name(), "lab, heavy");
    copy.materials().attribute("density").apply(Op::Mul, Value{std::int32_t{2}}, 0, 2);
    copy.group("spheres").add_objects(1);
    copy.parameters().set("time_step", Value{0.02f});
    EXPECT_EQ(set.materials().attribute("density").get(0), Value{1000.0f});
    EXPECT_EQ(copy.materials().attribute("density").get(0), Value{2000.0f});
    EXPECT_EQ(set.group("spheres").size(), 2u);
    EXPECT_EQ(copy.group("spheres").size(), 3u);
    EXPECT_EQ(set.parameters().as<float>("time_step"), 0.01f);
    EXPECT_THAT(copy.group_names(), ElementsAre("spheres", "walls"));
}

// ---- DataSets ----

TEST(DataSets, TheFirstAddedSetIsActive) {
    DataSets sets;
    EXPECT_THAT([&] { sets.active(); }, ThrowsMessage<Error>(HasSubstr("no data set")));
    sets.add("dry");
    sets.add("wet");
    EXPECT_EQ(sets.size(), 2u);
    EXPECT_EQ(sets.active_index(), 0u);
    EXPECT_EQ(sets.active().name(), "dry");
    EXPECT_THAT(sets.names(), ElementsAre("dry", "wet"));
}

TEST(DataSets, NamesAreUniqueAndUnknownNamesListTheKnownSets) {
    DataSets sets;
    sets.add("dry");
    sets.add("wet");
    EXPECT_THAT([&] { sets.add("dry"); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'dry'"), HasSubstr("already exists"))));
    EXPECT_THAT([&] { sets.get("icy"); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'icy'"), HasSubstr("dry, wet"))));
    EXPECT_THAT([&] { sets.switch_to("icy"); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'icy'"), HasSubstr("dry, wet"))));
    EXPECT_THAT([&] { sets.switch_to(std::size_t{2}); },
                ThrowsMessage<Error>(AllOf(HasSubstr("index 2"), HasSubstr("dry, wet"))));
    EXPECT_EQ(sets.active_index(), 0u);
}

TEST(DataSets, SwitchingMarksEveryAttributeOfTheNewSetDirty) {
    DataSets sets;
    fill(sets.add("dry"));
    fill(sets.add("wet"));
    DataSet& wet = sets.switch_to("wet");
    EXPECT_EQ(&wet, &sets.get("wet"));
    EXPECT_EQ(sets.active_index(), 1u);
    EXPECT_EQ(&sets.active(), &wet);
    expect_all_dirty(wet);
    expect_all_clean(sets.get("dry"));

    wet.clear_dirty();
    sets.switch_to(std::size_t{0});
    EXPECT_EQ(sets.active().name(), "dry");
    expect_all_dirty(sets.get("dry"));
    expect_all_clean(wet);
}

TEST(DataSets, ResetActiveRestoresTheInitialStateAndMarksItDirty) {
    DataSets sets;
    fill(sets.add("dry"));
    fill(sets.add("wet"));
    sets.get("wet").capture_initial();
    sets.switch_to("wet");
    sets.active().group("spheres").add_objects(5);
    sets.active().parameters().set("time_step", Value{0.5f});
    sets.active().clear_dirty();

    sets.reset_active();
    EXPECT_EQ(sets.active().group("spheres").size(), 2u);
    EXPECT_EQ(sets.active().parameters().as<float>("time_step"), 0.01f);
    expect_all_dirty(sets.active());
    EXPECT_THROW(sets.switch_to("dry").reset_to_initial(), Error);  // dry was never captured
}

TEST(DataSets, TakeADeepCopyOfAnotherSet) {
    DataSets sets;
    fill(sets.add("dry"));
    DataSet& copy = sets.add(sets.get("dry").deep_copy("dry, copy"));
    EXPECT_EQ(&sets.get("dry, copy"), &copy);
    EXPECT_EQ(copy.group("spheres").size(), 2u);
    std::vector<std::string> names;
    for (const DataSet& set : sets.all()) {
        names.push_back(set.name());
    }
    EXPECT_THAT(names, ElementsAre("dry", "dry, copy"));
    EXPECT_EQ(&sets.get(std::size_t{1}), &copy);
}

}  // namespace
}  // namespace viper

// object_group_test.cpp — object groups: attributes by name, views, group-wide element
// operations, resets and shared locks (thesis §2.3, §6.6).
#include "libcompute/runtime/data/object_group.hpp"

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

// Three spheres: radius r_i = i + 1, position (10 i, 0, 0), id i, force default (0, 0, 0).
ObjectGroup make_spheres() {
    ObjectGroup spheres("spheres", ObjectType::Sphere, 3);
    Attribute& radius = spheres.add_attribute("radius", ElementType::Float, Value{1.0f});
    Attribute& position = spheres.add_attribute("position", ElementType::Float3, Value{Float3{}},
                                                BufferFlags::Simulation);
    Attribute& id = spheres.add_attribute("id", ElementType::UInt, Value{std::uint32_t{0}});
    spheres.add_attribute("force", ElementType::Float3, (Value{Float3{}}));
    for (std::uint32_t i = 0; i < 3; ++i) {
        radius.set(i, Value{static_cast<float>(i + 1)});
        position.set(i, (Value{Float3{10.0f * static_cast<float>(i), 0, 0}}));
        id.set(i, Value{i});
    }
    spheres.clear_dirty();
    return spheres;
}

std::vector<std::uint32_t> ids(const ObjectGroup& group) {
    const auto values = group.attribute("id").values<std::uint32_t>();
    return {values.begin(), values.end()};
}

std::vector<float> radii(const ObjectGroup& group) {
    const auto values = group.attribute("radius").values<float>();
    return {values.begin(), values.end()};
}

// ---- object types ----

TEST(ObjectType, NamesRoundTripIgnoringCase) {
    EXPECT_EQ(to_string(ObjectType::SphParticle), "sph_particle");
    EXPECT_EQ(to_string(ObjectType::LbmCell), "lbm_cell");
    for (ObjectType type :
         {ObjectType::Sphere, ObjectType::Box, ObjectType::Capsule, ObjectType::Cylinder,
          ObjectType::Plane, ObjectType::Wedge, ObjectType::Sink, ObjectType::SphParticle,
          ObjectType::LbmCell, ObjectType::Material, ObjectType::Custom}) {
        EXPECT_EQ(object_type_from_string(to_string(type)), type);
    }
    EXPECT_EQ(object_type_from_string("Capsule"), ObjectType::Capsule);
    EXPECT_EQ(object_type_from_string("SPH_PARTICLE"), ObjectType::SphParticle);
}

TEST(ObjectType, UnknownNamesListTheValidOnes) {
    EXPECT_THAT([] { object_type_from_string("spheroid"); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'spheroid'"), HasSubstr("sphere, box"),
                                           HasSubstr("lbm_cell"), HasSubstr("custom"))));
}

// ---- attributes ----

TEST(ObjectGroup, NewAttributesHaveTheGroupSizeAndTheirDefaults) {
    ObjectGroup boxes("boxes", ObjectType::Box, 4);
    EXPECT_EQ(boxes.name(), "boxes");
    EXPECT_EQ(boxes.type(), ObjectType::Box);
    Attribute& extent =
        boxes.add_attribute("extent", ElementType::Float3, (Value{Float3{1, 2, 3}}));
    EXPECT_EQ(extent.size(), 4u);
    EXPECT_EQ(extent.get(3), (Value{Float3{1, 2, 3}}));
    EXPECT_EQ(&boxes.attribute("extent"), &extent);
}

TEST(ObjectGroup, DuplicateOrDottedAttributeNamesAreRejected) {
    ObjectGroup spheres = make_spheres();
    EXPECT_THAT([&] { spheres.add_attribute("radius", ElementType::Float, Value{1.0f}); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'spheres'"), HasSubstr("'radius'"),
                                           HasSubstr("already exists"))));
    EXPECT_THAT([&] { spheres.add_attribute("spin.x", ElementType::Float, Value{1.0f}); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'spheres'"), HasSubstr("'spin.x'"))));
    EXPECT_THROW(spheres.add_attribute("", ElementType::Float, Value{1.0f}), Error);
}

TEST(ObjectGroup, UnknownAttributesNameTheGroupAndListTheAttributes) {
    const ObjectGroup spheres = make_spheres();
    EXPECT_THAT([&] { spheres.attribute("velocity"); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'spheres'"), HasSubstr("'velocity'"),
                                           HasSubstr("radius, position, id, force"))));
    EXPECT_THAT([&] { spheres.attribute("velocity.y"); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'spheres'"), HasSubstr("'velocity.y'"))));
}

TEST(ObjectGroup, DottedNamesResolveToCachedComponentViews) {
    ObjectGroup spheres = make_spheres();
    Attribute& x = spheres.attribute("position.x");
    EXPECT_TRUE(x.is_view());
    EXPECT_EQ(x.name(), "position.x");
    EXPECT_EQ(&spheres.attribute("position.0"), &x);  // digits and letters name one view
    EXPECT_EQ(x.get(2), Value{20.0f});
    x.set(1, Value{-5.0f});
    EXPECT_EQ(spheres.attribute("position").get(1), (Value{Float3{-5, 0, 0}}));
    EXPECT_EQ(spheres.attribute("position").dirty(), (DirtyRange{1, 2}));
    const ObjectGroup& read_only = spheres;
    EXPECT_EQ(&read_only.attribute("position.x"), &x);
}

TEST(ObjectGroup, ComponentsBeyondTheTypeAreUnknown) {
    ObjectGroup spheres = make_spheres();
    EXPECT_FALSE(spheres.has_attribute("position.w"));  // Float3: w is padding
    EXPECT_THAT([&] { spheres.attribute("position.w"); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'spheres'"), HasSubstr("'position'"),
                                           HasSubstr("Float3"), HasSubstr("'w'"))));
    EXPECT_FALSE(spheres.has_attribute("radius.y"));
    EXPECT_TRUE(spheres.has_attribute("radius.x"));
}

TEST(ObjectGroup, HasAttributeKnowsBaseNamesAndViews) {
    const ObjectGroup spheres = make_spheres();
    EXPECT_TRUE(spheres.has_attribute("radius"));
    EXPECT_TRUE(spheres.has_attribute("position.z"));
    EXPECT_TRUE(spheres.has_attribute("position.2"));
    EXPECT_FALSE(spheres.has_attribute("velocity"));
    EXPECT_FALSE(spheres.has_attribute("position.q"));
}

TEST(ObjectGroup, IteratesBaseAttributesInInsertionOrder) {
    ObjectGroup spheres = make_spheres();
    spheres.attribute("position.y");  // views are not listed
    std::vector<std::string> names;
    for (const Attribute& attribute : spheres.attributes()) {
        names.push_back(attribute.name());
    }
    EXPECT_THAT(names, ElementsAre("radius", "position", "id", "force"));
    EXPECT_THAT(spheres.attribute_names(), ElementsAre("radius", "position", "id", "force"));
}

TEST(ObjectGroup, AttributeReferencesStayValidWhileAttributesAreAdded) {
    ObjectGroup spheres("spheres", ObjectType::Sphere, 1);
    Attribute& first = spheres.add_attribute("a0", ElementType::Float, Value{1.0f});
    for (int i = 1; i < 64; ++i) {
        std::string name = "a";
        name += std::to_string(i);  // not "a" + ...: GCC 12 -O3 reports a false -Wrestrict
        spheres.add_attribute(name, ElementType::Float, Value{0.0f});
    }
    EXPECT_EQ(&spheres.attribute("a0"), &first);
    EXPECT_EQ(first.get(0), Value{1.0f});
}

// ---- objects (thesis §6.6) ----

TEST(ObjectGroup, AddObjectsAppendsDefaultsToEveryAttribute) {
    ObjectGroup spheres = make_spheres();
    EXPECT_EQ(spheres.add_objects(2), 3u);
    EXPECT_EQ(spheres.size(), 5u);
    for (const Attribute& attribute : spheres.attributes()) {
        EXPECT_EQ(attribute.size(), 5u) << attribute.name();
        EXPECT_EQ(attribute.dirty(), (DirtyRange{3, 5})) << attribute.name();
    }
    EXPECT_THAT(radii(spheres), ElementsAre(1, 2, 3, 1, 1));
}

TEST(ObjectGroup, RemoveObjectMovesTheLastObjectIntoTheHoleInEveryAttribute) {
    ObjectGroup spheres = make_spheres();
    spheres.remove_object(0);
    EXPECT_EQ(spheres.size(), 2u);
    EXPECT_THAT(ids(spheres), ElementsAre(2u, 1u));
    EXPECT_THAT(radii(spheres), ElementsAre(3, 2));
    EXPECT_EQ(spheres.attribute("position").get(0), (Value{Float3{20, 0, 0}}));
    EXPECT_EQ(spheres.attribute("force").size(), 2u);
}

TEST(ObjectGroup, RemoveObjectsRemovesEachSelectedOnce) {
    ObjectGroup spheres = make_spheres();
    spheres.add_objects(2);  // ids 3 and 4 are default 0: give them their index
    spheres.attribute("id").set(3, Value{std::uint32_t{3}});
    spheres.attribute("id").set(4, Value{std::uint32_t{4}});
    spheres.remove_objects({1, 3, 1});
    EXPECT_EQ(spheres.size(), 3u);
    // Descending: 3 takes the last object (4), then 1 takes the new last object (4 again).
    EXPECT_THAT(ids(spheres), ElementsAre(0u, 4u, 2u));
    EXPECT_EQ(spheres.attribute("radius").size(), 3u);
}

TEST(ObjectGroup, ObjectIndicesOutOfRangeNameTheGroup) {
    ObjectGroup spheres = make_spheres();
    const auto message = ThrowsMessage<Error>(
        AllOf(HasSubstr("'spheres'"), HasSubstr("object index 3"), HasSubstr("size 3")));
    EXPECT_THAT([&] { spheres.remove_object(3); }, message);
    EXPECT_THAT([&] { spheres.remove_objects({0, 3}); }, message);
    EXPECT_THAT([&] { spheres.clone_object(3); }, message);
    EXPECT_THAT([&] { spheres.swap_objects(3, 0); }, message);
    EXPECT_EQ(spheres.size(), 3u);
    EXPECT_THAT(ids(spheres), ElementsAre(0u, 1u, 2u));
}

TEST(ObjectGroup, CloneObjectCopiesEveryAttribute) {
    ObjectGroup spheres = make_spheres();
    EXPECT_EQ(spheres.clone_object(1), 3u);
    EXPECT_EQ(spheres.size(), 4u);
    EXPECT_THAT(ids(spheres), ElementsAre(0u, 1u, 2u, 1u));
    EXPECT_EQ(spheres.attribute("position").get(3), (Value{Float3{10, 0, 0}}));
}

TEST(ObjectGroup, SwapObjectsSwapsEveryAttribute) {
    ObjectGroup spheres = make_spheres();
    spheres.swap_objects(0, 2);
    EXPECT_THAT(ids(spheres), ElementsAre(2u, 1u, 0u));
    EXPECT_THAT(radii(spheres), ElementsAre(3, 2, 1));
    EXPECT_EQ(spheres.attribute("id").dirty(), (DirtyRange{0, 3}));
}

// ---- resets ----

TEST(ObjectGroup, ResetToDefaultResetsOnlyTheNamedAttributes) {
    ObjectGroup spheres = make_spheres();
    spheres.attribute("force").assign(0, 3, (Value{Float3{1, 1, 1}}));
    spheres.attribute("radius").assign(0, 3, Value{7.0f});
    spheres.reset_to_default({"force", "position.x"});
    EXPECT_EQ(spheres.attribute("force").get(2), (Value{Float3{0, 0, 0}}));
    EXPECT_EQ(spheres.attribute("position").get(2), (Value{Float3{0, 0, 0}}));
    EXPECT_THAT(radii(spheres), ElementsAre(7, 7, 7));
}

TEST(ObjectGroup, ResetToDefaultChecksAllNamesBeforeChangingAnything) {
    ObjectGroup spheres = make_spheres();
    spheres.attribute("force").assign(0, 3, (Value{Float3{1, 1, 1}}));
    EXPECT_THAT(
        [&] {
            spheres.reset_to_default({"force", "torque"});
        },
        ThrowsMessage<Error>(AllOf(HasSubstr("'spheres'"), HasSubstr("'torque'"))));
    EXPECT_EQ(spheres.attribute("force").get(0), (Value{Float3{1, 1, 1}}));
}

TEST(ObjectGroup, ResetToInitialRestoresSizeAndData) {
    ObjectGroup spheres = make_spheres();
    spheres.capture_initial();
    EXPECT_TRUE(spheres.has_initial());
    spheres.remove_object(0);
    spheres.add_objects(3);
    spheres.attribute("radius").apply(Op::Mul, Value{2.0f}, 0, 4);
    spheres.clear_dirty();
    spheres.reset_to_initial();
    EXPECT_EQ(spheres.size(), 3u);
    EXPECT_THAT(ids(spheres), ElementsAre(0u, 1u, 2u));
    EXPECT_THAT(radii(spheres), ElementsAre(1, 2, 3));
    EXPECT_EQ(spheres.attribute("position").dirty(), (DirtyRange{0, 3}));
    EXPECT_EQ(spheres.attribute("position.x").size(), 3u);
}

TEST(ObjectGroup, ResetToInitialNeedsACaptureOfEveryAttribute) {
    ObjectGroup spheres = make_spheres();
    EXPECT_FALSE(spheres.has_initial());
    EXPECT_THAT([&] { spheres.reset_to_initial(); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'spheres'"), HasSubstr("capture_initial"))));
    spheres.capture_initial();
    spheres.add_attribute("torque", ElementType::Float3, (Value{Float3{}}));
    EXPECT_FALSE(spheres.has_initial());
    spheres.remove_object(0);
    EXPECT_THAT([&] { spheres.reset_to_initial(); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'spheres'"), HasSubstr("'torque'"))));
    EXPECT_EQ(spheres.size(), 2u);  // nothing was restored
}

// ---- locks and dirty state ----

TEST(ObjectGroup, ShareMutexGivesALogicalAttributeGroupOneLock) {
    ObjectGroup spheres = make_spheres();
    const auto shared = spheres.share_mutex({"position", "force"});
    EXPECT_EQ(shared, spheres.attribute("position").mutex());
    EXPECT_EQ(spheres.attribute("force").mutex(), shared);
    EXPECT_EQ(spheres.attribute("position.y").mutex(), shared);
    EXPECT_NE(spheres.attribute("radius").mutex(), shared);
}

TEST(ObjectGroup, ShareMutexTakesBaseAttributesOnly) {
    ObjectGroup spheres = make_spheres();
    EXPECT_THAT(
        [&] {
            spheres.share_mutex({"radius", "position.y"});
        },
        ThrowsMessage<Error>(AllOf(HasSubstr("'spheres'"), HasSubstr("'position.y'"))));
    EXPECT_THAT(
        [&] {
            spheres.share_mutex({"radius", "spin"});
        },
        ThrowsMessage<Error>(AllOf(HasSubstr("'spheres'"), HasSubstr("'spin'"))));
    EXPECT_THROW(spheres.share_mutex({}), Error);
    EXPECT_NE(spheres.attribute("radius").mutex(), spheres.attribute("position").mutex());
}

TEST(ObjectGroup, MarkAllDirtyMarksEveryAttributeCompletely) {
    ObjectGroup spheres = make_spheres();
    spheres.mark_all_dirty();
    for (const Attribute& attribute : spheres.attributes()) {
        EXPECT_EQ(attribute.dirty(), (DirtyRange{0, 3})) << attribute.name();
    }
    spheres.clear_dirty();
    for (const Attribute& attribute : spheres.attributes()) {
        EXPECT_TRUE(attribute.dirty().empty()) << attribute.name();
    }
}

TEST(ObjectGroup, DeepCopyIsIndependentAndKeepsLockGroups) {
    ObjectGroup spheres = make_spheres();
    spheres.share_mutex({"position", "force"});
    ObjectGroup copy = spheres.deep_copy();
    EXPECT_EQ(copy.name(), "spheres");
    EXPECT_EQ(copy.type(), ObjectType::Sphere);
    EXPECT_THAT(copy.attribute_names(), ElementsAre("radius", "position", "id", "force"));
    copy.remove_object(0);
    copy.attribute("radius").set(0, Value{9.0f});
    EXPECT_EQ(spheres.size(), 3u);
    EXPECT_THAT(radii(spheres), ElementsAre(1, 2, 3));
    EXPECT_THAT(radii(copy), ElementsAre(9, 2));
    EXPECT_EQ(copy.attribute("position").mutex(), copy.attribute("force").mutex());
    EXPECT_NE(copy.attribute("position").mutex(), spheres.attribute("position").mutex());
    EXPECT_NE(copy.attribute("radius").mutex(), copy.attribute("position").mutex());
    // Views of the copy see the copy's data: object 2 (x = 20) moved into the hole at 0.
    EXPECT_EQ(copy.attribute("position.x").get(0), Value{20.0f});
    EXPECT_EQ(spheres.attribute("position.x").get(0), Value{0.0f});
}

}  // namespace
}  // namespace viper

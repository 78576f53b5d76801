// attribute_test.cpp — every Attribute operation for every ElementType (thesis §2.3, §6.5, §6.6).
//
// Typed tests run each specification for Int, UInt, Float, Float2, Float3, Float4 and Quaternion
// with the hand-computed samples of element_samples.hpp.
#include "libcompute/runtime/data/attribute.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "runtime/data/element_samples.hpp"

namespace viper {
namespace {

using test::Samples;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// An attribute "data" of n default elements.
template <class T>
Attribute make_attribute(std::size_t n) {
    return Attribute("data", element_type_of<T>(), n, Value{Samples<T>::kDefault},
                     BufferFlags::Simulation);
}

// An attribute "data" holding exactly `elements`, with a clean dirty range.
template <class T>
Attribute make_attribute_of(const std::vector<T>& elements) {
    Attribute attribute = make_attribute<T>(elements.size());
    for (std::size_t i = 0; i < elements.size(); ++i) {
        attribute.set(i, Value{elements[i]});
    }
    attribute.clear_dirty();
    return attribute;
}

std::vector<Value> contents(const Attribute& attribute) {
    std::vector<Value> result;
    for (std::size_t i = 0; i < attribute.size(); ++i) {
        result.push_back(attribute.get(i));
    }
    return result;
}

template <class T>
std::vector<Value> as_values(const std::vector<T>& elements) {
    return std::vector<Value>(elements.begin(), elements.end());
}

// A type that is not T, for type-mismatch errors.
template <class T>
using OtherType = std::conditional_t<std::is_same_v<T, float>, std::int32_t, float>;

template <class T>
class AttributeOfEveryType : public ::testing::Test {};
TYPED_TEST_SUITE(AttributeOfEveryType, test::AllElementTypes);

// ---- construction and description ----

TYPED_TEST(AttributeOfEveryType, NewAttributeHoldsDefaultsAndIsFullyDirty) {
    using S = Samples<TypeParam>;
    const Attribute attribute = make_attribute<TypeParam>(3);
    EXPECT_EQ(attribute.name(), "data");
    EXPECT_EQ(attribute.type(), element_type_of<TypeParam>());
    EXPECT_EQ(attribute.size(), 3u);
    EXPECT_EQ(attribute.default_value(), Value{S::kDefault});
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kDefault, S::kDefault, S::kDefault}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{0, 3}));  // never uploaded yet
    EXPECT_FALSE(attribute.is_view());
}

TYPED_TEST(AttributeOfEveryType, ConstructionRejectsADefaultOfAnotherType) {
    using Other = OtherType<TypeParam>;
    const auto stored = std::string(to_string(element_type_of<TypeParam>()));
    const auto given = std::string(to_string(element_type_of<Other>()));
    EXPECT_THAT(
        [&] { Attribute("radius", element_type_of<TypeParam>(), 1, Value{Other{}}); },
        ThrowsMessage<Error>(AllOf(HasSubstr("'radius'"), HasSubstr(stored), HasSubstr(given))));
}

TYPED_TEST(AttributeOfEveryType, RawBytesHaveTheDeviceLayout) {
    using S = Samples<TypeParam>;
    const Attribute attribute = make_attribute_of<TypeParam>({S::kA, S::kB});
    EXPECT_EQ(attribute.element_size(), S::kSize);
    EXPECT_EQ(attribute.stride(), S::kSize);
    EXPECT_EQ(attribute.byte_size(), 2 * S::kSize);
    EXPECT_EQ(attribute.byte_offset(), 0u);
    const TypeParam expected[2] = {S::kA, S::kB};
    EXPECT_EQ(std::memcmp(attribute.bytes(), expected, sizeof(expected)), 0);
}

// ---- element access ----

TYPED_TEST(AttributeOfEveryType, SetThenGetRoundTripsAndMarksTheElement) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute<TypeParam>(4);
    attribute.clear_dirty();
    attribute.set(2, Value{S::kA});
    EXPECT_EQ(attribute.get(2), Value{S::kA});
    EXPECT_EQ(attribute.get(1), Value{S::kDefault});
    EXPECT_EQ(attribute.dirty(), (DirtyRange{2, 3}));
}

TYPED_TEST(AttributeOfEveryType, SetRejectsAValueOfAnotherType) {
    using Other = OtherType<TypeParam>;
    Attribute attribute = make_attribute<TypeParam>(1);
    EXPECT_THAT([&] { attribute.set(0, Value{Other{}}); },
                ThrowsMessage<Error>(
                    AllOf(HasSubstr("'data'"), HasSubstr(to_string(element_type_of<Other>())))));
}

TYPED_TEST(AttributeOfEveryType, AtAndValuesGiveTypedAccessWithoutDirtyTracking) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kDefault, S::kDefault});
    attribute.at<TypeParam>(1) = S::kA;
    EXPECT_EQ(attribute.get(1), Value{S::kA});
    const std::span<TypeParam> values = attribute.values<TypeParam>();
    ASSERT_EQ(values.size(), 2u);
    values[0] = S::kB;
    EXPECT_EQ(attribute.get(0), Value{S::kB});
    EXPECT_TRUE(attribute.dirty().empty());  // untracked: callers mark_dirty themselves
    const Attribute& read_only = attribute;
    EXPECT_EQ(read_only.at<TypeParam>(0), S::kB);
    EXPECT_EQ(read_only.values<TypeParam>()[1], S::kA);
}

TYPED_TEST(AttributeOfEveryType, TypedAccessWithTheWrongTypeNamesAttributeAndBothTypes) {
    using Other = OtherType<TypeParam>;
    Attribute attribute = make_attribute<TypeParam>(1);
    const auto stored = std::string("stored type ") + std::string(to_string(attribute.type()));
    const auto requested =
        std::string("requested ") + std::string(to_string(element_type_of<Other>()));
    EXPECT_THAT(
        [&] { attribute.at<Other>(0); },
        ThrowsMessage<Error>(AllOf(HasSubstr("'data'"), HasSubstr(stored), HasSubstr(requested))));
    EXPECT_THAT(
        [&] { attribute.values<Other>(); },
        ThrowsMessage<Error>(AllOf(HasSubstr("'data'"), HasSubstr(stored), HasSubstr(requested))));
}

TYPED_TEST(AttributeOfEveryType, IndicesOutOfRangeNameIndexAndSize) {
    Attribute attribute = make_attribute<TypeParam>(2);
    const auto message =
        ThrowsMessage<Error>(AllOf(HasSubstr("'data'"), HasSubstr("index 2"), HasSubstr("size 2")));
    EXPECT_THAT([&] { attribute.get(2); }, message);
    EXPECT_THAT([&] { attribute.set(2, attribute.default_value()); }, message);
    EXPECT_THAT([&] { attribute.at<TypeParam>(2); }, message);
    EXPECT_THAT([&] { attribute.to_scalar(2); }, message);
    EXPECT_THAT([&] { attribute.remove(2); }, message);
    EXPECT_THAT([&] { attribute.clone(2); }, message);
    EXPECT_THAT([&] { attribute.swap(0, 2); }, message);
    EXPECT_THAT([&] { attribute.apply(Op::Add, test::kAddModifier, std::vector<std::size_t>{2}); },
                message);
    EXPECT_THAT([&] { attribute.apply(Op::Add, test::kAddModifier, 1, 2); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'data'"), HasSubstr("[1, 3)"))));
    EXPECT_EQ(attribute.size(), 2u);
}

TYPED_TEST(AttributeOfEveryType, PrintShowsTheElement) {
    using S = Samples<TypeParam>;
    const Attribute attribute = make_attribute_of<TypeParam>({S::kA});
    EXPECT_EQ(attribute.print(0), S::kPrintA);
}

TYPED_TEST(AttributeOfEveryType, ToScalarIsTheValueOrTheVectorLength) {
    using S = Samples<TypeParam>;
    const Attribute attribute = make_attribute_of<TypeParam>({S::kA});
    EXPECT_DOUBLE_EQ(attribute.to_scalar(0), S::kScalarA);
}

// ---- type-dispatching modification (thesis §6.5) ----

// Applies op to elements [1, 3) of four copies of a; 0 and 3 must stay a.
template <class T>
void expect_range_op(Op op, const Value& modifier, const T& expected) {
    using S = Samples<T>;
    Attribute attribute = make_attribute_of<T>({S::kA, S::kA, S::kA, S::kA});
    attribute.apply(op, modifier, 1, 2);
    EXPECT_EQ(contents(attribute), as_values<T>({S::kA, expected, expected, S::kA}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{1, 3}));
}

TYPED_TEST(AttributeOfEveryType, ApplyAddAddsTheModifierToEveryComponent) {
    expect_range_op<TypeParam>(Op::Add, test::kAddModifier, Samples<TypeParam>::kAPlus2);
}

TYPED_TEST(AttributeOfEveryType, ApplySubSubtractsTheModifierFromEveryComponent) {
    expect_range_op<TypeParam>(Op::Sub, test::kSubModifier, Samples<TypeParam>::kAMinus2);
}

TYPED_TEST(AttributeOfEveryType, ApplyMulScales) {
    expect_range_op<TypeParam>(Op::Mul, test::kMulModifier, Samples<TypeParam>::kATimes3);
}

TYPED_TEST(AttributeOfEveryType, ApplyDivDividesAndTruncatesIntegers) {
    expect_range_op<TypeParam>(Op::Div, test::kDivModifier, Samples<TypeParam>::kAOver2);
}

TYPED_TEST(AttributeOfEveryType, ApplyAssignSetsEveryComponentToTheModifier) {
    expect_range_op<TypeParam>(Op::Assign, test::kAssignModifier, Samples<TypeParam>::kAssigned5);
}

TYPED_TEST(AttributeOfEveryType, ApplyOnASelectionChangesOnlySelectedAndMarksTheirHull) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kA, S::kA, S::kA, S::kA, S::kA});
    attribute.apply(Op::Mul, test::kMulModifier, std::vector<std::size_t>{3, 1});
    EXPECT_EQ(contents(attribute),
              as_values<TypeParam>({S::kA, S::kATimes3, S::kA, S::kATimes3, S::kA}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{1, 4}));
}

TYPED_TEST(AttributeOfEveryType, ApplyRejectsAVectorModifierAndChangesNothing) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kA});
    EXPECT_THAT(
        [&] {
            attribute.apply(Op::Add, Value{Float3{1, 1, 1}}, 0, 1);
        },
        ThrowsMessage<Error>(AllOf(HasSubstr("'data'"), HasSubstr("scalar"))));
    EXPECT_EQ(attribute.get(0), Value{S::kA});
    EXPECT_TRUE(attribute.dirty().empty());
}

TYPED_TEST(AttributeOfEveryType, AssignStoresAValueIntoARangeOrASelection) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kA, S::kA, S::kA, S::kA});
    attribute.assign(1, 2, Value{S::kB});
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kA, S::kB, S::kB, S::kA}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{1, 3}));

    attribute.clear_dirty();
    attribute.assign(std::vector<std::size_t>{3, 0}, Value{S::kDefault});
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kDefault, S::kB, S::kB, S::kDefault}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{0, 4}));
    EXPECT_THROW(attribute.assign(0, 1, Value{OtherType<TypeParam>{}}), Error);
}

// ---- element operations (thesis §6.6) ----

TYPED_TEST(AttributeOfEveryType, AddElementsAppendsDefaultsAndMarksThem) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kA, S::kB});
    EXPECT_EQ(attribute.add_elements(3), 2u);
    EXPECT_EQ(contents(attribute),
              as_values<TypeParam>({S::kA, S::kB, S::kDefault, S::kDefault, S::kDefault}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{2, 5}));
}

TYPED_TEST(AttributeOfEveryType, RemoveFillsTheHoleWithTheLastElement) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kA, S::kDefault, S::kAPlus2, S::kB});
    attribute.remove(1);
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kA, S::kB, S::kAPlus2}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{1, 3}));  // the hole through the new end
}

TYPED_TEST(AttributeOfEveryType, RemoveTheLastElementShrinksAndClampsTheDirtyRange) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kA, S::kDefault, S::kAPlus2, S::kB});
    attribute.mark_dirty(2, 2);
    attribute.remove(3);
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kA, S::kDefault, S::kAPlus2}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{2, 3}));
}

TYPED_TEST(AttributeOfEveryType, RemoveManyKeepsExactlyTheOthers) {
    using S = Samples<TypeParam>;
    Attribute attribute =
        make_attribute_of<TypeParam>({S::kA, S::kDefault, S::kAPlus2, S::kB, S::kATimes3});
    attribute.remove(std::vector<std::size_t>{3, 0, 3});  // unsorted, with a duplicate
    // Descending: removing 3 moves a*3 into it, removing 0 then moves a*3 into 0.
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kATimes3, S::kDefault, S::kAPlus2}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{0, 3}));
}

TYPED_TEST(AttributeOfEveryType, CloneAppendsACopy) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kA, S::kB});
    EXPECT_EQ(attribute.clone(0), 2u);
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kA, S::kB, S::kA}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{2, 3}));
}

TYPED_TEST(AttributeOfEveryType, SwapExchangesTwoElementsAndMarksTheSpan) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kA, S::kDefault, S::kDefault, S::kB});
    attribute.swap(3, 0);
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kB, S::kDefault, S::kDefault, S::kA}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{0, 4}));
}

TYPED_TEST(AttributeOfEveryType, ResizeGrowsWithDefaultsAndTruncates) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kA, S::kB});
    attribute.resize(4);
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kA, S::kB, S::kDefault, S::kDefault}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{2, 4}));

    attribute.clear_dirty();
    attribute.mark_dirty(1, 3);
    attribute.resize(1);
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kA}));
    EXPECT_TRUE(attribute.dirty().empty());  // [1, 4) clamped to size 1
    EXPECT_EQ(attribute.byte_size(), S::kSize);
}

// ---- resets (thesis §2.3) ----

TYPED_TEST(AttributeOfEveryType, ResetToDefaultOverwritesEveryElement) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kA, S::kB});
    attribute.reset_to_default();
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kDefault, S::kDefault}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{0, 2}));
}

TYPED_TEST(AttributeOfEveryType, ResetToInitialRestoresDataAndSize) {
    using S = Samples<TypeParam>;
    Attribute attribute = make_attribute_of<TypeParam>({S::kA, S::kB});
    EXPECT_FALSE(attribute.has_initial());
    attribute.capture_initial();
    EXPECT_TRUE(attribute.has_initial());
    attribute.set(0, Value{S::kB});
    attribute.add_elements(2);
    attribute.clear_dirty();
    attribute.reset_to_initial();
    EXPECT_EQ(contents(attribute), as_values<TypeParam>({S::kA, S::kB}));
    EXPECT_EQ(attribute.dirty(), (DirtyRange{0, 2}));
}

TYPED_TEST(AttributeOfEveryType, ResetToInitialWithoutACaptureThrows) {
    Attribute attribute = make_attribute<TypeParam>(1);
    EXPECT_THAT([&] { attribute.reset_to_initial(); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'data'"), HasSubstr("capture_initial"))));
}

TYPED_TEST(AttributeOfEveryType, DeepCopyIsIndependent) {
    using S = Samples<TypeParam>;
    Attribute original = make_attribute_of<TypeParam>({S::kA, S::kB});
    original.set_simulation_buffer(BufferId{7});
    original.capture_initial();
    Attribute copy = original.deep_copy();
    EXPECT_EQ(copy.name(), "data");
    EXPECT_EQ(copy.type(), element_type_of<TypeParam>());
    EXPECT_TRUE(copy.needs_simulation_buffer());
    EXPECT_EQ(copy.simulation_buffer(), BufferId{7});
    EXPECT_TRUE(copy.has_initial());
    EXPECT_NE(copy.bytes(), original.bytes());
    EXPECT_NE(copy.mutex(), original.mutex());

    copy.set(0, Value{S::kB});
    EXPECT_EQ(original.get(0), Value{S::kA});
    EXPECT_EQ(copy.get(0), Value{S::kB});
    EXPECT_TRUE(original.dirty().empty());
}

}  // namespace
}  // namespace viper

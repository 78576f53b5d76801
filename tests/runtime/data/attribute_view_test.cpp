// attribute_view_test.cpp — strided component views such as velocity.y (thesis §2.3, §6.5).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "libcompute/runtime/data/attribute.hpp"
#include "libcompute/runtime/error.hpp"
#include "runtime/data/element_samples.hpp"

namespace viper {
namespace {

using test::component;
using test::Samples;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// velocity = [(1, 2, 3), (4, 5, 6), (7, 8, 9)], dirty range cleared.
Attribute make_velocity() {
    Attribute velocity("velocity", ElementType::Float3, 3, Value{Float3{}},
                       BufferFlags::Simulation);
    velocity.set(0, (Value{Float3{1, 2, 3}}));
    velocity.set(1, (Value{Float3{4, 5, 6}}));
    velocity.set(2, (Value{Float3{7, 8, 9}}));
    velocity.clear_dirty();
    return velocity;
}

float float_at(const Attribute& attribute, std::size_t float_index) {
    float value;
    std::memcpy(&value, attribute.bytes() + float_index * sizeof(float), sizeof(float));
    return value;
}

TEST(AttributeView, VelocityYReadsEveryFourthFloatStartingAtOne) {
    Attribute velocity = make_velocity();
    const Attribute y = velocity.view(1);
    EXPECT_EQ(y.name(), "velocity.y");
    EXPECT_EQ(y.type(), ElementType::Float);
    EXPECT_TRUE(y.is_view());
    EXPECT_EQ(y.size(), 3u);
    EXPECT_EQ(y.element_size(), 4u);
    EXPECT_EQ(y.stride(), 16u);  // Float3 elements are 16 bytes like cl_float3
    EXPECT_EQ(y.byte_offset(), 4u);
    EXPECT_EQ(y.bytes(), velocity.bytes());
    EXPECT_EQ(y.get(0), Value{2.0f});
    EXPECT_EQ(y.get(1), Value{5.0f});
    EXPECT_EQ(y.get(2), Value{8.0f});
    EXPECT_EQ(y.at<float>(2), 8.0f);
    EXPECT_EQ(float_at(velocity, 1 + 4 * 2), 8.0f);
}

TEST(AttributeView, WritingTheViewWritesTheBaseComponentAndMarksTheBaseDirty) {
    Attribute velocity = make_velocity();
    Attribute y = velocity.view(1);
    y.set(2, Value{-1.0f});
    EXPECT_EQ(velocity.get(2), (Value{Float3{7, -1, 9}}));
    EXPECT_EQ(velocity.dirty(), (DirtyRange{2, 3}));
    EXPECT_EQ(y.dirty(), (DirtyRange{2, 3}));
    EXPECT_EQ(float_at(velocity, 4 * 2 + 3), 0.0f);  // padding untouched
}

TEST(AttributeView, ApplyThroughAViewChangesOnlyThatComponent) {
    Attribute velocity = make_velocity();
    Attribute x = velocity.view(0);
    x.apply(Op::Mul, Value{10.0f}, 0, 2);
    EXPECT_EQ(velocity.get(0), (Value{Float3{10, 2, 3}}));
    EXPECT_EQ(velocity.get(1), (Value{Float3{40, 5, 6}}));
    EXPECT_EQ(velocity.get(2), (Value{Float3{7, 8, 9}}));
    EXPECT_EQ(velocity.dirty(), (DirtyRange{0, 2}));
    EXPECT_DOUBLE_EQ(x.to_scalar(1), 40.0);
}

TEST(AttributeView, SwapAndResetThroughAViewTouchOnlyThatComponent) {
    Attribute velocity = make_velocity();
    Attribute z = velocity.view(2);
    z.swap(0, 2);
    EXPECT_EQ(velocity.get(0), (Value{Float3{1, 2, 9}}));
    EXPECT_EQ(velocity.get(2), (Value{Float3{7, 8, 3}}));
    z.reset_to_default();  // the z of Float3{} is 0
    EXPECT_EQ(velocity.get(1), (Value{Float3{4, 5, 0}}));
    EXPECT_EQ(velocity.dirty(), (DirtyRange{0, 3}));
}

TEST(AttributeView, DefaultIsTheComponentOfTheBaseDefault) {
    Attribute gravity("gravity", ElementType::Float3, 1, (Value{Float3{0, -9.81f, 0}}));
    EXPECT_EQ(gravity.view(1).default_value(), Value{-9.81f});
    Attribute rotation("rotation", ElementType::Quaternion, 1, (Value{Quaternion{}}));
    EXPECT_EQ(rotation.view(3).default_value(), Value{1.0f});
    EXPECT_EQ(rotation.view(3).name(), "rotation.w");
}

TEST(AttributeView, SeesTheCurrentSizeOfTheBase) {
    Attribute velocity = make_velocity();
    Attribute y = velocity.view(1);
    velocity.add_elements(2);
    EXPECT_EQ(y.size(), 5u);
    EXPECT_EQ(y.get(4), Value{0.0f});
    velocity.remove(0);  // the last element, a default (0, 0, 0), moves into the hole
    EXPECT_EQ(y.size(), 4u);
    EXPECT_EQ(y.get(0), Value{0.0f});
    EXPECT_EQ(y.get(2), Value{8.0f});
}

TEST(AttributeView, CannotChangeTheNumberOfElementsOrTheMutex) {
    Attribute velocity = make_velocity();
    Attribute y = velocity.view(1);
    const auto through_view =
        ThrowsMessage<Error>(AllOf(HasSubstr("'velocity.y'"), HasSubstr("view")));
    EXPECT_THAT([&] { y.add_elements(1); }, through_view);
    EXPECT_THAT([&] { y.remove(0); }, through_view);
    EXPECT_THAT([&] { y.remove(std::vector<std::size_t>{0}); }, through_view);
    EXPECT_THAT([&] { y.clone(0); }, through_view);
    EXPECT_THAT([&] { y.resize(1); }, through_view);
    EXPECT_THAT([&] { y.capture_initial(); }, through_view);
    EXPECT_THAT([&] { y.reset_to_initial(); }, through_view);
    EXPECT_THAT([&] { y.values<float>(); }, through_view);  // strided, not contiguous
    EXPECT_THAT([&] { y.set_mutex(std::make_shared<std::recursive_mutex>()); }, through_view);
    EXPECT_EQ(velocity.size(), 3u);
}

TEST(AttributeView, SharesTheBaseMutexAlsoAfterTheBaseChangesIt) {
    Attribute velocity = make_velocity();
    const Attribute y = velocity.view(1);
    EXPECT_EQ(y.mutex(), velocity.mutex());
    auto group_lock = std::make_shared<std::recursive_mutex>();
    velocity.set_mutex(group_lock);
    EXPECT_EQ(y.mutex(), group_lock);
}

TEST(AttributeView, ComponentsBeyondTheTypeAndViewsOfViewsAreRejected) {
    Attribute velocity = make_velocity();
    EXPECT_THAT([&] { velocity.view(3); },  // Float3 has no w: that is padding
                ThrowsMessage<Error>(AllOf(HasSubstr("'velocity'"), HasSubstr("component 3"))));
    Attribute y = velocity.view(1);
    EXPECT_THAT([&] { y.view(0); }, ThrowsMessage<Error>(HasSubstr("'velocity.y'")));
}

TEST(AttributeView, ScalarAttributesHaveOneComponentOfTheirOwnType) {
    Attribute count("count", ElementType::Int, 2, Value{std::int32_t{4}});
    const Attribute x = count.view(0);
    EXPECT_EQ(x.type(), ElementType::Int);
    EXPECT_EQ(x.name(), "count.x");
    EXPECT_EQ(x.get(1), Value{std::int32_t{4}});
    EXPECT_THROW(count.view(1), Error);
}

TEST(AttributeView, HasNoBufferFlagsOrIdsOfItsOwn) {
    Attribute velocity = make_velocity();
    velocity.set_simulation_buffer(BufferId{3});
    const Attribute y = velocity.view(1);
    EXPECT_TRUE(velocity.needs_simulation_buffer());
    EXPECT_FALSE(y.needs_simulation_buffer());
    EXPECT_EQ(y.simulation_buffer(), kNoBuffer);
}

TEST(AttributeView, DeepCopyOfAViewIsAContiguousBaseAttribute) {
    Attribute velocity = make_velocity();
    const Attribute copy = velocity.view(2).deep_copy();
    EXPECT_FALSE(copy.is_view());
    EXPECT_EQ(copy.name(), "velocity.z");
    EXPECT_EQ(copy.stride(), 4u);
    const std::span<const float> values = copy.values<float>();
    EXPECT_EQ(std::vector<float>(values.begin(), values.end()), (std::vector<float>{3, 6, 9}));
}

template <class T>
class VectorAttributeView : public ::testing::Test {};
TYPED_TEST_SUITE(VectorAttributeView, test::VectorElementTypes);

TYPED_TEST(VectorAttributeView, EveryComponentViewReadsAndWritesItsComponent) {
    using S = Samples<TypeParam>;
    Attribute base("data", element_type_of<TypeParam>(), 2, Value{S::kDefault});
    base.set(0, Value{S::kA});
    base.set(1, Value{S::kB});
    for (std::size_t k = 0; k < S::kComponents; ++k) {
        Attribute view = base.view(k);
        EXPECT_EQ(view.name(), std::string("data.") + "xyzw"[k]);
        EXPECT_EQ(view.type(), ElementType::Float);
        EXPECT_EQ(view.byte_offset(), 4 * k);
        EXPECT_EQ(view.get(0), Value{component(S::kA, k)});
        view.set(1, Value{100.0f + static_cast<float>(k)});
    }
    const auto written = base.at<TypeParam>(1);
    for (std::size_t k = 0; k < S::kComponents; ++k) {
        EXPECT_EQ(component(written, k), 100.0f + static_cast<float>(k));
    }
    EXPECT_EQ(base.get(0), Value{S::kA});
}

// ---- arithmetic details (thesis §6.5) ----

TEST(AttributeArithmetic, MulScalesVectorsAndAddActsPerComponent) {
    Attribute position("position", ElementType::Float3, 1, (Value{Float3{1, -2, 3}}));
    position.apply(Op::Mul, Value{2.0f}, 0, 1);
    EXPECT_EQ(position.get(0), (Value{Float3{2, -4, 6}}));
    position.apply(Op::Add, Value{0.5f}, 0, 1);
    EXPECT_EQ(position.get(0), (Value{Float3{2.5f, -3.5f, 6.5f}}));
}

TEST(AttributeArithmetic, Float3PaddingStaysZero) {
    Attribute position("position", ElementType::Float3, 1, (Value{Float3{}}));
    position.set(0, (Value{Float3{1, 2, 3, 42}}));  // padding given by the caller is dropped
    EXPECT_EQ(position.at<Float3>(0).padding, 0.0f);
    position.apply(Op::Add, Value{1.0f}, 0, 1);
    position.apply(Op::Assign, Value{7.0f}, 0, 1);
    EXPECT_EQ(position.at<Float3>(0).padding, 0.0f);
    EXPECT_EQ(position.get(0), (Value{Float3{7, 7, 7}}));
}

TEST(AttributeArithmetic, FloatModifiersOfIntegerAttributesTruncateTowardZero) {
    Attribute count("count", ElementType::Int, 1, Value{std::int32_t{10}});
    count.apply(Op::Mul, Value{2.9f}, 0, 1);  // 2.9 becomes 2
    EXPECT_EQ(count.get(0), Value{std::int32_t{20}});
    count.apply(Op::Add, Value{-1.7f}, 0, 1);  // -1.7 becomes -1
    EXPECT_EQ(count.get(0), Value{std::int32_t{19}});
    count.apply(Op::Sub, Value{std::uint32_t{4}}, 0, 1);
    EXPECT_EQ(count.get(0), Value{std::int32_t{15}});
}

TEST(AttributeArithmetic, IntegerModifiersOfFloatAttributesConvert) {
    Attribute time_step("time_step", ElementType::Float, 1, Value{0.5f});
    time_step.apply(Op::Mul, Value{std::uint32_t{3}}, 0, 1);
    EXPECT_EQ(time_step.get(0), Value{1.5f});
}

TEST(AttributeArithmetic, IntegerDivisionByZeroThrowsAndChangesNothing) {
    Attribute count("count", ElementType::UInt, 2, Value{std::uint32_t{8}});
    count.clear_dirty();
    EXPECT_THAT([&] { count.apply(Op::Div, Value{std::int32_t{0}}, 0, 2); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'count'"), HasSubstr("division by zero"))));
    EXPECT_THAT([&] { count.apply(Op::Div, Value{0.5f}, 0, 2); },  // truncates to 0
                ThrowsMessage<Error>(HasSubstr("division by zero")));
    EXPECT_EQ(count.get(0), Value{std::uint32_t{8}});
    EXPECT_TRUE(count.dirty().empty());
}

TEST(AttributeArithmetic, FloatDivisionByZeroGivesInfinity) {
    Attribute mass("mass", ElementType::Float, 1, Value{2.0f});
    mass.apply(Op::Div, Value{0.0f}, 0, 1);
    EXPECT_EQ(mass.at<float>(0), std::numeric_limits<float>::infinity());
}

TEST(AttributeArithmetic, ModifiersThatDoNotFitTheComponentTypeThrow) {
    Attribute count("count", ElementType::UInt, 1, Value{std::uint32_t{8}});
    EXPECT_THAT([&] { count.apply(Op::Add, Value{std::int32_t{-1}}, 0, 1); },
                ThrowsMessage<Error>(
                    AllOf(HasSubstr("'count'"), HasSubstr("-1"), HasSubstr("does not fit UInt"))));
    Attribute index("index", ElementType::Int, 1, Value{std::int32_t{0}});
    EXPECT_THAT([&] { index.apply(Op::Assign, Value{3e9f}, 0, 1); },
                ThrowsMessage<Error>(HasSubstr("does not fit Int")));
    EXPECT_THAT(
        [&] { index.apply(Op::Assign, Value{std::numeric_limits<float>::quiet_NaN()}, 0, 1); },
        ThrowsMessage<Error>(HasSubstr("does not fit Int")));
    EXPECT_EQ(count.get(0), Value{std::uint32_t{8}});
    EXPECT_EQ(index.get(0), Value{std::int32_t{0}});
}

TEST(AttributeArithmetic, IntegerArithmeticWrapsLikeOpenClC) {
    Attribute count("count", ElementType::UInt, 1, Value{std::uint32_t{0}});
    count.apply(Op::Sub, Value{std::int32_t{1}}, 0, 1);
    EXPECT_EQ(count.get(0), Value{std::uint32_t{4294967295u}});
    Attribute level("level", ElementType::Int, 1, Value{std::int32_t{2147483647}});
    level.apply(Op::Add, Value{std::int32_t{1}}, 0, 1);
    EXPECT_EQ(level.get(0), Value{std::int32_t{-2147483647 - 1}});
    level.apply(Op::Div, Value{std::int32_t{-1}}, 0, 1);  // INT_MIN / -1 wraps to INT_MIN
    EXPECT_EQ(level.get(0), Value{std::int32_t{-2147483647 - 1}});
}

TEST(AttributeArithmetic, QuaternionsAreTreatedLikeFourFloats) {
    Attribute rotation("rotation", ElementType::Quaternion, 1, (Value{Quaternion{}}));
    rotation.apply(Op::Add, Value{1.0f}, 0, 1);
    EXPECT_EQ(rotation.get(0), (Value{Quaternion{1, 1, 1, 2}}));  // not renormalised
    EXPECT_DOUBLE_EQ(rotation.to_scalar(0), std::sqrt(7.0));
}

// ---- dirty ranges (thesis §2.3) ----

TEST(DirtyRange, MergeGrowsToTheUnionHull) {
    DirtyRange range;
    EXPECT_TRUE(range.empty());
    range.merge(3, 2);
    EXPECT_EQ(range, (DirtyRange{3, 5}));
    range.merge(10, 2);
    EXPECT_EQ(range, (DirtyRange{3, 12}));  // one interval, the gap included
    range.merge(4, 1);
    EXPECT_EQ(range, (DirtyRange{3, 12}));
    range.merge(0, 0);  // an empty change changes nothing
    EXPECT_EQ(range, (DirtyRange{3, 12}));
    EXPECT_EQ(range.count(), 9u);
}

TEST(DirtyRange, ClampDropsElementsBeyondTheSize) {
    DirtyRange range{3, 12};
    range.clamp(8);
    EXPECT_EQ(range, (DirtyRange{3, 8}));
    range.clamp(2);
    EXPECT_TRUE(range.empty());
    EXPECT_EQ(range.count(), 0u);
}

TEST(AttributeDirtyRange, OperationsMarkExactlyWhatTheyTouch) {
    Attribute mass("mass", ElementType::Float, 10, Value{1.0f});
    mass.clear_dirty();
    mass.apply(Op::Mul, Value{2.0f}, 3, 2);
    EXPECT_EQ(mass.dirty(), (DirtyRange{3, 5}));
    mass.clear_dirty();
    mass.swap(2, 7);
    EXPECT_EQ(mass.dirty(), (DirtyRange{2, 8}));
    mass.set(9, Value{3.0f});
    EXPECT_EQ(mass.dirty(), (DirtyRange{2, 10}));
    mass.clear_dirty();
    mass.remove(4);
    EXPECT_EQ(mass.dirty(), (DirtyRange{4, 9}));  // the hole through the new end
    mass.clear_dirty();
    mass.mark_all_dirty();
    EXPECT_EQ(mass.dirty(), (DirtyRange{0, 9}));
}

TEST(AttributeDirtyRange, RemovingElementsClampsTheRangeToTheNewSize) {
    Attribute mass("mass", ElementType::Float, 6, Value{1.0f});
    mass.clear_dirty();
    mass.mark_dirty(5, 1);
    mass.remove(5);
    EXPECT_TRUE(mass.dirty().empty());
    mass.mark_dirty(1, 4);
    mass.remove(std::vector<std::size_t>{4, 3});
    EXPECT_EQ(mass.dirty(), (DirtyRange{1, 3}));
}

TEST(AttributeDirtyRange, MarkDirtyBeyondTheSizeThrows) {
    Attribute mass("mass", ElementType::Float, 4, Value{1.0f});
    EXPECT_THAT([&] { mass.mark_dirty(3, 2); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'mass'"), HasSubstr("[3, 5)"))));
}

// ---- locking, flags and ids ----

TEST(AttributeLocking, SetMutexLetsAttributesShareOneRecursiveLock) {
    Attribute position("position", ElementType::Float3, 1, (Value{Float3{}}));
    Attribute velocity("velocity", ElementType::Float3, 1, (Value{Float3{}}));
    EXPECT_NE(position.mutex(), velocity.mutex());
    velocity.set_mutex(position.mutex());
    EXPECT_EQ(position.mutex(), velocity.mutex());

    auto outer = position.lock();
    auto inner = velocity.lock();  // recursive: the same thread may lock again
    bool other_thread_got_it = true;
    std::thread([&] { other_thread_got_it = velocity.mutex()->try_lock(); }).join();
    EXPECT_FALSE(other_thread_got_it);
}

TEST(AttributeLocking, SetMutexRejectsNull) {
    Attribute position("position", ElementType::Float3, 1, (Value{Float3{}}));
    EXPECT_THAT([&] { position.set_mutex(nullptr); },
                ThrowsMessage<Error>(HasSubstr("'position'")));
}

TEST(AttributeBuffers, FlagsSayWhichDeviceBuffersAreNeeded) {
    const Attribute force("force", ElementType::Float3, 1, Value{Float3{}},
                          BufferFlags::Simulation);
    const Attribute colour("colour", ElementType::Float4, 1, Value{Float4{}},
                           BufferFlags::Visualization);
    const Attribute position("position", ElementType::Float3, 1, Value{Float3{}},
                             BufferFlags::Simulation | BufferFlags::Visualization);
    const Attribute selected("selected", ElementType::UInt, 1, Value{std::uint32_t{0}});
    EXPECT_TRUE(force.needs_simulation_buffer());
    EXPECT_FALSE(force.needs_visualization_buffer());
    EXPECT_FALSE(colour.needs_simulation_buffer());
    EXPECT_TRUE(colour.needs_visualization_buffer());
    EXPECT_TRUE(position.needs_simulation_buffer());
    EXPECT_TRUE(position.needs_visualization_buffer());
    EXPECT_FALSE(selected.needs_simulation_buffer());
    EXPECT_FALSE(selected.needs_visualization_buffer());
    EXPECT_EQ(selected.flags(), BufferFlags::None);
}

TEST(AttributeBuffers, BufferIdsStartUnsetAndAreStored) {
    Attribute position("position", ElementType::Float3, 1, (Value{Float3{}}));
    EXPECT_EQ(position.simulation_buffer(), kNoBuffer);
    EXPECT_EQ(position.visualization_buffer(), kNoBuffer);
    position.set_simulation_buffer(BufferId{4});
    position.set_visualization_buffer(BufferId{9});
    EXPECT_EQ(position.simulation_buffer(), BufferId{4});
    EXPECT_EQ(position.visualization_buffer(), BufferId{9});
}

// ---- view names ----

TEST(ViewNames, ComponentsAreLettersOrDigits) {
    EXPECT_EQ(component_index("x"), 0u);
    EXPECT_EQ(component_index("y"), 1u);
    EXPECT_EQ(component_index("z"), 2u);
    EXPECT_EQ(component_index("w"), 3u);
    EXPECT_EQ(component_index("0"), 0u);
    EXPECT_EQ(component_index("3"), 3u);
    EXPECT_EQ(component_index("4"), std::nullopt);
    EXPECT_EQ(component_index("q"), std::nullopt);
    EXPECT_EQ(component_index("xy"), std::nullopt);
    EXPECT_EQ(component_letter(2), 'z');
}

TEST(ViewNames, SplitAtTheLastDot) {
    const auto y = split_view_name("velocity.y");
    ASSERT_TRUE(y.has_value());
    EXPECT_EQ(y->base, "velocity");
    EXPECT_EQ(y->component, 1u);
    const auto two = split_view_name("angular_velocity.2");
    ASSERT_TRUE(two.has_value());
    EXPECT_EQ(two->base, "angular_velocity");
    EXPECT_EQ(two->component, 2u);
    EXPECT_FALSE(split_view_name("velocity").has_value());
    EXPECT_FALSE(split_view_name("velocity.q").has_value());
}

}  // namespace
}  // namespace viper

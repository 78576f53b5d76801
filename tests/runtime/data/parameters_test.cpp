// parameters_test.cpp — parameters as one-element attributes in one sorted map (thesis §2.3,
// §6.5).
#include "libcompute/runtime/data/parameters.hpp"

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

Parameters make_parameters() {
    Parameters parameters;
    parameters.add("time_step", Value{0.001f}, BufferFlags::Simulation);
    parameters.add("gravity", Value{Float3{0, -9.75f, 0}}, BufferFlags::Simulation);
    parameters.add("colour_bins", Value{std::uint32_t{16}}, BufferFlags::Visualization);
    parameters.clear_dirty();
    return parameters;
}

TEST(Parameters, AreOneElementAttributesWithTheirInitialValueAsDefault) {
    const Parameters parameters = make_parameters();
    const Attribute& gravity = parameters.get("gravity");
    EXPECT_EQ(gravity.size(), 1u);
    EXPECT_EQ(gravity.type(), ElementType::Float3);
    EXPECT_EQ(gravity.default_value(), (Value{Float3{0, -9.75f, 0}}));
    EXPECT_TRUE(gravity.needs_simulation_buffer());
    EXPECT_TRUE(parameters.get("colour_bins").needs_visualization_buffer());
    EXPECT_EQ(parameters.size(), 3u);
}

TEST(Parameters, ValueAndAsReadTheCurrentValue) {
    const Parameters parameters = make_parameters();
    EXPECT_EQ(parameters.value("time_step"), Value{0.001f});
    EXPECT_EQ(parameters.as<float>("time_step"), 0.001f);
    EXPECT_EQ(parameters.as<std::uint32_t>("colour_bins"), 16u);
    EXPECT_EQ(parameters.as<Float3>("gravity"), (Float3{0, -9.75f, 0}));
    EXPECT_EQ(parameters.as<float>("gravity.y"), -9.75f);
}

TEST(Parameters, AsWithTheWrongTypeNamesTheParameter) {
    const Parameters parameters = make_parameters();
    EXPECT_THAT([&] { parameters.as<std::int32_t>("time_step"); },
                ThrowsMessage<Error>(
                    AllOf(HasSubstr("'time_step'"), HasSubstr("Float"), HasSubstr("Int"))));
}

TEST(Parameters, SetStoresAndMarksDirty) {
    Parameters parameters = make_parameters();
    parameters.set("colour_bins", Value{std::uint32_t{32}});
    EXPECT_EQ(parameters.as<std::uint32_t>("colour_bins"), 32u);
    EXPECT_EQ(parameters.get("colour_bins").dirty(), (DirtyRange{0, 1}));
    EXPECT_TRUE(parameters.get("time_step").dirty().empty());
    EXPECT_THROW(parameters.set("colour_bins", Value{32.0f}), Error);
}

TEST(Parameters, ApplyDoublesTheTimeStep) {
    Parameters parameters = make_parameters();
    parameters.apply("time_step", Op::Mul, Value{std::int32_t{2}});
    EXPECT_EQ(parameters.as<float>("time_step"), 0.002f);
    EXPECT_EQ(parameters.get("time_step").dirty(), (DirtyRange{0, 1}));
}

TEST(Parameters, ViewsChangeOneComponentOnly) {
    Parameters parameters = make_parameters();
    EXPECT_TRUE(parameters.has("gravity.y"));
    EXPECT_TRUE(parameters.has("gravity.0"));
    EXPECT_FALSE(parameters.has("gravity.w"));
    EXPECT_FALSE(parameters.has("time_step.y"));
    parameters.apply("gravity.x", Op::Add, Value{1.5f});
    parameters.set("gravity.z", Value{-2.0f});
    EXPECT_EQ(parameters.as<Float3>("gravity"), (Float3{1.5f, -9.75f, -2.0f}));
    EXPECT_EQ(parameters.get("gravity").dirty(), (DirtyRange{0, 1}));
    EXPECT_EQ(&parameters.get("gravity.x"), &parameters.get("gravity.0"));
}

TEST(Parameters, UnknownNamesListTheKnownParameters) {
    const Parameters parameters = make_parameters();
    EXPECT_FALSE(parameters.has("viscosity"));
    EXPECT_THAT([&] { parameters.get("viscosity"); },
                ThrowsMessage<Error>(
                    AllOf(HasSubstr("'viscosity'"), HasSubstr("colour_bins, gravity, time_step"))));
    EXPECT_THAT([&] { parameters.get("gravity.w"); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'gravity'"), HasSubstr("'w'"))));
}

TEST(Parameters, DuplicateOrDottedNamesAreRejected) {
    Parameters parameters = make_parameters();
    EXPECT_THAT([&] { parameters.add("gravity", Value{1.0f}); },
                ThrowsMessage<Error>(AllOf(HasSubstr("'gravity'"), HasSubstr("already exists"))));
    EXPECT_THAT([&] { parameters.add("wind.x", Value{1.0f}); },
                ThrowsMessage<Error>(HasSubstr("'wind.x'")));
    EXPECT_EQ(parameters.size(), 3u);
}

TEST(Parameters, IterateSortedByName) {
    Parameters parameters = make_parameters();
    parameters.add("damping", Value{0.5f});
    std::vector<std::string> names;
    for (const Attribute& parameter : parameters.all()) {
        names.push_back(parameter.name());
    }
    EXPECT_THAT(names, ElementsAre("colour_bins", "damping", "gravity", "time_step"));
    EXPECT_THAT(parameters.names(), ElementsAre("colour_bins", "damping", "gravity", "time_step"));
}

TEST(Parameters, ResetToInitialRestoresCapturedValues) {
    Parameters parameters = make_parameters();
    parameters.capture_initial();
    EXPECT_TRUE(parameters.has_initial());
    parameters.apply("time_step", Op::Div, Value{std::int32_t{4}});
    parameters.set("gravity.y", Value{0.0f});
    parameters.clear_dirty();
    parameters.reset_to_initial();
    EXPECT_EQ(parameters.as<float>("time_step"), 0.001f);
    EXPECT_EQ(parameters.as<Float3>("gravity"), (Float3{0, -9.75f, 0}));
    EXPECT_EQ(parameters.get("colour_bins").dirty(), (DirtyRange{0, 1}));
}

TEST(Parameters, ResetToInitialNeedsEveryParameterCaptured) {
    Parameters parameters = make_parameters();
    parameters.capture_initial();
    parameters.add("damping", Value{0.5f});
    parameters.set("time_step", Value{1.0f});
    EXPECT_FALSE(parameters.has_initial());
    EXPECT_THAT([&] { parameters.reset_to_initial(); },
                ThrowsMessage<Error>(HasSubstr("'damping'")));
    EXPECT_EQ(parameters.as<float>("time_step"), 1.0f);  // nothing restored
}

TEST(Parameters, MarkAllDirtyMarksEveryParameter) {
    Parameters parameters = make_parameters();
    parameters.mark_all_dirty();
    for (const Attribute& parameter : parameters.all()) {
        EXPECT_EQ(parameter.dirty(), (DirtyRange{0, 1})) << parameter.name();
    }
}

TEST(Parameters, DeepCopyIsIndependent) {
    Parameters parameters = make_parameters();
    Parameters copy = parameters.deep_copy();
    copy.set("time_step", Value{0.5f});
    EXPECT_EQ(parameters.as<float>("time_step"), 0.001f);
    EXPECT_EQ(copy.as<float>("time_step"), 0.5f);
    EXPECT_EQ(copy.as<std::uint32_t>("colour_bins"), 16u);
    EXPECT_NE(copy.get("gravity").mutex(), parameters.get("gravity").mutex());
}

}  // namespace
}  // namespace viper

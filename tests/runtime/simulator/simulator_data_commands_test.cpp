// Specification of the data commands (thesis §2.3, §6.5): applied between iterations to the
// active data set, with the simulator's hooks called afterwards; a command that cannot be
// applied changes nothing, is reported, and the simulator goes on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>

#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/simulator/data_commands.hpp"
#include "recording_simulator.hpp"

namespace viper {
namespace {

using namespace std::chrono_literals;
using test::RecordingSimulator;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::Pair;

constexpr auto kPatience = 5s;

std::vector<float> x_components(Attribute& attribute) {
    std::vector<float> xs;
    for (std::size_t i = 0; i < attribute.size(); ++i) {
        xs.push_back(attribute.at<Float3>(i).x);
    }
    return xs;
}

std::vector<float> floats(Attribute& attribute) {
    std::vector<float> values;
    for (std::size_t i = 0; i < attribute.size(); ++i) {
        values.push_back(attribute.at<float>(i));
    }
    return values;
}

TEST(DataCommands, SetParameterThroughAViewChangesOneComponent) {
    RecordingSimulator simulator;
    simulator.submit(commands::SetParameter{"gravity.y", -1.5f});
    simulator.run_iterations(0);
    EXPECT_EQ(simulator.gravity_y(), -1.5f);
    EXPECT_EQ(simulator.data_sets().active().parameters().as<Float3>("gravity"),
              (Float3{0, -1.5f, 0}));
    EXPECT_THAT(simulator.parameters_changed(), ElementsAre("gravity.y"));
    EXPECT_THAT(simulator.command_errors(), IsEmpty());
}

TEST(DataCommands, SetParameterConvertsAScalarAndStoresAVectorOfTheParametersType) {
    RecordingSimulator simulator;
    simulator.submit(commands::SetParameter{"time_step", std::int32_t{2}});
    simulator.submit(commands::SetParameter{"gravity", Float3{1, 2, 3}});
    simulator.run_iterations(0);
    EXPECT_EQ(simulator.time_step(), 2.0f);
    EXPECT_EQ(simulator.data_sets().active().parameters().as<Float3>("gravity"), (Float3{1, 2, 3}));
}

TEST(DataCommands, ModifyParameterAppliesTheOperation) {
    RecordingSimulator simulator;
    simulator.submit(commands::ModifyParameter{"time_step", Op::Mul, 2.0f});  // §6.5's example
    simulator.submit(commands::ModifyParameter{"gravity.y", Op::Add, 1.0f});
    simulator.run_iterations(0);
    EXPECT_EQ(simulator.time_step(), 1.0f);
    EXPECT_FLOAT_EQ(simulator.gravity_y(), -8.81f);
    EXPECT_THAT(simulator.parameters_changed(), ElementsAre("time_step", "gravity.y"));
}

TEST(DataCommands, ModifyAttributeChangesOnlyTheSelectedObjects) {
    RecordingSimulator simulator;
    simulator.submit(commands::ModifyAttribute{"spheres", "velocity.x", Op::Add, 1.0f, {1, 3}});
    simulator.submit(commands::ModifyAttribute{"spheres", "radius", Op::Mul, 10.0f, {}});
    simulator.run_iterations(0);
    EXPECT_THAT(x_components(simulator.spheres("velocity")), ElementsAre(1, 2, 1, 2));
    EXPECT_EQ(simulator.spheres("velocity").at<Float3>(1), (Float3{2, 0, 0}))
        << "only the x component";
    EXPECT_THAT(floats(simulator.spheres("radius")), ElementsAre(10, 20, 30, 40))
        << "no indices means all objects";
}

TEST(DataCommands, ModifyAttributeMarksTheChangedElementsDirty) {
    RecordingSimulator simulator;
    simulator.spheres("velocity").clear_dirty();
    simulator.submit(commands::ModifyAttribute{"spheres", "velocity.x", Op::Add, 1.0f, {1, 2}});
    simulator.run_iterations(0);
    EXPECT_EQ(simulator.spheres("velocity").dirty(), (DirtyRange{1, 3}));
}

TEST(DataCommands, SetAttributeElementStoresOneElement) {
    RecordingSimulator simulator;
    simulator.submit(commands::SetAttributeElement{"spheres", "position", 2, Float3{7, 8, 9}});
    simulator.submit(commands::SetAttributeElement{"spheres", "radius", 0, 0.25f});
    simulator.run_iterations(0);
    EXPECT_EQ(simulator.spheres("position").at<Float3>(2), (Float3{7, 8, 9}));
    EXPECT_EQ(simulator.spheres("radius").at<float>(0), 0.25f);
}

TEST(DataCommands, AddAndRemoveObjectsResizeTheGroupAndCallOnObjectsChanged) {
    RecordingSimulator simulator;
    simulator.submit(commands::AddObjects{"spheres", 2});
    simulator.run_iterations(0);
    EXPECT_THAT(floats(simulator.spheres("radius")), ElementsAre(1, 2, 3, 4, 1, 1))
        << "new objects take the default values";

    simulator.submit(commands::RemoveObjects{"spheres", {0, 2}});
    simulator.run_iterations(0);
    EXPECT_THAT(simulator.objects_changed(), ElementsAre(Pair("spheres", 6), Pair("spheres", 4)));
    EXPECT_EQ(simulator.data_sets().active().group("spheres").size(), 4u);
    EXPECT_EQ(simulator.spheres("radius").size(), 4u);
}

TEST(DataCommands, ResetRestoresTheInitialDataOfTheActiveSet) {
    RecordingSimulator simulator;
    simulator.control_sequence().program({"integrate"});
    simulator.submit(commands::ModifyParameter{"gravity.y", Op::Assign, 0.0f});
    simulator.submit(commands::AddObjects{"spheres", 3});
    simulator.run_iterations(2);
    ASSERT_EQ(x_components(simulator.spheres("position")).front(), 1.0f) << "integrated";

    simulator.submit(commands::Reset{});
    simulator.run_iterations(0);
    EXPECT_THAT(x_components(simulator.spheres("position")), ElementsAre(0, 1, 2, 3));
    EXPECT_FLOAT_EQ(simulator.gravity_y(), -9.81f);
    EXPECT_EQ(simulator.resets(), 1);
    EXPECT_EQ(simulator.iteration(), 2u) << "the iteration count is not reset";
}

TEST(DataCommands, SwitchDataSetChangesTheActiveSet) {
    RecordingSimulator simulator;
    simulator.submit(commands::SwitchDataSet{"empty"});
    simulator.run_iterations(0);
    EXPECT_EQ(simulator.data_sets().active().name(), "empty");
    EXPECT_EQ(simulator.gravity_y(), 0.0f);
    EXPECT_EQ(simulator.data_set_switches(), 1);

    simulator.submit(commands::ModifyParameter{"time_step", Op::Add, 1.0f});
    simulator.submit(commands::SwitchDataSet{"lab"});
    simulator.run_iterations(0);
    EXPECT_EQ(simulator.time_step(), 0.5f) << "commands act on the active set only";
    EXPECT_EQ(simulator.data_sets().get("empty").parameters().as<float>("time_step"), 2.0f);
}

TEST(DataCommands, ABadCommandIsReportedNamingWhatFailedAndChangesNothing) {
    RecordingSimulator simulator;
    simulator.submit(commands::ModifyAttribute{"sphers", "velocity.x", Op::Add, 1.0f, {}});
    simulator.submit(commands::ModifyAttribute{"spheres", "velocty", Op::Add, 1.0f, {}});
    simulator.submit(commands::ModifyAttribute{"spheres", "radius", Op::Add, 1.0f, {0, 4}});
    simulator.submit(commands::SetAttributeElement{"spheres", "radius", 9, 1.0f});
    simulator.submit(commands::RemoveObjects{"spheres", {1, 4}});
    simulator.submit(commands::SetParameter{"gravity.q", 1.0f});
    simulator.submit(commands::ModifyParameter{"time_step", Op::Mul, Float3{1, 2, 3}});
    simulator.submit(commands::SwitchDataSet{"lob"});
    simulator.submit(commands::Step{1});
    EXPECT_EQ(simulator.run_iterations(1), 1u) << "the simulator goes on";

    const auto errors = simulator.command_errors();
    ASSERT_EQ(errors.size(), 8u);
    EXPECT_EQ(errors[0].command, "ModifyAttribute sphers.velocity.x += 1 on all objects");
    EXPECT_THAT(errors[0].message, HasSubstr("sphers"));
    EXPECT_THAT(errors[0].message, HasSubstr("spheres"));  // lists what exists
    EXPECT_THAT(errors[1].message, HasSubstr("velocty"));
    EXPECT_THAT(errors[2].message, HasSubstr("index 4 out of range"));
    EXPECT_THAT(errors[2].message, HasSubstr("radius"));
    EXPECT_THAT(errors[3].message, HasSubstr("index 9 out of range"));
    EXPECT_THAT(errors[4].message, HasSubstr("object 4"));
    EXPECT_THAT(errors[5].message, HasSubstr("gravity.q"));
    EXPECT_THAT(errors[6].message, HasSubstr("scalar modifier"));
    EXPECT_THAT(errors[7].message, HasSubstr("lob"));
    for (const auto& error : errors) {
        EXPECT_EQ(error.iteration, 0u);
    }

    EXPECT_THAT(floats(simulator.spheres("radius")), ElementsAre(1, 2, 3, 4))
        << "the partly valid selection changed nothing";
    EXPECT_EQ(simulator.data_sets().active().group("spheres").size(), 4u);
    EXPECT_EQ(simulator.time_step(), 0.5f);
    EXPECT_EQ(simulator.data_sets().active().name(), "lab");
    EXPECT_THAT(simulator.objects_changed(), IsEmpty()) << "no hooks for rejected commands";
    EXPECT_THAT(simulator.parameters_changed(), IsEmpty());
}

TEST(DataCommands, ABadCommandDoesNotStopARunningSimulator) {
    RecordingSimulator simulator;
    simulator.start_thread();
    simulator.submit(commands::Start{});
    ASSERT_TRUE(simulator.wait_until_iteration(2, kPatience));
    simulator.submit(commands::ModifyParameter{"gravty.y", Op::Mul, 2.0f});
    simulator.submit(commands::Pause{});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    const std::uint64_t paused_at = simulator.iteration();
    simulator.submit(commands::Step{3});
    ASSERT_TRUE(simulator.wait_until_idle(kPatience));
    EXPECT_EQ(simulator.iteration(), paused_at + 3);
    const auto errors = simulator.command_errors();
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_THAT(errors[0].message, HasSubstr("gravty.y"));
    EXPECT_GE(errors[0].iteration, 2u);
    EXPECT_NO_THROW(simulator.stop());
}

TEST(DataCommands, MaterialsAreReachedByTheirGroupName) {
    DataSets sets;
    DataSet& set = sets.add("lab");
    set.materials().add_attribute("friction", ElementType::Float, 0.5f);
    set.materials().add_objects(2);
    apply_command(sets, commands::ModifyAttribute{"materials", "friction", Op::Mul, 2.0f, {1}});
    EXPECT_EQ(set.materials().attribute("friction").at<float>(0), 0.5f);
    EXPECT_EQ(set.materials().attribute("friction").at<float>(1), 1.0f);
}

TEST(Describe, NamesTheCommandAndItsOperands) {
    EXPECT_EQ(describe(commands::Step{10}), "Step 10");
    EXPECT_EQ(describe(commands::ModifyParameter{"time_step", Op::Mul, 2.0f}),
              "ModifyParameter time_step *= 2");
    EXPECT_EQ(describe(commands::ModifyAttribute{"spheres", "velocity.x", Op::Sub, 1.5f, {1, 2}}),
              "ModifyAttribute spheres.velocity.x -= 1.5 on 2 objects");
    EXPECT_EQ(describe(commands::SetAttributeElement{"spheres", "position", 3, Float3{1, 2, 3}}),
              "SetAttributeElement spheres.position[3] = (1, 2, 3)");
    EXPECT_EQ(describe(commands::AddObjects{"spheres", 1}), "AddObjects 1 object to spheres");
    EXPECT_EQ(describe(commands::RemoveObjects{"spheres", {1, 2}}),
              "RemoveObjects 2 objects from spheres");
    EXPECT_EQ(describe(commands::SwitchDataSet{"empty"}), "SwitchDataSet empty");
    EXPECT_EQ(describe(commands::Custom{"split materials", nullptr}), "Custom split materials");
}

}  // namespace
}  // namespace viper

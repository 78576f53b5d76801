// Specification: data-set attributes are mirrored in device buffers as thesis §3.1 describes —
// one buffer per attribute type sized for the largest data set, and uploads of exactly the
// dirty element range (checked by reading the device buffer back).
#include "libcompute/runtime/data/device_sync.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "libcompute/runtime/error.hpp"
#include "support/test_context.hpp"

namespace viper {
namespace {

using ::testing::HasSubstr;

constexpr float kSentinel = -777.f;

// Two data sets with the same sphere group, 10 and 25 spheres.
class DeviceSync : public ::testing::Test {
  protected:
    void SetUp() override {
        for (const auto& [name, count] : {std::pair{"small", 10}, std::pair{"large", 25}}) {
            auto& set = data_sets.add(name);
            auto& grains = set.add_group("grains", ObjectType::Sphere, count);
            grains.add_attribute("position", ElementType::Float3, Float3{},
                                 BufferFlags::Simulation);
            grains.add_attribute("radius", ElementType::Float, 0.5f,
                                 BufferFlags::Simulation | BufferFlags::Visualization);
            grains.add_attribute("selected", ElementType::UInt, 0u, BufferFlags::Visualization);
            grains.add_attribute("scratch", ElementType::Float, 0.f, BufferFlags::None);
            set.parameters().add("gravity", Float3{0, -9.81f, 0}, BufferFlags::Simulation);
        }
    }
    void TearDown() override {
        release_device_buffers(data_sets, buffers(), BufferRole::Simulation);
        release_device_buffers(data_sets, buffers(), BufferRole::Visualization);
    }
    static BufferManager& buffers() { return testing::test_context().buffers(); }
    ObjectGroup& grains(const char* set) { return data_sets.get(set).group("grains"); }

    DataSets data_sets;
};

TEST_F(DeviceSync, OneBufferPerAttributeTypeSizedForTheLargestDataSet) {
    allocate_device_buffers(data_sets, buffers(), BufferRole::Simulation);
    auto& small = grains("small");
    auto& large = grains("large");
    const auto position = small.attribute("position").simulation_buffer();
    ASSERT_NE(position, kNoBuffer);
    EXPECT_EQ(large.attribute("position").simulation_buffer(), position);
    EXPECT_EQ(buffers().size(position), 25 * sizeof(Float3));
    EXPECT_EQ(buffers().size(large.attribute("radius").simulation_buffer()), 25 * sizeof(float));
    // Attributes that need no simulation buffer get none.
    EXPECT_EQ(small.attribute("selected").simulation_buffer(), kNoBuffer);
    EXPECT_EQ(small.attribute("scratch").simulation_buffer(), kNoBuffer);
    EXPECT_NE(data_sets.get("small").parameters().get("gravity").simulation_buffer(), kNoBuffer);

    allocate_device_buffers(data_sets, buffers(), BufferRole::Visualization);
    EXPECT_NE(small.attribute("selected").visualization_buffer(), kNoBuffer);
    EXPECT_NE(small.attribute("radius").visualization_buffer(),
              small.attribute("radius").simulation_buffer());
    EXPECT_EQ(small.attribute("position").visualization_buffer(), kNoBuffer);
}

TEST_F(DeviceSync, UploadsExactlyTheMergedDirtyRange) {
    allocate_device_buffers(data_sets, buffers(), BufferRole::Simulation);
    auto& set = data_sets.get("large");
    push_dirty(set, buffers(), BufferRole::Simulation);  // everything, once
    auto& radius = grains("large").attribute("radius");
    const auto id = radius.simulation_buffer();
    buffers().fill(id, kSentinel);

    radius.set(3, 1.f);
    radius.set(5, 2.f);
    radius.set(8, 3.f);  // dirty ranges merge to [3, 9)
    ASSERT_EQ(radius.dirty(), (DirtyRange{3, 9}));
    buffers().reset_transfer_counters();
    const auto stats = push_dirty(set, buffers(), BufferRole::Simulation);

    EXPECT_EQ(stats.bytes, 6 * sizeof(float));
    EXPECT_EQ(stats.transfers, 1u);
    EXPECT_EQ(buffers().transfers().bytes_written, 6 * sizeof(float));
    EXPECT_TRUE(radius.dirty().empty());
    const auto device = buffers().read_all<float>(id);
    for (std::size_t i = 0; i < 25; ++i) {
        const float expected = (i >= 3 && i < 9) ? radius.at<float>(i) : kSentinel;
        EXPECT_EQ(device[i], expected) << "element " << i;
    }
    // Nothing dirty: nothing is sent.
    EXPECT_EQ(push_dirty(set, buffers(), BufferRole::Simulation).bytes, 0u);
}

TEST_F(DeviceSync, ViewWritesUploadTheWholeElementOfTheBase) {
    allocate_device_buffers(data_sets, buffers(), BufferRole::Simulation);
    auto& set = data_sets.get("small");
    push_dirty(set, buffers(), BufferRole::Simulation);
    auto& group = grains("small");
    group.attribute("position.y").set(2, 4.25f);
    const auto stats = push_dirty(set, buffers(), BufferRole::Simulation);
    EXPECT_EQ(stats.bytes, sizeof(Float3));  // element 2, all 16 bytes
    const auto device = buffers().read_all<Float3>(group.attribute("position").simulation_buffer());
    EXPECT_EQ(device[2].y, 4.25f);
    EXPECT_EQ(device[2].x, 0.f);
}

TEST_F(DeviceSync, GrowingPastTheBufferResizesAndUploadsEverything) {
    allocate_device_buffers(data_sets, buffers(), BufferRole::Simulation);
    auto& set = data_sets.get("large");
    push_dirty(set, buffers(), BufferRole::Simulation);
    auto& group = grains("large");
    const auto first_new = group.add_objects(15);  // 40 > 25 allocated
    group.attribute("radius").set(first_new + 14, 9.f);
    push_dirty(set, buffers(), BufferRole::Simulation);
    const auto id = group.attribute("radius").simulation_buffer();
    EXPECT_EQ(buffers().size(id), 40 * sizeof(float));
    const auto device = buffers().read_all<float>(id);
    EXPECT_EQ(device[0], 0.5f);
    EXPECT_EQ(device[39], 9.f);
}

TEST_F(DeviceSync, SwitchingDataSetsUploadsTheWholeNewSet) {
    allocate_device_buffers(data_sets, buffers(), BufferRole::Simulation);
    push_dirty(data_sets.active(), buffers(), BufferRole::Simulation);
    auto& now_active = data_sets.switch_to("large");
    const auto stats = push_dirty(now_active, buffers(), BufferRole::Simulation);
    EXPECT_EQ(stats.bytes, 25 * sizeof(Float3) + 25 * sizeof(float) + sizeof(Float3));
}

TEST_F(DeviceSync, PullReadsDeviceResultsIntoTheHostAttribute) {
    allocate_device_buffers(data_sets, buffers(), BufferRole::Simulation);
    auto& radius = grains("small").attribute("radius");
    std::vector<float> computed(10);
    for (std::size_t i = 0; i < 10; ++i)
        computed[i] = 0.1f * static_cast<float>(i);
    buffers().write(radius.simulation_buffer(), std::span<const float>(computed));
    radius.clear_dirty();
    const auto stats = pull(radius, buffers(), BufferRole::Simulation, 4, 3);
    EXPECT_EQ(stats.bytes, 3 * sizeof(float));
    EXPECT_EQ(radius.at<float>(3), 0.5f);
    EXPECT_EQ(radius.at<float>(4), computed[4]);
    EXPECT_EQ(radius.at<float>(6), computed[6]);
    EXPECT_EQ(radius.at<float>(7), 0.5f);
    EXPECT_TRUE(radius.dirty().empty());  // pulled data is what the device has already

    const auto all = pull_all(data_sets.get("small"), buffers(), BufferRole::Simulation);
    EXPECT_EQ(all.bytes, 10 * sizeof(Float3) + 10 * sizeof(float) + sizeof(Float3));
    EXPECT_EQ(radius.at<float>(9), computed[9]);
}

TEST_F(DeviceSync, PushWithoutAllocationNamesTheAttribute) {
    try {
        push_dirty(data_sets.get("small"), buffers(), BufferRole::Simulation);
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("grains.position"));
        EXPECT_THAT(error.what(), HasSubstr("allocate_device_buffers"));
    }
}

}  // namespace
}  // namespace viper

// Specification: devices are enumerated, chosen by selector or VIPER_DEVICE, and described.
#include "libcompute/runtime/opencl/context.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "libcompute/runtime/error.hpp"
#include "support/test_context.hpp"

namespace viper {
namespace {

using ::testing::HasSubstr;

TEST(Devices, AreListedWithTheirFacts) {
    const auto devices = list_devices();
    ASSERT_FALSE(devices.empty());
    for (const auto& device : devices) {
        EXPECT_FALSE(device.name.empty());
        EXPECT_GT(device.compute_units, 0u);
        EXPECT_GT(device.max_work_group_size, 0u);
        EXPECT_GE(device.global_memory_bytes, device.max_allocation_bytes);
        EXPECT_THAT(device.opencl_c_version, HasSubstr("OpenCL C"));
    }
}

TEST(Devices, DefaultPrefersAGpuElseACpu) {
    const auto devices = list_devices();
    const bool any_gpu = std::any_of(devices.begin(), devices.end(),
                                     [](const auto& d) { return d.kind == DeviceKind::Gpu; });
    const auto chosen = select_device("");
    EXPECT_EQ(chosen.kind, any_gpu ? DeviceKind::Gpu : DeviceKind::Cpu);
}

TEST(Devices, SelectorsByIndexPairAndNameAgree) {
    const auto devices = list_devices();
    const auto& first = devices.front();
    EXPECT_EQ(select_device("0").name, first.name);
    EXPECT_EQ(select_device(std::to_string(first.platform_index) + ":" +
                            std::to_string(first.device_index))
                  .name,
              first.name);
    // A case-insensitive substring of the device name.
    std::string part = first.name.substr(0, std::min<std::size_t>(first.name.size(), 6));
    std::transform(part.begin(), part.end(), part.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    EXPECT_EQ(select_device(part).name, first.name);
}

TEST(Devices, UnmatchedSelectorListsTheDevices) {
    try {
        (void)select_device("no-such-device-anywhere");
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("no-such-device-anywhere"));
        EXPECT_THAT(error.what(), HasSubstr(list_devices().front().name));
    }
    EXPECT_THROW((void)select_device("99"), Error);
    EXPECT_THROW((void)select_device("7:7"), Error);
}

TEST(Devices, EnvironmentVariableChoosesWhenNoSelectorIsGiven) {
    const char* previous = std::getenv("VIPER_DEVICE");
    const std::string saved = previous ? previous : "";
    ::setenv("VIPER_DEVICE", "no-such-device-anywhere", 1);
    EXPECT_THROW((void)select_device(""), Error);
    ::setenv("VIPER_DEVICE", "0", 1);
    EXPECT_EQ(select_device("").name, list_devices().front().name);
    if (previous)
        ::setenv("VIPER_DEVICE", saved.c_str(), 1);
    else
        ::unsetenv("VIPER_DEVICE");
}

TEST(Devices, DescriptionNamesTheDeviceAndItsMemory) {
    const auto text = describe(testing::test_context().device());
    EXPECT_THAT(text, HasSubstr(testing::test_context().device().name));
    EXPECT_THAT(text, HasSubstr("global memory"));
    EXPECT_THAT(text, HasSubstr("compute units"));
}

}  // namespace
}  // namespace viper

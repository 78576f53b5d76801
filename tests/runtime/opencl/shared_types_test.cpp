// Specification: the structs of kernels/common/viper_shared.h have the same layout on the
// device as on the host (the host side is static_asserted in shared_types.hpp).
#include "libcompute/runtime/opencl/shared_types.hpp"

#include <gtest/gtest.h>

#include "support/test_context.hpp"

namespace viper {
namespace {

TEST(SharedTypes, DeviceLayoutMatchesTheHost) {
    auto& context = testing::test_context();
    auto& kernels = context.kernels();
    auto& buffers = context.buffers();
    const auto kernel = kernels.create_kernel("common/self_check.cl", "shared_layout");
    const auto out = buffers.create("shared-layout", 16 * sizeof(std::uint32_t));
    buffers.fill(out, std::uint32_t{0xFFFFFFFF});
    kernels.set_arg(kernel, 0, out);
    kernels.enqueue(kernel, 1);
    const auto layout = buffers.read_all<std::uint32_t>(out);
    EXPECT_EQ(layout[0], std::uint32_t{VP_SHARED_LAYOUT_VERSION});
    EXPECT_EQ(layout[1], sizeof(vp_self_check_params));
    EXPECT_EQ(layout[2], offsetof(vp_self_check_params, offset));
    EXPECT_EQ(layout[3], offsetof(vp_self_check_params, scale));
    EXPECT_EQ(layout[4], offsetof(vp_self_check_params, count));
    buffers.destroy(out);
}

}  // namespace
}  // namespace viper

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
    const auto out = buffers.create("shared-layout", kSharedLayout.size() * sizeof(std::uint32_t));
    buffers.fill(out, std::uint32_t{0xFFFFFFFF});
    kernels.set_arg(kernel, 0, out);
    kernels.enqueue(kernel, 1);
    const auto layout = buffers.read_all<std::uint32_t>(out);
    // Every entry: a struct size or a field offset as the device compiler sees it.
    for (std::size_t k = 0; k < kSharedLayout.size(); ++k)
        EXPECT_EQ(layout[k], kSharedLayout[k]) << "entry " << k << " of shared_layout";
    buffers.destroy(out);
}

}  // namespace
}  // namespace viper

// Specification: programs build from embedded sources (cached per source and options), kernels
// run with the right results, and every failure carries the symbolic code or the build log.
#include "libcompute/runtime/opencl/kernel_manager.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/shared_types.hpp"
#include "support/test_context.hpp"

namespace viper {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

struct SelfCheckBuffers {
    BufferId x, y, sums;
};

TEST(KernelManager, SelfCheckKernelMatchesTheCpu) {
    auto& context = testing::test_context();
    auto& kernels = context.kernels();
    auto& buffers = context.buffers();
    constexpr std::size_t n = 1000;  // not a multiple of the local size: exercises the guard
    std::vector<cl_float4> x(n);
    for (std::size_t i = 0; i < n; ++i)
        x[i] = cl_float4{{float(i), float(i) * 0.5f, -float(i), 1.0f}};
    const auto x_id = buffers.create("self-check-x", n * sizeof(cl_float4));
    const auto y_id = buffers.create("self-check-y", n * sizeof(cl_float4));
    const std::size_t global = round_up(n, VP_SELF_CHECK_LOCAL_SIZE);
    const std::size_t groups = global / VP_SELF_CHECK_LOCAL_SIZE;
    const auto sums_id = buffers.create("self-check-sums", groups * sizeof(float));
    buffers.write(x_id, std::span<const cl_float4>(x));

    const auto kernel = kernels.create_kernel("common/self_check.cl", "self_check_saxpy");
    vp_self_check_params params{};
    params.offset = cl_float4{{1.f, 2.f, 3.f, 4.f}};
    params.scale = 2.0f;
    params.count = n;
    kernels.set_arg(kernel, 0, x_id);
    kernels.set_arg(kernel, 1, y_id);
    kernels.set_arg(kernel, 2, sums_id);
    kernels.set_arg(kernel, 3, params);
    kernels.enqueue(kernel, global, VP_SELF_CHECK_LOCAL_SIZE);

    const auto y = buffers.read_all<cl_float4>(y_id);
    for (std::size_t i = 0; i < n; ++i) {
        // 2*x + offset is exact in float for these small integers and halves.
        ASSERT_EQ(y[i].s[0], 2.f * x[i].s[0] + 1.f) << i;
        ASSERT_EQ(y[i].s[1], 2.f * x[i].s[1] + 2.f) << i;
        ASSERT_EQ(y[i].s[2], 2.f * x[i].s[2] + 3.f) << i;
        ASSERT_EQ(y[i].s[3], 2.f * x[i].s[3] + 4.f) << i;
    }
    // Per-group sums of y.x = 2i + 1 over each group's valid indices; every partial sum is an
    // integer below 2^24, so float addition is exact in any order.
    const auto sums = buffers.read_all<float>(sums_id);
    for (std::size_t g = 0; g < groups; ++g) {
        double expected = 0;
        for (std::size_t i = g * VP_SELF_CHECK_LOCAL_SIZE;
             i < std::min(n, (g + 1) * VP_SELF_CHECK_LOCAL_SIZE); ++i)
            expected += 2.0 * double(i) + 1.0;
        EXPECT_EQ(sums[g], float(expected)) << "group " << g;
    }
    buffers.destroy(x_id);
    buffers.destroy(y_id);
    buffers.destroy(sums_id);
}

TEST(KernelManager, CachesProgramsPerSourceAndOptions) {
    auto& kernels = testing::test_context().kernels();
    const auto first = kernels.build_program("common/self_check.cl");
    const auto hits = kernels.program_cache_hits();
    EXPECT_EQ(kernels.build_program("common/self_check.cl"), first);
    EXPECT_EQ(kernels.program_cache_hits(), hits + 1);
    const auto other =
        kernels.build_program("common/self_check.cl", {{{"VIPER_TEST_DEFINE", "1"}}, ""});
    EXPECT_NE(other, first);
}

TEST(KernelManager, OptionsAlwaysSelectOpenClC12) {
    BuildOptions options{{{"A", "1"}, {"B", ""}}, "-cl-mad-enable"};
    EXPECT_EQ(options.to_string(), "-cl-std=CL1.2 -DA=1 -DB -cl-mad-enable");
}

TEST(KernelManager, SyntaxErrorReportsTheBuildLogWithLineNumber) {
    auto& kernels = testing::test_context().kernels();
    const std::string broken =
        "__kernel void broken(__global float* x) {\n"
        "    x[0] = 1.0f;\n"
        "    x[1] = undeclared_name + ;\n"
        "}\n";
    try {
        (void)kernels.build_program_from_source("broken.cl", broken);
        FAIL() << "expected a build error";
    } catch (const Error& error) {
        const std::string message = error.what();
        EXPECT_THAT(message, HasSubstr("broken.cl"));
        EXPECT_THAT(message, HasSubstr("CL_BUILD_PROGRAM_FAILURE"));
        EXPECT_THAT(message, HasSubstr("build log:"));
        // The compiler's diagnostic with file and line 3 (col varies by compiler).
        EXPECT_THAT(message, HasSubstr("broken.cl:3:"));
        EXPECT_THAT(message, HasSubstr("-cl-std=CL1.2"));
    }
}

TEST(KernelManager, WrongWorkGroupSizeReportsTheSymbolicCode) {
    auto& context = testing::test_context();
    auto& kernels = context.kernels();
    auto& buffers = context.buffers();
    const auto kernel = kernels.create_kernel("common/self_check.cl", "self_check_saxpy");
    const auto x = buffers.create("wg-x", 128 * sizeof(cl_float4));
    const auto y = buffers.create("wg-y", 128 * sizeof(cl_float4));
    const auto sums = buffers.create("wg-sums", 4 * sizeof(float));
    vp_self_check_params params{};
    params.count = 128;
    kernels.set_arg(kernel, 0, x);
    kernels.set_arg(kernel, 1, y);
    kernels.set_arg(kernel, 2, sums);
    kernels.set_arg(kernel, 3, params);
    // The kernel requires a work-group of VP_SELF_CHECK_LOCAL_SIZE; half of it is invalid.
    try {
        kernels.enqueue(kernel, 128, VP_SELF_CHECK_LOCAL_SIZE / 2);
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("clEnqueueNDRangeKernel"));
        EXPECT_THAT(error.what(), HasSubstr("self_check_saxpy"));
        EXPECT_THAT(error.what(), HasSubstr("CL_INVALID_WORK_GROUP_SIZE"));
    }
    buffers.destroy(x);
    buffers.destroy(y);
    buffers.destroy(sums);
}

TEST(KernelManager, BadArgumentsAndNamesAreReported) {
    auto& kernels = testing::test_context().kernels();
    const auto kernel = kernels.create_kernel("common/self_check.cl", "self_check_saxpy");
    try {
        kernels.set_arg(kernel, 9, 1.0f);
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("CL_INVALID_ARG_INDEX"));
        EXPECT_THAT(error.what(), HasSubstr("argument 9"));
    }
    try {
        (void)kernels.create_kernel("common/self_check.cl", "no_such_kernel");
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("no_such_kernel"));
        EXPECT_THAT(error.what(), HasSubstr("CL_INVALID_KERNEL_NAME"));
        EXPECT_THAT(error.what(), HasSubstr("self_check_saxpy"));  // what the program defines
    }
}

TEST(KernelManager, ProfilingReportsEveryLaunch) {
    auto& context = testing::test_context();
    ASSERT_TRUE(context.profiling());
    auto& kernels = context.kernels();
    auto& buffers = context.buffers();
    const auto kernel = kernels.create_kernel("common/self_check.cl", "shared_layout");
    const auto out = buffers.create("layout-out", 16 * sizeof(std::uint32_t));
    kernels.set_arg(kernel, 0, out);
    kernels.reset_timings();
    for (int i = 0; i < 5; ++i)
        kernels.enqueue(kernel, 1);
    const auto timings = kernels.timings();
    const auto found = std::find_if(timings.begin(), timings.end(),
                                    [](const auto& t) { return t.kernel == "shared_layout"; });
    ASSERT_NE(found, timings.end());
    EXPECT_EQ(found->launches, 5u);
    EXPECT_GE(found->total_ms, 0.0);
    EXPECT_LE(found->min_ms, found->max_ms);
    buffers.destroy(out);
}

}  // namespace
}  // namespace viper

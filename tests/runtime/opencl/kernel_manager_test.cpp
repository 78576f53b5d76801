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

// Reverses each work-group's slice through a __local scratch argument and scales it: checks
// buffer, scalar and local arguments, a 2-D-free 1-D launch and the out-of-range guard.
constexpr const char* kReverseSource = R"(
__kernel void reverse_scale(__global const int* in, __global int* out, __local int* scratch,
                            const int factor, const uint count) {
    const uint i = get_global_id(0);
    const uint lid = get_local_id(0);
    const uint size = get_local_size(0);
    scratch[lid] = i < count ? in[i] : 0;
    barrier(CLK_LOCAL_MEM_FENCE);
    const uint source = get_group_id(0) * size + (size - 1 - lid);
    if (i < count && source < count) out[i] = factor * scratch[size - 1 - lid];
}
)";

TEST(KernelManager, RunsAKernelWithBufferScalarAndLocalArguments) {
    auto& context = testing::test_context();
    auto& kernels = context.kernels();
    auto& buffers = context.buffers();
    constexpr std::size_t n = 256;
    constexpr std::size_t local = 32;
    std::vector<std::int32_t> in(n);
    for (std::size_t i = 0; i < n; ++i)
        in[i] = static_cast<std::int32_t>(i);
    const auto in_id = buffers.create("reverse-in", n * sizeof(std::int32_t));
    const auto out_id = buffers.create("reverse-out", n * sizeof(std::int32_t));
    buffers.write(in_id, std::span<const std::int32_t>(in));
    buffers.fill(out_id, std::int32_t{-1});

    const auto program = kernels.build_program_from_source("reverse.cl", kReverseSource);
    const auto kernel = kernels.create_kernel(program, "reverse_scale");
    EXPECT_EQ(kernels.kernel_name(kernel), "reverse_scale");
    kernels.set_arg(kernel, 0, in_id);
    kernels.set_arg(kernel, 1, out_id);
    kernels.set_local_arg(kernel, 2, local * sizeof(std::int32_t));
    kernels.set_arg(kernel, 3, std::int32_t{3});
    kernels.set_arg(kernel, 4, static_cast<std::uint32_t>(n));
    kernels.enqueue(kernel, n, local);

    const auto out = buffers.read_all<std::int32_t>(out_id);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t group_start = i / local * local;
        const auto mirrored = static_cast<std::int32_t>(group_start + (local - 1 - i % local));
        ASSERT_EQ(out[i], 3 * mirrored) << "element " << i;
    }
    buffers.destroy(in_id);
    buffers.destroy(out_id);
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

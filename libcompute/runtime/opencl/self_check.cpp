#include "libcompute/runtime/opencl/self_check.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <vector>

#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/runtime/opencl/shared_types.hpp"

namespace viper {

namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

bool layout_matches(ComputeContext& context, ProgramId program) {
    auto& kernels = context.kernels();
    auto& buffers = context.buffers();
    const auto kernel = kernels.create_kernel(program, "shared_layout");
    const auto out =
        buffers.create("self-check layout", kSharedLayout.size() * sizeof(std::uint32_t));
    kernels.set_arg(kernel, 0, out);
    kernels.enqueue(kernel, 1);
    const auto layout = buffers.read_all<std::uint32_t>(out);
    buffers.destroy(out);
    return std::equal(kSharedLayout.begin(), kSharedLayout.end(), layout.begin());
}

}  // namespace

SelfCheckResult run_self_check(ComputeContext& context, std::size_t count) {
    auto& kernels = context.kernels();
    auto& buffers = context.buffers();
    SelfCheckResult result;
    result.elements = count;

    auto start = std::chrono::steady_clock::now();
    const auto program = kernels.build_program("common/self_check.cl");
    const auto kernel = kernels.create_kernel(program, "self_check_saxpy");
    result.build_ms = milliseconds_since(start);

    // Small integers and halves: 2x + offset and all partial sums are exact in float32 as long
    // as the group sums stay below 2^24, which holds for groups of 64 elements of value < 2^17.
    std::vector<cl_float4> x(count);
    for (std::size_t i = 0; i < count; ++i) {
        const float v = static_cast<float>(i % 4096);
        x[i] = cl_float4{{v, 0.5f * v, -v, 1.0f}};
    }
    const std::size_t global = round_up(count, VP_SELF_CHECK_LOCAL_SIZE);
    const std::size_t groups = global / VP_SELF_CHECK_LOCAL_SIZE;
    const auto x_id = buffers.create("self-check x", count * sizeof(cl_float4));
    const auto y_id = buffers.create("self-check y", count * sizeof(cl_float4));
    const auto sums_id = buffers.create("self-check sums", groups * sizeof(float));
    buffers.write(x_id, std::span<const cl_float4>(x));

    vp_self_check_params params{};
    params.offset = cl_float4{{1.f, 2.f, 3.f, 4.f}};
    params.scale = 2.0f;
    params.count = static_cast<vp_uint>(count);
    kernels.set_arg(kernel, 0, x_id);
    kernels.set_arg(kernel, 1, y_id);
    kernels.set_arg(kernel, 2, sums_id);
    kernels.set_arg(kernel, 3, params);
    start = std::chrono::steady_clock::now();
    kernels.enqueue(kernel, global, VP_SELF_CHECK_LOCAL_SIZE);
    const auto y = buffers.read_all<cl_float4>(y_id);
    result.kernel_ms = milliseconds_since(start);
    const auto sums = buffers.read_all<float>(sums_id);
    buffers.destroy(x_id);
    buffers.destroy(y_id);
    buffers.destroy(sums_id);

    for (std::size_t i = 0; i < count; ++i) {
        for (int c = 0; c < 4; ++c) {
            if (y[i].s[c] != 2.f * x[i].s[c] + params.offset.s[c]) {
                ++result.mismatches;
                break;
            }
        }
    }
    for (std::size_t g = 0; g < groups; ++g) {
        double expected = 0;
        for (std::size_t i = g * VP_SELF_CHECK_LOCAL_SIZE;
             i < std::min(count, (g + 1) * VP_SELF_CHECK_LOCAL_SIZE); ++i)
            expected += 2.0 * x[i].s[0] + 1.0;
        if (sums[g] != static_cast<float>(expected))
            ++result.mismatches;
    }
    result.layout_matches = layout_matches(context, program);
    result.passed = result.mismatches == 0 && result.layout_matches;

    std::ostringstream summary;
    summary << (result.passed ? "PASSED" : "FAILED") << ": " << count << " float4 saxpy + "
            << groups << " work-group sums, " << result.mismatches << " mismatches, struct layout "
            << (result.layout_matches ? "matches" : "DIFFERS") << "; build " << result.build_ms
            << " ms, run+read " << result.kernel_ms << " ms";
    result.summary = summary.str();
    return result;
}

}  // namespace viper

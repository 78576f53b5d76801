// link_kernels — uses viper's runtime from another project: picks a device, builds a kernel
// that includes viper's shared header (resolved from the sources embedded in the library),
// runs it, and checks the result on the CPU; then loads the self-check kernel from the
// installed files (VIPER_KERNEL_DIR, the package's viper_KERNEL_DIR) and checks that it is the
// source the library embeds.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <libcompute/runtime/error.hpp>
#include <libcompute/runtime/opencl/buffer_manager.hpp>
#include <libcompute/runtime/opencl/context.hpp>
#include <libcompute/runtime/opencl/kernel_manager.hpp>
#include <libcompute/runtime/opencl/kernel_sources.hpp>
#include <libcompute/runtime/opencl/self_check.hpp>

constexpr const char* kSource = R"(
#include "common/viper_shared.h"
__kernel void square(__global vp_float* values, const vp_uint count) {
    const uint i = get_global_id(0);
    if (i < count) values[i] = values[i] * values[i];
}
)";

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw viper::Error(path + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

int main() {
    try {
        viper::ComputeContext context;
        auto& buffers = context.buffers();
        auto& kernels = context.kernels();

        constexpr unsigned count = 1000;
        std::vector<float> values(count);
        for (unsigned i = 0; i < count; ++i)
            values[i] = 0.5f * static_cast<float>(i);
        const auto id = buffers.create("values", count * sizeof(float));
        buffers.write(id, std::span<const float>(values));

        const auto kernel = kernels.create_kernel(
            kernels.build_program_from_source("square.cl", kSource), "square");
        kernels.set_arg(kernel, 0, id);
        kernels.set_arg(kernel, 1, count);
        kernels.enqueue(kernel, viper::round_up(count, 64), 64);

        const auto squared = buffers.read_all<float>(id);
        for (unsigned i = 0; i < count; ++i) {
            if (squared[i] != values[i] * values[i]) {
                std::printf("link-kernels: FAILED at %u: %g\n", i, double(squared[i]));
                return 1;
            }
        }
        // The installed kernels are the embedded ones, and build from the file.
        const std::string kernel_dir = VIPER_KERNEL_DIR;
        const std::string installed = read_file(kernel_dir + "/common/self_check.cl");
        if (installed != viper::kernel_source("common/self_check.cl")) {
            std::printf(
                "link-kernels: FAILED: %s/common/self_check.cl is not the embedded source\n",
                kernel_dir.c_str());
            return 1;
        }
        (void)kernels.create_kernel(
            kernels.build_program_from_source("common/self_check.cl", installed),
            "self_check_saxpy");
        // The library's own kernels are embedded as well.
        const auto check = viper::run_self_check(context, 4096);
        std::printf("link-kernels: OK on %s (%u squares; kernels from %s; self-check %s)\n",
                    context.device().name.c_str(), count, kernel_dir.c_str(),
                    check.passed ? "passed" : "FAILED");
        return check.passed ? 0 : 1;
    } catch (const viper::Error& error) {
        std::printf("link-kernels: error: %s\n", error.what());
        return 1;
    }
}

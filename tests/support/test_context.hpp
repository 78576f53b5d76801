// test_context.hpp — one OpenCL context shared by the tests of one executable.
//
// Creating a context and building kernels is slow on PoCL (docs/building.md), so tests reuse one
// profiling-enabled context on the device VIPER_DEVICE selects (default: first GPU, else CPU).
#pragma once

#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/context.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper::testing {

inline ComputeContext& test_context() {
    static ComputeContext context(ContextOptions{.device = "", .profiling = true});
    return context;
}

}  // namespace viper::testing

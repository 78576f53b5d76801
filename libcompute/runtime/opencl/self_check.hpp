// self_check.hpp — proves that a device compiles, runs and returns correct results.
//
// Runs kernels/common/self_check.cl: y = scale * x + offset over `count` float4 elements with
// per-work-group sums (barriers, local memory), compares with the CPU bit for bit, and checks
// the device layout of the shared structs. Used by `viper info`.
#pragma once

#include <cstddef>
#include <string>

#include "libcompute/runtime/opencl/context.hpp"

namespace viper {

struct SelfCheckResult {
    bool passed = false;
    std::size_t elements = 0;
    std::size_t mismatches = 0;   // elements or group sums that differ from the CPU
    bool layout_matches = false;  // viper_shared.h structs: device layout == host layout
    double build_ms = 0;          // program build (or cache hit)
    double kernel_ms = 0;         // one launch, wall clock including the read-back
    std::string summary;          // one line for humans
};

SelfCheckResult run_self_check(ComputeContext& context, std::size_t count = 1 << 20);

}  // namespace viper

// native.hpp — the OpenCL objects behind a ComputeContext, for code that calls OpenCL directly.
//
// Only include this where you need clhpp; the rest of viper addresses buffers and kernels by id.
// viper::compute passes its clhpp configuration on to whatever links it
// (CL_HPP_TARGET_OPENCL_VERSION=120, CL_HPP_MINIMUM_OPENCL_VERSION=120, CL_HPP_ENABLE_EXCEPTIONS),
// so this header compiles alone; a client must not define them differently.
#pragma once

#include <CL/opencl.hpp>

#include "libcompute/runtime/opencl/context.hpp"

namespace viper {

struct ComputeContext::Native {
    cl::Platform platform;
    cl::Device device;
    cl::Context context;
    cl::CommandQueue queue;
};

}  // namespace viper

// detail/cl.hpp — private: the clhpp include and the translation of cl::Error into viper::Error.
// Only .cpp files of libcompute/runtime/opencl include this; no public header does.
#pragma once

#include <CL/opencl.hpp>
#include <string>
#include <string_view>
#include <utility>

#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/cl_error.hpp"

namespace viper::detail {

// "clEnqueueNDRangeKernel(self_check_saxpy) failed: CL_INVALID_WORK_GROUP_SIZE (-54)"
[[noreturn]] inline void throw_cl_error(std::string_view call, int code,
                                        std::string_view context = {}) {
    std::string message(call);
    if (!context.empty())
        message += "(" + std::string(context) + ")";
    message += " failed: " + cl_error_name(code) + " (" + std::to_string(code) + ")";
    throw Error(message);
}

// Runs f; a cl::Error thrown by clhpp becomes a viper::Error naming the CL call and `context`.
template <class F>
decltype(auto) cl_guard(std::string_view context, F&& f) {
    try {
        return std::forward<F>(f)();
    } catch (const cl::Error& error) {
        throw_cl_error(error.what(), error.err(), context);
    }
}

}  // namespace viper::detail

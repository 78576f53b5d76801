// cl_error.hpp — symbolic names of OpenCL error codes.
#pragma once

#include <string>

namespace viper {

// "CL_INVALID_WORK_GROUP_SIZE" for -54; "CL_UNKNOWN_ERROR(-12345)" for codes no header defines.
std::string cl_error_name(int code);

}  // namespace viper

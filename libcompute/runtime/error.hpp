// error.hpp — the one exception type viper throws.
//
// Every failure that reaches a user is a viper::Error whose message names what failed: the
// OpenCL call and its symbolic code ("clEnqueueNDRangeKernel(self_check_saxpy):
// CL_INVALID_WORK_GROUP_SIZE"), the file/field/line of bad input, or the attribute and index.
#pragma once

#include <stdexcept>
#include <string>

namespace viper {

class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace viper

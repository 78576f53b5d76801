// Specification: OpenCL error codes are reported by their symbolic names.
#include "libcompute/runtime/opencl/cl_error.hpp"

#include <gtest/gtest.h>

namespace viper {
namespace {

TEST(ClErrorName, NamesTheCodesOfTheOpenClHeaders) {
    EXPECT_EQ(cl_error_name(0), "CL_SUCCESS");
    EXPECT_EQ(cl_error_name(-4), "CL_MEM_OBJECT_ALLOCATION_FAILURE");
    EXPECT_EQ(cl_error_name(-11), "CL_BUILD_PROGRAM_FAILURE");
    EXPECT_EQ(cl_error_name(-54), "CL_INVALID_WORK_GROUP_SIZE");
    EXPECT_EQ(cl_error_name(-1001), "CL_PLATFORM_NOT_FOUND_KHR");
}

TEST(ClErrorName, KeepsTheNumberOfUnknownCodes) {
    EXPECT_EQ(cl_error_name(-12345), "CL_UNKNOWN_ERROR(-12345)");
}

}  // namespace
}  // namespace viper

// shared_types.hpp — the host view of kernels/common/viper_shared.h.
//
// The structs are declared once, in the kernel header; here the host checks at compile time that
// its compiler lays them out as the OpenCL C rules require (size, alignment, offsets). The
// device side is checked at run time by tests/runtime/opencl/shared_types_test.cpp through the
// shared_layout kernel.
#pragma once

#include <cstddef>

#include "kernels/common/viper_shared.h"

namespace viper {

static_assert(sizeof(vp_float4) == 16 && alignof(vp_float4) == 16);
static_assert(sizeof(vp_float2) == 8);

static_assert(sizeof(vp_self_check_params) == 32);
static_assert(alignof(vp_self_check_params) == 16);
static_assert(offsetof(vp_self_check_params, offset) == 0);
static_assert(offsetof(vp_self_check_params, scale) == 16);
static_assert(offsetof(vp_self_check_params, count) == 20);

}  // namespace viper

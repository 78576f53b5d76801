/* viper_shared.h — every POD struct and constant shared by host and device.
 *
 * This one header is included by OpenCL C kernels and by C++ host code. On the device the
 * vp_* aliases are the native OpenCL types; on the host they are the cl_* types of
 * <CL/cl_platform.h>, which carry the same size and alignment (cl_float4 is 16-byte aligned,
 * cl_float3 is a cl_float4). Host code static_asserts every size and offset in
 * libcompute/runtime/opencl/shared_types.hpp, and tests/runtime/opencl/shared_types_test.cpp
 * checks them against what the device compiler reports.
 *
 * Rules (SPEC.md, portability): OpenCL C 1.2, float32 only, no bool or size_t members, order
 * members from largest alignment to smallest and pad explicitly so no implicit padding exists.
 */
#ifndef VIPER_KERNELS_COMMON_VIPER_SHARED_H
#define VIPER_KERNELS_COMMON_VIPER_SHARED_H

#ifdef __OPENCL_VERSION__
typedef int vp_int;
typedef uint vp_uint;
typedef float vp_float;
typedef float2 vp_float2;
typedef float4 vp_float4;
#else
#include <CL/cl_platform.h>
typedef cl_int vp_int;
typedef cl_uint vp_uint;
typedef cl_float vp_float;
typedef cl_float2 vp_float2;
typedef cl_float4 vp_float4;
#endif

/* Version of this header's layout; bump on any change so stale binaries are detected. */
#define VP_SHARED_LAYOUT_VERSION 1

/* Work-group size the self-check and layout kernels are launched with. Fixed, because PoCL
 * JIT-compiles once per distinct local size (TOOLCHAIN.md). */
#define VP_SELF_CHECK_LOCAL_SIZE 64

/* Parameters of the self-check kernel (kernels/common/self_check.cl): y = scale * x + offset,
 * followed by a per-work-group partial sum used to check barriers and local memory. */
typedef struct vp_self_check_params {
    vp_float4 offset; /* added per component to every float4 element */
    vp_float scale;   /* multiplies every element */
    vp_uint count;    /* number of float4 elements */
    vp_uint pad0;
    vp_uint pad1;
} vp_self_check_params;

#endif /* VIPER_KERNELS_COMMON_VIPER_SHARED_H */

/* self_check.cl — the kernel `viper info` and the runtime tests use to prove that a device
 * compiles, runs and returns correct results.
 *
 * self_check_saxpy: reads x (float4[count]), writes y = scale * x + offset, and writes per
 * work-group the sum of the y.x values into partial_sums (tree reduction in local memory),
 * which exercises barriers and __local memory. Launch with local size VP_SELF_CHECK_LOCAL_SIZE
 * and a global size rounded up to it.
 *
 * shared_layout: writes, for each struct in viper_shared.h, its sizeof and field offsets as the
 * device compiler sees them (the order is listed in opencl/shared_types.hpp), so the host can
 * compare them with its own.
 */
#include "common/viper_shared.h"

__kernel __attribute__((reqd_work_group_size(VP_SELF_CHECK_LOCAL_SIZE, 1, 1))) void
self_check_saxpy(__global const float4* x, __global float4* y, __global float* partial_sums,
                 const vp_self_check_params params) {
    __local float scratch[VP_SELF_CHECK_LOCAL_SIZE];
    const uint i = get_global_id(0);
    const uint lid = get_local_id(0);
    float4 value = (float4)(0.0f);
    if (i < params.count) {
        value = params.scale * x[i] + params.offset;
        y[i] = value;
    }
    scratch[lid] = (i < params.count) ? value.x : 0.0f;
    barrier(CLK_LOCAL_MEM_FENCE);
    for (uint stride = VP_SELF_CHECK_LOCAL_SIZE / 2; stride > 0; stride /= 2) {
        if (lid < stride)
            scratch[lid] += scratch[lid + stride];
        barrier(CLK_LOCAL_MEM_FENCE);
    }
    if (lid == 0)
        partial_sums[get_group_id(0)] = scratch[0];
}

/* Offset of a member measured on a private instance (no null-pointer tricks). */
#define VP_OFFSET_OF(object, field) ((uint)((char*)&(object).field - (char*)&(object)))

__kernel void shared_layout(__global uint* out) {
    if (get_global_id(0) != 0)
        return;
    vp_self_check_params self_check;
    vp_grid_params grid;
    vp_contact_params contact;
    vp_dem_params dem;
    vp_sph_params sph;
    out[0] = VP_SHARED_LAYOUT_VERSION;
    out[1] = (uint)sizeof(vp_self_check_params);
    out[2] = VP_OFFSET_OF(self_check, offset);
    out[3] = VP_OFFSET_OF(self_check, scale);
    out[4] = VP_OFFSET_OF(self_check, count);
    out[5] = (uint)sizeof(vp_grid_params);
    out[6] = VP_OFFSET_OF(grid, cell_size);
    out[7] = VP_OFFSET_OF(grid, cell_capacity);
    out[8] = VP_OFFSET_OF(grid, skin);
    out[9] = (uint)sizeof(vp_grid_status);
    out[10] = (uint)sizeof(vp_contact_params);
    out[11] = VP_OFFSET_OF(contact, friction);
    out[12] = (uint)sizeof(vp_dem_params);
    out[13] = VP_OFFSET_OF(dem, external_force);
    out[14] = VP_OFFSET_OF(dem, dt);
    out[15] = VP_OFFSET_OF(dem, material_count);
    out[16] = (uint)sizeof(vp_sph_params);
    out[17] = VP_OFFSET_OF(sph, dt);
    out[18] = VP_OFFSET_OF(sph, viscosity);
    out[19] = VP_OFFSET_OF(sph, equation_of_state);
    out[20] = VP_OFFSET_OF(sph, external_force);
    out[21] = VP_OFFSET_OF(sph, boundary_velocity);
}

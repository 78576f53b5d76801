/* smoothing_kernels_check.cl — evaluates the smoothing kernels of smoothing_kernels.h at given
 * offsets, so tests compare the device's float32 values with the CPU reference.
 * out[i] = (W_poly6, |∇W_poly6|·sign, ∇²W_poly6, ∇W_spiky·x̂, ∇²W_viscosity, 0, 0, 0) at x[i].
 */
#include "sph/smoothing_kernels.h"

__kernel void sph_smoothing_kernels_check(__global const float4* x, __global float8* out,
                                          const float h, const uint count) {
    const uint i = get_global_id(0);
    if (i >= count)
        return;
    const sph_kernel_constants k = sph_kernel_constants_for(h);
    const float3 p = x[i].xyz;
    const float r2 = dot(p, p);
    const float r = sqrt(r2);
    const float3 unit = r > 0.0f ? p / r : (float3)(0.0f);
    float8 v = (float8)(0.0f);
    v.s0 = sph_poly6(r2, &k);
    v.s1 = dot(sph_poly6_gradient(p, r2, &k), unit);
    v.s2 = sph_poly6_laplacian(r2, &k);
    v.s3 = r > 0.0f ? dot(sph_spiky_gradient(p, r, &k), unit) : 0.0f;
    v.s4 = sph_viscosity_laplacian(r, &k);
    out[i] = v;
}

/* quaternion.h — unit quaternions q = (x, y, z, w), w the scalar part, body -> world. */
#ifndef VIPER_KERNELS_COMMON_QUATERNION_H
#define VIPER_KERNELS_COMMON_QUATERNION_H

/* Hamilton product a ⊗ b. */
inline float4 quaternion_multiply(float4 a, float4 b) {
    return (float4)(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                    a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                    a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
                    a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);
}

/* q rotated by the angle |omega| dt about omega / |omega| (world frame), renormalised so rounding
 * never accumulates into a non-unit quaternion (docs/dem.md, step 1). */
inline float4 quaternion_integrate(float4 q, float4 omega, float dt) {
    const float rate = length(omega.xyz);
    if (rate == 0.0f)
        return q;
    const float half_angle = 0.5f * rate * dt;
    const float3 axis = omega.xyz / rate;
    const float4 dq = (float4)(sin(half_angle) * axis, cos(half_angle));
    const float4 rotated = quaternion_multiply(dq, q);
    return rotated / length(rotated);
}

#endif /* VIPER_KERNELS_COMMON_QUATERNION_H */

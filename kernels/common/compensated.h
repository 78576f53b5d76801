/* compensated.h — positions as compensated float pairs (docs/dem.md, "Position precision").
 *
 * A centre is hi + lo with |lo| <= ulp(hi)/2. Adding a displacement with TwoSum (Knuth, TAOCP
 * vol. 2, 4.2.2) keeps the rounding error of every step in lo instead of losing it, so a sphere
 * at x = 1000 (float spacing 6.1e-5) still moves by the 1e-7 steps a stiff contact needs.
 * Requires IEEE evaluation: build without -cl-fast-relaxed-math / -cl-unsafe-math-optimizations,
 * which would simplify (hi - (s - b)) to 0. FP_CONTRACT is off so no fma changes the rounding. */
#ifndef VIPER_KERNELS_COMMON_COMPENSATED_H
#define VIPER_KERNELS_COMMON_COMPENSATED_H

#pragma OPENCL FP_CONTRACT OFF

/* (hi, lo) += d, component-wise; the w components are left at 0. */
inline void compensated_add(float4* hi, float4* lo, float4 d) {
    const float4 y = d + *lo;
    const float4 s = *hi + y;
    const float4 b = s - *hi;
    const float4 e = (*hi - (s - b)) + (y - b);
    *hi = (float4)(s.xyz, 0.0f);
    *lo = (float4)(e.xyz, 0.0f);
}

/* (hi_a + lo_a) - (hi_b + lo_b) for nearby points: hi_a - hi_b is exact (Sterbenz) when the
 * points are within a factor 2 of each other, so the result keeps float precision relative to
 * the distance, not to |x|. */
inline float4 compensated_difference(float4 hi_a, float4 lo_a, float4 hi_b, float4 lo_b) {
    return (hi_a - hi_b) + (lo_a - lo_b);
}

#endif /* VIPER_KERNELS_COMMON_COMPENSATED_H */

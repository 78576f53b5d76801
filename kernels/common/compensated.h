/* compensated.h — positions as compensated float pairs (docs/dem.md, "Position precision").
 *
 * A centre is hi + lo with |lo| <= ulp(hi)/2. Adding a displacement with TwoSum (Knuth, TAOCP
 * vol. 2, 4.2.2, Theorem B; Møller 1965) keeps the rounding error of every step in lo instead of
 * losing it, so a sphere at x = 1000 (float spacing 6.1e-5) still moves by the 1e-7 steps a stiff
 * contact needs. Requires IEEE evaluation: build without -cl-fast-relaxed-math /
 * -cl-unsafe-math-optimizations, which would simplify (hi - (s - b)) to 0.
 *
 * FP_CONTRACT is off from here on in every program that includes this header, and inside the
 * functions below also where an includer turns it back on. TwoSum itself has no product to fuse
 * (so contraction cannot break the compensation), but an increment dt v + lo and a kick
 * v + (dt/2m) F have one: fused into an fma, they round once instead of twice, and the result is
 * no longer the one of the CPU references (integrators/compensated_sum.hpp,
 * velocity_verlet_reference.hpp). PoCL fuses a * b + c by default on CPUs with FMA. The DEM
 * programs also need it to agree with each other bit for bit (kernels/dem/dem_fast_step.cl). */
#ifndef VIPER_KERNELS_COMMON_COMPENSATED_H
#define VIPER_KERNELS_COMMON_COMPENSATED_H

#pragma OPENCL FP_CONTRACT OFF

/* (hi, lo) += d in the float type T, scalar or vector, lane by lane: y = d + lo, then TwoSum of
 * hi and y, so that hi + lo gains y exactly. hi and lo are variables; d is evaluated once, before
 * they change. A macro because OpenCL C 1.2 has no overloading, and the fast programs' lanes
 * cannot be passed to a function by value (common/lanes.h). */
#define COMPENSATED_ADD(T, hi, lo, d)                                                      \
    {                                                                                      \
        _Pragma("OPENCL FP_CONTRACT OFF") const T compensated_y = (d) + (lo);              \
        const T compensated_s = (hi) + compensated_y;                                      \
        const T compensated_b = compensated_s - (hi);                                      \
        (lo) = ((hi) - (compensated_s - compensated_b)) + (compensated_y - compensated_b); \
        (hi) = compensated_s;                                                              \
    }

/* (hi, lo) += d for the xyz of a float4 centre; the w components are left at 0. */
inline void compensated_add(float4* hi, float4* lo, float4 d) {
#pragma OPENCL FP_CONTRACT OFF
    float4 h = *hi, l = *lo;
    COMPENSATED_ADD(float4, h, l, d)
    *hi = (float4)(h.xyz, 0.0f);
    *lo = (float4)(l.xyz, 0.0f);
}

/* (hi_a + lo_a) - (hi_b + lo_b) for nearby points: hi_a - hi_b is exact (Sterbenz) when the
 * points are within a factor 2 of each other, so the result keeps float precision relative to
 * the distance, not to |x|. */
inline float4 compensated_difference(float4 hi_a, float4 lo_a, float4 hi_b, float4 lo_b) {
    return (hi_a - hi_b) + (lo_a - lo_b);
}

#endif /* VIPER_KERNELS_COMMON_COMPENSATED_H */

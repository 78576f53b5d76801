/* lanes.h — the vector-lane types and helpers of the fast programs (kernels/dem/dem_fast_step.cl,
 * kernels/sph/sph_fast_step.cl): a cluster of VW particles is one OpenCL vector, VW = 8 or 16,
 * chosen by the host (-D VW=…) for the device's preferred float width. The including file
 * defines its default VW first.
 *
 * GATHER(a, j) loads a[j.s0], a[j.s1], … into one vector (the neighbours of a cluster's lanes);
 * max_lane and any_lane reduce over halves, which PoCL compiles to a few vector operations (its
 * any() takes the lanes one by one).
 *
 * No function, OpenCL's or ours, takes or returns a vfloat, vint or vuint by value. With VW = 16
 * they are 512-bit vectors, and on an x86 CPU without AVX-512 (PoCL on AVX2) such a call passes
 * them differently than AVX-512 code would: clang warns at each one (-Wpsabi, "AVX vector argument
 * of type float16 without 'avx512f' enabled changes the ABI"). So for VW = 16 the builtins below
 * (VLOAD, VSQRT, VFMAX, …) apply to the two 8-lane halves; they act lane by lane, so the halves
 * give the same bits. Lanes are chosen with c ? a : b, which for a vector c is select(b, a, c)
 * without a call (OpenCL C 1.2 §6.3.i), and the programs' own helpers take pointers. */
#ifndef VIPER_LANES_H
#define VIPER_LANES_H

#if VW == 16
typedef float16 vfloat;
typedef int16 vint;
typedef uint16 vuint;
/* one vector from p[0 .. VW-1] (floats, uints), to p[0 .. VW-1] */
#define VLOAD(p) ((vfloat)(vload8(0, (p)), vload8(1, (p))))
#define VLOAD_U(p) ((vuint)(vload8(0, (p)), vload8(1, (p))))
#define VSTORE(v, p) (vstore8((v).lo, 0, (p)), vstore8((v).hi, 1, (p)))
/* f of each lane, as a result of vector type `type` */
#define LANEWISE(type, f, a) ((type)(f((a).lo), f((a).hi)))
#define LANEWISE2(type, f, a, b) ((type)(f((a).lo, (b).lo), f((a).hi, (b).hi)))
#define max_lane(c) max_lane8(max((c).lo, (c).hi))
#define any_lane(c) any_lane8((c).lo | (c).hi)
#define as_vuint as_uint16
#define as_vfloat as_float16
#define as_vint as_int16
#define LANE_IDS ((vuint)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15))
#define GATHER(a, j)                                                                       \
    ((vfloat)(a[(j).s0], a[(j).s1], a[(j).s2], a[(j).s3], a[(j).s4], a[(j).s5], a[(j).s6], \
              a[(j).s7], a[(j).s8], a[(j).s9], a[(j).sa], a[(j).sb], a[(j).sc], a[(j).sd], \
              a[(j).se], a[(j).sf]))
#define GATHER_U(a, j)                                                                    \
    ((vuint)(a[(j).s0], a[(j).s1], a[(j).s2], a[(j).s3], a[(j).s4], a[(j).s5], a[(j).s6], \
             a[(j).s7], a[(j).s8], a[(j).s9], a[(j).sa], a[(j).sb], a[(j).sc], a[(j).sd], \
             a[(j).se], a[(j).sf]))
#define GATHER_FIELD(a, j, f)                                                               \
    ((vfloat)(a[(j).s0].f, a[(j).s1].f, a[(j).s2].f, a[(j).s3].f, a[(j).s4].f, a[(j).s5].f, \
              a[(j).s6].f, a[(j).s7].f, a[(j).s8].f, a[(j).s9].f, a[(j).sa].f, a[(j).sb].f, \
              a[(j).sc].f, a[(j).sd].f, a[(j).se].f, a[(j).sf].f))
#elif VW == 8
typedef float8 vfloat;
typedef int8 vint;
typedef uint8 vuint;
#define VLOAD(p) vload8(0, (p))
#define VLOAD_U(p) vload8(0, (p))
#define VSTORE(v, p) vstore8((v), 0, (p))
#define LANEWISE(type, f, a) f(a)
#define LANEWISE2(type, f, a, b) f((a), (b))
#define max_lane(c) max_lane8(c)
#define any_lane(c) any_lane8(c)
#define as_vuint as_uint8
#define as_vfloat as_float8
#define as_vint as_int8
#define LANE_IDS ((vuint)(0, 1, 2, 3, 4, 5, 6, 7))
#define GATHER(a, j)                                                                       \
    ((vfloat)(a[(j).s0], a[(j).s1], a[(j).s2], a[(j).s3], a[(j).s4], a[(j).s5], a[(j).s6], \
              a[(j).s7]))
#define GATHER_U(a, j)                                                                    \
    ((vuint)(a[(j).s0], a[(j).s1], a[(j).s2], a[(j).s3], a[(j).s4], a[(j).s5], a[(j).s6], \
             a[(j).s7]))
#define GATHER_FIELD(a, j, f)                                                               \
    ((vfloat)(a[(j).s0].f, a[(j).s1].f, a[(j).s2].f, a[(j).s3].f, a[(j).s4].f, a[(j).s5].f, \
              a[(j).s6].f, a[(j).s7].f))
#else
#error "VW must be 8 or 16"
#endif

/* The builtins of the fast programs, per lane (arguments: vectors, no scalars). */
#define VSQRT(x) LANEWISE(vfloat, sqrt, x)
#define VSIN(x) LANEWISE(vfloat, sin, x)
#define VCOS(x) LANEWISE(vfloat, cos, x)
#define VISFINITE(x) LANEWISE(vint, isfinite, x)
#define VFMAX(a, b) LANEWISE2(vfloat, fmax, a, b)
#define VFMIN(a, b) LANEWISE2(vfloat, fmin, a, b)
#define VPOW(a, b) LANEWISE2(vfloat, pow, a, b)
#define VMIN_U(a, b) LANEWISE2(vuint, min, a, b)

/* The largest lane of 8; max_lane(c) above folds 16 lanes to 8 first. */
inline uint max_lane8(uint8 c) {
    const uint4 b = max(c.lo, c.hi);
    const uint2 d = max(b.lo, b.hi);
    return max(d.x, d.y);
}
/* Whether some lane of 8 is true (negative: a comparison's -1). */
inline int any_lane8(int8 c) {
    const int4 b = c.lo | c.hi;
    const int2 d = b.lo | b.hi;
    return (d.x | d.y) < 0;
}

#endif /* VIPER_LANES_H */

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
 * without a call (OpenCL C 1.2 §6.3.i), and the programs' own helpers take pointers.
 *
 * On an x86 target without AVX (PoCL's sse2, ssse3 and sse41 kernel libraries, chosen on such a
 * CPU or with POCL_KERNELLIB_NAME, docs/building.md) an 8-lane vector is too wide as well
 * ("AVX vector argument of type float8 without 'avx' enabled"), so there the builtins, loads,
 * stores and reductions apply to 4-lane quarters (VP_LANE_QUARTERS); the same bits again. */
#ifndef VIPER_LANES_H
#define VIPER_LANES_H

#if (defined(__x86_64__) || defined(__i386__)) && !defined(__AVX__)
#define VP_LANE_QUARTERS 1
#endif

#if VW == 16
typedef float16 vfloat;
typedef int16 vint;
typedef uint16 vuint;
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

/* VLOAD, VLOAD_U: one vector from p[0 .. VW-1] (floats, uints); VSTORE: to p[0 .. VW-1];
 * LANEWISE(2): f of each lane, as a result of vector type `type`; max_lane, any_lane: over all
 * lanes. In halves or quarters as explained above. */
#if VW == 16 && defined(VP_LANE_QUARTERS)
#define VLOAD(p) ((vfloat)(vload4(0, (p)), vload4(1, (p)), vload4(2, (p)), vload4(3, (p))))
#define VLOAD_U(p) ((vuint)(vload4(0, (p)), vload4(1, (p)), vload4(2, (p)), vload4(3, (p))))
#define VSTORE(v, p)                                                                     \
    (vstore4((v).lo.lo, 0, (p)), vstore4((v).lo.hi, 1, (p)), vstore4((v).hi.lo, 2, (p)), \
     vstore4((v).hi.hi, 3, (p)))
#define LANEWISE(type, f, a) ((type)(f((a).lo.lo), f((a).lo.hi), f((a).hi.lo), f((a).hi.hi)))
#define LANEWISE2(type, f, a, b)                                                       \
    ((type)(f((a).lo.lo, (b).lo.lo), f((a).lo.hi, (b).lo.hi), f((a).hi.lo, (b).hi.lo), \
            f((a).hi.hi, (b).hi.hi)))
#define max_lane(c) max_lane4(max(max((c).lo.lo, (c).lo.hi), max((c).hi.lo, (c).hi.hi)))
#define any_lane(c) any_lane4(((c).lo.lo | (c).lo.hi) | ((c).hi.lo | (c).hi.hi))
#elif VW == 16
#define VLOAD(p) ((vfloat)(vload8(0, (p)), vload8(1, (p))))
#define VLOAD_U(p) ((vuint)(vload8(0, (p)), vload8(1, (p))))
#define VSTORE(v, p) (vstore8((v).lo, 0, (p)), vstore8((v).hi, 1, (p)))
#define LANEWISE(type, f, a) ((type)(f((a).lo), f((a).hi)))
#define LANEWISE2(type, f, a, b) ((type)(f((a).lo, (b).lo), f((a).hi, (b).hi)))
#define max_lane(c) max_lane8(max((c).lo, (c).hi))
#define any_lane(c) any_lane8((c).lo | (c).hi)
#elif defined(VP_LANE_QUARTERS)
#define VLOAD(p) ((vfloat)(vload4(0, (p)), vload4(1, (p))))
#define VLOAD_U(p) ((vuint)(vload4(0, (p)), vload4(1, (p))))
#define VSTORE(v, p) (vstore4((v).lo, 0, (p)), vstore4((v).hi, 1, (p)))
#define LANEWISE(type, f, a) ((type)(f((a).lo), f((a).hi)))
#define LANEWISE2(type, f, a, b) ((type)(f((a).lo, (b).lo), f((a).hi, (b).hi)))
#define max_lane(c) max_lane4(max((c).lo, (c).hi))
#define any_lane(c) any_lane4((c).lo | (c).hi)
#else
#define VLOAD(p) vload8(0, (p))
#define VLOAD_U(p) vload8(0, (p))
#define VSTORE(v, p) vstore8((v), 0, (p))
#define LANEWISE(type, f, a) f(a)
#define LANEWISE2(type, f, a, b) f((a), (b))
#define max_lane(c) max_lane8(c)
#define any_lane(c) any_lane8(c)
#endif

/* 16 floats (LOAD16) from p, or 16 floats or ints to p (STORE16), whatever VW is: in halves, or
 * in quarters as above. */
#ifdef VP_LANE_QUARTERS
#define LOAD16(p) ((float16)(vload4(0, (p)), vload4(1, (p)), vload4(2, (p)), vload4(3, (p))))
#define STORE16(v, p)                                                                    \
    (vstore4((v).lo.lo, 0, (p)), vstore4((v).lo.hi, 1, (p)), vstore4((v).hi.lo, 2, (p)), \
     vstore4((v).hi.hi, 3, (p)))
#else
#define LOAD16(p) ((float16)(vload8(0, (p)), vload8(1, (p))))
#define STORE16(v, p) (vstore8((v).lo, 0, (p)), vstore8((v).hi, 1, (p)))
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

/* The largest lane of 4; max_lane(c) above folds wider vectors to 4 lanes first. */
inline uint max_lane4(uint4 b) {
    const uint2 d = max(b.lo, b.hi);
    return max(d.x, d.y);
}
/* Whether some lane of 4 is true (negative: a comparison's -1). */
inline int any_lane4(int4 b) {
    const int2 d = b.lo | b.hi;
    return (d.x | d.y) < 0;
}
#ifndef VP_LANE_QUARTERS
/* The same for 8 lanes; max_lane(c) above folds 16 lanes to 8 first. */
inline uint max_lane8(uint8 c) {
    return max_lane4(max(c.lo, c.hi));
}
inline int any_lane8(int8 c) {
    return any_lane4(c.lo | c.hi);
}
#endif

#endif /* VIPER_LANES_H */

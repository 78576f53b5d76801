/* lanes.h — the vector-lane types and helpers of the fast programs (kernels/dem/dem_fast_step.cl,
 * kernels/sph/sph_fast_step.cl): a cluster of VW particles is one OpenCL vector, VW = 8 or 16,
 * chosen by the host (-D VW=…) for the device's preferred float width. The including file
 * defines its default VW first.
 *
 * GATHER(a, j) loads a[j.s0], a[j.s1], … into one vector (the neighbours of a cluster's lanes);
 * max_lane and any_lane reduce over halves, which PoCL compiles to a few vector operations (its
 * any() takes the lanes one by one). */
#ifndef VIPER_LANES_H
#define VIPER_LANES_H

#if VW == 16
typedef float16 vfloat;
typedef int16 vint;
typedef uint16 vuint;
#define VLOAD vload16
#define VSTORE vstore16
#define convert_vuint convert_uint16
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
inline uint max_lane(vuint c) {
    const uint8 a = max(c.lo, c.hi);
    const uint4 b = max(a.lo, a.hi);
    const uint2 d = max(b.lo, b.hi);
    return max(d.x, d.y);
}
inline int any_lane(vint c) {
    const int8 a = c.lo | c.hi;
    const int4 b = a.lo | a.hi;
    const int2 d = b.lo | b.hi;
    return (d.x | d.y) < 0;
}
#elif VW == 8
typedef float8 vfloat;
typedef int8 vint;
typedef uint8 vuint;
#define VLOAD vload8
#define VSTORE vstore8
#define convert_vuint convert_uint8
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
inline uint max_lane(vuint c) {
    const uint4 b = max(c.lo, c.hi);
    const uint2 d = max(b.lo, b.hi);
    return max(d.x, d.y);
}
inline int any_lane(vint c) {
    const int4 b = c.lo | c.hi;
    const int2 d = b.lo | b.hi;
    return (d.x | d.y) < 0;
}
#else
#error "VW must be 8 or 16"
#endif

#endif /* VIPER_LANES_H */

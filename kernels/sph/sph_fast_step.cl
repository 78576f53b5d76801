/* sph_fast_step.cl — the fast SPH step: the velocity Verlet step of docs/sph.md over clusters of
 * VW consecutive cell-sorted particles in explicit vector code (docs/sph.md, "The fast program";
 * thesis §7.2; Müller, Charypar & Gross 2003).
 *
 * PoCL does not vectorise float4 one-particle-per-work-item code across work-items, so, as in
 * the fast DEM step (kernels/dem/dem_fast_step.cl), one work-item owns VW (8 or 16) consecutive
 * particles, one per lane of a floatVW, over a structure of arrays. Particles are kept sorted by
 * a row-major cell key (rows of cells of side `reach` = (h + skin) in y and z, finer cells of
 * reach/4 along x), so a row of cells is one contiguous index range. At each sort,
 * sph_fast_candidates gives every cluster the list of particles within h + skin of one of its
 * lanes, found in the rows around it; the density and force kernels loop over that list, each
 * candidate j a scalar broadcast to all lanes, with branch-free masking (max(h² − r², 0),
 * max(h − r, 0): a candidate beyond h adds exactly 0). No branch in the inner loop.
 *
 * The lists stay valid while every particle is within skin/2 of its position at the sort
 * (then any pair closer than h was closer than h + skin at the sort); the force kernel flags
 * the next sort when some particle moved further (the displacement rule of the broad phase).
 *
 * Per step (host: libcompute/simulators/sph/sph_fast_step.hpp):
 *   [sph_fast_keys, radix sort, sph_fast_gather, sph_fast_cell_starts, sph_fast_candidates]
 *                                                                          only when flagged
 *   sph_fast_density: ρ_i = Σ_j m W_poly6 (self and the walls' mirror images included),
 *                     p_i = EOS(ρ_i)                                          (docs/sph.md 1, 2)
 *   sph_fast_forces:  F_i at x(n+1) with v(n+1/2) (pressure, viscosity, surface tension,
 *                     gravity, walls, external force: docs/sph.md 3), then
 *                     v(n+1) = v(n+1/2) + dt/2 F/m, the next step's
 *                     v(n+3/2) = v(n+1) + dt/2 F/m and x(n+2) = x(n+1) + dt v(n+3/2)
 *                     (TwoSum, compensated), written to the other buffer of a ping-pong pair
 *                     (neighbours still read x(n+1), v(n+1/2)).
 * sph_fast_enter turns the data model's float4 state after step n into x(n+1), v(n+1/2);
 * sph_fast_leave writes the state after the last step back, in the original particle order.
 *
 * Summation order is cell order, not the ascending-index order of kernels/sph/sph.cl, so the
 * results agree with the readable program and the CPU reference to float rounding, not bit for
 * bit; a run repeats bit for bit on one device (gathers only; the one atomic is a flag).
 * Pair distances use the high parts of the positions (|lo| <= ulp(hi)/2 is dropped: below
 * 1e-5 h for tanks near the origin), or with COMPENSATED_PAIRS the compensated difference (the
 * host chooses by the tank's coordinates). The drift itself is always compensated, so positions
 * do not lose the small steps.
 *
 * Contraction: the pair sums may fuse a * b + c into an fma (FP_CONTRACT ON below, the OpenCL
 * default, which PoCL applies on CPUs with FMA): without it sph_fast_forces takes 20–40% longer
 * (dam break of 65k particles on AVX2, widths 16 and 8), and they are compared to float rounding
 * only. The kicks and drifts are not fused (FP_CONTRACT OFF in their blocks): they round like
 * sph.cl and the integrator's CPU reference, bit for bit (tests/integrators/).
 * Reference: libcompute/simulators/sph/sph_reference.hpp.
 */
#include "common/compensated.h"
#include "common/viper_shared.h"
#include "sph/smoothing_kernels.h"

/* compensated.h turns contraction off; the pair sums take it back (see above). */
#pragma OPENCL FP_CONTRACT ON

#ifndef VW
#define VW 16
#endif
#include "common/lanes.h"

/* The SoA arrays; AT() gives element i of array a (pitch: the particle count rounded up to VW).
 * state (ping-pong): position high and low parts, velocity (half step). */
enum { S_HX, S_HY, S_HZ, S_LX, S_LY, S_LZ, S_VX, S_VY, S_VZ, STATE_ARRAYS };
/* fields: density, pressure, 1/ρ and p/ρ (what neighbours read), the force of the last step,
 * and the positions at the last sort (the displacement rule). */
enum {
    F_DENSITY,
    F_PRESSURE,
    F_INVERSE_DENSITY,
    F_PRESSURE_OVER_DENSITY,
    F_FX,
    F_FY,
    F_FZ,
    F_SORTED_X,
    F_SORTED_Y,
    F_SORTED_Z,
    FIELD_ARRAYS
};
#define AT(a, i) ((size_t)(a)*pitch + (size_t)(i))
#define LOADV(buffer, array) VLOAD((buffer) + AT(array, first))
#define STOREV(value, buffer, array) VSTORE((value), (buffer) + AT(array, first))
/* Index ranges a cluster's candidates are searched in: at most 9 rows for each of its VW lanes
 * (a lane's own row and the 8 around it). */
#define MAX_RANGES (9 * VW)

/* The grid of the sort key (kernel arguments, gathered here): rows of side 1/inverse_row in y
 * and z, cells of 1/inverse_fine along x. Clamped to the grid (monotone, so two particles never end
 * up further apart in cells than they are in space). */
typedef struct {
    float4 origin;
    float inverse_row, inverse_fine;
    uint rows_y, rows_z, cells_x;
} sort_grid;

inline int grid_axis(float x, float origin, float inverse, uint cells) {
    return clamp(convert_int_sat_rtn((x - origin) * inverse), 0, (int)cells - 1);
}

/* cell_start[c] = the first slot whose key is >= c (count past the last): the slots of keys
 * [a, b] are [cell_start[a], cell_start[b + 1]). Slot k writes the keys in (key[k-1], key[k]],
 * the extra work-item k = count those after the last key. */
__kernel void sph_fast_cell_starts(__global const uint* keys, __global uint* cell_start,
                                   const uint count, const uint key_count) {
    const uint k = get_global_id(0);
    if (k > count)
        return;
    const uint from = k == 0 ? 0u : keys[k - 1] + 1u;
    const uint to = k == count ? key_count : keys[k]; /* inclusive */
    for (uint c = from; c <= to; ++c)
        cell_start[c] = k;
}

/* 1/√x for normal x > 0 to ~1 ulp, without a square root or division: PoCL compiles rsqrt()
 * (and native_rsqrt, half_rsqrt) of a float16 to vsqrtps + vdivps, about half the cost of a whole
 * pair term of the force loop. Initial guess by the exponent bit trick (Lomont 2003, relative error
 * <= 3.5e-2), then three Newton steps y (3/2 − x y²/2) (error 1.8e-3, 5e-6, 4e-11: the last
 * step ends at float rounding). */
inline void inverse_sqrt(const vfloat* x, vfloat* result) {
    vfloat y = as_vfloat((vint)(0x5f375a86) - (as_vint(*x) >> 1));
    const vfloat half_x = 0.5f * *x;
    y = y * (1.5f - half_x * (y * y));
    y = y * (1.5f - half_x * (y * y));
    y = y * (1.5f - half_x * (y * y));
    *result = y;
}

/* The equation of state of docs/sph.md, per lane. */
inline void eos(const vfloat* density, const vp_sph_params* p, vfloat* result) {
    vfloat pressure;
    if (p->equation_of_state == VP_SPH_IDEAL_GAS)
        pressure = p->gas_constant * (*density - p->rest_density);
    else
        pressure = p->tait_stiffness *
                   (VPOW(*density / p->rest_density, (vfloat)(p->tait_exponent)) - 1.0f);
    *result = p->clamp_negative_pressure ? VFMAX(pressure, (vfloat)(0.0f)) : pressure;
}

/* x(n+1), v(n+1/2) of particle i from the data model's state after step n (x, v, F):
 * v += dt/2 F/m; x += dt v with TwoSum (docs/sph.md 4). ids: the original index of each slot.
 * Padding slots (count <= i < pitch): at rest at the origin; they are never anyone's candidate. */
__kernel void sph_fast_enter(__global const float4* position, __global const float4* position_low,
                             __global const float4* velocity, __global const float4* force,
                             __global float* state, __global uint* ids, const vp_sph_params params,
                             const uint count, const uint pitch) {
#pragma OPENCL FP_CONTRACT OFF
    const uint i = get_global_id(0);
    if (i >= pitch)
        return;
    float4 hi = (float4)(0.0f), lo = (float4)(0.0f), v = (float4)(0.0f);
    if (i < count) {
        v = velocity[i] + (params.half_dt / params.mass) * force[i];
        hi = position[i];
        lo = position_low[i];
        compensated_add(&hi, &lo, params.dt * v);
    }
    const float values[STATE_ARRAYS] = {hi.x, hi.y, hi.z, lo.x, lo.y, lo.z, v.x, v.y, v.z};
    for (int a = 0; a < STATE_ARRAYS; ++a)
        state[AT(a, i)] = values[a];
    ids[i] = i;
}

/* Sort keys of the particles in their current slots (values: the slot). */
__kernel void sph_fast_keys(__global const float* state, __global uint* keys, __global uint* values,
                            const float4 origin, const float inverse_row, const float inverse_fine,
                            const uint rows_y, const uint rows_z, const uint cells_x,
                            const uint count, const uint pitch) {
    const sort_grid grid = {origin, inverse_row, inverse_fine, rows_y, rows_z, cells_x};
    const uint k = get_global_id(0);
    if (k >= count)
        return;
    const int x = grid_axis(state[AT(S_HX, k)], grid.origin.x, grid.inverse_fine, grid.cells_x);
    const int y = grid_axis(state[AT(S_HY, k)], grid.origin.y, grid.inverse_row, grid.rows_y);
    const int z = grid_axis(state[AT(S_HZ, k)], grid.origin.z, grid.inverse_row, grid.rows_z);
    keys[k] = ((uint)z * grid.rows_y + (uint)y) * grid.cells_x + (uint)x;
    values[k] = k;
}

/* After the sort of (key, slot): slot k of the new order takes the particle from slot
 * `from[k]` of the old one (state, original id) and records its position for the
 * displacement rule. Padding slots are reset to rest at the origin. */
__kernel void sph_fast_gather(__global const uint* from, __global const float* state,
                              __global float* sorted_state, __global const uint* ids,
                              __global uint* sorted_ids, __global float* fields, const uint count,
                              const uint pitch) {
    const uint k = get_global_id(0);
    if (k >= pitch)
        return;
    if (k >= count) {
        for (int a = 0; a < STATE_ARRAYS; ++a)
            sorted_state[AT(a, k)] = 0.0f;
        sorted_ids[k] = k;
        fields[AT(F_SORTED_X, k)] = fields[AT(F_SORTED_Y, k)] = fields[AT(F_SORTED_Z, k)] = 0.0f;
        return;
    }
    const uint s = from[k];
    for (int a = 0; a < STATE_ARRAYS; ++a)
        sorted_state[AT(a, k)] = state[AT(a, s)];
    sorted_ids[k] = ids[s];
    fields[AT(F_SORTED_X, k)] = state[AT(S_HX, s)];
    fields[AT(F_SORTED_Y, k)] = state[AT(S_HY, s)];
    fields[AT(F_SORTED_Z, k)] = state[AT(S_HZ, s)];
}

/* The candidates of cluster g (slots [g VW, g VW + VW)) at a sort, from the sorted keys and
 * positions: every particle closer than `reach` to one of its lanes, ascending, each once.
 * (Closer than reach to the cluster's bounding box was tried: as many candidates in a lattice,
 * but 40% more once the flow has mixed the clusters.) The search: for each run of its
 * lanes in one row, the 3 x 3 rows around it, each over the fine x cells within reach of the
 * run's particles (merged index ranges, so nothing is seen twice), then the distance test
 * (once per sort, so that the step kernels loop over about half as many as the rows hold).
 * candidates[g capacity + e], e < min(counts[g], capacity); counts[g] is the number found, so
 * the host sees when the capacity was too small and builds again with more. */
__kernel void sph_fast_candidates(__global const uint* keys, __global const uint* cell_start,
                                  __global const float* state, __global uint* candidates,
                                  __global uint* candidate_counts, const uint capacity,
                                  const float4 origin, const float inverse_row,
                                  const float inverse_fine, const uint rows_y, const uint rows_z,
                                  const uint cells_x, const float reach, const uint count,
                                  const uint pitch) {
    const sort_grid grid = {origin, inverse_row, inverse_fine, rows_y, rows_z, cells_x};
    const uint g = get_global_id(0);
    const uint first = g * VW;
    if (first >= pitch)
        return;
    const uint last = min(first + VW, count);
    uint2 found[MAX_RANGES];
    uint n = 0;
    for (uint k = first; k < last;) {
        const uint row = keys[k] / grid.cells_x;
        int lo = INT_MAX, hi = INT_MIN;
        for (; k < last && keys[k] / grid.cells_x == row; ++k) {
            const float x = state[AT(S_HX, k)];
            lo = min(lo, grid_axis(x - reach, grid.origin.x, grid.inverse_fine, grid.cells_x));
            hi = max(hi, grid_axis(x + reach, grid.origin.x, grid.inverse_fine, grid.cells_x));
        }
        const int y = (int)(row % grid.rows_y), z = (int)(row / grid.rows_y);
        for (int dz = -1; dz <= 1; ++dz) {
            for (int dy = -1; dy <= 1; ++dy) {
                if (y + dy < 0 || y + dy >= (int)grid.rows_y || z + dz < 0 ||
                    z + dz >= (int)grid.rows_z)
                    continue;
                const uint base = ((uint)(z + dz) * grid.rows_y + (uint)(y + dy)) * grid.cells_x;
                const uint start = cell_start[base + (uint)lo];
                const uint end = cell_start[base + (uint)hi + 1u];
                if (end <= start)
                    continue;
                uint at = n++; /* insert in ascending start */
                while (at > 0 && found[at - 1].x > start) {
                    found[at] = found[at - 1];
                    --at;
                }
                found[at] = (uint2)(start, end);
            }
        }
    }
    /* Each candidate is tested against every lane, 16 candidates at a time (the lanes'
     * positions broadcast): no reduction over lanes per candidate. */
    float lane_x[VW], lane_y[VW], lane_z[VW];
    const uint lanes = last - first;
    for (uint l = 0; l < lanes; ++l) {
        lane_x[l] = state[AT(S_HX, first + l)];
        lane_y[l] = state[AT(S_HY, first + l)];
        lane_z[l] = state[AT(S_HZ, first + l)];
    }
    const float reach2 = reach * reach;
    __global uint* out = candidates + (size_t)g * capacity;
    uint listed = 0, done = 0; /* done: slots below it were seen (ranges may overlap) */
    for (uint e = 0; e < n; ++e) {
        const uint end = found[e].y;
        for (uint j = max(found[e].x, done); j < end; j += 16) {
            /* 16 consecutive slots; those past `end` are masked (the loads stay inside the
             * state buffer: position arrays are followed by others). Loaded and stored in
             * pieces, as lanes.h does for VW = 16 (LOAD16, STORE16). */
            const float16 x = LOAD16(state + AT(S_HX, j));
            const float16 y = LOAD16(state + AT(S_HY, j));
            const float16 z = LOAD16(state + AT(S_HZ, j));
            int16 near = (int16)(0);
            for (uint l = 0; l < lanes; ++l) {
                const float16 dx = x - lane_x[l], dy = y - lane_y[l], dz = z - lane_z[l];
                near |= dx * dx + dy * dy + dz * dz < reach2;
            }
            const uint16 slot =
                (uint16)(j) + (uint16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
            const int16 inside = near & (slot < (uint16)(end));
            int flags[16];
            STORE16(inside, flags);
            /* appended without a branch (the test is unpredictable): every slot is written,
             * and the count moves on past those within reach */
            for (uint l = 0; l < 16; ++l) {
                out[min(listed, capacity - 1)] = j + l;
                listed += flags[l] != 0 ? 1u : 0u;
            }
        }
        done = max(done, end);
    }
    candidate_counts[g] = listed;
}

/* x_i − x_j of compensated centres: (hi_i − hi_j) + (lo_i − lo_j) (exact hi difference for
 * nearby particles, Sterbenz), or from the high parts only (off by up to ulp(x)/2). */
#ifndef COMPENSATED_PAIRS
#define COMPENSATED_PAIRS 0
#endif
#if COMPENSATED_PAIRS
#define PAIR(hi_i, hi_j, lo_i, LO, j) (((hi_i) - (hi_j)) + ((lo_i)-LO[j]))
#else
#define PAIR(hi_i, hi_j, lo_i, LO, j) ((hi_i) - (hi_j))
#endif

/* Distance to the nearer tank face on each axis, >= 0 (kernels/sph/sph.cl, wall_distances), of
 * a float and of lanes. */
#define WALL_DISTANCE(x, c) fmax(fmin((x)-params.domain_min.c, params.domain_max.c - (x)), 0.0f)
#define WALL_DISTANCES(x, c) \
    VFMAX(VFMIN((x)-params.domain_min.c, params.domain_max.c - (x)), (vfloat)(0.0f))

/* A cluster's centres, high and low parts. */
typedef struct {
    vfloat x, y, z, lx, ly, lz;
} lanes_centres;

/* Σ_j (h² − r²)³ over the candidates (the poly6 sum without m and the constant), with the
 * mirror images of the walls (docs/sph.md, "Walls": behind the nearer face on each axis, the
 * image of j lies at r² + 4 d_i d_j) on the axes where `near` says some lane is within h of a
 * face. Elsewhere they vanish: d_j >= d_i − r (d is 1-Lipschitz), so d_i >= h gives
 * 4 d_i d_j >= 4 h (h − r) >= h² − r² for r < h. `images` is a constant at each call site, so
 * the clusters away from the walls run the plain loop. */
static inline void density_sum(const lanes_centres* centres, __global const float* X,
                               __global const float* Y, __global const float* Z,
                               __global const float* LX, __global const float* LY,
                               __global const float* LZ, __global const uint* list,
                               const uint listed, const float h2, const int images, const int3 near,
                               const vfloat* twice_wall, const vp_sph_params params,
                               vfloat* result) {
    const vfloat xi = centres->x, yi = centres->y, zi = centres->z;
    const vfloat lxi = centres->lx, lyi = centres->ly, lzi = centres->lz;
    const vfloat twice_wall_x = twice_wall[0], twice_wall_y = twice_wall[1],
                 twice_wall_z = twice_wall[2];
    vfloat sum = (vfloat)(0.0f);
    for (uint e = 0; e < listed; ++e) {
        const uint j = list[e];
        const float xj = X[j], yj = Y[j], zj = Z[j];
        const vfloat dx = PAIR(xi, xj, lxi, LX, j), dy = PAIR(yi, yj, lyi, LY, j),
                     dz = PAIR(zi, zj, lzi, LZ, j);
        const vfloat r2 = dx * dx + dy * dy + dz * dz;
        const vfloat d = VFMAX(h2 - r2, (vfloat)(0.0f));
        sum += d * d * d;
        if (images) {
            if (near.x) {
                const vfloat w =
                    VFMAX(h2 - (r2 + twice_wall_x * WALL_DISTANCE(xj, x)), (vfloat)(0.0f));
                sum += w * w * w;
            }
            if (near.y) {
                const vfloat w =
                    VFMAX(h2 - (r2 + twice_wall_y * WALL_DISTANCE(yj, y)), (vfloat)(0.0f));
                sum += w * w * w;
            }
            if (near.z) {
                const vfloat w =
                    VFMAX(h2 - (r2 + twice_wall_z * WALL_DISTANCE(zj, z)), (vfloat)(0.0f));
                sum += w * w * w;
            }
        }
    }
    *result = sum;
}

/* ρ_i = Σ_j m (W_poly6(r_ij) + Σ_c W_poly6(r_ij² + 4 d_i,c d_j,c)) over the cluster's
 * candidates, which include i itself: its own term W(0) and its own images W(4 d_i,c²)
 * (docs/sph.md 1, "Walls"; the reference adds the same terms in another order), and
 * p_i = EOS(ρ_i); stores ρ, p, 1/ρ, p/ρ. Padding lanes get ρ0, p = 0. */
__kernel void sph_fast_density(__global const float* state, __global float* fields,
                               __global const uint* candidates,
                               __global const uint* candidate_counts, const uint capacity,
                               const vp_sph_params params, const uint count, const uint pitch) {
    const uint g = get_global_id(0);
    const uint first = g * VW;
    if (first >= pitch)
        return;
    const vint live = (vuint)(first) + LANE_IDS < (vuint)(count);
    const sph_kernel_constants k = sph_kernel_constants_for(params.smoothing_length);
    const vfloat xi = LOADV(state, S_HX), yi = LOADV(state, S_HY), zi = LOADV(state, S_HZ);
    const vfloat lxi = LOADV(state, S_LX), lyi = LOADV(state, S_LY), lzi = LOADV(state, S_LZ);
    /* the walls' distances from the exact centre, as sph.cl */
    const vfloat wall_x = WALL_DISTANCES(xi + lxi, x);
    const vfloat wall_y = WALL_DISTANCES(yi + lyi, y);
    const vfloat wall_z = WALL_DISTANCES(zi + lzi, z);
    const int3 near = (int3)(any_lane(live & (wall_x < k.h)), any_lane(live & (wall_y < k.h)),
                             any_lane(live & (wall_z < k.h)));
    __global const float* X = state + AT(S_HX, 0);
    __global const float* Y = state + AT(S_HY, 0);
    __global const float* Z = state + AT(S_HZ, 0);
    __global const float* LX = state + AT(S_LX, 0);
    __global const float* LY = state + AT(S_LY, 0);
    __global const float* LZ = state + AT(S_LZ, 0);
    const uint listed = min(candidate_counts[g], capacity);
    __global const uint* list = candidates + (size_t)g * capacity;
    const lanes_centres centres = {xi, yi, zi, lxi, lyi, lzi};
    const vfloat twice_wall[3] = {4.0f * wall_x, 4.0f * wall_y, 4.0f * wall_z};
    vfloat sum;
    if (near.x | near.y | near.z)
        density_sum(&centres, X, Y, Z, LX, LY, LZ, list, listed, k.h2, 1, near, twice_wall, params,
                    &sum);
    else
        density_sum(&centres, X, Y, Z, LX, LY, LZ, list, listed, k.h2, 0, near, twice_wall, params,
                    &sum);
    const vfloat density = live ? (params.mass * k.poly6) * sum : (vfloat)(params.rest_density);
    vfloat eos_pressure;
    eos(&density, &params, &eos_pressure);
    const vfloat pressure = live ? eos_pressure : (vfloat)(0.0f);
    STOREV(density, fields, F_DENSITY);
    STOREV(pressure, fields, F_PRESSURE);
    const vfloat inverse = 1.0f / density;
    STOREV(inverse, fields, F_INVERSE_DENSITY);
    STOREV(pressure * inverse, fields, F_PRESSURE_OVER_DENSITY);
}
#undef WALL_DISTANCE

/* F_i at x(n+1) (docs/sph.md 3) and the Verlet update; see the top of the file. With
 * `surface` (a constant at each call site, so the loop is specialised) the colour field of
 * Müller eqs. 15–19 is summed in the same loop. status[4 slot]: [0] sort needed (some particle
 * moved skin/2 since the last sort), [1] lanes with a non-finite state; each step clears the
 * other slot for the next one. */
static inline void forces(__global const float* state, __global float* next_state,
                          __global float* fields, __global const uint* candidates,
                          __global const uint* candidate_counts, const uint capacity,
                          __global uint* statuses, const uint slot, const vp_sph_params* params,
                          const float half_skin, const uint count, const uint pitch,
                          const int surface) {
    const uint g = get_global_id(0);
    const uint first = g * VW;
    if (first >= pitch)
        return;
    if (g == 0) {
        __global uint* next_status = statuses + 4 * (1 - slot);
        next_status[0] = next_status[1] = next_status[2] = next_status[3] = 0;
    }
    const vint live = (vuint)(first) + LANE_IDS < (vuint)(count);
    const sph_kernel_constants k = sph_kernel_constants_for(params->smoothing_length);
    const float m = params->mass;
    const vfloat xi = LOADV(state, S_HX), yi = LOADV(state, S_HY), zi = LOADV(state, S_HZ);
    const vfloat vxi = LOADV(state, S_VX), vyi = LOADV(state, S_VY), vzi = LOADV(state, S_VZ);
    const vfloat pi = LOADV(fields, F_PRESSURE);
    __global const float* X = state + AT(S_HX, 0);
    __global const float* Y = state + AT(S_HY, 0);
    __global const float* Z = state + AT(S_HZ, 0);
    __global const float* LX = state + AT(S_LX, 0);
    __global const float* LY = state + AT(S_LY, 0);
    __global const float* LZ = state + AT(S_LZ, 0);
    const vfloat lxi = LOADV(state, S_LX), lyi = LOADV(state, S_LY), lzi = LOADV(state, S_LZ);
    __global const float* VX = state + AT(S_VX, 0);
    __global const float* VY = state + AT(S_VY, 0);
    __global const float* VZ = state + AT(S_VZ, 0);
    __global const float* A = fields + AT(F_INVERSE_DENSITY, 0);
    __global const float* B = fields + AT(F_PRESSURE_OVER_DENSITY, 0);
    /* (1e-6 h)² is added to r² so that 1/r stays finite for j = i (x_ij = 0 there, so its
     * pressure term is exactly 0, and v_j − v_i = 0 its viscosity term); for r > 1e-3 h it is
     * below float rounding (cheaper than fmax, which PoCL compiles with its NaN rules). */
    const float tiny = 1e-12f * k.h2;
    vfloat px = (vfloat)(0.0f), py = (vfloat)(0.0f), pz = (vfloat)(0.0f); /* pressure sums */
    vfloat wx = (vfloat)(0.0f), wy = (vfloat)(0.0f), wz = (vfloat)(0.0f); /* viscosity sums */
    vfloat nx = (vfloat)(0.0f), ny = (vfloat)(0.0f), nz = (vfloat)(0.0f); /* colour normal */
    vfloat laplacian = (vfloat)(0.0f);
    const uint listed = min(candidate_counts[g], capacity);
    __global const uint* list = candidates + (size_t)g * capacity;
    for (uint e = 0; e < listed; ++e) {
        const uint j = list[e];
        const vfloat dx = PAIR(xi, X[j], lxi, LX, j), dy = PAIR(yi, Y[j], lyi, LY, j),
                     dz = PAIR(zi, Z[j], lzi, LZ, j);
        const vfloat r2 = dx * dx + dy * dy + dz * dz;
        const vfloat guarded = r2 + tiny;
        vfloat inverse_r;
        inverse_sqrt(&guarded, &inverse_r);
        const vfloat q = VFMAX(k.h - r2 * inverse_r, (vfloat)(0.0f)); /* h − r, 0 beyond h */
        const float aj = A[j];
        /* (p_i + p_j)/ρ_j · (h − r)²/r: the pressure pair term without m²/ρ_i and ∇W's constant */
        const vfloat cp = (pi * aj + B[j]) * (q * q * inverse_r);
        px += cp * dx, py += cp * dy, pz += cp * dz;
        const vfloat cv = aj * q; /* (h − r)/ρ_j */
        wx += cv * (VX[j] - vxi), wy += cv * (VY[j] - vyi), wz += cv * (VZ[j] - vzi);
        if (surface) {
            const vfloat d = VFMAX(k.h2 - r2, (vfloat)(0.0f));
            const vfloat cn = aj * d * d;
            nx += cn * dx, ny += cn * dy, nz += cn * dz;
            laplacian += aj * d * (3.0f * k.h2 - 7.0f * r2);
        }
    }
    const vfloat ai = LOADV(fields, F_INVERSE_DENSITY);
    /* F^p = −m² spiky' · (1/ρ_i) Σ (p_i + p_j)/ρ_j (h − r)²/r x_ij (docs/sph.md 3: the symmetric
     * form without Müller's 1/2) */
    const vfloat pressure_scale =
        (-m * m * (k.spiky_gradient * params->pressure_gradient_scale)) * ai;
    /* F^v = μ m² visc'' · (1/ρ_i) Σ (v_j − v_i)/ρ_j (h − r)          (Müller eq. 14) */
    const vfloat viscosity_scale = (params->viscosity * m * m * k.viscosity_laplacian) * ai;
    vfloat fx = pressure_scale * px + viscosity_scale * wx;
    vfloat fy = pressure_scale * py + viscosity_scale * wy;
    vfloat fz = pressure_scale * pz + viscosity_scale * wz;
    if (surface) {
        /* n_i = Σ (m/ρ_j) ∇W_poly6, L_i = Σ (m/ρ_j) ∇²W_poly6; F^s = −(m/ρ_i) σ L_i n_i/|n_i|
         * where |n_i| >= l (Müller eqs. 15–19) */
        const float scale = m * k.poly6_gradient;
        nx *= scale, ny *= scale, nz *= scale;
        const vfloat length = VSQRT(nx * nx + ny * ny + nz * nz);
        const vfloat s = (-(m * params->surface_tension) * ai) * (scale * laplacian) / length;
        const vint on = length >= params->surface_threshold;
        fx += on ? s * nx : (vfloat)(0.0f);
        fy += on ? s * ny : (vfloat)(0.0f);
        fz += on ? s * nz : (vfloat)(0.0f);
    }
    /* gravity, then the penalty walls of the six faces (docs/sph.md 3, as the reference): the
     * tank displaced by the moving boundary, the dashpot on the velocity relative to it (v − 0
     * = v: walls at rest give the bits they gave before they could move); then the external
     * force (+ 0 leaves f as it was) */
    const vfloat lx = lxi, ly = lyi, lz = lzi;
#define WALLS(f, h, l, v, c)                                                                      \
    {                                                                                             \
        const vfloat x = (h) + (l);                                                               \
        const vfloat zero = (vfloat)(0.0f);                                                       \
        const vfloat below = VFMAX(params->wall_distance - (x - params->domain_min.c), zero);     \
        const vfloat above = VFMAX(params->wall_distance - (params->domain_max.c - x), zero);     \
        const vfloat relative = (v)-params->boundary_velocity.c;                                  \
        const vfloat approaching = /* the dashpot damps only the approach */                      \
            below > 0.0f ? VFMIN(relative, zero) : (above > 0.0f ? VFMAX(relative, zero) : zero); \
        f += m * params->gravity.c;                                                               \
        f += m * (params->wall_stiffness * (below - above) - params->wall_damping * approaching); \
        f += params->external_force.c;                                                            \
    }
    WALLS(fx, xi, lx, vxi, x)
    WALLS(fy, yi, ly, vyi, y)
    WALLS(fz, zi, lz, vzi, z)
#undef WALLS
    fx = live ? fx : (vfloat)(0.0f);
    fy = live ? fy : (vfloat)(0.0f);
    fz = live ? fz : (vfloat)(0.0f);
    STOREV(fx, fields, F_FX);
    STOREV(fy, fields, F_FY);
    STOREV(fz, fields, F_FZ);

    /* v(n+1) = v(n+1/2) + dt/2 F/m; v(n+3/2) = v(n+1) + dt/2 F/m; x(n+2) by TwoSum, each
     * rounded like the reference (not fused) */
    {
#pragma OPENCL FP_CONTRACT OFF
        const float kick = params->half_dt / m;
        const float dt = params->dt;
        const vfloat v2x = (vxi + kick * fx) + kick * fx;
        const vfloat v2y = (vyi + kick * fy) + kick * fy;
        const vfloat v2z = (vzi + kick * fz) + kick * fz;
#define DRIFT(h, l, v, a_hi, a_lo, a_sorted)               \
    {                                                      \
        vfloat hi = (h), lo = (l);                         \
        COMPENSATED_ADD(vfloat, hi, lo, dt*(v))            \
        STOREV(lo, next_state, a_lo);                      \
        STOREV(hi, next_state, a_hi);                      \
        const vfloat moved = hi - LOADV(fields, a_sorted); \
        moved2 += moved * moved;                           \
    }
        vfloat moved2 = (vfloat)(0.0f);
        DRIFT(xi, lx, v2x, S_HX, S_LX, F_SORTED_X)
        DRIFT(yi, ly, v2y, S_HY, S_LY, F_SORTED_Y)
        DRIFT(zi, lz, v2z, S_HZ, S_LZ, F_SORTED_Z)
#undef DRIFT
        STOREV(v2x, next_state, S_VX);
        STOREV(v2y, next_state, S_VY);
        STOREV(v2z, next_state, S_VZ);
        __global uint* status = statuses + 4 * slot;
        if (any_lane(live & (moved2 > half_skin * half_skin)))
            atomic_or(&status[0], 1u);
        const vint broken =
            live & !(VISFINITE(v2x) & VISFINITE(v2y) & VISFINITE(v2z) & VISFINITE(moved2));
        if (any_lane(broken))
            atomic_add(&status[1], 1u);
    }
}

__kernel void sph_fast_forces(__global const float* state, __global float* next_state,
                              __global float* fields, __global const uint* candidates,
                              __global const uint* candidate_counts, const uint capacity,
                              __global uint* statuses, const uint slot, const vp_sph_params params,
                              const float half_skin, const uint count, const uint pitch) {
    forces(state, next_state, fields, candidates, candidate_counts, capacity, statuses, slot,
           &params, half_skin, count, pitch, 0);
}

__kernel void sph_fast_forces_surface(__global const float* state, __global float* next_state,
                                      __global float* fields, __global const uint* candidates,
                                      __global const uint* candidate_counts, const uint capacity,
                                      __global uint* statuses, const uint slot,
                                      const vp_sph_params params, const float half_skin,
                                      const uint count, const uint pitch) {
    forces(state, next_state, fields, candidates, candidate_counts, capacity, statuses, slot,
           &params, half_skin, count, pitch, 1);
}

/* The state after the last step, x(n+1), v(n+1) = v(n+1/2) + dt/2 F/m, F, ρ, p, written to the
 * data model's buffers at each particle's original index. */
__kernel void sph_fast_leave(__global const float* state, __global const float* fields,
                             __global const uint* ids, __global float4* position,
                             __global float4* position_low, __global float4* velocity,
                             __global float4* force, __global float* density,
                             __global float* pressure, const vp_sph_params params, const uint count,
                             const uint pitch) {
#pragma OPENCL FP_CONTRACT OFF
    const uint k = get_global_id(0);
    if (k >= count)
        return;
    const uint i = ids[k];
    const float kick = params.half_dt / params.mass;
    const float4 f = (float4)(fields[AT(F_FX, k)], fields[AT(F_FY, k)], fields[AT(F_FZ, k)], 0.0f);
    position[i] = (float4)(state[AT(S_HX, k)], state[AT(S_HY, k)], state[AT(S_HZ, k)], 0.0f);
    position_low[i] = (float4)(state[AT(S_LX, k)], state[AT(S_LY, k)], state[AT(S_LZ, k)], 0.0f);
    velocity[i] =
        (float4)(state[AT(S_VX, k)], state[AT(S_VY, k)], state[AT(S_VZ, k)], 0.0f) + kick * f;
    force[i] = f;
    density[i] = fields[AT(F_DENSITY, k)];
    pressure[i] = fields[AT(F_PRESSURE, k)];
}

/* Diagnostics: per slot k, the candidates its cluster loops over and its neighbours j != k
 * closer than h (in counts[k] and counts[pitch + k]). */
__kernel void sph_fast_statistics(__global const float* state, __global const uint* candidates,
                                  __global const uint* candidate_counts, const uint capacity,
                                  __global uint* counts, const vp_sph_params params,
                                  const uint count, const uint pitch) {
    const uint k = get_global_id(0);
    if (k >= count)
        return;
    const uint g = k / VW;
    const float h2 = params.smoothing_length * params.smoothing_length;
    const float x = state[AT(S_HX, k)], y = state[AT(S_HY, k)], z = state[AT(S_HZ, k)];
    const uint listed = min(candidate_counts[g], capacity);
    uint neighbours = 0;
    for (uint e = 0; e < listed; ++e) {
        const uint j = candidates[(size_t)g * capacity + e];
        const float dx = x - state[AT(S_HX, j)], dy = y - state[AT(S_HY, j)],
                    dz = z - state[AT(S_HZ, j)];
        neighbours += (j != k && dx * dx + dy * dy + dz * dz < h2) ? 1u : 0u;
    }
    counts[k] = listed;
    counts[pitch + k] = neighbours;
}

/* dem_fast_step.cl — the fast DEM step: one kernel per step over groups of VW consecutive
 * spheres in explicit vector code (docs/dem.md, "The fast program"; thesis §3.2).
 *
 * The thesis program runs the velocity Verlet step of docs/dem.md as eight kernels over float4
 * arrays of structures. PoCL does not vectorise float4 code across work-items, so here one
 * work-item owns VW (8 or 16) consecutive spheres, each lane of a floatVW one sphere, and the
 * device state is a structure of arrays (one float array per component). One kernel per step:
 *
 *   dem_fast_step: reads P(n+1) = (x(n+1), v(n+1/2), w(n+1/2)) of all spheres and q(n), and
 *     1. F, T = contacts at x(n+1) (neighbours, then the group's walls) + m g + F_ext
 *     2. v(n+1) = v(n+1/2) + dt/2 F/m, w likewise                      (step 6 of step n+1)
 *     3. guards on x(n+1), v(n+1), max_overlap                         ("check for failures")
 *     4. v(n+3/2) = v(n+1) + dt/2 F/m; x(n+2) = x(n+1) + dt v(n+3/2)   (step 1 of step n+2)
 *     5. the skin rule on x(n+2): sets the rebuild flag
 *     6. q(n+1) = rot(w(n+1/2) dt) q(n), in place                      (step 1 of step n+1)
 *   and writes P(n+2) to the other buffer of a ping-pong pair. F, T and max_overlap stay in
 *   registers; dem_fast_step with forces_only evaluates step 1 again on P(n+1) for
 *   dem_fast_leave.
 *
 * The operations and their order are those of kernels/dem/dem.cl, contact_model.h and
 * integrators/velocity_verlet.cl per component, with FP_CONTRACT OFF, so a lane computes what
 * the thesis program computes for its sphere (tests/simulators/dem/dem_fast_step_test.cpp
 * checks the bits). A lane's contacts are summed in the order of its neighbour list (ascending
 * sphere id), then its group's walls in ascending order: a gather, no atomics, repeatable bit
 * for bit. Lanes without a contact are masked (select), never branched on. Neighbours are loaded
 * either by offset lists (one vector load per array and offset d = j - i shared by the group:
 * spheres in spatial order; where a lane's list does not ascend in slots, its terms wait in
 * ranked accumulators and are added in list order) or lane by lane from the per-lane lists
 * (dem_fast_group_offsets decides per group). Walls are a short per-group list (walls a lane can
 * reach before the next rebuild), made with the neighbour lists, so the six walls of a box cost
 * nothing inside.
 *
 * Spatial order: the state is stored by *slot*, not by sphere id. At each list build the spheres
 * are re-sorted into the row order of a fine grid (cells a little under a diameter), so a group
 * holds neighbouring spheres and its neighbours lie in a few nearby places of memory, whatever
 * order the data model keeps them in. ids[slot] is the sphere in a slot and slots[id] its slot;
 * the broad phase still sees the spheres by id, and each slot's list is the broad phase's list
 * of its sphere with the entries replaced by their slots, in the same order (ascending id): a
 * lane still sums its contacts in the thesis program's order, so the bits do not change.
 *
 * dem_fast_enter converts the data model's float4 arrays (state after step n) into P(n+1), in
 * the data model's order (slot = id); dem_fast_leave converts P(n+1) and the result back (state
 * after step n+1) to the spheres' ids. At a list build: dem_fast_list_positions writes the
 * positions the broad phase reads, dem_fast_order_keys and a radix sort give the new order,
 * dem_fast_reorder moves the state into it, dem_fast_slot_lists translates the lists, and
 * dem_fast_prepare_lists writes the positions of the build and the group wall lists.
 * Layout: see AT() below; padding lanes have zero radius, zero dt/2m and never touch anything.
 * Host driver: libcompute/simulators/dem/dem_fast_step.hpp. Reference: the thesis program
 * (dem.cl, velocity_verlet.cl) and libcompute/simulators/dem/dem_reference.hpp.
 */
#include "broadphase/grid_cells.h"
#include "common/compensated.h" /* also sets FP_CONTRACT OFF */
#include "common/quaternion.h"
#include "common/viper_shared.h"

#ifndef VW
#define VW 8
#endif
#include "common/lanes.h"

/* The SoA arrays of each buffer (AT() below gives element i of array a). */
/* clang-format off */
enum {
    S_HX, S_HY, S_HZ, /* position, high part */
    S_LX, S_LY, S_LZ, /* position, low part */
    S_VX, S_VY, S_VZ, /* velocity (half step) */
    S_WX, S_WY, S_WZ, /* angular velocity (half step) */
    STATE_ARRAYS
};
/* clang-format on */
/* Orientations are updated in place (no neighbour reads them), one step behind: the step
 * kernel turns q(n) into q(n+1) with w(n+1/2), so they always belong to the last full step. */
enum { O_QX, O_QY, O_QZ, O_QW, ORIENTATION_ARRAYS };
enum { P_RADIUS, P_MASS, P_HALF_DT_OVER_MASS, P_HALF_DT_OVER_INERTIA, PROPERTY_ARRAYS };
enum { R_FX, R_FY, R_FZ, R_TX, R_TY, R_TZ, R_MAX_OVERLAP, RESULT_ARRAYS };
/* B_TRAVEL: per group (element g), a bound on how far its spheres moved since the build */
enum { B_HX, B_HY, B_HZ, B_LX, B_LY, B_LZ, B_TRAVEL, BUILT_ARRAYS };
/* status (statuses + 4 slot): [0] ~(lowest failing sphere) (0: none), [1] 1 non-finite |
 * 2 overlap, [2] spheres outside the domain, [3] lists must be rebuilt. Steps alternate
 * between two slots and each clears the other one for the next, so the host never has to. */

/* Element i of array a of a SoA buffer. `pitch` = VW + (spheres rounded up to VW) + VW: the
 * VW-element margins on both sides keep the vector loads at first + d of the offset lists
 * (below) inside the buffer; only listed lanes use what they load. */
#define AT(a, i) ((size_t)(a)*pitch + (size_t)(VW + (int)(i)))
#define LOADV(buffer, array) VLOAD((buffer) + AT(array, first))
#define STOREV(value, buffer, array) VSTORE((value), (buffer) + AT(array, first))
/* The offset list of group g at group_offsets + g * GROUP_STRIDE(capacity), for a capacity of
 * `offset_capacity` entries (dem_fast_group_offsets):
 *   [0] the count of entries, or GATHER_LISTS: the step uses the per-lane lists;
 *   [1] 0: every lane's list ascends in slots, so contacts are added as they come; else K, the
 *       longest list: the step keeps K ranked accumulators (see RANKED_MAX);
 *   then per entry two uints, the offset d and the bits of the lanes that list j = i + d;
 *   from RANKS_AT(capacity) on, VW uints per entry: per lane the place (rank) of j in that
 *   lane's list (apart, so that the plain form reads its entries from one or two cache lines).
 * The host sizes the buffer by the same layout (DemFastStep::group_stride). */
#define GATHER_LISTS 0xFFFFFFFFu
#define GROUP_STRIDE(capacity) (2 + (size_t)(capacity) * (2 + VW))
#define RANKS_AT(capacity) (2 + 2 * (size_t)(capacity))
/* Lists of at most RANKED_MAX entries may be summed through ranked accumulators; a group with a
 * longer list whose lists do not ascend in slots uses the per-lane lists. */
#define RANKED_MAX 16

/* One contact per lane: the operands of contact_model.h's add_contact. */
typedef struct {
    vfloat nx, ny, nz, overlap; /* unit normal from j to i, overlap */
    vfloat vx, vy, vz;          /* v_i - v_j */
    vfloat lx, ly, lz;          /* the lever R_i w_i + R_j w_j */
    vfloat kn, cn, ct, mu;      /* the pair's parameters */
    vint active;                /* the lanes it is added to */
} lanes_contact;

/* What one contact adds to F and takes from T, per lane (contact_model.h's add_contact). */
typedef struct {
    vfloat fx, fy, fz; /* F += normal_force n + tangential */
    vfloat tx, ty, tz; /* T -= R_i n x tangential */
} lanes_terms;

static inline void contact_terms(const lanes_contact* c, const vfloat* radius, lanes_terms* t) {
    const vfloat nx = c->nx, ny = c->ny, nz = c->nz, overlap = c->overlap;
    const vfloat vx = c->vx, vy = c->vy, vz = c->vz, lx = c->lx, ly = c->ly, lz = c->lz;
    const vfloat kn = c->kn, cn = c->cn, ct = c->ct, mu = c->mu, radius_i = *radius;
    const vint active = c->active;
    const vfloat normal_speed = vx * nx + vy * ny + vz * nz;
    const vfloat normal_force = VFMAX((vfloat)(0.0f), kn * overlap - cn * normal_speed);
    /* slip = v_rel - normal_speed n - lever x n */
    const vfloat sx = (vx - normal_speed * nx) - (ly * nz - lz * ny);
    const vfloat sy = (vy - normal_speed * ny) - (lz * nx - lx * nz);
    const vfloat sz = (vz - normal_speed * nz) - (lx * ny - ly * nx);
    /* The tangential force g is 0 where nothing slips (sqrt(s²) > 0 exactly when s² > 0), so
     * its square root and division are skipped when no touching lane slips (resting contacts
     * along the axes of a lattice). The adds below still add that 0: x + 0 is not x for -0. */
    const vfloat slip_squared = sx * sx + sy * sy + sz * sz;
    vfloat gx = (vfloat)(0.0f), gy = (vfloat)(0.0f), gz = (vfloat)(0.0f);
    if (any_lane(active & (slip_squared > 0.0f))) {
        const vfloat slip_speed = VSQRT(slip_squared);
        const vfloat scale = (-VFMIN(ct * slip_speed, mu * normal_force)) / slip_speed;
        const vint slipping = slip_speed > 0.0f;
        gx = slipping ? scale * sx : (vfloat)(0.0f);
        gy = slipping ? scale * sy : (vfloat)(0.0f);
        gz = slipping ? scale * sz : (vfloat)(0.0f);
    }
    t->fx = normal_force * nx + gx;
    t->fy = normal_force * ny + gy;
    t->fz = normal_force * nz + gz;
    t->tx = radius_i * (ny * gz - nz * gy);
    t->ty = radius_i * (nz * gx - nx * gz);
    t->tz = radius_i * (nx * gy - ny * gx);
}

/* F, T and the largest overlap ratio of a group's lanes, summed over their contacts. */
typedef struct {
    vfloat fx, fy, fz, tx, ty, tz, worst;
} lanes_sums;

/* contact_model.h's add_contact, per lane, for the lanes in `active` (others unchanged). */
static inline void add_terms(const lanes_terms* t, const vint* lanes, lanes_sums* sums) {
    const vint active = *lanes;
    sums->fx = active ? sums->fx + t->fx : sums->fx;
    sums->fy = active ? sums->fy + t->fy : sums->fy;
    sums->fz = active ? sums->fz + t->fz : sums->fz;
    sums->tx = active ? sums->tx - t->tx : sums->tx;
    sums->ty = active ? sums->ty - t->ty : sums->ty;
    sums->tz = active ? sums->tz - t->tz : sums->tz;
}

static inline void add_contacts(const lanes_contact* c, const vfloat* radius, lanes_sums* sums) {
    lanes_terms terms;
    contact_terms(c, radius, &terms);
    add_terms(&terms, &c->active, sums);
}

/* P(n+1) of sphere i from the data model's state after step n (docs/dem.md step 1, exactly as
 * verlet_advance_positions and verlet_advance_rotations), and its constant properties.
 * Padding (count <= i < rounded count): zeros, with dt/2m = dt/2I = 0 so it never moves. */
__kernel void dem_fast_enter(__global const float4* position, __global const float4* position_low,
                             __global const float4* velocity,
                             __global const float4* angular_velocity,
                             __global const float4* orientation, __global const float4* force,
                             __global const float4* torque, __global const float* mass,
                             __global const float* radius, __global float* state,
                             __global float* orientations, __global float* properties,
                             __global uint* ids, __global uint* slots, const float dt,
                             const uint count, const uint pitch) {
    const uint i = get_global_id(0);
    if (i >= pitch - 2 * VW)
        return;
    ids[i] = i; /* the data model's order; the first list build sorts */
    slots[i] = i;
    float4 hi = (float4)(0.0f), lo = (float4)(0.0f), v = (float4)(0.0f), w = (float4)(0.0f);
    float4 q = (float4)(0.0f, 0.0f, 0.0f, 1.0f);
    float r = 0.0f, m = 1.0f, half_dt_over_mass = 0.0f, half_dt_over_inertia = 0.0f;
    if (i < count) {
        m = mass[i];
        r = radius[i];
        const float inertia = 0.4f * m * r * r;
        half_dt_over_mass = 0.5f * dt / m;
        half_dt_over_inertia = 0.5f * dt / inertia;
        v = velocity[i] + half_dt_over_mass * force[i];
        hi = position[i];
        lo = position_low[i];
        compensated_add(&hi, &lo, dt * v);
        w = angular_velocity[i] + half_dt_over_inertia * torque[i];
        q = orientation[i]; /* q(n): the first step turns it */
    }
    const float values[STATE_ARRAYS] = {hi.x, hi.y, hi.z, lo.x, lo.y, lo.z,
                                        v.x,  v.y,  v.z,  w.x,  w.y,  w.z};
    for (int a = 0; a < STATE_ARRAYS; ++a)
        state[AT(a, i)] = values[a];
    orientations[AT(O_QX, i)] = q.x;
    orientations[AT(O_QY, i)] = q.y;
    orientations[AT(O_QZ, i)] = q.z;
    orientations[AT(O_QW, i)] = q.w;
    properties[AT(P_RADIUS, i)] = r;
    properties[AT(P_MASS, i)] = m;
    properties[AT(P_HALF_DT_OVER_MASS, i)] = half_dt_over_mass;
    properties[AT(P_HALF_DT_OVER_INERTIA, i)] = half_dt_over_inertia;
}

/* The data model's state after step n+1 from P(n+1) and the forces at x(n+1) (docs/dem.md
 * step 6, as verlet_advance_velocities). Writes every attribute the thesis program writes. */
__kernel void dem_fast_leave(__global const float* state, __global const float* orientations,
                             __global const float* properties, __global const float* result,
                             __global float4* position, __global float4* position_low,
                             __global float4* velocity, __global float4* angular_velocity,
                             __global float4* orientation, __global float4* force,
                             __global float4* torque, __global float* max_overlap,
                             __global const uint* ids, const uint count, const uint pitch) {
    const uint i = get_global_id(0); /* the slot; the data model's index is ids[i] */
    if (i >= count)
        return;
    const uint id = ids[i];
#define S(a) state[AT(a, i)]
#define R(a) result[AT(a, i)]
    const float4 f = (float4)(R(R_FX), R(R_FY), R(R_FZ), 0.0f);
    const float4 t = (float4)(R(R_TX), R(R_TY), R(R_TZ), 0.0f);
    const float4 v =
        (float4)(S(S_VX), S(S_VY), S(S_VZ), 0.0f) + properties[AT(P_HALF_DT_OVER_MASS, i)] * f;
    const float4 w =
        (float4)(S(S_WX), S(S_WY), S(S_WZ), 0.0f) + properties[AT(P_HALF_DT_OVER_INERTIA, i)] * t;
    position[id] = (float4)(S(S_HX), S(S_HY), S(S_HZ), 0.0f);
    position_low[id] = (float4)(S(S_LX), S(S_LY), S(S_LZ), 0.0f);
    velocity[id] = (float4)(v.xyz, 0.0f);
    angular_velocity[id] = (float4)(w.xyz, 0.0f);
    orientation[id] = (float4)(orientations[AT(O_QX, i)], orientations[AT(O_QY, i)],
                               orientations[AT(O_QZ, i)], orientations[AT(O_QW, i)]);
    force[id] = f;
    torque[id] = t;
    max_overlap[id] = R(R_MAX_OVERLAP);
#undef S
#undef R
}

/* At a neighbour-list build, per slot s: the position the broad phase reads (float4 pairs), at
 * the sphere's id. */
__kernel void dem_fast_list_positions(__global const float* state, __global const uint* ids,
                                      __global float4* position, __global float4* position_low,
                                      const uint count, const uint pitch) {
    const uint i = get_global_id(0);
    if (i >= count)
        return;
    const uint id = ids[i];
    position[id] = (float4)(state[AT(S_HX, i)], state[AT(S_HY, i)], state[AT(S_HZ, i)], 0.0f);
    position_low[id] = (float4)(state[AT(S_LX, i)], state[AT(S_LY, i)], state[AT(S_LZ, i)], 0.0f);
}

/* The sort keys of the spatial order, per sphere id: the index of its cell in the row order
 * (x fastest) of the host's fine grid, whose cells are a little smaller than a diameter, so a
 * dense packing has about one sphere per cell and a lattice keeps its rows. The stable sort of
 * (key, id) leaves spheres of one cell in ascending id. */
__kernel void dem_fast_order_keys(__global const float4* position, const vp_grid_params grid,
                                  __global uint* keys, __global uint* values, const uint count) {
    const uint i = get_global_id(0);
    if (i >= count)
        return;
    keys[i] = grid_cell_index(grid_cell_of(position[i], &grid), &grid);
    values[i] = i;
}

/* The state in the new order: slot s takes the sphere sorted[s] from its slot before the sort
 * (slots[sorted[s]]), reading one copy of each buffer and writing the other; then ids and slots
 * describe the new order. Each work-item reads and writes only slots[sorted[s]]: no races. */
__kernel void dem_fast_reorder(__global const float* state, __global float* next_state,
                               __global const float* orientations,
                               __global float* next_orientations, __global const float* properties,
                               __global float* next_properties, __global const uint* material,
                               __global uint* next_material, __global const uint* sorted,
                               __global uint* ids, __global uint* slots, const uint count,
                               const uint pitch) {
    const uint s = get_global_id(0);
    if (s >= count)
        return;
    const uint id = sorted[s];
    const uint from = slots[id];
    for (int a = 0; a < STATE_ARRAYS; ++a)
        next_state[AT(a, s)] = state[AT(a, from)];
    for (int a = 0; a < ORIENTATION_ARRAYS; ++a)
        next_orientations[AT(a, s)] = orientations[AT(a, from)];
    for (int a = 0; a < PROPERTY_ARRAYS; ++a)
        next_properties[AT(a, s)] = properties[AT(a, from)];
    next_material[VW + s] = material[VW + from];
    ids[s] = id;
    slots[id] = s;
}

/* The neighbour list of each slot: its sphere's list from the broad phase (ascending id, the
 * thesis program's summation order) with every entry replaced by that sphere's slot. */
__kernel void dem_fast_slot_lists(__global const uint* counts, __global const uint* neighbours,
                                  const uint capacity, __global const uint* ids,
                                  __global const uint* slots, __global uint* slot_counts,
                                  __global uint* slot_neighbours, const uint count) {
    const uint s = get_global_id(0);
    if (s >= count)
        return;
    const uint id = ids[s];
    const uint n = counts[id];
    slot_counts[s] = n;
    __global const uint* from = neighbours + (size_t)id * capacity;
    __global uint* to = slot_neighbours + (size_t)s * capacity;
    for (uint k = 0; k < min(n, capacity); ++k)
        to[k] = slots[from[k]];
}

/* At a neighbour-list build, after the re-sort, per group g of VW slots:
 * - the positions of the build (skin rule);
 * - the group's wall list: the walls (displaced by the moving boundary's `boundary_offset`)
 *   some lane is closer to than R + skin; with the rebuild at a displacement of skin/2 of a
 *   sphere or of the boundary (the host's rule) no other wall can touch a lane before the next
 *   build.
 *   group_walls[g * (wall_count + 1)] is the count, the indices follow in ascending order.
 * Positions only. */
__kernel void dem_fast_prepare_lists(__global const float* state, __global const float* properties,
                                     __global float* built, __global const float4* wall_point,
                                     __global const float4* wall_normal, __global uint* group_walls,
                                     const uint wall_count, const float4 boundary_offset,
                                     const float skin, const uint count, const uint pitch) {
    const uint g = get_global_id(0);
    if (g * VW >= pitch - 2 * VW)
        return;
    const uint first = g * VW;
    const vfloat hx = LOADV(state, S_HX), hy = LOADV(state, S_HY), hz = LOADV(state, S_HZ);
    const vfloat lx = LOADV(state, S_LX), ly = LOADV(state, S_LY), lz = LOADV(state, S_LZ);
    const vfloat r = LOADV(properties, P_RADIUS);
    STOREV(hx, built, B_HX);
    STOREV(hy, built, B_HY);
    STOREV(hz, built, B_HZ);
    STOREV(lx, built, B_LX);
    STOREV(ly, built, B_LY);
    STOREV(lz, built, B_LZ);
    built[AT(B_TRAVEL, g)] = 0.0f;
    const vint live = ((vuint)(first) + LANE_IDS) < (vuint)(count);
    __global uint* list = group_walls + (size_t)g * (wall_count + 1);
    uint n = 0;
    for (uint k = 0; k < wall_count; ++k) {
        const float4 p = wall_point[k] + boundary_offset, nrm = wall_normal[k];
        const vfloat height =
            ((hx - p.x) + lx) * nrm.x + ((hy - p.y) + ly) * nrm.y + ((hz - p.z) + lz) * nrm.z;
        /* NaN positions keep the wall (the guard reports them). */
        if (any_lane(live & !(height - r >= skin)))
            list[1 + n++] = k;
    }
    list[0] = n;
}

/* After the broad phase, per group g: the group's offset list (layout at GATHER_LISTS), the
 * distinct d = j - i over its lanes' lists in ascending order, each with the lanes that list
 * j = i + d and the place of j in each lane's list. When the spheres are stored in spatial
 * order a group has few distinct offsets, and the step loads neighbours with one contiguous
 * vector load per array instead of VW scalar loads. Where some lane's list (ascending id) does
 * not ascend in slots, the step sums through ranked accumulators, which keep each lane's order.
 * More than offsets_per_place times the longest list (vector loads that mostly load unused
 * lanes), or a non-ascending list longer than RANKED_MAX: GATHER_LISTS. */
__kernel void dem_fast_group_offsets(__global const uint* neighbour_counts,
                                     __global const uint* neighbours, const uint neighbour_capacity,
                                     __global uint* group_offsets, const uint offset_capacity,
                                     const uint offsets_per_place, const uint count,
                                     const uint pitch) {
    const uint g = get_global_id(0);
    if (g * VW >= pitch - 2 * VW)
        return;
    const uint first = g * VW;
    uint end[VW];
    int last_rank[VW];
    uint longest = 0;
    for (uint l = 0; l < VW; ++l) {
        end[l] = first + l < count ? min(neighbour_counts[first + l], neighbour_capacity) : 0;
        longest = max(longest, end[l]);
        last_rank[l] = -1;
    }
    const uint capacity = min(offset_capacity, offsets_per_place * longest);
    __global uint* header = group_offsets + g * GROUP_STRIDE(offset_capacity);
    __global uint* entries = header + 2;
    uint n = 0;
    int ascending = 1;
    long previous = LONG_MIN; /* entries strictly above the last one emitted */
    for (;;) {
        long best = LONG_MAX;
        for (uint l = 0; l < VW; ++l) {
            const uint i = first + l;
            for (uint k = 0; k < end[l]; ++k) {
                const long d = (long)neighbours[(size_t)i * neighbour_capacity + k] - (long)i;
                if (d > previous && d < best)
                    best = d;
            }
        }
        if (best == LONG_MAX)
            break;
        if (n == capacity) {
            n = GATHER_LISTS;
            break;
        }
        __global uint* entry = entries + 2 * n;
        __global uint* entry_ranks = header + RANKS_AT(offset_capacity) + (size_t)n * VW;
        uint bits = 0;
        for (uint l = 0; l < VW; ++l) {
            const uint i = first + l;
            uint rank = 0;
            for (uint k = 0; k < end[l]; ++k)
                if ((long)neighbours[(size_t)i * neighbour_capacity + k] - (long)i == best) {
                    bits |= 1u << l;
                    rank = k;
                    ascending &= (int)k > last_rank[l];
                    last_rank[l] = (int)k;
                }
            entry_ranks[l] = rank;
        }
        entry[0] = as_uint((int)best);
        entry[1] = bits;
        previous = best;
        ++n;
    }
    if (n != GATHER_LISTS && !ascending && longest > RANKED_MAX)
        n = GATHER_LISTS;
    header[0] = n;
    header[1] = ascending ? 0u : longest;
}

/* The state of a group's lanes that their contacts need. */
typedef struct {
    vfloat hx, hy, hz, lx, ly, lz, vx, vy, vz, sx, sy, sz, r;
    vuint pair_row; /* material * material_count */
} lanes_state;

/* One place of the lanes' neighbour lists. */
typedef struct {
    vint listed; /* the lanes whose lists have an entry there */
    vuint lanes; /* per-lane form: the neighbours' indices + VW (as AT() counts) */
    int j;       /* offset form: lane 0's neighbour */
    vint rank;   /* ranked offset form: the place of the neighbour in each lane's list */
} lanes_place;

/* The ranked form: the terms of each lane's k-th list entry wait in waiting[k] (zero where a
 * lane has no contact there) until the group's places are done, and are then added in
 * ascending k, each lane's own list order. Adding a zero changes nothing: F and T start at +0,
 * and a sum of them in round to nearest is -0 only when both terms are. */
static inline void wait_terms(const lanes_terms* t, const vint* active, const vint* rank,
                              uint ranks, lanes_terms* waiting) {
    for (uint k = 0; k < ranks; ++k) {
        const vint at = *active & (*rank == (vint)((int)k));
        waiting[k].fx = at ? t->fx : waiting[k].fx;
        waiting[k].fy = at ? t->fy : waiting[k].fy;
        waiting[k].fz = at ? t->fz : waiting[k].fz;
        waiting[k].tx = at ? t->tx : waiting[k].tx;
        waiting[k].ty = at ? t->ty : waiting[k].ty;
        waiting[k].tz = at ? t->tz : waiting[k].tz;
    }
}

/* Element `array` of the group's neighbours at one list place: the offset form loads lanes
 * j .. j + VW - 1 with one vector load (j: lane 0's neighbour), the per-lane form gathers at
 * `lanes` (neighbour indices + VW, as AT() counts). `ordered` is the same for a whole group. */
#define NEIGHBOUR(buffer, array) \
    (ordered ? VLOAD((buffer) + AT(array, j)) : GATHER((buffer), lanes + (uint)(array)*pitch))

/* Per lane, the contact with its neighbour at one list place (see NEIGHBOUR), for the lanes in
 * `listed`: dem.cl's gather_sphere_contacts body, operation for operation. Called from one
 * place only, so that the compiler inlines it, and loading the neighbours' velocities only
 * when some lane touches. */
static inline void sphere_contacts(const lanes_state* s, const lanes_place* place, int ordered,
                                   __global const float* state, __global const float* properties,
                                   __global const uint* material, uint pitch,
                                   __global const float4* pairs, int one_material,
                                   float worst_floor, uint ranks, lanes_terms* waiting,
                                   lanes_sums* sums) {
    const vint listed = place->listed;
    const vuint lanes = place->lanes;
    const int j = place->j;
    const vfloat dx = (s->hx - NEIGHBOUR(state, S_HX)) + (s->lx - NEIGHBOUR(state, S_LX));
    const vfloat dy = (s->hy - NEIGHBOUR(state, S_HY)) + (s->ly - NEIGHBOUR(state, S_LY));
    const vfloat dz = (s->hz - NEIGHBOUR(state, S_HZ)) + (s->lz - NEIGHBOUR(state, S_LZ));
    const vfloat squared = dx * dx + dy * dy + dz * dz;
    const vfloat rj = NEIGHBOUR(properties, P_RADIUS);
    const vfloat reach = s->r + rj;
    /* Cheap test first: sqrt(squared) < reach needs squared < reach² (a margin of 1e-4 covers
     * the roundings); most listed neighbours are not touching. */
    if (!any_lane(listed & (squared < reach * reach * 1.0001f)))
        return;
    const vfloat distance = VSQRT(squared);
    const vfloat overlap = reach - distance;
    const vint touching = listed & (overlap > 0.0f);
    /* max_overlap (see worst_floor in dem_fast_step) of every touching lane, coincident
     * centres included: they have no normal and get no force, but the guard must see their
     * full overlap (dem.cl's gather_sphere_contacts does the same). */
    const vfloat smaller = VFMIN(s->r, rj);
    if (worst_floor < 0.0f || any_lane(touching & (overlap > worst_floor * smaller)))
        sums->worst = touching ? VFMAX(sums->worst, overlap / smaller) : sums->worst;
    const vint active = touching & (distance != 0.0f);
    if (!any_lane(active))
        return; /* no lane has a contact force with this neighbour */
    vfloat kn, cn, ct, mu;
    if (one_material) {
        const float4 p = pairs[0];
        kn = (vfloat)(p.x), cn = (vfloat)(p.y), ct = (vfloat)(p.z), mu = (vfloat)(p.w);
    } else {
        const vuint material_j = ordered ? VLOAD_U(material + (VW + j)) : GATHER_U(material, lanes);
        const vuint p = s->pair_row + material_j;
        kn = GATHER_FIELD(pairs, p, x), cn = GATHER_FIELD(pairs, p, y);
        ct = GATHER_FIELD(pairs, p, z), mu = GATHER_FIELD(pairs, p, w);
    }
    /* the lever R_i w_i + R_j w_j: each product as the contact model forms it */
    const lanes_contact contact = {dx / distance,
                                   dy / distance,
                                   dz / distance,
                                   overlap,
                                   s->vx - NEIGHBOUR(state, S_VX),
                                   s->vy - NEIGHBOUR(state, S_VY),
                                   s->vz - NEIGHBOUR(state, S_VZ),
                                   s->sx + rj * NEIGHBOUR(state, S_WX),
                                   s->sy + rj * NEIGHBOUR(state, S_WY),
                                   s->sz + rj * NEIGHBOUR(state, S_WZ),
                                   kn,
                                   cn,
                                   ct,
                                   mu,
                                   active};
    lanes_terms terms;
    contact_terms(&contact, &s->r, &terms);
    if (ranks == 0)
        add_terms(&terms, &active, sums);
    else
        wait_terms(&terms, &active, &place->rank, ranks, waiting);
}
#undef NEIGHBOUR

/* One step, per group of VW spheres (see the top of the file). forces_only: only step 1, with
 * F, T and max_overlap written to `result` (for dem_fast_leave); nothing else is touched. */
__kernel void dem_fast_step(__global const float* state, __global float* next_state,
                            __global float* orientations, __global const float* properties,
                            __global const uint* material, __global const uint* neighbour_counts,
                            __global const uint* neighbours, const uint neighbour_capacity,
                            __global const uint* group_offsets, const uint offset_capacity,
                            __global const float4* wall_point, __global const float4* wall_normal,
                            __global const uint* wall_material, __global const uint* group_walls,
                            __global const float4* pairs, __global float* result,
                            __global float* built, __global uint* statuses,
                            __global const uint* ids, const uint slot, const vp_dem_params params,
                            const float4 domain_min, const float4 domain_max,
                            const float max_overlap_ratio, const float half_skin, const uint pitch,
                            const int forces_only) {
    const uint g = get_global_id(0);
    if (g * VW >= pitch - 2 * VW)
        return;
    const uint first = g * VW;
    const uint count = params.sphere_count;
    const vuint self = (vuint)(first) + LANE_IDS;
    const vint live = self < (vuint)(count);
    const int one_material = params.material_count == 1;
    __global uint* status = statuses + 4 * slot;
    if (g == 0 && !forces_only) {
        __global uint* next_status = statuses + 4 * (1 - slot);
        next_status[0] = next_status[1] = next_status[2] = next_status[3] = 0;
    }

    lanes_state s;
    s.hx = LOADV(state, S_HX), s.hy = LOADV(state, S_HY), s.hz = LOADV(state, S_HZ);
    s.lx = LOADV(state, S_LX), s.ly = LOADV(state, S_LY), s.lz = LOADV(state, S_LZ);
    s.vx = LOADV(state, S_VX), s.vy = LOADV(state, S_VY), s.vz = LOADV(state, S_VZ);
    s.r = LOADV(properties, P_RADIUS);
    /* w(n+1/2); the spin lever R w (the contact model's product, formed by each side: a lane's
     * own here, its neighbours' in sphere_contacts from their loaded R and w) */
    const vfloat wx = LOADV(state, S_WX), wy = LOADV(state, S_WY), wz = LOADV(state, S_WZ);
    s.sx = s.r * wx, s.sy = s.r * wy, s.sz = s.r * wz;
    s.pair_row = VLOAD_U(material + VW + first) * params.material_count;

    lanes_sums sums;
    sums.fx = sums.fy = sums.fz = sums.tx = sums.ty = sums.tz = sums.worst = (vfloat)(0.0f);
    /* max_overlap = max(xi / min(R_i, R_j)) is stored only by forces_only; a step needs it
     * only for the guard worst > max_overlap_ratio. fl(xi / R) > ratio needs xi > ratio R
     * (rounding is monotone), hence xi > fl(fl(0.999 ratio) R) (radii far above the float
     * underflow): contacts below that cannot fail the guard and skip the division, so `worst`
     * may stay lower but exceeds the ratio exactly when the thesis value does. forces_only
     * (worst_floor < 0) divides for every contact. */
    const float worst_floor = forces_only ? -1.0f : 0.999f * max_overlap_ratio;

    /* ---- sphere contacts, each lane in the order of its own list (ascending j) ---- */
    __global const uint* offsets = group_offsets + g * GROUP_STRIDE(offset_capacity);
    const uint offset_count = offsets[0];
    /* Spatially ordered groups: neighbours i + d for all lanes, one vector load per array.
     * Otherwise lane l takes the k-th entry of its own list. One loop for both forms, so that
     * sphere_contacts has one call site. */
    const int ordered = offset_count != GATHER_LISTS;
    const uint ranks = ordered ? offsets[1] : 0;
    lanes_terms waiting[RANKED_MAX];
    for (uint k = 0; k < ranks; ++k)
        waiting[k].fx = waiting[k].fy = waiting[k].fz = waiting[k].tx = waiting[k].ty =
            waiting[k].tz = (vfloat)(0.0f);
    vuint counts = (vuint)(0), row = (vuint)(0);
    uint places = ordered ? offset_count : 0;
    if (!ordered) {
        const vuint clamped = VMIN_U(self, (vuint)(count - 1));
        counts = live ? VMIN_U(GATHER_U(neighbour_counts, clamped), (vuint)(neighbour_capacity))
                      : (vuint)(0);
        places = max_lane(counts);
        row = self * neighbour_capacity;
    }
    for (uint e = 0; e < places; ++e) {
        lanes_place place;
        place.j = 0;
        place.lanes = (vuint)(0);
        place.rank = (vint)(0);
        if (ordered) {
            place.j = (int)first + as_int(offsets[2 + 2 * e]); /* lane 0's, >= 1 - VW */
            place.listed = (((vuint)(offsets[3 + 2 * e]) >> LANE_IDS) & 1u) != 0u;
            if (ranks != 0)
                place.rank = as_vint(VLOAD_U(offsets + RANKS_AT(offset_capacity) + (size_t)e * VW));
        } else {
            place.listed = (vuint)(e) < counts;
            const vuint entry = place.listed ? row + e : (vuint)(0);
            place.lanes = (place.listed ? GATHER_U(neighbours, entry) : self) + VW;
        }
        sphere_contacts(&s, &place, ordered, state, properties, material, pitch, pairs,
                        one_material, worst_floor, ranks, waiting, &sums);
    }
    const vint every_lane = (vint)(-1);
    for (uint k = 0; k < ranks; ++k)
        add_terms(&waiting[k], &every_lane, &sums);

    /* ---- walls of this group (ascending): each wall's data is the same for all lanes ---- */
    __global const uint* walls = group_walls + (size_t)g * (params.wall_count + 1);
    const uint wall_entries = walls[0];
    /* The moving boundary: walls displaced by the offset pair, v_rel against their velocity
     * (as gather_wall_contacts in dem.cl). */
    const float4 oh = params.boundary_offset, ol = params.boundary_offset_low;
    const float4 vb = params.boundary_velocity;
    for (uint e = 0; e < wall_entries; ++e) {
        const uint k = walls[1 + e];
        const float4 p = wall_point[k], n = wall_normal[k];
        const vfloat height = (((s.hx - p.x) - oh.x) + (s.lx - ol.x)) * n.x +
                              (((s.hy - p.y) - oh.y) + (s.ly - ol.y)) * n.y +
                              (((s.hz - p.z) - oh.z) + (s.lz - ol.z)) * n.z;
        const vfloat overlap = s.r - height;
        const vint active = live & (overlap > 0.0f);
        if (!any_lane(active))
            continue;
        vfloat kn, cn, ct, mu;
        if (one_material) {
            const float4 p0 = pairs[0];
            kn = (vfloat)(p0.x), cn = (vfloat)(p0.y), ct = (vfloat)(p0.z), mu = (vfloat)(p0.w);
        } else {
            const vuint pi = s.pair_row + (vuint)(wall_material[k]);
            kn = GATHER_FIELD(pairs, pi, x), cn = GATHER_FIELD(pairs, pi, y);
            ct = GATHER_FIELD(pairs, pi, z), mu = GATHER_FIELD(pairs, pi, w);
        }
        const lanes_contact contact = {(vfloat)(n.x),
                                       (vfloat)(n.y),
                                       (vfloat)(n.z),
                                       overlap,
                                       s.vx - vb.x,
                                       s.vy - vb.y,
                                       s.vz - vb.z,
                                       s.sx,
                                       s.sy,
                                       s.sz,
                                       kn,
                                       cn,
                                       ct,
                                       mu,
                                       active};
        add_contacts(&contact, &s.r, &sums);
        if (worst_floor < 0.0f || any_lane(active & (overlap > worst_floor * s.r)))
            sums.worst = active ? VFMAX(sums.worst, overlap / s.r) : sums.worst;
    }
    vfloat fx = sums.fx, fy = sums.fy, fz = sums.fz;
    const vfloat tx = sums.tx, ty = sums.ty, tz = sums.tz, worst = sums.worst;

    /* ---- m g + F_ext, then the closing half kick of step n+1 ---- */
    const vfloat m = LOADV(properties, P_MASS);
    fx = fx + (m * params.gravity.x + params.external_force.x);
    fy = fy + (m * params.gravity.y + params.external_force.y);
    fz = fz + (m * params.gravity.z + params.external_force.z);
    if (forces_only) {
        /* F(n+1), T(n+1), max_overlap for dem_fast_leave: recomputed from P(n+1) when the state
         * goes back to the data model, so the steps themselves never store them. */
        STOREV(fx, result, R_FX);
        STOREV(fy, result, R_FY);
        STOREV(fz, result, R_FZ);
        STOREV(tx, result, R_TX);
        STOREV(ty, result, R_TY);
        STOREV(tz, result, R_TZ);
        STOREV(worst, result, R_MAX_OVERLAP);
        return;
    }
    const vfloat hm = LOADV(properties, P_HALF_DT_OVER_MASS);
    const vfloat hI = LOADV(properties, P_HALF_DT_OVER_INERTIA);
    const vfloat v1x = s.vx + hm * fx, v1y = s.vy + hm * fy, v1z = s.vz + hm * fz;
    const vfloat w1x = wx + hI * tx, w1y = wy + hI * ty, w1z = wz + hI * tz;

    /* ---- guards on step n+1 (dem_check) ---- */
    {
        const vfloat xx = s.hx + s.lx, xy = s.hy + s.ly, xz = s.hz + s.lz;
        const vint finite = VISFINITE(xx) & VISFINITE(xy) & VISFINITE(xz) & VISFINITE(v1x) &
                            VISFINITE(v1y) & VISFINITE(v1z);
        const vint failed = live & (!finite | (worst > max_overlap_ratio));
        if (any_lane(failed)) {
            int failed_lanes[VW], finite_lanes[VW];
            VSTORE(failed, failed_lanes);
            VSTORE(finite, finite_lanes);
            for (uint l = 0; l < VW; ++l) {
                if (!failed_lanes[l])
                    continue;
                atomic_max(&status[0], ~ids[first + l]); /* the lowest id wins */
                atomic_or(&status[1], finite_lanes[l] ? 2u : 1u);
            }
        }
        const vint outside =
            live & ((xx < domain_min.x) | (xy < domain_min.y) | (xz < domain_min.z) |
                    (xx > domain_max.x) | (xy > domain_max.y) | (xz > domain_max.z));
        if (any_lane(outside)) {
            int outside_lanes[VW];
            VSTORE(outside, outside_lanes);
            uint n = 0;
            for (uint l = 0; l < VW; ++l)
                n += outside_lanes[l] ? 1u : 0u;
            atomic_add(&status[2], n);
        }
    }

    /* ---- the opening half kick and drift of step n+2 (COMPENSATED_ADD per component) ---- */
    const float dt = params.dt;
    const vfloat v2x = v1x + hm * fx, v2y = v1y + hm * fy, v2z = v1z + hm * fz;
    const vfloat w2x = w1x + hI * tx, w2y = w1y + hI * ty, w2z = w1z + hI * tz;
    vfloat x2hx = s.hx, x2hy = s.hy, x2hz = s.hz, x2lx = s.lx, x2ly = s.ly, x2lz = s.lz;
    COMPENSATED_ADD(vfloat, x2hx, x2lx, dt * v2x)
    COMPENSATED_ADD(vfloat, x2hy, x2ly, dt * v2y)
    COMPENSATED_ADD(vfloat, x2hz, x2lz, dt * v2z)
    STOREV(x2hx, next_state, S_HX);
    STOREV(x2hy, next_state, S_HY);
    STOREV(x2hz, next_state, S_HZ);
    STOREV(x2lx, next_state, S_LX);
    STOREV(x2ly, next_state, S_LY);
    STOREV(x2lz, next_state, S_LZ);
    /* The skin rule on x(n+2) (kernels/broadphase/skin.cl): sum of squared displacements from
     * the build. Its six loads are skipped while the group's travel since the build, a sum of
     * dt |v| over its fastest lane with every rounding taken upwards (the 1.001 covers |v|'s
     * and the drift's roundings, nextafter the sum's), stays below 0.9 skin/2: then no lane
     * can have moved skin/2 and the rule is false anyway (the decisions do not change). */
    const float fastest =
        as_float(max_lane(live ? as_vuint(v2x * v2x + v2y * v2y + v2z * v2z) : (vuint)(0)));
    const float travel =
        nextafter(built[AT(B_TRAVEL, g)] + fabs(dt) * sqrt(fastest) * 1.001f, INFINITY);
    built[AT(B_TRAVEL, g)] = travel;
    if (!(travel < 0.9f * half_skin)) {
        /* also NaN: the guard reports it */
        const vfloat mx = (x2hx - LOADV(built, B_HX)) + (x2lx - LOADV(built, B_LX));
        const vfloat my = (x2hy - LOADV(built, B_HY)) + (x2ly - LOADV(built, B_LY));
        const vfloat mz = (x2hz - LOADV(built, B_HZ)) + (x2lz - LOADV(built, B_LZ));
        const vfloat moved2 = ((vfloat)(0.0f) + mx * mx + my * my) + mz * mz;
        if (any_lane(live & (moved2 > half_skin * half_skin)))
            atomic_or(&status[3], 1u);
    }
    STOREV(v2x, next_state, S_VX);
    STOREV(v2y, next_state, S_VY);
    STOREV(v2z, next_state, S_VZ);
    STOREV(w2x, next_state, S_WX);
    STOREV(w2y, next_state, S_WY);
    STOREV(w2z, next_state, S_WZ);
    {
        /* q(n+1) = quaternion_integrate(q(n), w(n+1/2), dt) per lane; q unchanged where w = 0,
         * and not even loaded when no lane of the group spins. PoCL's length(float4) sums
         * pairwise, (x² + y²) + (z² + w²); the renormalisation here does the same. */
        const vfloat rate = VSQRT(wx * wx + wy * wy + wz * wz);
        const vint spinning = rate != 0.0f;
        if (any_lane(spinning)) {
            const vfloat qx = LOADV(orientations, O_QX), qy = LOADV(orientations, O_QY);
            const vfloat qz = LOADV(orientations, O_QZ), qw = LOADV(orientations, O_QW);
            const vfloat half_angle = 0.5f * rate * dt;
            const vfloat sn = VSIN(half_angle), cs = VCOS(half_angle);
            const vfloat ax = sn * (wx / rate), ay = sn * (wy / rate), az = sn * (wz / rate);
            const vfloat ox = cs * qx + ax * qw + ay * qz - az * qy;
            const vfloat oy = cs * qy - ax * qz + ay * qw + az * qx;
            const vfloat oz = cs * qz + ax * qy - ay * qx + az * qw;
            const vfloat ow = cs * qw - ax * qx - ay * qy - az * qz;
            const vfloat norm = VSQRT((ox * ox + oy * oy) + (oz * oz + ow * ow));
            STOREV(spinning ? ox / norm : qx, orientations, O_QX);
            STOREV(spinning ? oy / norm : qy, orientations, O_QY);
            STOREV(spinning ? oz / norm : qz, orientations, O_QZ);
            STOREV(spinning ? ow / norm : qw, orientations, O_QW);
        }
    }
}

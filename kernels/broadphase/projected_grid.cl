/* projected_grid.cl — the thesis's projected-grid broad phase (§3.2, "projected grid technique")
 * producing canonical neighbour lists (broadphase/broadphase.hpp).
 *
 * Centres are binned into a uniform 3D grid (vp_grid_params) whose cells are projected onto the
 * coordinate planes xy, xz and yz. A plane cell holds one bit per particle, as 32-bit words: bit
 * j of plane cell (a, b) is set when particle j's projected cell lies within +-1 of (a, b) in both
 * axes (the thesis inserts every object into its cell and the neighbouring cells, so one plane
 * cell per plane answers the whole 27-cell search). AND of the xy and xz words of particle i's
 * home cell is then exactly the set of particles in the 27 cells around it.
 * Groups of PG_GROUP_WORDS words (4 x 32 objects, the thesis's best size) have a counter of set
 * bits in every plane cell of all three planes; a group is skipped when any of the three is zero.
 * The yz plane keeps only these counters ("two full grids and counters only for the third").
 *
 * Layouts (row = plane cell, words_per_cell = ceil(N / 32), groups = ceil(words / group_words)):
 *   xy bits    [(y * cells_x + x) * words_per_cell + word]    counters [(y * cells_x + x) * groups
 * + g] xz bits    [(z * cells_x + x) * words_per_cell + word]    counters [(z * cells_x + x) *
 * groups + g] yz                                                        counters [(z * cells_y + y)
 * * groups + g] cells[i]   xyz: the 3D cell particle i is inserted with (its "last cells")
 *
 * pg_update: full != 0 inserts every particle into zeroed planes; full == 0 is the thesis's
 *   incremental update: a particle whose cell changed removes its bit from the plane cells it
 *   leaves and adds it to those it enters. Every bit is owned by one particle and is known to be
 *   set (remove) or clear (add), so atomic_sub/atomic_add on the word never carry into another
 *   bit and the result does not depend on the order of the atomics: an incremental update gives
 *   the same words and counters as a full rebuild, word for word.
 * pg_build_neighbour_lists: extracts the set bits of AND(xy, xz) in ascending word and bit order,
 *   so candidates come in ascending j without sorting, and keeps those with
 *   |x_i - x_j| < R_i + R_j + skin by the rule every method shares (grid_cells.h), so the lists
 *   are bit-equal to the other methods'. Lists longer than neighbour_capacity are counted, not
 *   truncated: status.max_neighbour_count reports the length needed.
 * moved (one word) counts the particles whose cell changed in an incremental update.
 * Preconditions: cell_size >= max over pairs of (R_i + R_j + skin); grid.cell_capacity unused.
 * Host driver: broadphase/projected_grid.hpp; CPU reference: broadphase/neighbour_reference.hpp.
 */
#include "broadphase/grid_cells.h"

#ifndef PG_GROUP_WORDS
#define PG_GROUP_WORDS 4
#endif

inline uint pg_words_per_cell(const vp_grid_params* grid) {
    return (grid->particle_count + 31u) / 32u;
}

inline uint pg_groups_per_cell(const vp_grid_params* grid) {
    return (pg_words_per_cell(grid) + PG_GROUP_WORDS - 1u) / PG_GROUP_WORDS;
}

/* Adds (add != 0) or removes particle i in the plane cells within +-1 of (a, b) — skipping those
 * also within +-1 of (keep_a, keep_b) when `keep` is set, which the particle stays in. `words` is
 * only touched when has_words (the yz plane has counters only). */
inline void pg_touch_plane(__global uint* words, __global uint* counters, int has_words, int a,
                           int b, int size_a, int size_b, int keep, int keep_a, int keep_b, uint i,
                           int add, uint words_per_cell, uint groups_per_cell) {
    const uint word = i / 32u;
    const uint bit = 1u << (i % 32u);
    const uint group = word / PG_GROUP_WORDS;
    for (int db = -1; db <= 1; ++db) {
        const int cb = b + db;
        if (cb < 0 || cb >= size_b)
            continue;
        for (int da = -1; da <= 1; ++da) {
            const int ca = a + da;
            if (ca < 0 || ca >= size_a)
                continue;
            if (keep && abs(ca - keep_a) <= 1 && abs(cb - keep_b) <= 1)
                continue;
            const size_t row = (size_t)cb * (size_t)size_a + (size_t)ca;
            if (add) {
                if (has_words)
                    atomic_add(&words[row * words_per_cell + word], bit);
                atomic_inc(&counters[row * groups_per_cell + group]);
            } else {
                if (has_words)
                    atomic_sub(&words[row * words_per_cell + word], bit);
                atomic_dec(&counters[row * groups_per_cell + group]);
            }
        }
    }
}

/* Moves particle i in one plane from projected cell (old_a, old_b) to (new_a, new_b); with
 * `full` it is only inserted at the new cell (the planes start zeroed). */
inline void pg_move_in_plane(__global uint* words, __global uint* counters, int has_words,
                             int old_a, int old_b, int new_a, int new_b, int size_a, int size_b,
                             int full, uint i, uint words_per_cell, uint groups_per_cell) {
    if (full) {
        pg_touch_plane(words, counters, has_words, new_a, new_b, size_a, size_b, 0, 0, 0, i, 1,
                       words_per_cell, groups_per_cell);
        return;
    }
    if (old_a == new_a && old_b == new_b)
        return;
    pg_touch_plane(words, counters, has_words, old_a, old_b, size_a, size_b, 1, new_a, new_b, i, 0,
                   words_per_cell, groups_per_cell);
    pg_touch_plane(words, counters, has_words, new_a, new_b, size_a, size_b, 1, old_a, old_b, i, 1,
                   words_per_cell, groups_per_cell);
}

/* Reads: position, cells (when !full). Writes: cells[i], the plane words and counters (atomic),
 * moved (atomic). */
__kernel void pg_update(__global const float4* position, __global uint4* cells,
                        __global uint* xy_words, __global uint* xz_words,
                        __global uint* xy_counters, __global uint* xz_counters,
                        __global uint* yz_counters, __global uint* moved, const vp_grid_params grid,
                        const uint full) {
    const uint i = get_global_id(0);
    if (i >= grid.particle_count)
        return;
    const int3 now = grid_cell_of(position[i], &grid);
    const int3 before = full ? now : convert_int3(cells[i].xyz);
    if (!full && all(before == now))
        return;
    if (!full)
        atomic_inc(moved);
    const uint words = pg_words_per_cell(&grid);
    const uint groups = pg_groups_per_cell(&grid);
    const int nx = (int)grid.cells_x, ny = (int)grid.cells_y, nz = (int)grid.cells_z;
    const int f = full ? 1 : 0;
    pg_move_in_plane(xy_words, xy_counters, 1, before.x, before.y, now.x, now.y, nx, ny, f, i,
                     words, groups);
    pg_move_in_plane(xz_words, xz_counters, 1, before.x, before.z, now.x, now.z, nx, nz, f, i,
                     words, groups);
    pg_move_in_plane(xz_words, yz_counters, 0, before.y, before.z, now.y, now.z, ny, nz, f, i,
                     words, groups);
    cells[i] = (uint4)((uint)now.x, (uint)now.y, (uint)now.z, 0u);
}

/* Reads: position, position_low, radius, cells, the plane words and counters.
 * Writes: neighbour_counts[i], neighbours[i * capacity ...] (ascending),
 * status.max_neighbour_count. */
__kernel void pg_build_neighbour_lists(__global const float4* position,
                                       __global const float4* position_low,
                                       __global const float* radius, __global const uint4* cells,
                                       __global const uint* xy_words, __global const uint* xz_words,
                                       __global const uint* xy_counters,
                                       __global const uint* xz_counters,
                                       __global const uint* yz_counters,
                                       __global uint* neighbour_counts, __global uint* neighbours,
                                       __global vp_grid_status* status, const vp_grid_params grid) {
    const uint i = get_global_id(0);
    if (i >= grid.particle_count)
        return;
    const list_owner owner = {i, position[i], position_low[i], radius[i] + grid.skin};
    const uint4 home = cells[i];
    const size_t words = pg_words_per_cell(&grid);
    const uint groups = pg_groups_per_cell(&grid);
    const size_t xy_row = (size_t)home.y * grid.cells_x + home.x;
    const size_t xz_row = (size_t)home.z * grid.cells_x + home.x;
    const size_t yz_row = (size_t)home.z * grid.cells_y + home.y;
    __global const uint* xy = xy_words + xy_row * words;
    __global const uint* xz = xz_words + xz_row * words;
    __global const uint* xy_count = xy_counters + xy_row * groups;
    __global const uint* xz_count = xz_counters + xz_row * groups;
    __global const uint* yz_count = yz_counters + yz_row * groups;
    __global uint* list = neighbours + (size_t)i * grid.neighbour_capacity;
    uint count = 0;
    for (uint g = 0; g < groups; ++g) {
        /* A group with no object in any one projection has none in the 3D neighbourhood. */
        if (xy_count[g] == 0u || xz_count[g] == 0u || yz_count[g] == 0u)
            continue;
        const uint first = g * PG_GROUP_WORDS;
        const uint end = min(first + PG_GROUP_WORDS, (uint)words);
        for (uint w = first; w < end; ++w) {
            uint bits = xy[w];
            if (bits == 0u)
                continue; /* the xz word need not be read */
            bits &= xz[w];
            while (bits != 0u) {
                const uint lowest = bits & (~bits + 1u);
                bits ^= lowest;
                /* Ascending j: the list's insertion step never moves an entry. */
                count = neighbour_list_consider(list, count, grid.neighbour_capacity, &owner,
                                                w * 32u + (31u - clz(lowest)), position,
                                                position_low, radius);
            }
        }
    }
    neighbour_counts[i] = count;
    atomic_max(&status->max_neighbour_count, count);
}

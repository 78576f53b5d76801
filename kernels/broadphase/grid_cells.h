/* grid_cells.h — the uniform grid of cells shared by the grid-based broad phases (thesis §3.2),
 * and the one rule by which every method adds a candidate to a canonical neighbour list.
 *
 * Cells have side >= the largest cutoff R_i + R_j + skin, so the neighbours of a particle lie in
 * the 27 cells around its own. Centres outside the grid go to its border cells: clamping never
 * separates two nearby particles by more than one cell, so the 27-cell search stays complete.
 * The conversion saturates, so centres far outside (or NaN, which converts to 0) still land in a
 * defined cell; a NaN particle never passes the distance test.
 */
#ifndef VIPER_BROADPHASE_GRID_CELLS_H
#define VIPER_BROADPHASE_GRID_CELLS_H

#include "common/compensated.h"
#include "common/viper_shared.h"

#define VP_NO_PARTICLE 0xffffffffu

inline int3 grid_cell_of(float4 position, const vp_grid_params* grid) {
    const float3 scaled = (position.xyz - grid->origin.xyz) * grid->inverse_cell_size;
    const int3 cell = convert_int3_sat_rtn(scaled);
    return clamp(cell, (int3)(0),
                 (int3)((int)grid->cells_x - 1, (int)grid->cells_y - 1, (int)grid->cells_z - 1));
}

inline bool grid_cell_inside(int3 cell, const vp_grid_params* grid) {
    return all(cell >= (int3)(0)) &&
           all(cell < (int3)((int)grid->cells_x, (int)grid->cells_y, (int)grid->cells_z));
}

/* The n-th of the 27 cells around (and including) a cell, n = 0 … 26, in z-y-x order. */
inline int3 grid_neighbour_offset(int n) {
    return (int3)(n % 3 - 1, n / 3 % 3 - 1, n / 9 - 1);
}

inline uint grid_cell_index(int3 cell, const vp_grid_params* grid) {
    return ((uint)cell.z * grid->cells_y + (uint)cell.y) * grid->cells_x + (uint)cell.x;
}

/* The particle whose list is being built: its index, compensated centre and R_i + skin. */
typedef struct {
    uint index;
    float4 hi, lo;
    float reach;
} list_owner;

/* |x_i - x_j| < R_i + R_j + skin, written so a NaN distance fails: a broken sphere never becomes
 * anyone's neighbour. */
inline bool neighbour_within(const list_owner* owner, float4 hi, float4 lo, float radius) {
    const float4 d = compensated_difference(owner->hi, owner->lo, hi, lo);
    const float cutoff = owner->reach + radius;
    return dot(d.xyz, d.xyz) < cutoff * cutoff;
}

/* Adds j to a list kept in ascending j whatever order candidates arrive in (lists are short:
 * O(k^2) is fine). Past the capacity it only counts, so the host learns the length needed and
 * rebuilds — a list is never truncated. Returns the new length. */
inline uint neighbour_list_add(__global uint* list, uint count, uint capacity, uint j) {
    if (count < capacity) {
        uint at = count;
        while (at > 0 && list[at - 1] > j) {
            list[at] = list[at - 1];
            --at;
        }
        list[at] = j;
    }
    return count + 1;
}

/* The one rule of every method: candidate j joins the owner's list when within the cutoff. */
inline uint neighbour_list_consider(__global uint* list, uint count, uint capacity,
                                    const list_owner* owner, uint j,
                                    __global const float4* position,
                                    __global const float4* position_low,
                                    __global const float* radius) {
    if (j == owner->index || !neighbour_within(owner, position[j], position_low[j], radius[j]))
        return count;
    return neighbour_list_add(list, count, capacity, j);
}

#endif

/* binning.cl — binning with linked lists (thesis §3.2, figure 5), producing canonical lists.
 *
 * binning_link: every particle is binned by centre; the cell's head and the particles' `next`
 *   indices form a linked list built with one atomic exchange per particle (no capacity, so a
 *   crowded cell never overflows — the thesis's structure).
 * binning_build_neighbour_lists: every particle walks the lists of the 27 cells around its own
 *   and keeps each j != i with |x_i - x_j| < R_i + R_j + skin in ascending j. The atomics make
 *   the linked order vary from run to run; the ascending insertion makes the result canonical
 *   (broadphase.hpp), so force gathers stay bit-for-bit repeatable.
 * Preconditions: heads are VP_NO_PARTICLE before binning_link (the host fills them); the cell
 * side is at least the largest cutoff (grid_cells.h).
 * Host driver: broadphase/binning.hpp; CPU reference: broadphase/neighbour_reference.hpp.
 */
#include "broadphase/grid_cells.h"

/* Reads: position. Writes: heads (atomic exchange), next. */
__kernel void binning_link(__global const float4* position, __global uint* heads,
                           __global uint* next, const vp_grid_params grid) {
    const uint i = get_global_id(0);
    if (i >= grid.particle_count)
        return;
    const uint cell = grid_cell_index(grid_cell_of(position[i], &grid), &grid);
    next[i] = atomic_xchg(&heads[cell], i);
}

/* Reads: position, position_low, radius, heads, next.
 * Writes: neighbour_counts[i], neighbours[i * capacity ...] (ascending),
 * status.max_neighbour_count. */
__kernel void binning_build_neighbour_lists(
    __global const float4* position, __global const float4* position_low,
    __global const float* radius, __global const uint* heads, __global const uint* next,
    __global uint* neighbour_counts, __global uint* neighbours, __global vp_grid_status* status,
    const vp_grid_params grid) {
    const uint i = get_global_id(0);
    if (i >= grid.particle_count)
        return;
    const list_owner owner = {i, position[i], position_low[i], radius[i] + grid.skin};
    const int3 home = grid_cell_of(owner.hi, &grid);
    __global uint* list = neighbours + (size_t)i * grid.neighbour_capacity;
    uint count = 0;
    for (int n = 0; n < 27; ++n) {
        const int3 cell = home + grid_neighbour_offset(n);
        if (!grid_cell_inside(cell, &grid))
            continue;
        for (uint j = heads[grid_cell_index(cell, &grid)]; j != VP_NO_PARTICLE; j = next[j])
            count = neighbour_list_consider(list, count, grid.neighbour_capacity, &owner, j,
                                            position, position_low, radius);
    }
    neighbour_counts[i] = count;
    atomic_max(&status->max_neighbour_count, count);
}

/* uniform_grid.cl — binning broad phase producing canonical neighbour lists (thesis §3.2).
 *
 * grid_bin: every particle is binned by centre into a cell of the uniform grid (vp_grid_params);
 *   one atomic counter per cell hands out slots; a full cell only counts (status.max_cell_fill
 *   tells the host how much room a rebuild needs — nothing is silently dropped).
 * grid_build_neighbour_lists: every particle searches the 27 cells around its own and keeps each
 *   j != i with |x_i - x_j| < R_i + R_j + skin, sorted by ascending j. The order is canonical
 *   (independent of the atomics' order), so force gathers over the lists are bit-for-bit
 *   repeatable. A list longer than neighbour_capacity is counted, not truncated silently:
 *   status.max_neighbour_count reports the length needed.
 * Preconditions: the cell counters are zero before grid_bin (the host fills them);
 * cell_size >= max over pairs of (R_i + R_j + skin). Cells and the list rule: grid_cells.h.
 * Host driver: broadphase/uniform_grid.hpp; CPU reference: broadphase/neighbour_reference.hpp.
 */
#include "broadphase/grid_cells.h"

/* Reads: position. Writes: cell_counts (atomic), cell_entries, status.max_cell_fill. */
__kernel void grid_bin(__global const float4* position, __global uint* cell_counts,
                       __global uint* cell_entries, __global vp_grid_status* status,
                       const vp_grid_params grid) {
    const uint i = get_global_id(0);
    if (i >= grid.particle_count)
        return;
    const uint cell = grid_cell_index(grid_cell_of(position[i], &grid), &grid);
    const uint slot = atomic_inc(&cell_counts[cell]);
    if (slot < grid.cell_capacity)
        cell_entries[cell * grid.cell_capacity + slot] = i;
    atomic_max(&status->max_cell_fill, slot + 1);
}

/* Reads: position, position_low, radius, cell_counts, cell_entries.
 * Writes: neighbour_counts[i], neighbours[i * capacity ...] (ascending),
 * status.max_neighbour_count. */
__kernel void grid_build_neighbour_lists(
    __global const float4* position, __global const float4* position_low,
    __global const float* radius, __global const uint* cell_counts,
    __global const uint* cell_entries, __global uint* neighbour_counts, __global uint* neighbours,
    __global vp_grid_status* status, const vp_grid_params grid) {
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
        const uint c = grid_cell_index(cell, &grid);
        const uint fill = min(cell_counts[c], grid.cell_capacity);
        for (uint k = 0; k < fill; ++k)
            count = neighbour_list_consider(list, count, grid.neighbour_capacity, &owner,
                                            cell_entries[c * grid.cell_capacity + k], position,
                                            position_low, radius);
    }
    neighbour_counts[i] = count;
    atomic_max(&status->max_neighbour_count, count);
}

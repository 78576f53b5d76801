/* hash_grid.cl — sorted hash grid broad phase producing canonical neighbour lists (thesis §3.2;
 * the layout GPU codes use: Green 2008, "Particle Simulation using CUDA", NVIDIA `particles`
 * sample; Bullet3 b3GpuGridBroadphase).
 *
 * hash_grid_cells: every particle gets the linear index of its (clamped) cell of the uniform grid
 *   vp_grid_params, and its own id as the value to sort with it.
 * (radix_sort.cl sorts the (cell, id) pairs stably: ids inside a cell stay ascending.)
 * hash_grid_reorder: from the sorted cells, cell_start[c] = first sorted position whose cell is
 *   >= c for every c in [0, cells] (so cell c is [cell_start[c], cell_start[c + 1]), and a row of
 *   neighbouring cells is one contiguous range); and the particles' centres and radii gathered
 *   into sorted order, so the search reads neighbours from nearby memory.
 * hash_grid_build_neighbour_lists: every particle searches the 3 x 3 rows of 3 cells around its
 *   own and keeps each j != i with |x_i - x_j| < R_i + R_j + skin, in ORIGINAL ids, ascending j.
 *   Candidates pass the one rule of grid_cells.h (neighbour_within, neighbour_list_add), so
 *   every method gives the same lists bit for bit. Lists longer than neighbour_capacity are
 *   counted, not truncated.
 * hash_grid_max_count: the longest list, for the host's overflow check (one atomic per tile).
 * Preconditions: cell_size >= max over pairs of (R_i + R_j + skin); cells < 2^32 - 1.
 * Cells and the list rule: grid_cells.h.
 * Host driver: broadphase/hash_grid.hpp; CPU reference: broadphase/neighbour_reference.hpp.
 */
#include "broadphase/grid_cells.h"

/* Reads: position. Writes: cell_keys[i], ids[i] = i. */
__kernel void hash_grid_cells(__global const float4* position, __global uint* cell_keys,
                              __global uint* ids, const vp_grid_params grid) {
    const uint i = get_global_id(0);
    if (i >= grid.particle_count)
        return;
    cell_keys[i] = grid_cell_index(grid_cell_of(position[i], &grid), &grid);
    ids[i] = i;
}

/* Reads: cell_keys and ids (sorted by cell), position, position_low, radius.
 * Writes: cell_start[0 .. cells] (every entry exactly once, so no clearing is needed),
 * sorted_position[p] = position[ids[p]], likewise sorted_position_low and sorted_radius. */
__kernel void hash_grid_reorder(__global const uint* cell_keys, __global const uint* ids,
                                __global const float4* position,
                                __global const float4* position_low, __global const float* radius,
                                __global uint* cell_start, __global float4* sorted_position,
                                __global float4* sorted_position_low, __global float* sorted_radius,
                                const vp_grid_params grid) {
    const uint p = get_global_id(0);
    const uint n = grid.particle_count;
    if (p >= n)
        return;
    const uint cell = cell_keys[p];
    /* Position p starts every cell after the previous particle's, up to its own. */
    const uint first = p == 0 ? 0 : cell_keys[p - 1] + 1;
    for (uint c = first; c <= cell; ++c)
        cell_start[c] = p;
    if (p == n - 1) {
        const uint cells = grid.cells_x * grid.cells_y * grid.cells_z;
        for (uint c = cell + 1; c <= cells; ++c)
            cell_start[c] = n;
    }
    const uint i = ids[p];
    sorted_position[p] = position[i];
    sorted_position_low[p] = position_low[i];
    sorted_radius[p] = radius[i];
}

/* Reads: the sorted arrays of hash_grid_reorder, ids, cell_keys, cell_start.
 * Writes: neighbour_counts[i], neighbours[i * capacity ...] (ascending) for i = ids[p]. */
__kernel void hash_grid_build_neighbour_lists(
    __global const float4* sorted_position, __global const float4* sorted_position_low,
    __global const float* sorted_radius, __global const uint* ids, __global const uint* cell_keys,
    __global const uint* cell_start, __global uint* neighbour_counts, __global uint* neighbours,
    const vp_grid_params grid) {
    const uint p = get_global_id(0);
    if (p >= grid.particle_count)
        return;
    const list_owner owner = {ids[p], sorted_position[p], sorted_position_low[p],
                              sorted_radius[p] + grid.skin};
    const uint home = cell_keys[p];
    const int hx = (int)(home % grid.cells_x);
    const int hy = (int)((home / grid.cells_x) % grid.cells_y);
    const int hz = (int)(home / (grid.cells_x * grid.cells_y));
    /* The three cells of a row along x are consecutive indices, hence one sorted range. */
    const uint x0 = (uint)max(hx - 1, 0);
    const uint x1 = (uint)min(hx + 1, (int)grid.cells_x - 1);
    __global uint* list = neighbours + (size_t)owner.index * grid.neighbour_capacity;
    uint count = 0;
    for (int z = max(hz - 1, 0); z <= min(hz + 1, (int)grid.cells_z - 1); ++z) {
        for (int y = max(hy - 1, 0); y <= min(hy + 1, (int)grid.cells_y - 1); ++y) {
            const uint row = ((uint)z * grid.cells_y + (uint)y) * grid.cells_x;
            const uint end = cell_start[row + x1 + 1];
            for (uint q = cell_start[row + x0]; q < end; ++q)
                if (q != p && neighbour_within(&owner, sorted_position[q], sorted_position_low[q],
                                               sorted_radius[q]))
                    count = neighbour_list_add(list, count, grid.neighbour_capacity, ids[q]);
        }
    }
    neighbour_counts[owner.index] = count;
}

/* Reads: neighbour_counts[0 .. count). Writes: status.max_neighbour_count (atomic max, one per
 * work-item over a tile of tile_size counts: per-element atomics are slow on CPU devices). */
__kernel void hash_grid_max_count(__global const uint* neighbour_counts, const uint count,
                                  const uint tile_size, __global vp_grid_status* status) {
    const uint t = get_global_id(0);
    const uint begin = min(t * tile_size, count);
    const uint end = min(begin + tile_size, count);
    uint longest = 0;
    for (uint k = begin; k < end; ++k)
        longest = max(longest, neighbour_counts[k]);
    if (longest > 0)
        atomic_max(&status->max_neighbour_count, longest);
}

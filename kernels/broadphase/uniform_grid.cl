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
 * cell_size >= max over pairs of (R_i + R_j + skin).
 * Host driver: broadphase/uniform_grid.hpp; CPU reference: broadphase/neighbour_reference.hpp.
 */
#include "common/viper_shared.h"
#include "common/compensated.h"

inline int3 grid_cell_of(float4 position, const vp_grid_params* grid) {
    const float3 scaled = (position.xyz - grid->origin.xyz) * grid->inverse_cell_size;
    const int3 cell = convert_int3_rtn(scaled);
    /* Centres outside the grid go to its border cells: clamping never separates two nearby
     * particles by more than one cell, so the 27-cell search stays complete. */
    return clamp(cell, (int3)(0), (int3)((int)grid->cells_x - 1, (int)grid->cells_y - 1,
                                         (int)grid->cells_z - 1));
}

inline uint grid_cell_index(int3 cell, const vp_grid_params* grid) {
    return ((uint)cell.z * grid->cells_y + (uint)cell.y) * grid->cells_x + (uint)cell.x;
}

/* Reads: position. Writes: cell_counts (atomic), cell_entries, status.max_cell_fill. */
__kernel void grid_bin(__global const float4* position, __global uint* cell_counts,
                       __global uint* cell_entries, __global vp_grid_status* status,
                       const vp_grid_params grid) {
    const uint i = get_global_id(0);
    if (i >= grid.particle_count) return;
    const uint cell = grid_cell_index(grid_cell_of(position[i], &grid), &grid);
    const uint slot = atomic_inc(&cell_counts[cell]);
    if (slot < grid.cell_capacity) cell_entries[cell * grid.cell_capacity + slot] = i;
    atomic_max(&status->max_cell_fill, slot + 1);
}

/* Reads: position, position_low, radius, cell_counts, cell_entries.
 * Writes: neighbour_counts[i], neighbours[i * capacity ...] (ascending), status.max_neighbour_count. */
__kernel void grid_build_neighbour_lists(__global const float4* position,
                                         __global const float4* position_low,
                                         __global const float* radius,
                                         __global const uint* cell_counts,
                                         __global const uint* cell_entries,
                                         __global uint* neighbour_counts,
                                         __global uint* neighbours,
                                         __global vp_grid_status* status,
                                         const vp_grid_params grid) {
    const uint i = get_global_id(0);
    if (i >= grid.particle_count) return;
    const float4 hi = position[i];
    const float4 lo = position_low[i];
    const float reach = radius[i] + grid.skin;
    const int3 home = grid_cell_of(hi, &grid);
    __global uint* list = neighbours + (size_t)i * grid.neighbour_capacity;
    uint count = 0;
    for (int dz = -1; dz <= 1; ++dz) {
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const int3 cell = home + (int3)(dx, dy, dz);
                if (any(cell < (int3)(0)) ||
                    any(cell >= (int3)((int)grid.cells_x, (int)grid.cells_y, (int)grid.cells_z)))
                    continue;
                const uint c = grid_cell_index(cell, &grid);
                const uint fill = min(cell_counts[c], grid.cell_capacity);
                for (uint k = 0; k < fill; ++k) {
                    const uint j = cell_entries[c * grid.cell_capacity + k];
                    if (j == i) continue;
                    const float4 d = compensated_difference(hi, lo, position[j], position_low[j]);
                    const float cutoff = reach + radius[j];
                    /* Written so a NaN distance fails too: a broken sphere never becomes
                     * anyone's neighbour. */
                    if (!(dot(d.xyz, d.xyz) < cutoff * cutoff)) continue;
                    /* Insert j keeping the list ascending (lists are short: O(k^2) is fine). */
                    if (count < grid.neighbour_capacity) {
                        uint at = count;
                        while (at > 0 && list[at - 1] > j) {
                            list[at] = list[at - 1];
                            --at;
                        }
                        list[at] = j;
                    }
                    ++count;
                }
            }
        }
    }
    neighbour_counts[i] = count;
    atomic_max(&status->max_neighbour_count, count);
}

/* neighbour_lists.cl — neighbour lists built without a grid (thesis §3.2, figure 6): every
 * particle tests every other, O(n²), in tiles staged through local memory (the n-body pattern,
 * so a GPU reads each tile once per work-group).
 *
 * all_pairs_build_neighbour_lists: j runs in ascending order, so each list comes out canonical
 *   (ascending j, broadphase.hpp) without any sorting. The thesis found generation much more
 *   costly than binning; with a skin the lists are then reused for many steps (§3.2, offset/skip).
 * Host driver: broadphase/neighbour_lists.hpp; CPU reference: broadphase/neighbour_reference.hpp.
 */
#include "broadphase/grid_cells.h"

#define TILE VP_PARTICLE_LOCAL_SIZE

/* Reads: position, position_low, radius.
 * Writes: neighbour_counts[i], neighbours[i * capacity ...] (ascending),
 * status.max_neighbour_count. Must be launched with local size VP_PARTICLE_LOCAL_SIZE. */
__kernel __attribute__((reqd_work_group_size(VP_PARTICLE_LOCAL_SIZE, 1, 1))) void
all_pairs_build_neighbour_lists(__global const float4* position,
                                __global const float4* position_low, __global const float* radius,
                                __global uint* neighbour_counts, __global uint* neighbours,
                                __global vp_grid_status* status, const uint particle_count,
                                const uint capacity, const float skin) {
    __local float4 tile_hi[TILE];
    __local float4 tile_lo[TILE];
    __local float tile_radius[TILE];
    const uint i = get_global_id(0);
    const uint lane = get_local_id(0);
    const bool active = i < particle_count;
    /* Inactive lanes of the last group still stage tiles (every lane reaches every barrier). */
    const uint me = active ? i : 0;
    const list_owner owner = {i, position[me], position_low[me], radius[me] + skin};
    __global uint* list = neighbours + (size_t)me * capacity;
    uint count = 0;
    for (uint base = 0; base < particle_count; base += TILE) {
        const uint load = base + lane;
        barrier(CLK_LOCAL_MEM_FENCE);
        if (load < particle_count) {
            tile_hi[lane] = position[load];
            tile_lo[lane] = position_low[load];
            tile_radius[lane] = radius[load];
        }
        barrier(CLK_LOCAL_MEM_FENCE);
        const uint in_tile = min((uint)TILE, particle_count - base);
        if (!active)
            continue;
        for (uint k = 0; k < in_tile; ++k) {
            const uint j = base + k;
            if (j != i && neighbour_within(&owner, tile_hi[k], tile_lo[k], tile_radius[k]))
                count = neighbour_list_add(list, count, capacity, j);
        }
    }
    if (!active)
        return;
    neighbour_counts[i] = count;
    atomic_max(&status->max_neighbour_count, count);
}

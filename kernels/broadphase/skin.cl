/* skin.cl — when must neighbour lists with a skin be rebuilt? (thesis §3.2, offset/skip)
 *
 * Lists built with cutoff R_i + R_j + skin stay complete while no particle has moved more than
 * skin / 2 since the build (two particles approaching each other close the gap by at most the
 * sum of their displacements). skin_check sets *rebuild when any particle moved further; only
 * those particles touch the flag, so a quiet system does no atomics at all.
 * skin_remember stores the positions of the build.
 * Host driver: broadphase/skin_tracker.hpp.
 */
#include "common/compensated.h"
#include "common/viper_shared.h"

/* Reads: position, position_low, built_position, built_position_low. Writes: *rebuild (1). */
__kernel void skin_check(__global const float4* position, __global const float4* position_low,
                         __global const float4* built_position,
                         __global const float4* built_position_low, __global uint* rebuild,
                         const float half_skin, const uint count) {
    const uint i = get_global_id(0);
    if (i >= count)
        return;
    const float4 d = compensated_difference(position[i], position_low[i], built_position[i],
                                            built_position_low[i]);
    if (dot(d.xyz, d.xyz) > half_skin * half_skin)
        atomic_or(rebuild, 1u);
}

/* Reads: position, position_low. Writes: built_position, built_position_low. */
__kernel void skin_remember(__global const float4* position, __global const float4* position_low,
                            __global float4* built_position, __global float4* built_position_low,
                            const uint count) {
    const uint i = get_global_id(0);
    if (i >= count)
        return;
    built_position[i] = position[i];
    built_position_low[i] = position_low[i];
}

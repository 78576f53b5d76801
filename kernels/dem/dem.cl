/* dem.cl — force kernels of the DEM of spheres (thesis §3.2; docs/dem.md).
 *
 * Each kernel is a per-particle gather (no atomics): sphere i sums its own contacts in the order
 * of its neighbour list (ascending j), then walls in ascending order, so a run repeats bit for
 * bit on one device. Forces and torques are reset by the host (buffer fill) before
 * dem_sphere_collisions. Launch with VP_PARTICLE_LOCAL_SIZE, global rounded up.
 * Host driver: libcompute/simulators/dem/dem_simulator.hpp;
 * CPU reference: libcompute/simulators/dem/dem_reference.hpp.
 */
#include "common/viper_shared.h"
#include "common/compensated.h"
#include "dem/contact_model.h"

/* Reads: position(+low), velocity, angular_velocity, radius, material, neighbour lists, pairs.
 * Reads/writes: force, torque (adds). Writes: max_overlap (max xi / min(R_i, R_j)).
 * Precondition: neighbour lists built for these positions (or within their skin). */
__kernel void dem_sphere_collisions(__global const float4* position,
                                    __global const float4* position_low,
                                    __global const float4* velocity,
                                    __global const float4* angular_velocity,
                                    __global const float* radius, __global const uint* material,
                                    __global const uint* neighbour_counts,
                                    __global const uint* neighbours, const uint neighbour_capacity,
                                    __global const vp_contact_params* pairs,
                                    __global float4* force, __global float4* torque,
                                    __global float* max_overlap, const vp_dem_params params) {
    const uint i = get_global_id(0);
    if (i >= params.sphere_count) return;
    const float4 hi = position[i];
    const float4 lo = position_low[i];
    const float3 v = velocity[i].xyz;
    const float3 w = angular_velocity[i].xyz;
    const float r = radius[i];
    __global const vp_contact_params* pair_row = pairs + material[i] * params.material_count;
    float3 f = force[i].xyz;
    float3 t = torque[i].xyz;
    float worst = 0.0f;
    const uint count = min(neighbour_counts[i], neighbour_capacity);
    __global const uint* list = neighbours + (size_t)i * neighbour_capacity;
    for (uint k = 0; k < count; ++k) {
        const uint j = list[k];
        const float3 d = compensated_difference(hi, lo, position[j], position_low[j]).xyz;
        const float distance = length(d);
        const float overlap = r + radius[j] - distance;
        if (!(overlap > 0.0f) || distance == 0.0f) continue; /* NaN-safe: no contact */
        const float3 n = d / distance;
        add_contact(n, overlap, v - velocity[j].xyz, r * w + radius[j] * angular_velocity[j].xyz,
                    r, pair_row[material[j]], &f, &t);
        worst = fmax(worst, overlap / fmin(r, radius[j]));
    }
    force[i] = (float4)(f, 0.0f);
    torque[i] = (float4)(t, 0.0f);
    max_overlap[i] = worst;
}

/* Reads: position(+low), velocity, angular_velocity, radius, material, walls, pairs.
 * Reads/writes: force, torque (adds), max_overlap (max with xi / R_i). A wall is the plane through wall_point with unit normal
 * wall_normal pointing into the domain; the sphere touches it when its centre is closer than R. */
__kernel void dem_wall_collisions(__global const float4* position,
                                  __global const float4* position_low,
                                  __global const float4* velocity,
                                  __global const float4* angular_velocity,
                                  __global const float* radius, __global const uint* material,
                                  __global const float4* wall_point,
                                  __global const float4* wall_normal,
                                  __global const uint* wall_material,
                                  __global const vp_contact_params* pairs,
                                  __global float4* force, __global float4* torque,
                                  __global float* max_overlap, const vp_dem_params params) {
    const uint i = get_global_id(0);
    if (i >= params.sphere_count) return;
    const float4 hi = position[i];
    const float4 lo = position_low[i];
    const float3 v = velocity[i].xyz;
    const float3 w = angular_velocity[i].xyz;
    const float r = radius[i];
    __global const vp_contact_params* pair_row = pairs + material[i] * params.material_count;
    float3 f = force[i].xyz;
    float3 t = torque[i].xyz;
    float worst = max_overlap[i];
    for (uint k = 0; k < params.wall_count; ++k) {
        const float3 n = wall_normal[k].xyz;
        /* (hi - p) is exact for a nearby wall point; lo adds the remainder. */
        const float height = dot((hi - wall_point[k]).xyz + lo.xyz, n);
        const float overlap = r - height;
        if (!(overlap > 0.0f)) continue;
        add_contact(n, overlap, v, r * w, r, pair_row[wall_material[k]], &f, &t);
        worst = fmax(worst, overlap / r);
    }
    force[i] = (float4)(f, 0.0f);
    torque[i] = (float4)(t, 0.0f);
    max_overlap[i] = worst;
}

/* Reads: mass. Reads/writes: force (adds m g + F_ext). */
__kernel void dem_gravity(__global const float* mass, __global float4* force,
                          const vp_dem_params params) {
    const uint i = get_global_id(0);
    if (i >= params.sphere_count) return;
    force[i] += (float4)(mass[i] * params.gravity.xyz + params.external_force.xyz, 0.0f);
}

/* Guards (docs/dem.md): the lowest id of a sphere with a non-finite position or velocity or an
 * overlap above max_overlap_ratio goes to status[0] (atomic_min; 0xFFFFFFFF = none), with
 * status[1] |= 1 (non-finite) or 2 (overlap); status[2] counts centres outside the domain.
 * Only failing spheres touch the atomics. Reads: position(+low), velocity, max_overlap. */
__kernel void dem_check(__global const float4* position, __global const float4* position_low,
                        __global const float4* velocity, __global const float* max_overlap,
                        __global uint* status, const float4 domain_min, const float4 domain_max,
                        const float max_overlap_ratio, const uint count) {
    const uint i = get_global_id(0);
    if (i >= count) return;
    const float4 x = position[i] + position_low[i];
    const float4 v = velocity[i];
    const int finite = all(isfinite(x.xyz)) && all(isfinite(v.xyz));
    if (!finite || max_overlap[i] > max_overlap_ratio) {
        atomic_min(&status[0], i);
        atomic_or(&status[1], finite ? 2u : 1u);
    }
    if (any(x.xyz < domain_min.xyz) || any(x.xyz > domain_max.xyz)) atomic_inc(&status[2]);
}

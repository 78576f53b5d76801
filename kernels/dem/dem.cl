/* dem.cl — force kernels of the DEM of spheres (thesis §3.2; docs/dem.md).
 *
 * Each kernel is a per-particle gather (no atomics): sphere i sums its own contacts in the order
 * of its neighbour list (ascending j), then walls in ascending order, then m g + F_ext, so a run
 * repeats bit for bit on one device. The control sequence of §3.2 runs them as separate steps
 * (dem_sphere_collisions, dem_wall_collisions, dem_gravity, with the host resetting F and T
 * first); dem_forces does all of it in one pass with the same operations in the same order, so
 * both give the same bits. Launch with VP_PARTICLE_LOCAL_SIZE, global rounded up.
 * Host driver: libcompute/simulators/dem/dem_simulator.hpp;
 * CPU reference: libcompute/simulators/dem/dem_reference.hpp.
 */
#include "common/compensated.h"
#include "common/viper_shared.h"
#include "dem/contact_model.h"

/* The state of sphere i that its contacts need. */
typedef struct {
    float4 hi, lo;
    float3 v, w;
    float r;
    __global const vp_contact_params* pair_row; /* pairs of i's material with every material */
} sphere_state;

inline sphere_state load_sphere(uint i, __global const float4* position,
                                __global const float4* position_low,
                                __global const float4* velocity,
                                __global const float4* angular_velocity,
                                __global const float* radius, __global const uint* material,
                                __global const vp_contact_params* pairs, uint material_count) {
    sphere_state s;
    s.hi = position[i];
    s.lo = position_low[i];
    s.v = velocity[i].xyz;
    s.w = angular_velocity[i].xyz;
    s.r = radius[i];
    s.pair_row = pairs + material[i] * material_count;
    return s;
}

/* Adds the contacts with the listed neighbours (ascending j); *worst = max xi / min(R_i, R_j). */
inline void gather_sphere_contacts(const sphere_state* s, uint i, __global const float4* position,
                                   __global const float4* position_low,
                                   __global const float4* velocity,
                                   __global const float4* angular_velocity,
                                   __global const float* radius, __global const uint* material,
                                   __global const uint* neighbour_counts,
                                   __global const uint* neighbours, uint neighbour_capacity,
                                   float3* f, float3* t, float* worst) {
    const uint count = min(neighbour_counts[i], neighbour_capacity);
    __global const uint* list = neighbours + (size_t)i * neighbour_capacity;
    for (uint k = 0; k < count; ++k) {
        const uint j = list[k];
        const float3 d = compensated_difference(s->hi, s->lo, position[j], position_low[j]).xyz;
        const float distance = length(d);
        const float overlap = s->r + radius[j] - distance;
        if (!(overlap > 0.0f))
            continue; /* NaN-safe: no contact */
        /* Coincident centres have no normal, hence no force, but their full overlap is
         * measured: the guard stops the run instead of letting them fall as one. */
        if (distance != 0.0f) {
            const float3 n = d / distance;
            add_contact(n, overlap, s->v - velocity[j].xyz,
                        s->r * s->w + radius[j] * angular_velocity[j].xyz, s->r,
                        s->pair_row[material[j]], f, t);
        }
        *worst = fmax(*worst, overlap / fmin(s->r, radius[j]));
    }
}

/* Adds the contacts with the walls (ascending): the plane through wall_point with unit normal
 * wall_normal into the domain, displaced by the moving boundary's offset, touches the sphere
 * when its centre is closer than R; its velocity enters v_rel (thesis §6.4). */
inline void gather_wall_contacts(const sphere_state* s, __global const float4* wall_point,
                                 __global const float4* wall_normal,
                                 __global const uint* wall_material, const vp_dem_params* params,
                                 float3* f, float3* t, float* worst) {
    const float3 offset = params->boundary_offset.xyz, offset_low = params->boundary_offset_low.xyz;
    const float3 v_rel = s->v - params->boundary_velocity.xyz;
    for (uint k = 0; k < params->wall_count; ++k) {
        const float3 n = wall_normal[k].xyz;
        /* (hi - p) is exact for a nearby wall point; the offset and lo add the remainders
         * (with the boundary at rest both are exactly what they were without it). */
        const float height =
            dot(((s->hi - wall_point[k]).xyz - offset) + (s->lo.xyz - offset_low), n);
        const float overlap = s->r - height;
        if (!(overlap > 0.0f))
            continue;
        add_contact(n, overlap, v_rel, s->r * s->w, s->r, s->pair_row[wall_material[k]], f, t);
        *worst = fmax(*worst, overlap / s->r);
    }
}

/* Reads: position(+low), velocity, angular_velocity, radius, material, neighbour lists, pairs.
 * Reads/writes: force, torque (adds). Writes: max_overlap (max xi / min(R_i, R_j)).
 * Precondition: neighbour lists built for these positions (or within their skin). */
__kernel void dem_sphere_collisions(
    __global const float4* position, __global const float4* position_low,
    __global const float4* velocity, __global const float4* angular_velocity,
    __global const float* radius, __global const uint* material,
    __global const uint* neighbour_counts, __global const uint* neighbours,
    const uint neighbour_capacity, __global const vp_contact_params* pairs, __global float4* force,
    __global float4* torque, __global float* max_overlap, const vp_dem_params params) {
    const uint i = get_global_id(0);
    if (i >= params.sphere_count)
        return;
    const sphere_state s = load_sphere(i, position, position_low, velocity, angular_velocity,
                                       radius, material, pairs, params.material_count);
    float3 f = force[i].xyz;
    float3 t = torque[i].xyz;
    float worst = 0.0f;
    gather_sphere_contacts(&s, i, position, position_low, velocity, angular_velocity, radius,
                           material, neighbour_counts, neighbours, neighbour_capacity, &f, &t,
                           &worst);
    force[i] = (float4)(f, 0.0f);
    torque[i] = (float4)(t, 0.0f);
    max_overlap[i] = worst;
}

/* Reads: position(+low), velocity, angular_velocity, radius, material, walls, pairs.
 * Reads/writes: force, torque (adds), max_overlap (max with xi / R_i). */
__kernel void dem_wall_collisions(
    __global const float4* position, __global const float4* position_low,
    __global const float4* velocity, __global const float4* angular_velocity,
    __global const float* radius, __global const uint* material, __global const float4* wall_point,
    __global const float4* wall_normal, __global const uint* wall_material,
    __global const vp_contact_params* pairs, __global float4* force, __global float4* torque,
    __global float* max_overlap, const vp_dem_params params) {
    const uint i = get_global_id(0);
    if (i >= params.sphere_count)
        return;
    const sphere_state s = load_sphere(i, position, position_low, velocity, angular_velocity,
                                       radius, material, pairs, params.material_count);
    float3 f = force[i].xyz;
    float3 t = torque[i].xyz;
    float worst = max_overlap[i];
    gather_wall_contacts(&s, wall_point, wall_normal, wall_material, &params, &f, &t, &worst);
    force[i] = (float4)(f, 0.0f);
    torque[i] = (float4)(t, 0.0f);
    max_overlap[i] = worst;
}

/* m g + F_ext, added last to every sphere's force. */
inline float3 body_force(float mass, const vp_dem_params* params) {
    return mass * params->gravity.xyz + params->external_force.xyz;
}

/* Reads: mass. Reads/writes: force (adds m g + F_ext). */
__kernel void dem_gravity(__global const float* mass, __global float4* force,
                          const vp_dem_params params) {
    const uint i = get_global_id(0);
    if (i >= params.sphere_count)
        return;
    force[i] = (float4)(force[i].xyz + body_force(mass[i], &params), 0.0f);
}

/* All forces of one evaluation in one pass — reset, sphere contacts, walls, gravity — with the
 * operations of the separate kernels in the same order (same bits).
 * Reads: what the three kernels read. Writes: force, torque, max_overlap. */
__kernel void dem_forces(__global const float4* position, __global const float4* position_low,
                         __global const float4* velocity, __global const float4* angular_velocity,
                         __global const float* radius, __global const uint* material,
                         __global const uint* neighbour_counts, __global const uint* neighbours,
                         const uint neighbour_capacity, __global const float4* wall_point,
                         __global const float4* wall_normal, __global const uint* wall_material,
                         __global const float* mass, __global const vp_contact_params* pairs,
                         __global float4* force, __global float4* torque,
                         __global float* max_overlap, const vp_dem_params params) {
    const uint i = get_global_id(0);
    if (i >= params.sphere_count)
        return;
    const sphere_state s = load_sphere(i, position, position_low, velocity, angular_velocity,
                                       radius, material, pairs, params.material_count);
    float3 f = (float3)(0.0f);
    float3 t = (float3)(0.0f);
    float worst = 0.0f;
    gather_sphere_contacts(&s, i, position, position_low, velocity, angular_velocity, radius,
                           material, neighbour_counts, neighbours, neighbour_capacity, &f, &t,
                           &worst);
    gather_wall_contacts(&s, wall_point, wall_normal, wall_material, &params, &f, &t, &worst);
    force[i] = (float4)(f + body_force(mass[i], &params), 0.0f);
    torque[i] = (float4)(t, 0.0f);
    max_overlap[i] = worst;
}

/* Guards (docs/dem.md): the lowest id of a sphere with a non-finite position or velocity or an
 * overlap above max_overlap_ratio goes to status[0] (atomic_min; 0xFFFFFFFF = none), with
 * status[1] |= 1 (non-finite) or 2 (overlap); status[2] counts centres outside the domain.
 * Only failing spheres touch the atomics. Spheres a sink captured (captured[i] != 0, read only
 * when has_captured) rest on the sink's centre on purpose: their overlap is not a failure.
 * Reads: position(+low), velocity, max_overlap, captured. */
__kernel void dem_check(__global const float4* position, __global const float4* position_low,
                        __global const float4* velocity, __global const float* max_overlap,
                        __global const uint* captured, const uint has_captured,
                        __global uint* status, const float4 domain_min, const float4 domain_max,
                        const float max_overlap_ratio, const uint count) {
    const uint i = get_global_id(0);
    if (i >= count)
        return;
    const float4 x = position[i] + position_low[i];
    const float4 v = velocity[i];
    const int finite = all(isfinite(x.xyz)) && all(isfinite(v.xyz));
    const int overlapping =
        max_overlap[i] > max_overlap_ratio && !(has_captured && captured[i] != 0u);
    if (!finite || overlapping) {
        atomic_min(&status[0], i);
        atomic_or(&status[1], finite ? 2u : 1u);
    }
    if (any(x.xyz < domain_min.xyz) || any(x.xyz > domain_max.xyz))
        atomic_inc(&status[2]);
}

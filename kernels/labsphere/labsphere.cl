/* labsphere.cl — the LabSphere objects of the DEM (thesis §7.1; docs/labsphere.md).
 *
 * Three per-sphere gathers the DEM control sequence runs after "gravity" when a data set has
 * such objects (none of them is launched otherwise, thesis §3.2):
 *   labsphere_double_sphere  contact with the inner and the outer boundary sphere
 *   labsphere_wedges         contact with every wedge, ascending (wedge_contact.h)
 *   labsphere_sinks          capture, then 1/d² attraction; last, because a captured sphere
 *                            must end the force evaluation with F = T = 0 and v = ω = 0 so the
 *                            integrator leaves it where it is
 * Contacts use the DEM contact model (dem/contact_model.h) with the surface at rest, R_j = 0,
 * as walls do; max_overlap is raised to ξ / R_i like a wall's, so the DEM guards see it.
 * Positions are compensated pairs (hi, lo); relative vectors are (hi − p) + lo as for walls.
 * Host driver: libcompute/simulators/labsphere/labsphere.hpp;
 * CPU reference: libcompute/simulators/labsphere/labsphere_reference.hpp.
 */
#include "common/compensated.h" /* also sets FP_CONTRACT OFF */
#include "common/viper_shared.h"
#include "dem/contact_model.h"
#include "labsphere/wedge_contact.h"

/* Reads: position(+low), velocity, angular_velocity, radius, material, pairs.
 * Reads/writes: force, torque (adds), max_overlap (max with ξ / R_i).
 * Spheres stay in inner + R <= |x − centre| <= outer − R; inner = 0 disables the inner surface.
 * Inner surface first, then outer (fixed order: same bits every run). */
__kernel void labsphere_double_sphere(
    __global const float4* position, __global const float4* position_low,
    __global const float4* velocity, __global const float4* angular_velocity,
    __global const float* radius, __global const uint* material, const float4 centre,
    const float inner_radius, const float outer_radius, const uint boundary_material,
    __global const vp_contact_params* pairs, __global float4* force, __global float4* torque,
    __global float* max_overlap, const vp_dem_params params) {
    const uint i = get_global_id(0);
    if (i >= params.sphere_count)
        return;
    const float3 d = (position[i] - centre).xyz + position_low[i].xyz;
    const float distance = length(d);
    if (distance == 0.0f)
        return; /* no direction; only possible on the inner surface's centre */
    const float r = radius[i];
    const float3 v = velocity[i].xyz;
    const float3 spin = r * angular_velocity[i].xyz;
    const vp_contact_params pair = pairs[material[i] * params.material_count + boundary_material];
    const float3 outward = d / distance;
    float3 f = force[i].xyz;
    float3 t = torque[i].xyz;
    float worst = max_overlap[i];
    const float inner_overlap = (inner_radius + r) - distance;
    if (inner_radius > 0.0f && inner_overlap > 0.0f) {
        add_contact(outward, inner_overlap, v, spin, r, pair, &f, &t);
        worst = fmax(worst, inner_overlap / r);
    }
    const float outer_overlap = (distance + r) - outer_radius;
    if (outer_overlap > 0.0f) {
        add_contact(-outward, outer_overlap, v, spin, r, pair, &f, &t);
        worst = fmax(worst, outer_overlap / r);
    }
    force[i] = (float4)(f, 0.0f);
    torque[i] = (float4)(t, 0.0f);
    max_overlap[i] = worst;
}

/* Reads: position(+low), velocity, angular_velocity, radius, material, wedges, pairs.
 * Reads/writes: force, torque (adds), max_overlap (max with ξ / R_i). Every wedge is tested
 * (no broad phase: the labyrinth has a few hundred; the plane distance exits early). */
__kernel void labsphere_wedges(__global const float4* position, __global const float4* position_low,
                               __global const float4* velocity,
                               __global const float4* angular_velocity,
                               __global const float* radius, __global const uint* material,
                               __global const float4* corner_a, __global const float4* corner_b,
                               __global const float4* corner_c, __global const float4* wedge_normal,
                               __global const uint* wedge_material, const uint wedge_count,
                               __global const vp_contact_params* pairs, __global float4* force,
                               __global float4* torque, __global float* max_overlap,
                               const vp_dem_params params) {
    const uint i = get_global_id(0);
    if (i >= params.sphere_count)
        return;
    const float4 hi = position[i];
    const float3 lo = position_low[i].xyz;
    const float r = radius[i];
    const float3 v = velocity[i].xyz;
    const float3 spin = r * angular_velocity[i].xyz;
    __global const vp_contact_params* pair_row = pairs + material[i] * params.material_count;
    float3 f = force[i].xyz;
    float3 t = torque[i].xyz;
    float worst = max_overlap[i];
    for (uint k = 0; k < wedge_count; ++k) {
        const float4 a = corner_a[k];
        const float3 x_a = (hi - a).xyz + lo;
        float3 n;
        float overlap;
        if (!wedge_contact(x_a, (corner_b[k] - a).xyz, (corner_c[k] - a).xyz, wedge_normal[k].xyz,
                           r, &n, &overlap))
            continue;
        add_contact(n, overlap, v, spin, r, pair_row[wedge_material[k]], &f, &t);
        worst = fmax(worst, overlap / r);
    }
    force[i] = (float4)(f, 0.0f);
    torque[i] = (float4)(t, 0.0f);
    max_overlap[i] = worst;
}

/* Reads/writes: captured (0 free, k + 1 captured by sink k), position(+low), velocity,
 * angular_velocity, force, torque; sink_captured (atomic_inc, one per capture: integer, so the
 * counts are exact and repeatable). Reads: sink position, radius, strength, range; mass unused.
 *  - captured spheres: F = T = 0, v = ω = 0 (the integrator then leaves x and q unchanged);
 *  - free spheres: the first sink (ascending) with |c − x| < radius captures: x = c exactly
 *    (lo = 0), v = ω = F = T = 0;
 *  - else F += Σ_k strength_k (c_k − x) / d³ over the sinks with d < range_k (ascending k),
 *    |F| = strength / d² with d >= radius > 0: the cap near d → 0 is the capture itself. */
__kernel void labsphere_sinks(__global float4* position, __global float4* position_low,
                              __global float4* velocity, __global float4* angular_velocity,
                              __global uint* captured, __global const float4* sink_position,
                              __global const float* sink_radius,
                              __global const float* sink_strength, __global const float* sink_range,
                              __global uint* sink_captured, const uint sink_count,
                              __global float4* force, __global float4* torque,
                              const vp_dem_params params) {
    const uint i = get_global_id(0);
    if (i >= params.sphere_count)
        return;
    const float4 zero = (float4)(0.0f);
    if (captured[i] != 0u) {
        velocity[i] = zero;
        angular_velocity[i] = zero;
        force[i] = zero;
        torque[i] = zero;
        return;
    }
    const float4 hi = position[i];
    const float3 lo = position_low[i].xyz;
    for (uint k = 0; k < sink_count; ++k) {
        const float3 d = (sink_position[k] - hi).xyz - lo;
        if (length(d) < sink_radius[k]) {
            captured[i] = k + 1u;
            position[i] = (float4)(sink_position[k].xyz, 0.0f);
            position_low[i] = zero;
            velocity[i] = zero;
            angular_velocity[i] = zero;
            force[i] = zero;
            torque[i] = zero;
            atomic_inc(&sink_captured[k]);
            return;
        }
    }
    float3 f = force[i].xyz;
    for (uint k = 0; k < sink_count; ++k) {
        const float3 d = (sink_position[k] - hi).xyz - lo;
        const float distance = length(d);
        if (!(distance < sink_range[k]))
            continue;
        const float capped = fmax(distance, sink_radius[k]);
        f += (sink_strength[k] / (capped * capped * capped)) * d;
    }
    force[i] = (float4)(f, 0.0f);
}

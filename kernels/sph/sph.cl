/* sph.cl — the readable SPH kernels (Müller, Charypar & Gross 2003; thesis §7.2; docs/sph.md).
 *
 * Per-particle gathers over the canonical neighbour lists of the broad phase (ascending j, all
 * j with |x_i − x_j| < h + skin; the smoothing kernels vanish beyond h), so a run repeats bit for
 * bit on one device. One work-item per particle; launch with VP_PARTICLE_LOCAL_SIZE.
 *   sph_density   ρ_i = Σ_j m W_poly6 (own term first), p_i = EOS(ρ_i)
 *   sph_forces    F_i = pressure + viscosity (+ surface tension) + m g + walls + external force
 *   sph_check     NaN/Inf, particles outside the tank, peak speed and acceleration
 * Host driver: libcompute/simulators/sph/sph_simulator.hpp;
 * CPU reference: libcompute/simulators/sph/sph_reference.hpp.
 */
#include "common/compensated.h"
#include "common/viper_shared.h"
#include "sph/smoothing_kernels.h"

/* The equation of state of docs/sph.md. */
inline float sph_pressure(float density, __global const vp_sph_params* p) {
    const float ideal = p->gas_constant * (density - p->rest_density);
    const float tait =
        p->tait_stiffness * (pow(density / p->rest_density, p->tait_exponent) - 1.0f);
    const float pressure = p->equation_of_state == VP_SPH_IDEAL_GAS ? ideal : tait;
    return p->clamp_negative_pressure ? fmax(pressure, 0.0f) : pressure;
}

/* Distance to the nearer tank face on each axis (≥ 0 inside the tank). The tank of the
 * parameters is the one the moving boundary displaced (docs/sph.md, "Moving boundary"). */
inline float3 wall_distances(float3 x, __global const vp_sph_params* p) {
    return fmax(fmin(x - p->domain_min.xyz, p->domain_max.xyz - x), (float3)(0.0f));
}

__kernel void sph_density(__global const float4* position, __global const float4* position_low,
                          __global float* density, __global float* pressure,
                          __global const uint* neighbour_counts, __global const uint* neighbours,
                          const uint neighbour_capacity, __global const vp_sph_params* params) {
    const uint i = get_global_id(0);
    if (i >= params->particle_count)
        return;
    const sph_kernel_constants k = sph_kernel_constants_for(params->smoothing_length);
    const float m = params->mass;
    const float4 hi = position[i];
    const float4 lo = position_low[i];
    /* Walls (docs/sph.md, "Walls"): the fluid continues behind each face as the mirror image
     * of the particles in front of it. On each axis the nearer face mirrors; a neighbour at
     * distance d_j from it has its image at r² + 4 d_i d_j, the particle's own image at 4 d_i². */
    const float3 x = hi.xyz + lo.xyz;
    const float3 wall = wall_distances(x, params);
    float rho = m * (k.poly6 * (k.h2 * k.h2 * k.h2)); /* own term: W(0) */
    rho += m * sph_poly6(4.0f * wall.x * wall.x, &k);
    rho += m * sph_poly6(4.0f * wall.y * wall.y, &k);
    rho += m * sph_poly6(4.0f * wall.z * wall.z, &k);
    const uint count = min(neighbour_counts[i], neighbour_capacity);
    __global const uint* list = neighbours + (size_t)i * neighbour_capacity;
    for (uint n = 0; n < count; ++n) {
        const uint j = list[n];
        const float4 hi_j = position[j];
        const float4 lo_j = position_low[j];
        const float3 d = compensated_difference(hi, lo, hi_j, lo_j).xyz;
        const float r2 = d.x * d.x + d.y * d.y + d.z * d.z;
        const float3 wall_j = wall_distances(hi_j.xyz + lo_j.xyz, params);
        rho += m * sph_poly6(r2, &k);
        rho += m * sph_poly6(r2 + 4.0f * wall.x * wall_j.x, &k);
        rho += m * sph_poly6(r2 + 4.0f * wall.y * wall_j.y, &k);
        rho += m * sph_poly6(r2 + 4.0f * wall.z * wall_j.z, &k);
    }
    density[i] = rho;
    pressure[i] = sph_pressure(rho, params);
}

/* Wall force per unit mass along one axis: both faces of the tank (docs/sph.md). The dashpot
 * damps only the approach, so fluid leaves a wall freely; v is the velocity relative to the
 * walls (v − boundary_velocity: a moving wall drags nothing that moves with it). */
inline float sph_wall_acceleration(float x, float v, float lower, float upper,
                                   __global const vp_sph_params* p) {
    const float below = fmax(p->wall_distance - (x - lower), 0.0f);
    const float above = fmax(p->wall_distance - (upper - x), 0.0f);
    const float approaching = below > 0.0f ? fmin(v, 0.0f) : (above > 0.0f ? fmax(v, 0.0f) : 0.0f);
    return p->wall_stiffness * (below - above) - p->wall_damping * approaching;
}

__kernel void sph_forces(__global const float4* position, __global const float4* position_low,
                         __global const float4* velocity, __global const float* density,
                         __global const float* pressure, __global float4* force,
                         __global const uint* neighbour_counts, __global const uint* neighbours,
                         const uint neighbour_capacity, __global const vp_sph_params* params) {
    const uint i = get_global_id(0);
    if (i >= params->particle_count)
        return;
    const sph_kernel_constants k = sph_kernel_constants_for(params->smoothing_length);
    const float m = params->mass;
    const float mu = params->viscosity;
    const float spiky = k.spiky_gradient * params->pressure_gradient_scale;
    const float4 hi = position[i];
    const float4 lo = position_low[i];
    const float3 v_i = velocity[i].xyz;
    const float rho_i = density[i];
    const float p_i = pressure[i];
    float3 f = (float3)(0.0f);
    float3 normal = (float3)(0.0f);
    float laplacian = m / rho_i * (k.poly6_gradient * k.h2 * (3.0f * k.h2)); /* own term */
    const uint count = min(neighbour_counts[i], neighbour_capacity);
    __global const uint* list = neighbours + (size_t)i * neighbour_capacity;
    for (uint n = 0; n < count; ++n) {
        const uint j = list[n];
        const float3 d = compensated_difference(hi, lo, position[j], position_low[j]).xyz;
        const float r2 = d.x * d.x + d.y * d.y + d.z * d.z;
        const float rho_j = density[j];
        const float r = sqrt(r2);
        const float inverse_r = r2 > 0.0f ? 1.0f / r : 0.0f; /* coincident: no direction */
        const float reach = fmax(k.h - r, 0.0f);
        const float pair_density = rho_i * rho_j;
        /* Pressure, symmetric (docs/sph.md: Müller's eq. 10 without its 1/2, which gives ∇p/2);
         * viscosity (Müller eq. 14). Both symmetric in i, j. */
        const float pressure_scale =
            -(m * m) * (p_i + pressure[j]) / pair_density * (spiky * reach * reach * inverse_r);
        const float viscosity_scale = mu * (m * m) / pair_density * (k.viscosity_laplacian * reach);
        const float w = fmax(k.h2 - r2, 0.0f);
        const float colour = m / rho_j;
        const float3 v_j = velocity[j].xyz;
        f.x += pressure_scale * d.x + viscosity_scale * (v_j.x - v_i.x);
        f.y += pressure_scale * d.y + viscosity_scale * (v_j.y - v_i.y);
        f.z += pressure_scale * d.z + viscosity_scale * (v_j.z - v_i.z);
        const float gradient = k.poly6_gradient * w * w;
        normal.x += colour * gradient * d.x;
        normal.y += colour * gradient * d.y;
        normal.z += colour * gradient * d.z;
        laplacian += colour * (k.poly6_gradient * w * (3.0f * k.h2 - 7.0f * r2));
    }
    if (params->surface_tension > 0.0f) {
        /* Müller eqs. 15–19: F = −(m/ρ_i) σ ∇²c n/|n| where |n| ≥ l. */
        const float length = sqrt(normal.x * normal.x + normal.y * normal.y + normal.z * normal.z);
        if (length >= params->surface_threshold) {
            const float scale = -(m / rho_i) * params->surface_tension * laplacian / length;
            f.x += scale * normal.x;
            f.y += scale * normal.y;
            f.z += scale * normal.z;
        }
    }
    const float3 x = hi.xyz + lo.xyz;
    const float4 g = params->gravity;
    const float4 lower = params->domain_min;
    const float4 upper = params->domain_max;
    /* Exact for walls at rest (v − 0 = v): the same bits as before the boundary could move. */
    const float3 v_wall = v_i - params->boundary_velocity.xyz;
    f.x += m * g.x;
    f.x += m * sph_wall_acceleration(x.x, v_wall.x, lower.x, upper.x, params);
    f.y += m * g.y;
    f.y += m * sph_wall_acceleration(x.y, v_wall.y, lower.y, upper.y, params);
    f.z += m * g.z;
    f.z += m * sph_wall_acceleration(x.z, v_wall.z, lower.z, upper.z, params);
    /* The push of thesis §6.4, a force (not an acceleration); + 0 leaves f as it was. */
    f += params->external_force.xyz;
    force[i] = (float4)(f, 0.0f);
}

/* The guards (docs/sph.md), the DEM's convention (dem_check): status[0]: lowest particle with a
 * non-finite position, velocity or force (atomic_min; 0xffffffff: none), touched only by
 * failing particles, so the every-step launch with measure = 0 costs one pass and a 16-byte
 * read. With measure: status[1]: particles outside the tank (as the moving boundary displaced
 * it); status[2], status[3]: bits of the largest |v| and |F|/m (non-negative floats order like
 * their bit patterns, so atomic_max on uint works). */
__kernel void sph_check(__global const float4* position, __global const float4* velocity,
                        __global const float4* force, __global uint* status,
                        __global const vp_sph_params* params, const int measure) {
    const uint i = get_global_id(0);
    if (i >= params->particle_count)
        return;
    const float4 x = position[i];
    const float4 v = velocity[i];
    const float4 f = force[i];
    const int finite = isfinite(x.x) && isfinite(x.y) && isfinite(x.z) && isfinite(v.x) &&
                       isfinite(v.y) && isfinite(v.z) && isfinite(f.x) && isfinite(f.y) &&
                       isfinite(f.z);
    if (!finite) {
        atomic_min(&status[0], i);
        return;
    }
    if (!measure)
        return;
    const float4 lower = params->domain_min;
    const float4 upper = params->domain_max;
    if (x.x < lower.x || x.y < lower.y || x.z < lower.z || x.x > upper.x || x.y > upper.y ||
        x.z > upper.z)
        atomic_inc(&status[1]);
    atomic_max(&status[2], as_uint(length(v.xyz)));
    atomic_max(&status[3], as_uint(length(f.xyz) / params->mass));
}

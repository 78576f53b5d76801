/* velocity_verlet.cl — explicit velocity Verlet (docs/dem.md, "Time integration"; thesis §3.2).
 *
 * Forces are evaluated at x(n+1) with the half-step velocities (LAMMPS nve/sphere):
 *   advance_positions:  v += dt/2 F/m;  x += dt v          (x compensated, common/compensated.h)
 *   advance_rotations:  w += dt/2 T/I;  q = rot(w dt) ⊗ q  (solid spheres, I = 2/5 m R^2)
 *   ... force evaluation ...
 *   advance_velocities: v += dt/2 F/m;  w += dt/2 T/I      (angular part only with radius)
 * One work-item per particle; launch with VP_PARTICLE_LOCAL_SIZE, global rounded up.
 * Host driver: integrators/velocity_verlet.hpp; CPU reference:
 * integrators/velocity_verlet_reference.hpp.
 */
#include "common/compensated.h"
#include "common/quaternion.h"
#include "common/viper_shared.h"

/* Reads/writes: position, position_low, velocity. Reads: force, mass. */
__kernel void verlet_advance_positions(__global float4* position, __global float4* position_low,
                                       __global float4* velocity, __global const float4* force,
                                       __global const float* mass, const float dt,
                                       const uint count) {
    const uint i = get_global_id(0);
    if (i >= count)
        return;
    const float4 v = velocity[i] + (0.5f * dt / mass[i]) * force[i];
    float4 hi = position[i];
    float4 lo = position_low[i];
    compensated_add(&hi, &lo, dt * v);
    position[i] = hi;
    position_low[i] = lo;
    velocity[i] = (float4)(v.xyz, 0.0f);
}

/* Reads/writes: angular_velocity, orientation. Reads: torque, mass, radius. */
__kernel void verlet_advance_rotations(__global float4* angular_velocity,
                                       __global float4* orientation, __global const float4* torque,
                                       __global const float* mass, __global const float* radius,
                                       const float dt, const uint count) {
    const uint i = get_global_id(0);
    if (i >= count)
        return;
    const float inertia = 0.4f * mass[i] * radius[i] * radius[i];
    const float4 w = angular_velocity[i] + (0.5f * dt / inertia) * torque[i];
    angular_velocity[i] = (float4)(w.xyz, 0.0f);
    orientation[i] = quaternion_integrate(orientation[i], w, dt);
}

/* Reads/writes: velocity. Reads: force, mass. */
__kernel void verlet_advance_velocities(__global float4* velocity, __global const float4* force,
                                        __global const float* mass, const float dt,
                                        const uint count) {
    const uint i = get_global_id(0);
    if (i >= count)
        return;
    const float4 v = velocity[i] + (0.5f * dt / mass[i]) * force[i];
    velocity[i] = (float4)(v.xyz, 0.0f);
}

__kernel void verlet_advance_angular_velocities(__global float4* angular_velocity,
                                                __global const float4* torque,
                                                __global const float* mass,
                                                __global const float* radius, const float dt,
                                                const uint count) {
    const uint i = get_global_id(0);
    if (i >= count)
        return;
    const float inertia = 0.4f * mass[i] * radius[i] * radius[i];
    const float4 w = angular_velocity[i] + (0.5f * dt / inertia) * torque[i];
    angular_velocity[i] = (float4)(w.xyz, 0.0f);
}

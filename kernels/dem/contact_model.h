/* contact_model.h — one sphere contact: linear spring-dashpot normal force and Haff–Werner
 * tangential force (thesis §3.2; docs/dem.md, "Contact model").
 *
 *   F_n = max(0, k_n xi + c_n xi_dot) n,       xi_dot = -(v_rel . n)
 *   v_t = v_rel - (v_rel . n) n - (R_i w_i + R_j w_j) x n
 *   F_t = -min(c_t |v_t|, mu F_n) v_t / |v_t|  (0 when |v_t| = 0)
 *   T_i = -R_i n x F_t
 */
#ifndef VIPER_KERNELS_DEM_CONTACT_MODEL_H
#define VIPER_KERNELS_DEM_CONTACT_MODEL_H

#include "common/viper_shared.h"

/* n: unit normal from j to i; overlap > 0; v_rel = v_i - v_j; spin_lever = R_i w_i + R_j w_j.
 * Adds the force on i to *force and -R_i n x F_t to *torque. */
inline void add_contact(float3 n, float overlap, float3 v_rel, float3 spin_lever, float radius_i,
                        vp_contact_params p, float3* force, float3* torque) {
    const float normal_speed = dot(v_rel, n);
    const float normal_force = fmax(0.0f, p.stiffness * overlap - p.normal_damping * normal_speed);
    const float3 slip = v_rel - normal_speed * n - cross(spin_lever, n);
    const float slip_speed = length(slip);
    float3 tangential = (float3)(0.0f);
    if (slip_speed > 0.0f) {
        const float magnitude = fmin(p.tangential_damping * slip_speed, p.friction * normal_force);
        tangential = (-magnitude / slip_speed) * slip;
    }
    *force += normal_force * n + tangential;
    *torque -= radius_i * cross(n, tangential);
}

#endif /* VIPER_KERNELS_DEM_CONTACT_MODEL_H */

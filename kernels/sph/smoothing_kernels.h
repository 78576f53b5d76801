/* smoothing_kernels.h — the SPH smoothing kernels of Müller, Charypar & Gross, "Particle-Based
 * Fluid Simulation for Interactive Applications" (SCA 2003), eqs. 20–22, in 3D, support radius h.
 *
 *   poly6      W(r)  = 315 / (64 π h⁹) (h² − r²)³            density, colour field (eq. 20)
 *   spiky      ∇W(x) = −45 / (π h⁶) (h − r)² x / r           pressure force (eq. 21: no vanishing
 *                                                             gradient at r → 0, so no clustering)
 *   viscosity  ∇²W(r) = 45 / (π h⁶) (h − r)                  viscosity force (eq. 22: positive
 *                                                             Laplacian, so it only damps)
 * plus the poly6 gradient and Laplacian for the surface-tension colour field (§4.4). All vanish
 * for r ≥ h. Written branch-free with max(h − r, 0) so they vectorise; float32 throughout.
 * CPU reference (same expressions, in double or float): libcompute/simulators/sph/
 * smoothing_kernels_reference.hpp. Normalisation tests: tests/simulators/sph/.
 */
#ifndef VIPER_SPH_SMOOTHING_KERNELS_H
#define VIPER_SPH_SMOOTHING_KERNELS_H

#define VP_SPH_PI 3.14159265358979323846f

/* Constants that depend on h only, computed once per step on the host or device. */
typedef struct {
    float h, h2;
    float poly6;               /* 315 / (64 π h⁹) */
    float poly6_gradient;      /* −945 / (32 π h⁹) */
    float spiky_gradient;      /* −45 / (π h⁶) */
    float viscosity_laplacian; /* 45 / (π h⁶) */
} sph_kernel_constants;

inline sph_kernel_constants sph_kernel_constants_for(float h) {
    const float h3 = h * h * h;
    const float h6 = h3 * h3;
    const float h9 = h6 * h3;
    sph_kernel_constants k;
    k.h = h;
    k.h2 = h * h;
    k.poly6 = 315.0f / (64.0f * VP_SPH_PI * h9);
    k.poly6_gradient = -945.0f / (32.0f * VP_SPH_PI * h9);
    k.spiky_gradient = -45.0f / (VP_SPH_PI * h6);
    k.viscosity_laplacian = 45.0f / (VP_SPH_PI * h6);
    return k;
}

/* W_poly6 of the squared distance r² (no square root needed for densities). */
inline float sph_poly6(float r2, const sph_kernel_constants* k) {
    const float d = fmax(k->h2 - r2, 0.0f);
    return k->poly6 * d * d * d;
}

/* ∇W_poly6 at x (r2 = |x|²): a vector along x. */
inline float3 sph_poly6_gradient(float3 x, float r2, const sph_kernel_constants* k) {
    const float d = fmax(k->h2 - r2, 0.0f);
    return (k->poly6_gradient * d * d) * x;
}

/* ∇²W_poly6 at r² : −945/(32 π h⁹) (h² − r²)(3h² − 7r²). */
inline float sph_poly6_laplacian(float r2, const sph_kernel_constants* k) {
    const float d = fmax(k->h2 - r2, 0.0f);
    return k->poly6_gradient * d * (3.0f * k->h2 - 7.0f * r2);
}

/* ∇W_spiky at x with r = |x| > 0 (callers skip r = 0, where the direction is undefined). */
inline float3 sph_spiky_gradient(float3 x, float r, const sph_kernel_constants* k) {
    const float d = fmax(k->h - r, 0.0f);
    return (k->spiky_gradient * d * d / r) * x;
}

/* ∇²W_viscosity at r. */
inline float sph_viscosity_laplacian(float r, const sph_kernel_constants* k) {
    return k->viscosity_laplacian * fmax(k->h - r, 0.0f);
}

#endif

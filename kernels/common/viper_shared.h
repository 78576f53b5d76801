/* viper_shared.h — every POD struct and constant shared by host and device.
 *
 * This one header is included by OpenCL C kernels and by C++ host code. On the device the
 * vp_* aliases are the native OpenCL types; on the host they are the cl_* types of
 * <CL/cl_platform.h>, which carry the same size and alignment (cl_float4 is 16-byte aligned,
 * cl_float3 is a cl_float4). Host code static_asserts every size and offset in
 * libcompute/runtime/opencl/shared_types.hpp, and tests/runtime/opencl/shared_types_test.cpp
 * checks them against what the device compiler reports.
 *
 * Rules (docs/building.md, kernel portability): OpenCL C 1.2, float32 only, no bool or size_t
 * members, order members from largest alignment to smallest and pad explicitly so no implicit
 * padding exists.
 */
#ifndef VIPER_KERNELS_COMMON_VIPER_SHARED_H
#define VIPER_KERNELS_COMMON_VIPER_SHARED_H

#ifdef __OPENCL_VERSION__
typedef int vp_int;
typedef uint vp_uint;
typedef float vp_float;
typedef float2 vp_float2;
typedef float4 vp_float4;
#else
#include <CL/cl_platform.h>
typedef cl_int vp_int;
typedef cl_uint vp_uint;
typedef cl_float vp_float;
typedef cl_float2 vp_float2;
typedef cl_float4 vp_float4;
#endif

/* Version of this header's layout; bump on any change so stale binaries are detected. */
#define VP_SHARED_LAYOUT_VERSION 3

/* Work-group size the self-check and layout kernels are launched with. Fixed, because PoCL
 * JIT-compiles once per distinct local size (docs/building.md). */
#define VP_SELF_CHECK_LOCAL_SIZE 64

/* Parameters of the self-check kernel (kernels/common/self_check.cl): y = scale * x + offset,
 * followed by a per-work-group partial sum used to check barriers and local memory. */
typedef struct vp_self_check_params {
    vp_float4 offset; /* added per component to every float4 element */
    vp_float scale;   /* multiplies every element */
    vp_uint count;    /* number of float4 elements */
    vp_uint pad0;
    vp_uint pad1;
} vp_self_check_params;

/* ---- neighbour search (kernels/broadphase/) ---------------------------------------------- */

/* Work-group size of the per-particle kernels (broad phase, DEM, integrators). */
#define VP_PARTICLE_LOCAL_SIZE 64

/* Uniform grid of the binning broad phase (kernels/broadphase/uniform_grid.cl). Particles are
 * binned by centre into cells of side cell_size >= the largest cutoff; centres outside the grid
 * are clamped into its border cells, which keeps the 27-cell search complete. Each cell holds at
 * most cell_capacity entries; overflow is detected and the host rebuilds with more room. */
typedef struct vp_grid_params {
    vp_float4 origin;   /* xyz: lower corner of cell (0, 0, 0) */
    vp_float cell_size; /* side of a cell */
    vp_float inverse_cell_size;
    vp_uint cells_x;
    vp_uint cells_y;
    vp_uint cells_z;
    vp_uint cell_capacity; /* entries per cell */
    vp_uint particle_count;
    vp_uint neighbour_capacity; /* entries per particle neighbour list */
    vp_float skin;              /* added to R_i + R_j in the neighbour-list cutoff */
    vp_uint pad0;
    vp_uint pad1;
    vp_uint pad2;
} vp_grid_params;

/* Overflow report of a broad-phase build, written by the device. */
typedef struct vp_grid_status {
    vp_uint max_cell_fill;       /* largest number of particles that fell into one cell */
    vp_uint max_neighbour_count; /* largest neighbour-list length that was needed */
    vp_uint pad0;
    vp_uint pad1;
} vp_grid_status;

/* ---- DEM of spheres (kernels/dem/, docs/dem.md) -------------------------------------------- */

/* Contact parameters of one material pair (docs/dem.md, pair rule). */
typedef struct vp_contact_params {
    vp_float stiffness;          /* k_n */
    vp_float normal_damping;     /* c_n */
    vp_float tangential_damping; /* c_t */
    vp_float friction;           /* mu */
} vp_contact_params;

/* Per-step constants of the DEM kernels. */
typedef struct vp_dem_params {
    vp_float4 gravity;        /* xyz */
    vp_float4 external_force; /* xyz, added to every sphere */
    /* The moving boundary (libcompute/simulators/particle/moving_boundary.hpp): every wall is
     * displaced by offset + offset_low (a compensated pair, like positions) and moves with
     * boundary_velocity, which its contacts see in v_rel. All zero: walls at rest. */
    vp_float4 boundary_offset;
    vp_float4 boundary_offset_low;
    vp_float4 boundary_velocity;
    vp_float dt;
    vp_float half_dt;
    vp_uint sphere_count;
    vp_uint wall_count;
    vp_uint material_count; /* the pair table is material_count x material_count */
    vp_uint pad0;
    vp_uint pad1;
    vp_uint pad2;
} vp_dem_params;

/* ---- SPH fluids (kernels/sph/, docs/sph.md) ------------------------------------------------ */

#define VP_SPH_IDEAL_GAS 0u /* p = k (rho - rho0), Mueller et al. 2003 eq. 12 */
#define VP_SPH_TAIT 1u      /* p = B ((rho/rho0)^gamma - 1), weakly compressible */

/* Per-step constants of the SPH kernels (all particles of a fluid share m and h). */
typedef struct vp_sph_params {
    vp_float4 gravity; /* xyz */
    /* xyz: lower and upper corner of the tank (penalty walls on its six faces), displaced by
     * the moving boundary (libcompute/simulators/particle/moving_boundary.hpp) */
    vp_float4 domain_min;
    vp_float4 domain_max;
    vp_float4 external_force;    /* xyz, newtons, added to every particle (thesis 6.4, "push") */
    vp_float4 boundary_velocity; /* xyz: the walls' velocity; their dashpots damp v - this */
    vp_float dt;
    vp_float half_dt;
    vp_float mass;                   /* particle mass m */
    vp_float smoothing_length;       /* support radius h of the kernels */
    vp_float rest_density;           /* rho0 */
    vp_float gas_constant;           /* k of the ideal-gas law */
    vp_float tait_stiffness;         /* B of the Tait law */
    vp_float tait_exponent;          /* gamma of the Tait law */
    vp_float viscosity;              /* mu */
    vp_float surface_tension;        /* sigma (0: off) */
    vp_float surface_threshold;      /* |n| below which no surface force acts */
    vp_float wall_distance;          /* walls push particles closer than this to a face */
    vp_float wall_stiffness;         /* acceleration per unit penetration (1/s^2) */
    vp_float wall_damping;           /* per unit approach speed inside the range (1/s) */
    vp_uint equation_of_state;       /* VP_SPH_IDEAL_GAS or VP_SPH_TAIT */
    vp_uint clamp_negative_pressure; /* 1: p = max(p, 0) (free surfaces, docs/sph.md) */
    vp_uint particle_count;
    vp_float pressure_gradient_scale; /* multiplies grad W_spiky in the pressure force */
    vp_uint pad1;
    vp_uint pad2;
} vp_sph_params;

#endif /* VIPER_KERNELS_COMMON_VIPER_SHARED_H */

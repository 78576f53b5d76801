// shared_types.hpp — the host view of kernels/common/viper_shared.h.
//
// The structs are declared once, in the kernel header; here the host checks at compile time that
// its compiler lays them out as the OpenCL C rules require (size, alignment, offsets). The
// device side is checked at run time by tests/runtime/opencl/shared_types_test.cpp through the
// shared_layout kernel.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "kernels/common/viper_shared.h"

namespace viper {

static_assert(sizeof(vp_float4) == 16 && alignof(vp_float4) == 16);
static_assert(sizeof(vp_float2) == 8);

static_assert(sizeof(vp_self_check_params) == 32);
static_assert(alignof(vp_self_check_params) == 16);
static_assert(offsetof(vp_self_check_params, offset) == 0);
static_assert(offsetof(vp_self_check_params, scale) == 16);
static_assert(offsetof(vp_self_check_params, count) == 20);

static_assert(sizeof(vp_grid_params) == 64 && alignof(vp_grid_params) == 16);
static_assert(offsetof(vp_grid_params, cell_size) == 16);
static_assert(offsetof(vp_grid_params, cell_capacity) == 36);
static_assert(offsetof(vp_grid_params, skin) == 48);
static_assert(sizeof(vp_grid_status) == 16);
static_assert(sizeof(vp_contact_params) == 16 && offsetof(vp_contact_params, friction) == 12);
static_assert(sizeof(vp_dem_params) == 112 && alignof(vp_dem_params) == 16);
static_assert(offsetof(vp_dem_params, external_force) == 16);
static_assert(offsetof(vp_dem_params, boundary_velocity) == 64);
static_assert(offsetof(vp_dem_params, dt) == 80);
static_assert(offsetof(vp_dem_params, material_count) == 96);
static_assert(sizeof(vp_sph_params) == 160 && alignof(vp_sph_params) == 16);
static_assert(offsetof(vp_sph_params, external_force) == 48);
static_assert(offsetof(vp_sph_params, boundary_velocity) == 64);
static_assert(offsetof(vp_sph_params, dt) == 80);
static_assert(offsetof(vp_sph_params, viscosity) == 112);
static_assert(offsetof(vp_sph_params, equation_of_state) == 136);

// What the shared_layout kernel (kernels/common/self_check.cl) must report, in its order.
inline constexpr std::array<std::uint32_t, 22> kSharedLayout = {
    VP_SHARED_LAYOUT_VERSION,
    sizeof(vp_self_check_params),
    offsetof(vp_self_check_params, offset),
    offsetof(vp_self_check_params, scale),
    offsetof(vp_self_check_params, count),
    sizeof(vp_grid_params),
    offsetof(vp_grid_params, cell_size),
    offsetof(vp_grid_params, cell_capacity),
    offsetof(vp_grid_params, skin),
    sizeof(vp_grid_status),
    sizeof(vp_contact_params),
    offsetof(vp_contact_params, friction),
    sizeof(vp_dem_params),
    offsetof(vp_dem_params, external_force),
    offsetof(vp_dem_params, dt),
    offsetof(vp_dem_params, material_count),
    sizeof(vp_sph_params),
    offsetof(vp_sph_params, dt),
    offsetof(vp_sph_params, viscosity),
    offsetof(vp_sph_params, equation_of_state),
    offsetof(vp_sph_params, external_force),
    offsetof(vp_sph_params, boundary_velocity),
};

}  // namespace viper

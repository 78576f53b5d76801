// labsphere.hpp — host driver of kernels/labsphere/labsphere.cl: the double-sphere boundary,
// wedge and sink steps of the DEM control sequence (thesis §7.1, §3.2; docs/labsphere.md).
//
// DemSimulator makes one when the active data set has LabSphere objects (labsphere_data.hpp)
// and runs its three steps after "gravity" (thesis and fused programs):
//
//   "double sphere boundary"   contact with the inner and outer boundary spheres
//   "wedge collisions"         contact with every wedge
//   "sinks"                    capture, attraction; captured spheres end with F = T = v = ω = 0
//
// A data set without LabSphere objects makes none, so nothing of this is built or launched.
// Captured counts live in the sinks' captured_count device buffer: captured_counts() reads
// just those few integers, not the spheres.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/runtime/ids.hpp"
#include "libcompute/runtime/opencl/context.hpp"

namespace viper::labsphere {

// The DEM's sphere buffers and pair table the steps read and write.
struct SphereBuffers {
    std::uint32_t count = 0;
    BufferId position, position_low, velocity, angular_velocity, radius, material;
    BufferId force, torque, max_overlap;
    BufferId pair_table;
};

class LabSphereSteps {
  public:
    explicit LabSphereSteps(ComputeContext& context);

    // Takes the objects of `data_set` (device buffers allocated, data pushed). Error when sinks
    // exist but the sphere group `spheres` lacks the "captured" attribute.
    void bind(const DataSet& data_set, std::string_view spheres);

    bool has_boundary() const { return boundary_; }
    std::uint32_t wedges() const { return wedge_count_; }
    std::uint32_t sinks() const { return sink_count_; }

    // The steps; each enqueues one kernel, or nothing when its objects are absent.
    void double_sphere_boundary(const SphereBuffers& spheres, const vp_dem_params& params);
    void wedge_collisions(const SphereBuffers& spheres, const vp_dem_params& params);
    void apply_sinks(const SphereBuffers& spheres, const vp_dem_params& params);

    // Captured spheres per sink, read from the device (waits for queued work).
    std::vector<std::uint32_t> captured_counts() const;

  private:
    ComputeContext& context_;
    KernelId boundary_kernel_, wedge_kernel_, sink_kernel_;
    bool boundary_ = false;
    cl_float4 centre_{};
    float inner_ = 0, outer_ = 0;
    std::uint32_t boundary_material_ = 0;
    std::uint32_t wedge_count_ = 0, sink_count_ = 0;
    BufferId corner_a_, corner_b_, corner_c_, wedge_normal_, wedge_material_;
    BufferId sink_position_, sink_radius_, sink_strength_, sink_range_, sink_captured_;
    BufferId captured_;
};

}  // namespace viper::labsphere

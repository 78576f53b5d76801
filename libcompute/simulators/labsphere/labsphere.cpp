#include "libcompute/simulators/labsphere/labsphere.hpp"

#include <string>

#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"

namespace viper::labsphere {

LabSphereSteps::LabSphereSteps(ComputeContext& context) : context_(context) {
    auto& kernels = context.kernels();
    const auto program = kernels.build_program("labsphere/labsphere.cl");
    boundary_kernel_ = kernels.create_kernel(program, "labsphere_double_sphere");
    wedge_kernel_ = kernels.create_kernel(program, "labsphere_wedges");
    sink_kernel_ = kernels.create_kernel(program, "labsphere_sinks");
}

void LabSphereSteps::bind(const DataSet& set, std::string_view spheres) {
    boundary_ = has_double_sphere_boundary(set);
    if (boundary_) {
        const auto b = labsphere::double_sphere_boundary(set);
        centre_ = cl_float4{{static_cast<float>(b.centre[0]), static_cast<float>(b.centre[1]),
                             static_cast<float>(b.centre[2]), 0.f}};
        inner_ = static_cast<float>(b.inner_radius);
        outer_ = static_cast<float>(b.outer_radius);
        boundary_material_ = b.material;
        if (boundary_material_ >= set.materials().size())
            throw Error("data set '" + set.name() + "': double-sphere boundary material " +
                        std::to_string(boundary_material_) + " does not exist");
    }
    wedge_count_ = static_cast<std::uint32_t>(wedge_count(set));
    if (wedge_count_ > 0) {
        const auto& wedges = set.group(kWedges);
        const auto id = [&](const char* name) {
            return wedges.attribute(name).simulation_buffer();
        };
        corner_a_ = id("corner_a");
        corner_b_ = id("corner_b");
        corner_c_ = id("corner_c");
        wedge_normal_ = id("normal");
        wedge_material_ = id("material");
        for (const std::uint32_t m : wedges.attribute("material").values<std::uint32_t>())
            if (m >= set.materials().size())
                throw Error("group '" + std::string(kWedges) + "': material " + std::to_string(m) +
                            " does not exist");
    }
    sink_count_ = static_cast<std::uint32_t>(sink_count(set));
    if (sink_count_ > 0) {
        const auto& sinks = set.group(kSinks);
        const auto id = [&](const char* name) { return sinks.attribute(name).simulation_buffer(); };
        sink_position_ = id("position");
        sink_radius_ = id("radius");
        sink_strength_ = id("strength");
        sink_range_ = id("range");
        sink_captured_ = id("captured_count");
        const auto& sphere_group = set.group(spheres);
        if (!sphere_group.has_attribute(kCaptured))
            throw Error("group '" + std::string(spheres) + "': needs the attribute '" +
                        std::string(kCaptured) + "' because the data set '" + set.name() +
                        "' has sinks (labsphere::add_sink adds it)");
        captured_ = sphere_group.attribute(kCaptured).simulation_buffer();
    }
}

void LabSphereSteps::double_sphere_boundary(const SphereBuffers& s, const vp_dem_params& params) {
    if (!boundary_ || s.count == 0)
        return;
    auto& kernels = context_.kernels();
    kernels.set_args(boundary_kernel_, s.position, s.position_low, s.velocity, s.angular_velocity,
                     s.radius, s.material, centre_, inner_, outer_, boundary_material_,
                     s.pair_table, s.force, s.torque, s.max_overlap, params);
    kernels.enqueue_elements(boundary_kernel_, s.count, VP_PARTICLE_LOCAL_SIZE);
}

void LabSphereSteps::wedge_collisions(const SphereBuffers& s, const vp_dem_params& params) {
    if (wedge_count_ == 0 || s.count == 0)
        return;
    auto& kernels = context_.kernels();
    kernels.set_args(wedge_kernel_, s.position, s.position_low, s.velocity, s.angular_velocity,
                     s.radius, s.material, corner_a_, corner_b_, corner_c_, wedge_normal_,
                     wedge_material_, wedge_count_, s.pair_table, s.force, s.torque, s.max_overlap,
                     params);
    kernels.enqueue_elements(wedge_kernel_, s.count, VP_PARTICLE_LOCAL_SIZE);
}

void LabSphereSteps::apply_sinks(const SphereBuffers& s, const vp_dem_params& params) {
    if (sink_count_ == 0 || s.count == 0)
        return;
    auto& kernels = context_.kernels();
    kernels.set_args(sink_kernel_, s.position, s.position_low, s.velocity, s.angular_velocity,
                     captured_, sink_position_, sink_radius_, sink_strength_, sink_range_,
                     sink_captured_, sink_count_, s.force, s.torque, params);
    kernels.enqueue_elements(sink_kernel_, s.count, VP_PARTICLE_LOCAL_SIZE);
}

std::vector<std::uint32_t> LabSphereSteps::captured_counts() const {
    std::vector<std::uint32_t> counts(sink_count_);
    if (sink_count_ > 0)
        context_.buffers().read(sink_captured_, 0, counts.data(),
                                counts.size() * sizeof(std::uint32_t));
    return counts;
}

}  // namespace viper::labsphere

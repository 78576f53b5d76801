#include "libcompute/simulators/dem/dem_fast_step.hpp"

#include <algorithm>
#include <string>

#include "broadphase/grid_cells.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper::dem {

namespace {

// Arrays per buffer, as the enums of kernels/dem/dem_fast_step.cl number them.
constexpr std::size_t kStateArrays = 12;
constexpr std::size_t kOrientationArrays = 4;
constexpr std::size_t kPropertyArrays = 4;
constexpr std::size_t kResultArrays = 7;
constexpr std::size_t kBuiltArrays = 7;

cl_float4 to_cl(const Float3& v) {
    return cl_float4{{v.x, v.y, v.z, 0.f}};
}

// The moving boundary's displacement as one vector (for the wall lists, which have a skin).
cl_float4 boundary_offset(const vp_dem_params& params) {
    const auto &hi = params.boundary_offset.s, &lo = params.boundary_offset_low.s;
    return cl_float4{{hi[0] + lo[0], hi[1] + lo[1], hi[2] + lo[2], 0.f}};
}

// The wall lists hold for a boundary displacement below skin/2 since they were made (with the
// spheres' own skin/2, the skin in all).
bool boundary_left_lists(const cl_float4& now, const cl_float4& at_build, float skin) {
    const float dx = now.s[0] - at_build.s[0], dy = now.s[1] - at_build.s[1],
                dz = now.s[2] - at_build.s[2];
    const float moved = dx * dx + dy * dy + dz * dz;
    return moved != 0.0f && !(moved < 0.25f * skin * skin);
}

}  // namespace

DemFastStep::DemFastStep(ComputeContext& context, unsigned width)
    : context_(context), width_(width) {
    if (width != 8 && width != 16)
        throw Error("DEM fast step: vector width " + std::to_string(width) +
                    " is not supported (8 or 16)");
    auto& kernels = context.kernels();
    BuildOptions options;
    options.defines.push_back({"VW", std::to_string(width)});
    const auto program = kernels.build_program("dem/dem_fast_step.cl", options);
    enter_ = kernels.create_kernel(program, "dem_fast_enter");
    exit_ = kernels.create_kernel(program, "dem_fast_leave");
    prepare_ = kernels.create_kernel(program, "dem_fast_prepare_lists");
    offsets_ = kernels.create_kernel(program, "dem_fast_group_offsets");
    step_ = kernels.create_kernel(program, "dem_fast_step");
    status_ = context.buffers().create("dem fast status", 8 * sizeof(vp_uint));  // two slots
}

DemFastStep::~DemFastStep() {
    auto& buffers = context_.buffers();
    for (BufferId id :
         {state_[0], state_[1], orientations_, properties_, material_, result_, built_,
          group_walls_, group_offsets_, status_, list_position_, list_position_low_}) {
        if (id != kNoBuffer)
            buffers.destroy(id);
    }
}

void DemFastStep::reserve(const DemFastBinding& b) {
    auto& buffers = context_.buffers();
    groups_ = (b.spheres + width_ - 1) / width_;
    pitch_ = (groups_ + 2) * width_;  // margins of one width on both sides, see the kernel
    const std::size_t floats = std::size_t{pitch_} * sizeof(float);
    ensure_buffer(buffers, state_[0], "dem fast", "state a", kStateArrays * floats);
    ensure_buffer(buffers, state_[1], "dem fast", "state b", kStateArrays * floats);
    ensure_buffer(buffers, orientations_, "dem fast", "orientations", kOrientationArrays * floats);
    ensure_buffer(buffers, properties_, "dem fast", "properties", kPropertyArrays * floats);
    ensure_buffer(buffers, material_, "dem fast", "material", floats);
    ensure_buffer(buffers, result_, "dem fast", "result", kResultArrays * floats);
    ensure_buffer(buffers, built_, "dem fast", "built positions", kBuiltArrays * floats);
    ensure_buffer(buffers, group_walls_, "dem fast", "group walls",
                  std::size_t{groups_} * (b.walls + 1) * sizeof(vp_uint));
    ensure_buffer(buffers, list_position_, "dem fast", "list position",
                  std::size_t{b.spheres} * sizeof(cl_float4));
    ensure_buffer(buffers, list_position_low_, "dem fast", "list position low",
                  std::size_t{b.spheres} * sizeof(cl_float4));
}

void DemFastStep::enter(const DemFastBinding& b, const vp_dem_params& params) {
    entered_ = true;
    stepped_ = false;
    if (b.spheres == 0)
        return;
    reserve(b);
    auto& buffers = context_.buffers();
    auto& kernels = context_.kernels();
    // Margins and padding are zero (material 0, radius 0, never moving).
    const float zero = 0;
    for (BufferId id :
         {state_[0], state_[1], orientations_, properties_, material_, result_, built_, status_})
        buffers.fill(id, &zero, sizeof(zero), 0, buffers.size(id));
    buffers.copy(b.material, material_, 0, width_ * sizeof(vp_uint),
                 std::size_t{b.spheres} * sizeof(vp_uint));
    current_ = 0;
    kernels.set_args(enter_, b.position, b.position_low, b.velocity, b.angular_velocity,
                     b.orientation, b.force, b.torque, b.mass, b.radius, state_[current_],
                     orientations_, properties_, params.dt, b.spheres, pitch_);
    kernels.enqueue_elements(enter_, std::size_t{groups_} * width_, VP_PARTICLE_LOCAL_SIZE);
    rebuild_ = true;  // lists for x(n+1)
}

void DemFastStep::prepare_lists(const DemFastBinding& b, const vp_dem_params& params,
                                Broadphase& broadphase) {
    auto& kernels = context_.kernels();
    boundary_at_build_ = boundary_offset(params);
    kernels.set_args(prepare_, state_[current_], properties_, list_position_, list_position_low_,
                     built_, b.wall_point, b.wall_normal, group_walls_, b.walls, boundary_at_build_,
                     b.settings.skin, b.spheres, pitch_);
    kernels.enqueue_elements(prepare_, groups_, VP_PARTICLE_LOCAL_SIZE);
    broadphase.build({list_position_, list_position_low_, b.radius, b.spheres}, b.settings);
    rebuild_ = false;

    // Offset lists of up to two entries per list place: spatially ordered groups have about as
    // many distinct offsets as one lane has neighbours; others use the per-lane lists.
    const auto& lists = broadphase.lists();
    offset_capacity_ = 2 * lists.capacity;
    ensure_buffer(context_.buffers(), group_offsets_, "dem fast", "group offsets",
                  std::size_t{groups_} * (1 + 2 * std::size_t{offset_capacity_}) * sizeof(vp_uint));
    kernels.set_args(offsets_, lists.counts, lists.neighbours, lists.capacity, group_offsets_,
                     offset_capacity_, b.spheres, pitch_);
    kernels.enqueue_elements(offsets_, groups_, VP_PARTICLE_LOCAL_SIZE);
}

DemFastStatus DemFastStep::step(const DemFastBinding& b, const vp_dem_params& params,
                                const DemFastLimits& limits, Broadphase& broadphase) {
    if (!entered_)
        throw Error("DEM fast step: step() before enter()");
    DemFastStatus status;
    if (b.spheres == 0)
        return status;
    if (b.walls > 0 &&
        boundary_left_lists(boundary_offset(params), boundary_at_build_, b.settings.skin))
        rebuild_ = true;
    status.rebuilt_lists = rebuild_;
    if (rebuild_)
        prepare_lists(b, params, broadphase);

    launch_step(b, params, limits, broadphase, current_, false);
    vp_uint values[4];
    context_.buffers().read(status_, std::size_t(current_) * sizeof(values), values,
                            sizeof(values));
    current_ = 1 - current_;
    stepped_ = true;
    last_ = {params, limits, &broadphase};
    rebuild_ = b.rebuild_every_step || values[3] != 0;
    status.failed_sphere = values[0] != 0 ? ~values[0] : DemFastStatus::kNoFailure;
    status.failure = values[1];
    status.outside_domain = values[2];
    return status;
}

// The step kernel reading state_[from]; with forces_only it writes only the result buffer.
void DemFastStep::launch_step(const DemFastBinding& b, const vp_dem_params& params,
                              const DemFastLimits& limits, const Broadphase& broadphase, int from,
                              bool forces_only) {
    auto& kernels = context_.kernels();
    const auto& lists = broadphase.lists();
    kernels.set_args(step_, state_[from], state_[1 - from], orientations_, properties_, material_,
                     lists.counts, lists.neighbours, lists.capacity, group_offsets_,
                     offset_capacity_, b.wall_point, b.wall_normal, b.wall_material, group_walls_,
                     b.pair_table, result_, built_, status_, vp_uint(from), params,
                     to_cl(limits.domain_min), to_cl(limits.domain_max), limits.max_overlap_ratio,
                     0.5f * b.settings.skin, pitch_, cl_int(forces_only ? 1 : 0));
    kernels.enqueue_elements(step_, groups_, VP_PARTICLE_LOCAL_SIZE);
}

DemFastStep::GroupCounts DemFastStep::group_counts() const {
    GroupCounts counts;
    if (group_offsets_ == kNoBuffer || groups_ == 0)
        return counts;
    const auto entries = context_.buffers().read_all<vp_uint>(group_offsets_);
    const std::size_t per_group = 1 + 2 * std::size_t{offset_capacity_};
    counts.groups = groups_;
    for (std::size_t g = 0; g < groups_; ++g)
        counts.ordered += entries[g * per_group] != 0xFFFFFFFFu ? 1 : 0;  // GATHER_LISTS
    return counts;
}

void DemFastStep::leave(const DemFastBinding& b) {
    if (!entered_ || !stepped_ || b.spheres == 0)
        return;
    // The last step read P(n+1) from the buffer it did not write; its forces, with the lists
    // and parameters it used, are evaluated again (same bits) for the closing half kick.
    launch_step(b, last_.params, last_.limits, *last_.broadphase, 1 - current_, true);
    auto& kernels = context_.kernels();
    kernels.set_args(exit_, state_[1 - current_], orientations_, properties_, result_, b.position,
                     b.position_low, b.velocity, b.angular_velocity, b.orientation, b.force,
                     b.torque, b.max_overlap, b.spheres, pitch_);
    kernels.enqueue_elements(exit_, b.spheres, VP_PARTICLE_LOCAL_SIZE);
}

}  // namespace viper::dem

#include "libcompute/simulators/dem/dem_fast_step.hpp"

#include <algorithm>
#include <bit>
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
// Offsets a group may have per place of its longest list before the per-lane lists are cheaper.
// On PoCL a place of per-lane gathers costs about six places of vector loads (docs/benchmarks.md,
// "Spatial order"); 8 let 99% of the default pour's groups use vector loads, 4 only 26%.
constexpr std::uint32_t kOffsetsPerPlace = 8;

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
    : context_(context), width_(width), sort_(context) {
    if (width != 8 && width != 16)
        throw Error("DEM fast step: vector width " + std::to_string(width) +
                    " is not supported (8 or 16)");
    auto& kernels = context.kernels();
    BuildOptions options;
    options.defines.push_back({"VW", std::to_string(width)});
    const auto program = kernels.build_program("dem/dem_fast_step.cl", options);
    enter_ = kernels.create_kernel(program, "dem_fast_enter");
    exit_ = kernels.create_kernel(program, "dem_fast_leave");
    list_positions_ = kernels.create_kernel(program, "dem_fast_list_positions");
    order_keys_ = kernels.create_kernel(program, "dem_fast_order_keys");
    reorder_ = kernels.create_kernel(program, "dem_fast_reorder");
    slot_lists_ = kernels.create_kernel(program, "dem_fast_slot_lists");
    prepare_ = kernels.create_kernel(program, "dem_fast_prepare_lists");
    offsets_ = kernels.create_kernel(program, "dem_fast_group_offsets");
    step_ = kernels.create_kernel(program, "dem_fast_step");
    status_ = context.buffers().create("dem fast status", 8 * sizeof(vp_uint));  // two slots
}

DemFastStep::~DemFastStep() {
    auto& buffers = context_.buffers();
    release_buffers(buffers, {state_[0],
                              state_[1],
                              orientations_[0],
                              orientations_[1],
                              properties_[0],
                              properties_[1],
                              material_[0],
                              material_[1],
                              result_,
                              built_,
                              group_walls_,
                              group_offsets_,
                              status_,
                              list_position_,
                              list_position_low_,
                              ids_,
                              slots_,
                              order_keys_buffer_,
                              order_values_,
                              slot_neighbours_.counts,
                              slot_neighbours_.neighbours});
}

void DemFastStep::reserve(const DemFastBinding& b) {
    auto& buffers = context_.buffers();
    groups_ = (b.spheres + width_ - 1) / width_;
    pitch_ = (groups_ + 2) * width_;  // margins of one width on both sides, see the kernel
    const std::size_t floats = std::size_t{pitch_} * sizeof(float);
    ensure_buffer(buffers, state_[0], "dem fast", "state a", kStateArrays * floats);
    ensure_buffer(buffers, state_[1], "dem fast", "state b", kStateArrays * floats);
    for (int k = 0; k < 2; ++k) {
        ensure_buffer(buffers, orientations_[k], "dem fast", "orientations",
                      kOrientationArrays * floats);
        ensure_buffer(buffers, properties_[k], "dem fast", "properties", kPropertyArrays * floats);
        ensure_buffer(buffers, material_[k], "dem fast", "material", floats);
    }
    ensure_buffer(buffers, ids_, "dem fast", "ids", floats);
    ensure_buffer(buffers, slots_, "dem fast", "slots", floats);
    const std::size_t uints = std::size_t{b.spheres} * sizeof(vp_uint);
    ensure_buffer(buffers, order_keys_buffer_, "dem fast", "order keys", uints);
    ensure_buffer(buffers, order_values_, "dem fast", "order values", uints);
    ensure_buffer(buffers, slot_neighbours_.counts, "dem fast", "slot counts", floats);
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
    for (BufferId id : {state_[0], state_[1], orientations_[0], properties_[0], material_[0],
                        result_, built_, status_})
        buffers.fill(id, &zero, sizeof(zero), 0, buffers.size(id));
    buffers.copy(b.material, material_[0], 0, width_ * sizeof(vp_uint),
                 std::size_t{b.spheres} * sizeof(vp_uint));
    current_ = 0;
    sorted_ = 0;
    status_slot_ = 0;
    kernels.set_args(enter_, b.position, b.position_low, b.velocity, b.angular_velocity,
                     b.orientation, b.force, b.torque, b.mass, b.radius, state_[current_],
                     orientations_[0], properties_[0], ids_, slots_, params.dt, b.spheres, pitch_);
    kernels.enqueue_elements(enter_, std::size_t{groups_} * width_, VP_PARTICLE_LOCAL_SIZE);
    // The second copies start as the first, margins and padding included: a re-sort writes only
    // the slots of spheres.
    for (BufferId* pair : {orientations_, properties_, material_})
        buffers.copy(pair[0], pair[1], 0, 0, buffers.size(pair[0]));
    rebuild_ = true;  // lists for x(n+1)
}

// The state into the row order of a grid of cells 0.95 of a diameter (dem_fast_order_keys),
// from the broad phase's positions of this build (list_position_, by sphere id).
void DemFastStep::sort_spatially(const DemFastBinding& b) {
    auto& kernels = context_.kernels();
    BroadphaseSettings fine = b.settings;
    fine.max_radius = 0.95f * b.settings.max_radius;
    fine.skin = 0.f;
    const vp_grid_params grid = grid_layout(b.spheres, fine, "DEM fast step spatial order");
    kernels.set_args(order_keys_, list_position_, grid, order_keys_buffer_, order_values_,
                     b.spheres);
    kernels.enqueue_elements(order_keys_, b.spheres, VP_PARTICLE_LOCAL_SIZE);
    sort_.sort(order_keys_buffer_, order_values_, b.spheres,
               static_cast<std::uint32_t>(std::bit_width(cell_count(grid) - 1)));
    kernels.set_args(reorder_, state_[current_], state_[1 - current_], orientations_[sorted_],
                     orientations_[1 - sorted_], properties_[sorted_], properties_[1 - sorted_],
                     material_[sorted_], material_[1 - sorted_], order_values_, ids_, slots_,
                     b.spheres, pitch_);
    kernels.enqueue_elements(reorder_, b.spheres, VP_PARTICLE_LOCAL_SIZE);
    current_ = 1 - current_;
    sorted_ = 1 - sorted_;
}

void DemFastStep::prepare_lists(const DemFastBinding& b, const vp_dem_params& params,
                                Broadphase& broadphase) {
    auto& kernels = context_.kernels();
    kernels.set_args(list_positions_, state_[current_], ids_, list_position_, list_position_low_,
                     b.spheres, pitch_);
    kernels.enqueue_elements(list_positions_, b.spheres, VP_PARTICLE_LOCAL_SIZE);
    broadphase.build({list_position_, list_position_low_, b.radius, b.spheres}, b.settings);
    if (b.spatial_order)
        sort_spatially(b);
    rebuild_ = false;

    // The lists by slot, in the broad phase's order of each list.
    const auto& lists = broadphase.lists();
    slot_neighbours_.capacity = lists.capacity;
    ensure_buffer(context_.buffers(), slot_neighbours_.neighbours, "dem fast", "slot neighbours",
                  std::size_t{b.spheres} * lists.capacity * sizeof(vp_uint));
    kernels.set_args(slot_lists_, lists.counts, lists.neighbours, lists.capacity, ids_, slots_,
                     slot_neighbours_.counts, slot_neighbours_.neighbours, b.spheres);
    kernels.enqueue_elements(slot_lists_, b.spheres, VP_PARTICLE_LOCAL_SIZE);

    boundary_at_build_ = boundary_offset(params);
    kernels.set_args(prepare_, state_[current_], properties_[sorted_], built_, b.wall_point,
                     b.wall_normal, group_walls_, b.walls, boundary_at_build_, b.settings.skin,
                     b.spheres, pitch_);
    kernels.enqueue_elements(prepare_, groups_, VP_PARTICLE_LOCAL_SIZE);

    // Offset lists of up to kOffsetsPerPlace entries per list place: a group of spatially
    // ordered spheres has about as many distinct offsets as one lane has neighbours; others use
    // the per-lane lists.
    offset_capacity_ = kOffsetsPerPlace * lists.capacity;
    ensure_buffer(context_.buffers(), group_offsets_, "dem fast", "group offsets",
                  std::size_t{groups_} * group_stride() * sizeof(vp_uint));
    kernels.set_args(offsets_, slot_neighbours_.counts, slot_neighbours_.neighbours, lists.capacity,
                     group_offsets_, offset_capacity_, kOffsetsPerPlace, b.spheres, pitch_);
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

    launch_step(b, params, limits, current_, false);
    vp_uint values[4];
    context_.buffers().read(status_, std::size_t(status_slot_) * sizeof(values), values,
                            sizeof(values));
    current_ = 1 - current_;
    status_slot_ = 1 - status_slot_;
    stepped_ = true;
    last_ = {params, limits};
    rebuild_ = b.rebuild_every_step || values[3] != 0;
    status.failed_sphere = values[0] != 0 ? ~values[0] : DemFastStatus::kNoFailure;
    status.failure = values[1];
    status.outside_domain = values[2];
    return status;
}

// The step kernel reading state_[from]; with forces_only it writes only the result buffer.
void DemFastStep::launch_step(const DemFastBinding& b, const vp_dem_params& params,
                              const DemFastLimits& limits, int from, bool forces_only) {
    auto& kernels = context_.kernels();
    const auto& lists = slot_neighbours_;
    kernels.set_args(step_, state_[from], state_[1 - from], orientations_[sorted_],
                     properties_[sorted_], material_[sorted_], lists.counts, lists.neighbours,
                     lists.capacity, group_offsets_, offset_capacity_, b.wall_point, b.wall_normal,
                     b.wall_material, group_walls_, b.pair_table, result_, built_, status_, ids_,
                     vp_uint(status_slot_), params, to_cl(limits.domain_min),
                     to_cl(limits.domain_max), limits.max_overlap_ratio, 0.5f * b.settings.skin,
                     pitch_, cl_int(forces_only ? 1 : 0));
    kernels.enqueue_elements(step_, groups_, VP_PARTICLE_LOCAL_SIZE);
}

DemFastStep::GroupCounts DemFastStep::group_counts() const {
    GroupCounts counts;
    if (group_offsets_ == kNoBuffer || groups_ == 0)
        return counts;
    const auto entries = context_.buffers().read_all<vp_uint>(group_offsets_);
    counts.groups = groups_;
    for (std::size_t g = 0; g < groups_; ++g) {
        const vp_uint* header = entries.data() + g * group_stride();
        if (header[0] == 0xFFFFFFFFu)  // GATHER_LISTS
            continue;
        ++counts.ordered;
        counts.ranked += header[1] != 0 ? 1 : 0;
        counts.offsets += header[0];
    }
    return counts;
}

void DemFastStep::leave(const DemFastBinding& b) {
    if (!entered_ || !stepped_ || b.spheres == 0)
        return;
    // The last step read P(n+1) from the buffer it did not write; its forces, with the lists
    // and parameters it used, are evaluated again (same bits) for the closing half kick.
    launch_step(b, last_.params, last_.limits, 1 - current_, true);
    auto& kernels = context_.kernels();
    kernels.set_args(exit_, state_[1 - current_], orientations_[sorted_], properties_[sorted_],
                     result_, b.position, b.position_low, b.velocity, b.angular_velocity,
                     b.orientation, b.force, b.torque, b.max_overlap, ids_, b.spheres, pitch_);
    kernels.enqueue_elements(exit_, b.spheres, VP_PARTICLE_LOCAL_SIZE);
}

}  // namespace viper::dem

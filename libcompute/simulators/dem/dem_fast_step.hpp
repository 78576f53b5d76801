// dem_fast_step.hpp — host driver of kernels/dem/dem_fast_step.cl: the DEM step as one kernel
// per step over a structure-of-arrays state in explicit float8/float16 vector code (docs/dem.md,
// "The fast program"). DemSimulator runs it as the step "fast step" of fast_program().
//
// The device state between steps is P(n+1) = (x(n+1), v(n+1/2), w(n+1/2)) in one of two
// ping-pong buffers (and q(n), updated in place); the data model's float4 buffers are converted at
// enter() and written back by leave(), so commands, copy_to_host, outputs and checkpoints see
// the data model as the thesis program leaves it. Neighbour lists come from any Broadphase, rebuilt
// by the skin rule of kernels/broadphase/skin.cl (evaluated inside the step kernel). At every
// rebuild the device state is re-sorted into spatial order (docs/dem.md, "Spatial order"); each
// sphere still sums its contacts in ascending id. Reference: the thesis program
// (DemSimulator::thesis_program()), bit for bit on PoCL, in either order.
#pragma once

#include <cstddef>
#include <cstdint>

#include "broadphase/broadphase.hpp"
#include "broadphase/radix_sort.hpp"
#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/opencl/context.hpp"

namespace viper::dem {

// The data model buffers of the simulated spheres and walls (DemSimulator's bound data set).
struct DemFastBinding {
    std::uint32_t spheres = 0, walls = 0;
    BufferId position, position_low, velocity, angular_velocity, orientation, force, torque;
    BufferId mass, radius, material, max_overlap;
    BufferId wall_point, wall_normal, wall_material, pair_table;
    BroadphaseSettings settings;
    bool rebuild_every_step = false;  // else by the displacement rule (skin/2)
    bool spatial_order = true;        // re-sort the device state at every list build
};

// What the guards and the skin rule found in one step (dem_check's status, docs/dem.md).
struct DemFastStatus {
    static constexpr std::uint32_t kNoFailure = 0xFFFFFFFFu;
    std::uint32_t failed_sphere = kNoFailure;  // lowest failing sphere
    std::uint32_t failure = 0;                 // 1: non-finite, 2: overlap
    std::uint32_t outside_domain = 0;
    bool rebuilt_lists = false;  // the lists were rebuilt before this step's forces
};

struct DemFastLimits {
    Float3 domain_min, domain_max;
    float max_overlap_ratio = 0.5f;
};

class DemFastStep {
  public:
    // width: spheres per work-item (8 or 16), the vector width of the kernel.
    DemFastStep(ComputeContext& context, unsigned width);
    ~DemFastStep();
    DemFastStep(const DemFastStep&) = delete;
    DemFastStep& operator=(const DemFastStep&) = delete;

    // Starts from the data model's state after step n: computes P(n+1); the next step()
    // rebuilds the neighbour lists. The data model is left as it is.
    void enter(const DemFastBinding& binding, const vp_dem_params& params);
    bool entered() const { return entered_; }
    // Forgets the device state (the data model changed or another program runs).
    void discard() { entered_ = false; }

    // Step n+1: forces at x(n+1), v(n+1), the guards, P(n+2). Reads the status back.
    DemFastStatus step(const DemFastBinding& binding, const vp_dem_params& params,
                       const DemFastLimits& limits, Broadphase& broadphase);

    // Writes the state after the last step into the data model's buffers (all attributes the
    // thesis program writes: position(+low), velocities, orientation, force, torque,
    // max_overlap). Nothing to do before the first step after enter(). The device state stays
    // valid: step() may go on (as SphFastStep::leave).
    void leave(const DemFastBinding& binding);

    unsigned width() const { return width_; }
    // Groups of the last list build, how many of them load their neighbours with vector loads
    // (offset lists: spheres stored in spatial order) rather than per-lane gathers, and how many
    // of those sum through ranked accumulators (some lane's list does not ascend in slots).
    // Reads the group lists back from the device (diagnostics, tests).
    struct GroupCounts {
        std::uint32_t groups = 0, ordered = 0, ranked = 0;
        std::uint64_t offsets = 0;  // entries of the offset lists of the ordered groups
    };
    GroupCounts group_counts() const;

  private:
    void reserve(const DemFastBinding& binding);
    void sort_spatially(const DemFastBinding& binding);
    void prepare_lists(const DemFastBinding& binding, const vp_dem_params& params,
                       Broadphase& broadphase);
    void launch_step(const DemFastBinding& binding, const vp_dem_params& params,
                     const DemFastLimits& limits, int from, bool forces_only);
    // uints per group offset list (GROUP_STRIDE in the kernel): count and ranks, then per entry
    // the offset and lane bits, then per entry a rank per lane.
    std::size_t group_stride() const { return 2 + std::size_t{offset_capacity_} * (2 + width_); }

    ComputeContext& context_;
    unsigned width_;
    KernelId enter_, exit_, list_positions_, order_keys_, reorder_, slot_lists_, prepare_, offsets_,
        step_;
    RadixSort sort_;
    // The sorted arrays in pairs: the re-sort reads one and writes the other, then they swap.
    BufferId state_[2] = {kNoBuffer, kNoBuffer};
    BufferId orientations_[2] = {kNoBuffer, kNoBuffer}, properties_[2] = {kNoBuffer, kNoBuffer},
             material_[2] = {kNoBuffer, kNoBuffer};
    BufferId result_ = kNoBuffer;
    BufferId ids_ = kNoBuffer, slots_ = kNoBuffer;  // sphere per slot, slot per sphere
    BufferId order_keys_buffer_ = kNoBuffer, order_values_ = kNoBuffer;
    NeighbourLists slot_neighbours_;  // the broad phase's lists, in slots
    BufferId built_ = kNoBuffer, group_walls_ = kNoBuffer, group_offsets_ = kNoBuffer;
    BufferId status_ = kNoBuffer;
    BufferId list_position_ = kNoBuffer, list_position_low_ = kNoBuffer;
    std::uint32_t groups_ = 0;           // spheres / width, rounded up
    std::uint32_t pitch_ = 0;            // floats per SoA array: (groups + 2) * width
    std::uint32_t offset_capacity_ = 0;  // entries per group offset list
    int current_ = 0;                    // state_[current_] holds P(n+1)
    int sorted_ = 0;                     // the orientations_, properties_, material_ in use
    int status_slot_ = 0;                // steps alternate between two status slots
    bool entered_ = false, stepped_ = false, rebuild_ = true;
    cl_float4 boundary_at_build_{};  // the moving boundary's offset when the wall lists were made
    struct LastStep {                // what leave() needs to evaluate the last step's forces again
        vp_dem_params params{};
        DemFastLimits limits;
    } last_;
};

}  // namespace viper::dem

// sph_fast_step.hpp — host driver of kernels/sph/sph_fast_step.cl: the SPH velocity-Verlet step
// of docs/sph.md over cell-sorted particles in clusters of `width` consecutive particles, one per
// lane of a float16 (docs/sph.md, "The fast program"). The readable program
// (kernels/sph/sph.cl, SphSimulator) is the reference of the same physics; this one sums in cell
// order, so the two agree to float rounding, not bit for bit. CPU reference: sph_reference.hpp.
//
//   SphFastStep fast(context);
//   fast.enter(binding, params);   // the data model's state (F of that state included)
//   for (...) fast.step(params);
//   fast.leave();                  // state after the last step, original particle order
#pragma once

#include <cstdint>

#include "broadphase/radix_sort.hpp"
#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/opencl/context.hpp"

namespace viper::sph {

// The data model's simulation buffers of the fluid group (float4 arrays of structures).
struct SphFastBinding {
    BufferId position, position_low, velocity, force;  // float4 per particle (w unused)
    BufferId density, pressure;                        // float per particle
    std::uint32_t count = 0;
};

// Whether the tank of `params` is far enough from the origin for pair distances to need the
// compensated centres (ulp(x)/2 of its largest coordinate above 1e-5 h).
bool needs_compensated_pairs(const vp_sph_params& params);

// Neighbour statistics of the current lists (statistics()) and counters.
struct SphFastStatistics {
    double mean_candidates = 0;  // candidates its cluster loops over, per particle
    std::uint32_t max_candidates = 0;
    double mean_neighbours = 0;  // j != i closer than h
    std::uint32_t max_neighbours = 0;
    std::uint64_t steps = 0;
    std::uint64_t sorts = 0;            // re-sorts (enter() included)
    std::uint64_t broken_clusters = 0;  // clusters with a non-finite state, summed over steps
};

class SphFastStep {
  public:
    // width: particles per work-item (8 or 16). skin, as a fraction of h: the candidate lists
    // hold until some particle moved skin/2 since the sort (larger: fewer sorts, more
    // candidates; docs/benchmarks.md "SPH" for the choice of 0.1).
    explicit SphFastStep(ComputeContext& context, unsigned width = 16, float skin = 0.1f);
    ~SphFastStep();
    SphFastStep(const SphFastStep&) = delete;
    SphFastStep& operator=(const SphFastStep&) = delete;

    // Takes the state from the binding's buffers into its own SoA layout in cell order (and
    // sorts). `force` holds the forces of the current state, used by the first half kick. Enter
    // again after the tank (domain) or the particles changed; dt, g, σ, the EOS and the other
    // parameters may change from step to step, h too (it re-sorts).
    void enter(const SphFastBinding& binding, const vp_sph_params& params);
    // One velocity-Verlet step of docs/sph.md: v += dt/2 F/m; x += dt v (compensated); re-sort
    // when needed; density and pressure; forces; v += dt/2 F/m. Reads a 16-byte status back.
    // Returns the clusters whose new state is not finite (the forces kernel's flag; 0: none).
    std::uint32_t step(const vp_sph_params& params);
    // Writes position, position_low, velocity, force, density and pressure of the state after
    // the last step to the binding's buffers in the original particle order (nothing to do
    // before the first step). The fast state stays valid: step() may go on.
    void leave();

    bool entered() const { return entered_; }
    unsigned width() const { return width_; }
    float skin() const { return skin_; }
    // Whether the pair distances of this run use the compensated centres (tanks far from the
    // origin) rather than the high parts (see sph_fast_step.cpp, kHighPartsError).
    bool compensated_pairs() const { return compensated_; }
    // Neighbour statistics at the current positions over the current lists (runs a kernel,
    // reads counts back; complete while the lists hold, i.e. before a pending re-sort).
    SphFastStatistics statistics() const;

  private:
    struct Grid;
    void reserve(std::uint32_t count);
    void sort(const vp_sph_params& params);

    ProgramId build(bool compensated);
    void create_pair_kernels(ProgramId program, bool compensated);

    ComputeContext& context_;
    unsigned width_;
    float skin_;
    RadixSort radix_;

    KernelId enter_, keys_kernel_, gather_, cell_starts_, candidates_kernel_, leave_, statistics_;
    // The kernels that form pair distances, from the high parts or compensated (built when
    // first needed).
    struct PairKernels {
        KernelId density, forces, forces_surface;
        bool built = false;
    } pair_kernels_[2];
    bool compensated_ = false;
    BufferId state_[2] = {kNoBuffer, kNoBuffer};
    BufferId ids_[2] = {kNoBuffer, kNoBuffer};
    BufferId fields_ = kNoBuffer, keys_ = kNoBuffer, values_ = kNoBuffer;
    BufferId cell_start_ = kNoBuffer;
    BufferId candidates_ = kNoBuffer, candidate_counts_ = kNoBuffer, status_ = kNoBuffer;
    std::uint32_t capacity_ = 0;  // candidates per cluster the lists have room for
    SphFastBinding binding_;
    vp_sph_params last_params_{};  // of the last step (leave's half kick)
    float sorted_h_ = 0;           // h the current lists were made for
    std::uint32_t pitch_ = 0;      // floats per SoA array: count rounded up to the width
    std::uint32_t clusters_ = 0;
    int current_ = 0;  // state_[current_] holds x(n+1), v(n+1/2)
    int ids_current_ = 0;
    int slot_ = 0;  // status slot of the next step
    bool entered_ = false, stepped_ = false, sort_ = true;
    std::uint64_t steps_ = 0, sorts_ = 0, broken_ = 0;
};

}  // namespace viper::sph

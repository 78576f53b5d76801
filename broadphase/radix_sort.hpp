// radix_sort.hpp — host driver of kernels/broadphase/radix_sort.cl: a stable device LSD radix
// sort of (uint key, uint value) pairs, sorting only the key bits the caller says are used.
// Reference: std::stable_sort by key (tests/broadphase/radix_sort_test.cpp).
//
//   RadixSort sort(context);
//   sort.sort(keys, values, count, std::bit_width(largest_key));  // in place, stable
#pragma once

#include <cstddef>
#include <cstdint>

#include "libcompute/runtime/ids.hpp"
#include "libcompute/runtime/opencl/context.hpp"

namespace viper {

// How a sort of `count` pairs by `key_bits` bits is cut into passes and tiles.
struct RadixPlan {
    std::uint32_t passes = 0;      // ceil(key_bits / max digit width); 0 when key_bits == 0
    std::uint32_t digit_bits = 0;  // bits of every pass but possibly the last (which has fewer)
    std::uint32_t tile_count = 0;  // work-items of the histogram and scatter kernels
    std::uint32_t tile_size = 0;   // pairs per tile
};
RadixPlan radix_plan(std::uint32_t count, std::uint32_t key_bits);

class RadixSort {
  public:
    explicit RadixSort(ComputeContext& context);
    ~RadixSort();
    RadixSort(const RadixSort&) = delete;
    RadixSort& operator=(const RadixSort&) = delete;

    // Sorts the first `count` pairs of `keys` and `values` (uint buffers) by the low `key_bits`
    // (0..32) bits of the key, stably, in place. Key bits above key_bits do not take part in
    // the order (they travel with the key). Enqueues only; nothing is read back.
    void sort(BufferId keys, BufferId values, std::uint32_t count, std::uint32_t key_bits);

    // Scratch memory the sort holds on the device.
    std::size_t device_bytes() const;

  private:
    void ensure(BufferId& id, const char* name, std::size_t bytes);

    ComputeContext& context_;
    KernelId histogram_, scan_, scatter_;
    BufferId scratch_keys_ = kNoBuffer, scratch_values_ = kNoBuffer, offsets_ = kNoBuffer;
};

}  // namespace viper

#include "broadphase/radix_sort.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "broadphase/grid_cells.hpp"
#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/buffer_manager.hpp"
#include "libcompute/runtime/opencl/kernel_manager.hpp"

namespace viper {

namespace {

// RADIX_MAX_BITS and RADIX_SCAN_GROUP of radix_sort.cl. 8-bit digits: a 21-bit cell index
// (1M particles) takes 3 passes, and 256 counters per tile stay in a CPU core's L1.
constexpr std::uint32_t kMaxDigitBits = 8;
constexpr std::size_t kScanGroup = 64;
// Tiles: whole work-groups of VP_PARTICLE_LOCAL_SIZE work-items; at least kMinTileSize pairs per
// tile where there are enough pairs, and at most kMaxGroups groups (enough to keep every core
// of a CPU busy while the digit-major table, buckets * tiles entries, stays small for the
// one-work-group scan).
constexpr std::uint32_t kMinTileSize = 256;
constexpr std::uint32_t kMaxGroups = 16;

}  // namespace

RadixPlan radix_plan(std::uint32_t count, std::uint32_t key_bits) {
    if (key_bits > 32)
        throw Error("radix_sort: key_bits " + std::to_string(key_bits) + " exceeds 32");
    RadixPlan plan;
    plan.passes = (key_bits + kMaxDigitBits - 1) / kMaxDigitBits;
    // Spread the bits evenly (21 bits: 7 + 7 + 7 rather than 8 + 8 + 5): fewer buckets per pass.
    plan.digit_bits = plan.passes == 0 ? 0 : (key_bits + plan.passes - 1) / plan.passes;
    const std::uint32_t group = VP_PARTICLE_LOCAL_SIZE;
    const std::uint64_t wanted_groups =
        (std::uint64_t{count} + std::uint64_t{group} * kMinTileSize - 1) /
        (std::uint64_t{group} * kMinTileSize);
    const auto groups =
        static_cast<std::uint32_t>(std::clamp<std::uint64_t>(wanted_groups, 1, kMaxGroups));
    plan.tile_count = groups * group;
    plan.tile_size =
        static_cast<std::uint32_t>((std::uint64_t{count} + plan.tile_count - 1) / plan.tile_count);
    return plan;
}

RadixSort::RadixSort(ComputeContext& context) : context_(context) {
    auto& kernels = context.kernels();
    const auto program = kernels.build_program("broadphase/radix_sort.cl");
    histogram_ = kernels.create_kernel(program, "radix_histogram");
    scan_ = kernels.create_kernel(program, "radix_scan");
    scatter_ = kernels.create_kernel(program, "radix_scatter");
}

RadixSort::~RadixSort() {
    release_buffers(context_.buffers(), {scratch_keys_, scratch_values_, offsets_});
}

void RadixSort::ensure(BufferId& id, const char* name, std::size_t bytes) {
    ensure_buffer(context_.buffers(), id, "radix_sort", name, bytes);
}

void RadixSort::sort(BufferId keys, BufferId values, std::uint32_t count, std::uint32_t key_bits) {
    const auto plan = radix_plan(count, key_bits);
    if (count <= 1 || plan.passes == 0)
        return;
    auto& buffers = context_.buffers();
    const std::size_t bytes = std::size_t{count} * sizeof(std::uint32_t);
    if (buffers.size(keys) < bytes || buffers.size(values) < bytes)
        throw Error("radix_sort: key or value buffer holds fewer than " + std::to_string(count) +
                    " uints");
    ensure(scratch_keys_, "scratch keys", bytes);
    ensure(scratch_values_, "scratch values", bytes);
    const std::uint32_t entries = (1u << plan.digit_bits) * plan.tile_count;
    ensure(offsets_, "offsets", std::size_t{entries} * sizeof(std::uint32_t));

    auto& kernels = context_.kernels();
    BufferId in_keys = keys, in_values = values;
    BufferId out_keys = scratch_keys_, out_values = scratch_values_;
    for (std::uint32_t pass = 0; pass < plan.passes; ++pass) {
        const std::uint32_t shift = pass * plan.digit_bits;
        const std::uint32_t bits = std::min(plan.digit_bits, key_bits - shift);
        const std::uint32_t pass_entries = (1u << bits) * plan.tile_count;
        kernels.set_args(histogram_, in_keys, count, shift, bits, plan.tile_size, plan.tile_count,
                         offsets_);
        kernels.enqueue(histogram_, plan.tile_count, VP_PARTICLE_LOCAL_SIZE);
        kernels.set_args(scan_, offsets_, pass_entries);
        kernels.enqueue(scan_, kScanGroup, kScanGroup);
        kernels.set_args(scatter_, in_keys, in_values, out_keys, out_values, count, shift, bits,
                         plan.tile_size, plan.tile_count, offsets_);
        kernels.enqueue(scatter_, plan.tile_count, VP_PARTICLE_LOCAL_SIZE);
        std::swap(in_keys, out_keys);
        std::swap(in_values, out_values);
    }
    // After an odd number of passes the result is in the scratch pair: copy it home (a device
    // copy of 8 bytes per pair, cheaper than a further pass).
    if (in_keys != keys) {
        buffers.copy(in_keys, keys, 0, 0, bytes);
        buffers.copy(in_values, values, 0, 0, bytes);
    }
}

std::size_t RadixSort::device_bytes() const {
    std::size_t bytes = 0;
    for (const auto id : {scratch_keys_, scratch_values_, offsets_})
        if (id != kNoBuffer)
            bytes += context_.buffers().size(id);
    return bytes;
}

}  // namespace viper

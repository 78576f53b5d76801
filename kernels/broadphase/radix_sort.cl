/* radix_sort.cl — one pass of a stable LSD radix sort of (uint key, uint value) pairs.
 *
 * Counting sort per digit (Knuth, TAOCP vol. 3, §5.2.5), laid out as on GPUs (Satish, Harris &
 * Garland 2009, "Designing efficient sorting algorithms for manycore GPUs"): the pairs are cut
 * into tile_count contiguous tiles, one work-item each;
 *   radix_histogram  counts the digits of each tile into histogram[digit * tile_count + tile],
 *   radix_scan       turns that digit-major table into exclusive offsets (one work-group),
 *   radix_scatter    moves each tile's pairs, in order, to offset[digit][tile]++.
 * Digit-major offsets put every tile's pairs of one digit after those of the tiles before it, and
 * each tile is walked in order, so equal digits keep their input order: the pass is stable and
 * LSD passes over ascending digits sort by the whole key.
 * Why tiles per work-item: on a CPU device (PoCL) a work-group runs its work-items one after
 * another on one core, so the scatter writes one sequential stream per digit, as a CPU radix sort
 * does. On a GPU the same code is correct and its cost bounded (radix_plan caps the tiles at
 * 1024, ~1K pairs each for 1M pairs; private counters and uncoalesced tile reads make it slower
 * than a work-group-ranked GPU sort, not pathological).
 * Host driver: broadphase/radix_sort.hpp; reference: std::stable_sort (tests/broadphase).
 */

/* Digit width is at most this many bits (the host may use fewer per pass). */
#ifndef RADIX_MAX_BITS
#define RADIX_MAX_BITS 8
#endif
#define RADIX_MAX_BUCKETS (1u << RADIX_MAX_BITS)
/* radix_scan runs as exactly one work-group of this size. */
#define RADIX_SCAN_GROUP 64

/* Reads: keys. Writes: histogram[d * tile_count + t], d < 2^bits.
 * Precondition: global size == tile_count, bits <= RADIX_MAX_BITS. */
__kernel void radix_histogram(__global const uint* keys, const uint count, const uint shift,
                              const uint bits, const uint tile_size, const uint tile_count,
                              __global uint* histogram) {
    const uint t = get_global_id(0);
    if (t >= tile_count)
        return;
    const uint buckets = 1u << bits;
    const uint mask = buckets - 1u;
    uint counts[RADIX_MAX_BUCKETS];
    for (uint d = 0; d < buckets; ++d)
        counts[d] = 0;
    const uint begin = min(t * tile_size, count);
    const uint end = min(begin + tile_size, count);
    for (uint k = begin; k < end; ++k)
        ++counts[(keys[k] >> shift) & mask];
    for (uint d = 0; d < buckets; ++d)
        histogram[d * tile_count + t] = counts[d];
}

/* Exclusive prefix sum of histogram[0 .. entries) in place.
 * Precondition: one work-group of RADIX_SCAN_GROUP work-items. */
__kernel __attribute__((reqd_work_group_size(RADIX_SCAN_GROUP, 1, 1))) void radix_scan(
    __global uint* histogram, const uint entries) {
    __local uint partial[RADIX_SCAN_GROUP];
    const uint l = get_local_id(0);
    const uint span = (entries + RADIX_SCAN_GROUP - 1) / RADIX_SCAN_GROUP;
    const uint begin = min(l * span, entries);
    const uint end = min(begin + span, entries);
    uint sum = 0;
    for (uint k = begin; k < end; ++k)
        sum += histogram[k];
    partial[l] = sum;
    barrier(CLK_LOCAL_MEM_FENCE);
    if (l == 0) {
        uint running = 0;
        for (uint w = 0; w < RADIX_SCAN_GROUP; ++w) {
            const uint part = partial[w];
            partial[w] = running;
            running += part;
        }
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    uint running = partial[l];
    for (uint k = begin; k < end; ++k) {
        const uint c = histogram[k];
        histogram[k] = running;
        running += c;
    }
}

/* Reads: keys_in, values_in, offsets (the scanned histogram). Writes: keys_out, values_out.
 * Preconditions as radix_histogram, with the same count, shift, bits and tiles. */
__kernel void radix_scatter(__global const uint* keys_in, __global const uint* values_in,
                            __global uint* keys_out, __global uint* values_out, const uint count,
                            const uint shift, const uint bits, const uint tile_size,
                            const uint tile_count, __global const uint* offsets) {
    const uint t = get_global_id(0);
    if (t >= tile_count)
        return;
    const uint buckets = 1u << bits;
    const uint mask = buckets - 1u;
    uint next[RADIX_MAX_BUCKETS];
    for (uint d = 0; d < buckets; ++d)
        next[d] = offsets[d * tile_count + t];
    const uint begin = min(t * tile_size, count);
    const uint end = min(begin + tile_size, count);
    for (uint k = begin; k < end; ++k) {
        const uint key = keys_in[k];
        const uint at = next[(key >> shift) & mask]++;
        keys_out[at] = key;
        values_out[at] = values_in[k];
    }
}

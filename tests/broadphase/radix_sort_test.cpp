// Specification: the device radix sort orders (key, value) pairs by the low key_bits bits of the
// key exactly as std::stable_sort does — same keys, and equal keys keep their input order (the
// values, which start as the input positions, show it) — for any size and any bit count.
#include "broadphase/radix_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "libcompute/runtime/error.hpp"
#include "support/test_context.hpp"

namespace viper {
namespace {

struct Pairs {
    std::vector<std::uint32_t> keys, values;
};

class RadixSortTest : public ::testing::Test {
  protected:
    ~RadixSortTest() override {
        for (const auto id : {keys_, values_})
            if (id != kNoBuffer)
                buffers().destroy(id);
    }
    static BufferManager& buffers() { return testing::test_context().buffers(); }

    Pairs device_sort(RadixSort& sort, const std::vector<std::uint32_t>& keys,
                      std::uint32_t key_bits) {
        const auto n = keys.size();
        std::vector<std::uint32_t> values(n);
        std::iota(values.begin(), values.end(), 0u);
        const std::size_t bytes = std::max<std::size_t>(n, 1) * sizeof(std::uint32_t);
        keys_ = buffers().create("test keys", bytes);
        values_ = buffers().create("test values", bytes);
        buffers().write(keys_, std::span<const std::uint32_t>(keys));
        buffers().write(values_, std::span<const std::uint32_t>(values));
        sort.sort(keys_, values_, static_cast<std::uint32_t>(n), key_bits);
        Pairs sorted{std::vector<std::uint32_t>(n), std::vector<std::uint32_t>(n)};
        buffers().read(keys_, std::span<std::uint32_t>(sorted.keys));
        buffers().read(values_, std::span<std::uint32_t>(sorted.values));
        buffers().destroy(keys_);
        buffers().destroy(values_);
        keys_ = values_ = kNoBuffer;
        return sorted;
    }

    BufferId keys_ = kNoBuffer, values_ = kNoBuffer;
};

Pairs reference_sort(const std::vector<std::uint32_t>& keys, std::uint32_t key_bits) {
    const std::uint32_t mask = key_bits >= 32 ? ~0u : (1u << key_bits) - 1u;
    std::vector<std::uint32_t> order(keys.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return (keys[a] & mask) < (keys[b] & mask);
    });
    Pairs sorted;
    for (const auto i : order) {
        sorted.keys.push_back(keys[i]);
        sorted.values.push_back(i);
    }
    return sorted;
}

std::vector<std::uint32_t> random_keys(std::size_t n, std::uint32_t key_bits, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    const std::uint32_t mask = key_bits >= 32 ? ~0u : (1u << key_bits) - 1u;
    std::vector<std::uint32_t> keys(n);
    for (auto& key : keys)
        key = static_cast<std::uint32_t>(random()) & mask;
    return keys;
}

// Comparisons are exact: sorting moves integers, nothing is rounded.

TEST_F(RadixSortTest, RandomKeysOfEverySizeMatchStableSort) {
    RadixSort sort(testing::test_context());
    for (const std::size_t n : {0, 1, 2, 63, 64, 65, 1000, 16385, 100000})
        for (const std::uint32_t bits : {1u, 5u, 8u, 13u, 21u, 32u}) {
            const auto keys = random_keys(n, bits, 1000 * n + bits);
            const auto sorted = device_sort(sort, keys, bits);
            const auto expected = reference_sort(keys, bits);
            EXPECT_EQ(sorted.keys, expected.keys) << n << " keys of " << bits << " bits";
            EXPECT_EQ(sorted.values, expected.values) << n << " keys of " << bits << " bits";
        }
}

TEST_F(RadixSortTest, EqualSortedAndReversedKeysKeepTheirOrder) {
    RadixSort sort(testing::test_context());
    for (const std::size_t n : {63, 64, 65, 1000, 20000}) {
        std::vector<std::uint32_t> equal(n, 5), ascending(n), descending(n), few(n);
        for (std::size_t i = 0; i < n; ++i) {
            ascending[i] = static_cast<std::uint32_t>(i);
            descending[i] = static_cast<std::uint32_t>(n - 1 - i);
            few[i] = static_cast<std::uint32_t>((i * 7919) % 3);  // many duplicates of 3 keys
        }
        for (const auto* keys : {&equal, &ascending, &descending, &few}) {
            const auto sorted = device_sort(sort, *keys, 15);
            const auto expected = reference_sort(*keys, 15);
            EXPECT_EQ(sorted.keys, expected.keys) << n;
            EXPECT_EQ(sorted.values, expected.values) << n;
        }
    }
}

TEST_F(RadixSortTest, BitsAboveKeyBitsTravelWithTheKeyButDoNotOrder) {
    RadixSort sort(testing::test_context());
    const auto keys = random_keys(5000, 32, 3);
    for (const std::uint32_t bits : {0u, 3u, 11u, 17u}) {
        const auto sorted = device_sort(sort, keys, bits);
        const auto expected = reference_sort(keys, bits);
        EXPECT_EQ(sorted.keys, expected.keys) << bits << " bits";
        EXPECT_EQ(sorted.values, expected.values) << bits << " bits";
    }
}

TEST_F(RadixSortTest, AMillionCellIndicesSortLikeStableSort) {
    // The hash grid's case: ~1M particles, 21-bit cell indices (3 passes of 7 bits).
    RadixSort sort(testing::test_context());
    const std::size_t n = (1u << 20) + 3;
    const auto keys = random_keys(n, 21, 21);
    const auto sorted = device_sort(sort, keys, 21);
    const auto expected = reference_sort(keys, 21);
    EXPECT_TRUE(sorted.keys == expected.keys);
    EXPECT_TRUE(sorted.values == expected.values);
}

TEST_F(RadixSortTest, BuffersShorterThanTheCountAreRefused) {
    RadixSort sort(testing::test_context());
    keys_ = buffers().create("test keys", 100 * sizeof(std::uint32_t));
    values_ = buffers().create("test values", 100 * sizeof(std::uint32_t));
    EXPECT_THROW(sort.sort(keys_, values_, 101, 8), Error);
}

TEST(RadixPlan, PassesSpreadTheKeyBitsAndTilesCoverEveryPair) {
    EXPECT_EQ(radix_plan(1000, 0).passes, 0u);
    const auto plan = radix_plan(1u << 20, 21);
    EXPECT_EQ(plan.passes, 3u);
    EXPECT_EQ(plan.digit_bits, 7u);
    EXPECT_GE(std::uint64_t{plan.tile_count} * plan.tile_size, 1u << 20);
    EXPECT_EQ(radix_plan(10, 32).passes, 4u);
    EXPECT_THROW(radix_plan(10, 33), Error);
}

}  // namespace
}  // namespace viper

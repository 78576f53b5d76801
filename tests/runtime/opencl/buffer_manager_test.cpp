// Specification: buffers are created, resized and destroyed by id, and typed transfers round
// trip exactly (float bits are copied, so equality is exact).
#include "libcompute/runtime/opencl/buffer_manager.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numeric>

#include "libcompute/runtime/error.hpp"
#include "support/test_context.hpp"

namespace viper {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

BufferManager& buffers() {
    return testing::test_context().buffers();
}

std::vector<float> iota(std::size_t n, float start = 0.5f) {
    std::vector<float> values(n);
    std::iota(values.begin(), values.end(), start);
    return values;
}

TEST(BufferManager, WriteThenReadRoundTripsTypedData) {
    auto& b = buffers();
    const auto values = iota(1000);
    const auto id = b.create("round-trip", values.size() * sizeof(float));
    b.write(id, std::span<const float>(values));
    EXPECT_EQ(b.read_all<float>(id), values);

    // Partial write at an element offset changes only those elements.
    const std::vector<float> patch{-1.f, -2.f, -3.f};
    b.write(id, std::span<const float>(patch), 10);
    std::vector<float> window(5);
    b.read(id, std::span<float>(window), 9);
    EXPECT_THAT(window, ElementsAre(9.5f, -1.f, -2.f, -3.f, 13.5f));
    b.destroy(id);
}

TEST(BufferManager, AccountsAllocatedBytesAndTransfers) {
    auto& b = buffers();
    const auto before = b.allocated_bytes();
    const auto count_before = b.buffer_count();
    const auto first = b.create("accounting-a", 4096);
    const auto second = b.create("accounting-b", 100);
    EXPECT_EQ(b.allocated_bytes(), before + 4196);
    EXPECT_EQ(b.buffer_count(), count_before + 2);
    EXPECT_EQ(b.size(second), 100u);
    EXPECT_EQ(b.name(first), "accounting-a");

    b.reset_transfer_counters();
    const std::vector<std::uint32_t> data(25, 7u);
    b.write(second, std::span<const std::uint32_t>(data));
    (void)b.read_all<std::uint32_t>(second);
    EXPECT_EQ(b.transfers().bytes_written, 100u);
    EXPECT_EQ(b.transfers().bytes_read, 100u);

    b.resize(first, 8192);
    EXPECT_EQ(b.allocated_bytes(), before + 8292);
    b.destroy(first);
    b.destroy(second);
    EXPECT_EQ(b.allocated_bytes(), before);
    EXPECT_FALSE(b.exists(first));
}

TEST(BufferManager, ResizeKeepsThePrefix) {
    auto& b = buffers();
    const auto values = iota(64);
    const auto id = b.create("resized", 64 * sizeof(float));
    b.write(id, std::span<const float>(values));
    b.resize(id, 128 * sizeof(float));
    auto grown = b.read_all<float>(id);
    ASSERT_EQ(grown.size(), 128u);
    EXPECT_TRUE(std::equal(values.begin(), values.end(), grown.begin()));
    b.resize(id, 16 * sizeof(float));
    EXPECT_EQ(b.read_all<float>(id), std::vector<float>(values.begin(), values.begin() + 16));
    b.destroy(id);
}

TEST(BufferManager, CopyFillAndMap) {
    auto& b = buffers();
    const auto source = b.create("copy-source", 32 * sizeof(float));
    const auto target = b.create("copy-target", 32 * sizeof(float));
    b.fill(target, 2.5f);
    EXPECT_EQ(b.read_all<float>(target), std::vector<float>(32, 2.5f));

    const auto values = iota(32);
    b.write(source, std::span<const float>(values));
    b.copy(source, target, 4 * sizeof(float), 0, 4 * sizeof(float));
    auto copied = b.read_all<float>(target);
    EXPECT_THAT(std::vector<float>(copied.begin(), copied.begin() + 5),
                ElementsAre(4.5f, 5.5f, 6.5f, 7.5f, 2.5f));

    {
        auto mapping = b.map(source, 8 * sizeof(float), 2 * sizeof(float), MapMode::ReadWrite);
        auto mapped = mapping.as<float>();
        ASSERT_EQ(mapped.size(), 2u);
        EXPECT_EQ(mapped[0], 8.5f);
        mapped[1] = 42.f;
    }
    std::vector<float> after(1);
    b.read(source, std::span<float>(after), 9);
    EXPECT_EQ(after[0], 42.f);
    b.destroy(source);
    b.destroy(target);
}

TEST(BufferManager, OutOfRangeAccessNamesTheBuffer) {
    auto& b = buffers();
    const auto id = b.create("small-buffer", 16);
    std::vector<float> big(8);
    try {
        b.write(id, std::span<const float>(big));
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("small-buffer"));
        EXPECT_THAT(error.what(), HasSubstr("exceeds its size 16"));
    }
    const float pattern = 0;
    EXPECT_THROW(b.fill(id, &pattern, 3, 0, 15), Error);  // 3-byte patterns are not allowed
    b.destroy(id);
    EXPECT_THROW((void)b.size(id), Error);
}

TEST(BufferManager, OversizedAllocationReportsRequestAndDeviceLimits) {
    auto& b = buffers();
    const auto& device = testing::test_context().device();
    const std::size_t too_big = device.max_allocation_bytes + 1;
    try {
        (void)b.create("huge-buffer", too_big);
        FAIL() << "expected an error";
    } catch (const Error& error) {
        EXPECT_THAT(error.what(), HasSubstr("huge-buffer"));
        EXPECT_THAT(error.what(), HasSubstr(std::to_string(too_big) + " bytes"));
        EXPECT_THAT(error.what(), HasSubstr("per buffer"));
        EXPECT_THAT(error.what(), HasSubstr("global memory"));
    }
}

TEST(BufferManager, EmptyBuffersAreAllowed) {
    auto& b = buffers();
    const auto id = b.create("empty", 0);
    EXPECT_EQ(b.size(id), 0u);
    EXPECT_TRUE(b.read_all<float>(id).empty());
    b.destroy(id);
}

}  // namespace
}  // namespace viper

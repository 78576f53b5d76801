// Specification of CommandQueue: a thread-safe FIFO drained between iterations (thesis §3.1).
#include "libcompute/runtime/simulator/command_queue.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>
#include <variant>
#include <vector>

namespace viper {
namespace {

using namespace std::chrono_literals;

std::uint64_t step_count(const Command& command) {
    return std::get<commands::Step>(command).count;
}

TEST(CommandQueue, DrainMovesAllPendingCommandsOutOldestFirst) {
    CommandQueue queue;
    EXPECT_TRUE(queue.empty());
    queue.push(commands::Step{1});
    queue.push(commands::Step{2});
    queue.push(commands::Step{3});
    EXPECT_EQ(queue.size(), 3u);

    const std::vector<Command> drained = queue.drain();
    ASSERT_EQ(drained.size(), 3u);
    EXPECT_EQ(step_count(drained[0]), 1u);
    EXPECT_EQ(step_count(drained[1]), 2u);
    EXPECT_EQ(step_count(drained[2]), 3u);
    EXPECT_TRUE(queue.empty());
    EXPECT_TRUE(queue.drain().empty());
}

TEST(CommandQueue, WaitForTimesOutWhenNothingArrives) {
    CommandQueue queue;
    EXPECT_FALSE(queue.wait_for(1ms));
}

TEST(CommandQueue, WaitForReturnsAtOnceWhenACommandIsPending) {
    CommandQueue queue;
    queue.push(commands::Start{});
    EXPECT_TRUE(queue.wait_for(0ms));
    EXPECT_EQ(queue.size(), 1u) << "waiting does not consume";
}

TEST(CommandQueue, APushWakesAWaitingConsumer) {
    CommandQueue queue;
    auto waited = std::async(std::launch::async, [&] { return queue.wait_for(60s); });
    queue.push(commands::Pause{});
    ASSERT_EQ(waited.wait_for(5s), std::future_status::ready) << "the push did not wake the waiter";
    EXPECT_TRUE(waited.get());
}

TEST(CommandQueue, InterruptWakesAWaitingConsumerWithoutACommand) {
    CommandQueue queue;
    auto waited = std::async(std::launch::async, [&] { return queue.wait_for(60s); });
    queue.interrupt();
    ASSERT_EQ(waited.wait_for(5s), std::future_status::ready);
    EXPECT_FALSE(waited.get());
    EXPECT_FALSE(queue.wait_for(0ms)) << "an interrupt is consumed by one wait";
}

TEST(CommandQueue, KeepsEachProducersOrderUnderConcurrentPushes) {
    constexpr std::uint64_t kThreads = 4;
    constexpr std::uint64_t kPerThread = 500;
    CommandQueue queue;
    std::vector<std::thread> producers;
    for (std::uint64_t t = 0; t < kThreads; ++t) {
        producers.emplace_back([&queue, t] {
            for (std::uint64_t i = 0; i < kPerThread; ++i) {
                queue.push(commands::Step{t * kPerThread + i});
            }
        });
    }
    std::vector<Command> received;
    while (received.size() < kThreads * kPerThread) {
        queue.wait_for(10ms);
        for (auto& command : queue.drain()) {
            received.push_back(std::move(command));
        }
    }
    for (auto& producer : producers) {
        producer.join();
    }
    std::vector<std::uint64_t> next(kThreads, 0);
    for (const auto& command : received) {
        const std::uint64_t value = step_count(command);
        const std::uint64_t thread = value / kPerThread;
        EXPECT_EQ(value % kPerThread, next[thread]) << "thread " << thread << " out of order";
        next[thread] = value % kPerThread + 1;
    }
    EXPECT_TRUE(queue.empty());
}

}  // namespace
}  // namespace viper

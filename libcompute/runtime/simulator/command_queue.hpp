// command_queue.hpp — the synchronized command buffer between the application and a simulator.
//
// Thesis §3.1: "any issued command is buffered in a synchronized queue and then processed
// between single iterations, directly in the simulator thread. This approach reduces the time
// required for locking to a minimum". push() may be called from any thread; the simulator
// drains everything pending at once, so the lock is held only for a swap.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <vector>

#include "libcompute/runtime/simulator/command.hpp"

namespace viper {

class CommandQueue {
  public:
    // Appends a command and wakes a waiting consumer. Commands pushed by one thread are drained
    // in the order that thread pushed them.
    void push(Command command);

    // Moves all pending commands out, oldest first.
    std::vector<Command> drain();

    // Blocks until a command is pending, interrupt() was called, or `timeout` passed. Returns
    // true if a command is pending. Consumes a pending interrupt().
    bool wait_for(std::chrono::nanoseconds timeout);

    // Wakes the consumer blocked in wait_for() (or makes its next wait_for() return at once)
    // without pushing a command; used to stop a paused simulator.
    void interrupt();

    // Lock-free checks, e.g. to skip drain() on the hot path; exact only in the consumer.
    bool empty() const { return size_.load(std::memory_order_acquire) == 0; }
    std::size_t size() const { return size_.load(std::memory_order_acquire); }

  private:
    mutable std::mutex mutex_;
    std::condition_variable pushed_;
    std::vector<Command> pending_;  // guarded by mutex_
    bool interrupted_ = false;      // guarded by mutex_
    std::atomic<std::size_t> size_{0};
};

}  // namespace viper

// command_queue.cpp — mutex + condition variable FIFO of simulator commands (thesis §3.1).
#include "libcompute/runtime/simulator/command_queue.hpp"

#include <utility>

namespace viper {

void CommandQueue::push(Command command) {
    {
        const std::lock_guard lock(mutex_);
        pending_.push_back(std::move(command));
        size_.store(pending_.size(), std::memory_order_release);
    }
    pushed_.notify_one();
}

std::vector<Command> CommandQueue::drain() {
    std::vector<Command> drained;
    const std::lock_guard lock(mutex_);
    drained.swap(pending_);
    size_.store(0, std::memory_order_release);
    return drained;
}

bool CommandQueue::wait_for(std::chrono::nanoseconds timeout) {
    std::unique_lock lock(mutex_);
    pushed_.wait_for(lock, timeout, [this] { return !pending_.empty() || interrupted_; });
    interrupted_ = false;
    return !pending_.empty();
}

void CommandQueue::interrupt() {
    {
        const std::lock_guard lock(mutex_);
        interrupted_ = true;
    }
    pushed_.notify_all();
}

}  // namespace viper

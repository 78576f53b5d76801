#include "viewer/render_commands.hpp"

namespace viper::viewer {

void RenderQueue::push(RenderCommand command) {
    const std::lock_guard lock(mutex_);
    pending_.push_back(std::move(command));
}

std::vector<RenderCommand> RenderQueue::drain() {
    std::vector<RenderCommand> out;
    const std::lock_guard lock(mutex_);
    out.swap(pending_);
    return out;
}

}  // namespace viper::viewer

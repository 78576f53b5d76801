// progress.hpp — a generator's progress, passed on at most every kProgressInterval.
//
//   ProgressThrottle progress(options.progress, node.path(), count);  // count: 0 if not known yet
//   for (...) { place one; progress.update(placed); }
//   progress.finish(placed);
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "libcompute/simulators/scene/scene.hpp"

namespace viper::scene {

class ProgressThrottle {
  public:
    ProgressThrottle(const ProgressCallback& callback, std::string path, std::size_t requested)
        : callback_(callback),
          path_(std::move(path)),
          requested_(requested),
          last_(std::chrono::steady_clock::now()) {}

    void set_requested(std::size_t requested) { requested_ = requested; }

    // Cheap enough to call for every particle: it reads the clock every 1024 calls only.
    void update(std::size_t placed) {
        if (!callback_ || (++calls_ & 1023u) != 0) {
            return;
        }
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_).count() < kProgressInterval) {
            return;
        }
        last_ = now;
        report(placed);
    }
    void finish(std::size_t placed) {
        if (callback_) {
            report(placed, 1.0);
        }
    }

  private:
    void report(std::size_t placed, double fraction = -1) const {
        if (fraction < 0) {
            fraction = requested_ == 0
                           ? 1.0
                           : static_cast<double>(placed) / static_cast<double>(requested_);
        }
        callback_(GenerationProgress{path_, fraction, placed, requested_});
    }

    const ProgressCallback& callback_;
    std::string path_;
    std::size_t requested_;
    std::size_t calls_ = 0;
    std::chrono::steady_clock::time_point last_;
};

}  // namespace viper::scene

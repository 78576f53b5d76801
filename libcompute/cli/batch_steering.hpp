// batch_steering.hpp — steering a `viper run` (docs/steering.md, "Batch runs"):
//   --steer         phrases from stdin, applied between steps; a line "at step 120: <phrase>"
//                   waits for step 120; pause, start and step N hold and release the run
//   --record FILE   every applied command with its step (JSON lines; with --steer and frames,
//                   the default is the frame folder's commands.jsonl)
//   --replay FILE   the commands of a log at their steps: the steered run again, bit for bit
// The run loop asks next_stop() how far it may run and calls at_step() there.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "libcompute/runtime/simulator/simulator.hpp"

namespace viper::cli {

struct SteeringChoices {
    bool steer = false;
    std::string record;  // empty: none (or the default folder, see above)
    std::string replay;  // empty: none
};

class BatchSteering {
  public:
    // Error when the replay log cannot be read or was recorded on another scene (its hash
    // differs from `scene_hash`), or when the record file cannot be created.
    BatchSteering(Simulator& simulator, const SteeringChoices& choices,
                  const std::string& scene_hash, const std::string& default_record);
    ~BatchSteering();
    BatchSteering(const BatchSteering&) = delete;
    BatchSteering& operator=(const BatchSteering&) = delete;

    // What it reads and writes, for the run's first lines.
    std::string describe() const;
    // The step at which the loop must stop next (a timed phrase, a logged command, the end of a
    // `step N`), at most `limit`; with --steer also never more than a few steps ahead, so typed
    // phrases apply promptly.
    std::uint64_t next_stop(std::uint64_t step, std::uint64_t limit) const;
    // At `step`, between steps: submits what is due, prints the replies, and holds while the run
    // is paused. Returns false when the run is to end here (exit).
    bool at_step(std::uint64_t step);

  private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace viper::cli

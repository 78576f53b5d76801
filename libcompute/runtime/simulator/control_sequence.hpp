// control_sequence.hpp — the programmable list of named steps a simulator runs every iteration.
//
// Thesis §3.1: "applications can program the currently used simulator, in such that they can
// specify a fixed sequence of operations to be performed every iteration. These operations are
// represented by unique strings and mostly connected to encapsulated functions."
//
// A simulator registers its steps once; the application programs their order:
//
//   sequence.register_step("integrate", [this] { integrate(); });
//   sequence.register_step("collide", [this] { collide(); });
//   sequence.program({"collide", "integrate"});
//   sequence.run();  // collide, then integrate
//
// Not thread-safe: a Simulator uses its sequence only from its own thread (reprogramming at run
// time goes through the ProgramSequence command, applied between iterations).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace viper {

class ControlSequence {
  public:
    using Function = std::function<void()>;

    // Binds `name` to `function`. Throws viper::Error if the name is taken or empty, or the
    // function is empty.
    void register_step(std::string name, Function function);
    bool has_step(const std::string& name) const;
    // Registered names in alphabetical order.
    std::vector<std::string> registered_steps() const;

    // Replaces the program. An unknown name throws viper::Error naming it and listing the
    // registered steps; the previous program is then kept. A name may appear more than once.
    // Called from inside a running step, the new program takes effect on the next run().
    void program(std::vector<std::string> names);
    // The programmed names, in execution order.
    const std::vector<std::string>& steps() const;

    // Executes the programmed steps in order. An exception from a step is rethrown as a
    // viper::Error "control sequence step 'NAME': MESSAGE" with the original exception nested
    // (std::throw_with_nested), and the remaining steps of this run are skipped.
    void run();

  private:
    struct Program {
        std::vector<std::string> names;
        std::vector<const Function*> functions;  // into functions_; entries are never erased
    };
    std::map<std::string, Function, std::less<>> functions_;
    // Shared so that run() keeps the program it started with even if a step reprograms.
    std::shared_ptr<const Program> program_ = std::make_shared<const Program>();
};

}  // namespace viper

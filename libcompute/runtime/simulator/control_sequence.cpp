// control_sequence.cpp — named steps and their programmed order (thesis §3.1).
#include "libcompute/runtime/simulator/control_sequence.hpp"

#include <exception>
#include <utility>

#include "libcompute/runtime/data/names.hpp"
#include "libcompute/runtime/error.hpp"

namespace viper {

void ControlSequence::register_step(std::string name, Function function) {
    if (name.empty()) {
        throw Error("ControlSequence::register_step: the step name is empty");
    }
    if (!function) {
        throw Error("ControlSequence::register_step('" + name + "'): the function is empty");
    }
    if (functions_.contains(name)) {
        throw Error("ControlSequence::register_step: step '" + name + "' is already registered");
    }
    functions_.emplace(std::move(name), std::move(function));
}

bool ControlSequence::has_step(const std::string& name) const {
    return functions_.contains(name);
}

std::vector<std::string> ControlSequence::registered_steps() const {
    std::vector<std::string> names;
    names.reserve(functions_.size());
    for (const auto& entry : functions_) {
        names.push_back(entry.first);
    }
    return names;
}

void ControlSequence::program(std::vector<std::string> names) {
    auto next = std::make_shared<Program>();
    next->functions.reserve(names.size());
    for (const auto& name : names) {
        const auto found = functions_.find(name);
        if (found == functions_.end()) {
            throw Error("ControlSequence::program: unknown step '" + name +
                        "'; registered steps: " + join_names(registered_steps()));
        }
        next->functions.push_back(&found->second);
    }
    next->names = std::move(names);
    program_ = std::move(next);
}

const std::vector<std::string>& ControlSequence::steps() const {
    return program_->names;
}

void ControlSequence::run() {
    const std::shared_ptr<const Program> running = program_;
    for (std::size_t i = 0; i < running->functions.size(); ++i) {
        try {
            (*running->functions[i])();
        } catch (const std::exception& error) {
            std::throw_with_nested(
                Error("control sequence step '" + running->names[i] + "': " + error.what()));
        } catch (...) {
            std::throw_with_nested(
                Error("control sequence step '" + running->names[i] + "': unknown exception"));
        }
    }
}

}  // namespace viper

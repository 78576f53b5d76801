// fuzz_contract.hpp — what every harness treats as a finding (docs/building.md, "Fuzzing").
//
// A reader refuses bad input with viper::Error: that is the expected outcome. Any other
// exception is a finding: it is printed with its type and message, then the harness aborts so
// that libFuzzer saves the input and reports it (crashes, leaks, UB and timeouts it reports by
// itself).
#pragma once

#include <cxxabi.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <typeinfo>

#include "libcompute/runtime/error.hpp"

namespace viper::fuzz {

[[noreturn]] inline void report_unexpected(const char* type, const char* what) {
    int status = 0;
    const std::unique_ptr<char, decltype(&std::free)> readable(
        abi::__cxa_demangle(type, nullptr, nullptr, &status), &std::free);
    std::fprintf(stderr, "fuzz: FINDING: an exception other than viper::Error escaped: %s: %s\n",
                 status == 0 ? readable.get() : type, what);
    std::abort();
}

// Runs `read`; returns normally when it succeeds or throws viper::Error.
template <class Read>
void expect_success_or_error(Read&& read) {
    try {
        read();
    } catch (const viper::Error&) {
        // The expected refusal.
    } catch (const std::exception& e) {
        report_unexpected(typeid(e).name(), e.what());
    } catch (...) {
        const std::type_info* type = abi::__cxa_current_exception_type();
        report_unexpected(type != nullptr ? type->name() : "unknown", "(not a std::exception)");
    }
}

}  // namespace viper::fuzz

// viper — the command-line entry point. The subcommands register themselves (subcommands.hpp):
// run and info from libcompute/cli, view from viewer/cli when the viewer is built.
//
// Whatever goes wrong ends here as one line "viper: error: ..." and a non-zero exit status, never
// std::terminate: a command-line mistake exits with CLI11's code (after its message), anything
// thrown by a subcommand, on the main thread or carried over from the simulator's thread (which
// hands its failure to stop()), with 1.
#include <CLI/CLI.hpp>

#include <iostream>
#include <new>
#include <string>

#include "libcompute/cli/subcommands.hpp"
#include "libcompute/runtime/error.hpp"

namespace {

// "info, run, view".
std::string subcommand_names(CLI::App& app) {
    std::string names;
    for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; }))
        names += (names.empty() ? "" : ", ") + command->get_name();
    return names;
}

// CLI11 says only "A subcommand is required" for `viper bogus`; this names the word and the
// subcommands. Empty when `error` is not about the subcommand.
std::string subcommand_mistake(CLI::App& app, const CLI::ParseError& error) {
    if (!app.get_subcommands().empty())
        return {};  // a subcommand was recognised: the error is about its options
    const bool required = dynamic_cast<const CLI::RequiredError*>(&error) != nullptr;
    const bool extra = dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr;
    if (!required && !extra)
        return {};
    const auto words = app.remaining();
    const std::string hint =
        "; the subcommands are " + subcommand_names(app) + " (viper --help describes them)";
    if (words.empty())
        return "a subcommand is required" + hint;
    if (words.front().starts_with("-"))
        return "unknown option '" + words.front() + "' before the subcommand" + hint;
    return "unknown subcommand '" + words.front() + "'" + hint;
}

int fail(const std::string& message) {
    std::cerr << "viper: error: " << message << "\n";
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        CLI::App app{"viper — portable OpenCL kernels for interactive particle physics"};
        app.set_version_flag("--version", "viper 0.1.0");
        app.require_subcommand(1);
        // One form for every refusal (the subcommands copy it when they are added).
        app.failure_message([](const CLI::App* failed, const CLI::Error& error) {
            return "viper: error: " + CLI::FailureMessage::simple(failed, error);
        });
        viper::cli::add_subcommands(app);
        try {
            app.parse(argc, argv);
        } catch (const CLI::ParseError& error) {
            const std::string mistake = subcommand_mistake(app, error);
            if (mistake.empty())
                return app.exit(error);
            std::cerr << "viper: error: " << mistake << "\n";
            return error.get_exit_code();
        }
    } catch (const viper::Error& error) {
        return fail(error.what());
    } catch (const std::bad_alloc&) {
        return fail(
            "out of memory (std::bad_alloc): the scene or the requested output is "
            "larger than this machine holds");
    } catch (const std::exception& error) {
        return fail(error.what());
    } catch (...) {
        return fail("an exception of unknown type ended the command");
    }
    return 0;
}

// viper — the command-line entry point. The subcommands register themselves (subcommands.hpp):
// run and info from libcompute/cli, view from viewer/cli when the viewer is built.
#include <CLI/CLI.hpp>

#include <iostream>

#include "libcompute/cli/subcommands.hpp"
#include "libcompute/runtime/error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"viper — portable OpenCL kernels for interactive particle physics"};
    app.set_version_flag("--version", "viper 0.1.0");
    app.require_subcommand(1);
    viper::cli::add_subcommands(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error);
    } catch (const viper::Error& error) {
        std::cerr << "viper: error: " << error.what() << "\n";
        return 1;
    }
    return 0;
}

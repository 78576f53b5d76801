// viper — the command-line entry point. Sub-commands live in *_command.cpp files.
#include <CLI/CLI.hpp>

#include <iostream>

#include "libcompute/cli/commands.hpp"
#include "libcompute/runtime/error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"viper — portable OpenCL kernels for interactive particle physics"};
    app.set_version_flag("--version", "viper 0.1.0");
    app.require_subcommand(1);
    viper::cli::add_info_command(app);
    viper::cli::add_run_command(app);
#ifdef VIPER_HAS_VIEWER
    viper::cli::add_view_command(app);
#endif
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

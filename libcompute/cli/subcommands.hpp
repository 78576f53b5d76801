// subcommands.hpp — how the subcommands of the one `viper` command find it.
//
// Each subcommand lives with its layer: the compute ones (`run`, `info`) here in libcompute/cli,
// the ones that need a screen (`view`) in viewer/cli. Each registers itself with one object in
// its own .cpp, so the command's main() knows none of them and nothing here includes viewer/:
//
//   void add_run_command(CLI::App& app) { app.add_subcommand("run", ...); ... }
//   const Subcommand registered{20, add_run_command};
//
// The files are compiled into the `viper` executable itself (not a static library, whose unused
// objects the linker would drop with their registrations); see libcompute/cli/CMakeLists.txt.
#pragma once

namespace CLI {
class App;
}

namespace viper::cli {

struct Subcommand {
    using Add = void (*)(CLI::App& app);
    // `order` sorts the subcommands in --help (info 10, run 20, view 30).
    Subcommand(int order, Add add);
};

// Adds every registered subcommand to `app`, in their order.
void add_subcommands(CLI::App& app);

}  // namespace viper::cli

// commands.hpp — the sub-commands of `viper`, each registered on the CLI11 app by one function.
#pragma once

#include <CLI/CLI.hpp>

namespace viper::cli {

// `viper info [--device D]`: list OpenCL platforms and devices, run the self-check kernel.
void add_info_command(CLI::App& app);

// `viper run [scene.json] --steps N --device D --out DIR --format F --every K ...`: a DEM run.
void add_run_command(CLI::App& app);

// `viper view [scene.json] --frames N --screenshot out.png --size WxH --effects ...`: the viewer.
void add_view_command(CLI::App& app);

}  // namespace viper::cli

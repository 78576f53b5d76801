// `viper info`: what OpenCL sees on this machine, and whether the chosen device computes right.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "libcompute/cli/option_checks.hpp"
#include "libcompute/cli/subcommands.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/context.hpp"
#include "libcompute/runtime/opencl/self_check.hpp"

namespace viper::cli {

namespace {

struct InfoOptions {
    std::string device;
    std::size_t elements = 1 << 20;
};

void run_info(const InfoOptions& options) {
    const auto devices = list_devices();
    std::cout << "OpenCL devices:\n";
    for (std::size_t i = 0; i < devices.size(); ++i) {
        const auto& d = devices[i];
        std::cout << "  " << i << " (" << d.platform_index << ":" << d.device_index << ") "
                  << d.platform_name << " / " << d.name << " [" << to_string(d.kind) << "]\n";
    }
    ComputeContext context({.device = options.device, .profiling = false});
    std::cout << "\nselected device:\n" << describe(context.device()) << "\nself-check: ";
    const auto result = run_self_check(context, options.elements);
    std::cout << result.summary << "\n";
    if (!result.passed)
        throw Error("the self-check failed on " + context.device().name);
}

void add_info_command(CLI::App& app) {
    auto options = std::make_shared<InfoOptions>();
    auto* info =
        app.add_subcommand("info", "List OpenCL platforms and devices and run a self-check kernel");
    info->add_option("-d,--device", options->device,
                     "Device: index, platform:device, gpu, cpu or a name substring "
                     "(default: $VIPER_DEVICE, else the first GPU, else the first CPU)");
    info->add_option("--elements", options->elements, "Elements the self-check computes")
        ->check(count_in(1, std::uint64_t{1} << 26));
    info->callback([options] { run_info(*options); });
}

const Subcommand registered{10, add_info_command};

}  // namespace

}  // namespace viper::cli

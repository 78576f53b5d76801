// `viper run` on an SPH scene (docs/sph.md): the SphSimulator with progress, frames (vtp, csv:
// every attribute, so density and pressure open in ParaView), checkpoints and a summary.
#include <cmath>
#include <iostream>
#include <memory>

#include "libcompute/cli/run_support.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/output/checkpoint.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"

namespace viper::cli {

namespace {

void print_fluid(const DataSet& set) {
    const auto f = sph::fluid_parameters(set);
    const auto limits =
        sph::time_step_limits(f, 0, std::hypot(f.gravity[0], f.gravity[1], f.gravity[2]));
    std::fprintf(stderr,
                 "fluid: %zu particles, h = %.4g m, m = %.4g kg, rho0 = %.4g kg/m^3, %s, c0 = "
                 "%.4g m/s, mu = %.4g Pa s, sigma = %.4g N/m\n"
                 "time step: dt = %.4g s; limits at rest: CFL %.3g, viscous %.3g, walls %.3g s\n",
                 set.group(sph::kFluid).size(), f.smoothing_length, f.particle_mass, f.rest_density,
                 std::string(sph::to_string(f.equation_of_state)).c_str(), sph::speed_of_sound(f),
                 f.viscosity, f.surface_tension, f.dt, limits.cfl, limits.viscous, limits.wall);
}

void print_summary(const DataSet& set, const sph::SphSimulator& simulator, double seconds,
                   std::uint64_t steps_run) {
    const auto& fluid = set.group(sph::kFluid);
    const auto gravity = set.parameters().as<Float3>("gravity");
    double kinetic = 0, potential = 0, max_speed = 0, max_pressure = 0;
    double min_density = INFINITY, max_density = 0, sum_density = 0;
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        const auto v = fluid.attribute("velocity").at<Float3>(i);
        const double m = fluid.attribute("mass").at<float>(i);
        const double v2 = double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z;
        const auto x = dem::centre(fluid, i);
        kinetic += 0.5 * m * v2;
        potential -= m * (gravity.x * x[0] + gravity.y * x[1] + gravity.z * x[2]);
        max_speed = std::max(max_speed, std::sqrt(v2));
        const double rho = fluid.attribute("density").at<float>(i);
        min_density = std::min(min_density, rho);
        max_density = std::max(max_density, rho);
        sum_density += rho;
        max_pressure = std::max(max_pressure, double(fluid.attribute("pressure").at<float>(i)));
    }
    const auto& d = simulator.diagnostics();
    std::printf("summary after step %llu (t = %.6g s):\n",
                static_cast<unsigned long long>(simulator.steps()), simulator.time());
    std::printf("  particles            %zu\n", fluid.size());
    std::printf("  kinetic energy       %.6g J\n", kinetic);
    std::printf("  potential energy     %.6g J (gravity, relative to the origin)\n", potential);
    std::printf("  density              min %.6g, mean %.6g, max %.6g kg/m^3\n", min_density,
                fluid.size() ? sum_density / double(fluid.size()) : 0.0, max_density);
    std::printf("  max pressure         %.6g Pa\n", max_pressure);
    std::printf("  max velocity         %.6g m/s (peak over the run %.6g)\n", max_speed,
                d.peak_speed);
    std::printf(
        "  time step            dt %.4g s; at the last check: CFL %.3g, force %.3g, "
        "viscous %.3g, walls %.3g s; %llu of %llu checks over a limit\n",
        set.parameters().as<float>("dt"), d.last_limits.cfl, d.last_limits.force,
        d.last_limits.viscous, d.last_limits.wall,
        static_cast<unsigned long long>(d.checks_over_limit),
        static_cast<unsigned long long>(d.checks));
    std::printf("  outside the tank     %u particles\n", d.particles_outside);
    if (const auto* fast = simulator.fast_step_driver()) {
        const auto statistics = fast->statistics();
        std::printf(
            "  neighbour search     fast program: %llu cell sorts in %llu steps, %.1f "
            "candidates and %.1f neighbours within h per particle\n",
            static_cast<unsigned long long>(statistics.sorts),
            static_cast<unsigned long long>(statistics.steps), statistics.mean_candidates,
            statistics.mean_neighbours);
    } else {
        std::printf("  neighbour search     %s: %llu builds\n",
                    std::string(simulator.broadphase().name()).c_str(),
                    static_cast<unsigned long long>(simulator.neighbour_builds()));
    }
    if (seconds > 0 && steps_run > 0)
        std::printf("  throughput           %.0f steps/s, %.3g particle-steps/s (%.2f s)\n",
                    double(steps_run) / seconds, double(steps_run) * double(fluid.size()) / seconds,
                    seconds);
}

}  // namespace

void run_sph(const RunOptions& options, scene::Scene loaded) {
    DataSets data_sets = std::move(loaded.data_sets);
    sph::SphOptions sph_options;
    // The command line overrides the scene's "run.broadphase", which overrides the defaults.
    const auto broadphase = choose_broadphase(options, loaded, sph_options.broadphase);
    sph_options.broadphase = broadphase.method;
    sph_options.rebuild = broadphase.rebuild;
    sph_options.program = choose_sph_program(options, loaded);
    const output::CheckpointMeta resumed = restart_from_checkpoint(options, data_sets, "sph");
    if (!options.restart.empty())
        sph_options.prime_forces = false;  // the checkpoint holds ρ, p and F
    if (!options.quiet)
        print_fluid(data_sets.active());

    ComputeContext context({.device = options.device, .profiling = false});
    std::cerr << "device: " << context.device().name << " (" << context.device().platform_name
              << ")\n";
    sph::SphSimulator simulator(context, std::move(data_sets), sph_options);
    simulator.set_clock(resumed.step, resumed.time);

    const std::uint64_t steps = options.steps.value_or(loaded.run.steps.value_or(1000));
    const auto chosen_outputs = choose_outputs(options, loaded, sph::kFluid, "sph");
    const RunOutputs& outputs = chosen_outputs.outputs;
    if (outputs.writer && outputs.writer->format() != output::Format::Vtp &&
        outputs.writer->format() != output::Format::Csv)
        throw Error("frame format '" + std::string(output::to_string(outputs.writer->format())) +
                    "': SPH frames are written as vtp or csv (the lammps and xyz columns are "
                    "those of DEM spheres)");
    auto& set = simulator.data_sets().active();
    const double seconds =
        run_with_outputs(simulator, steps, outputs, set.group(sph::kFluid).size(), options.quiet);
    print_summary(set, simulator, seconds, steps);
}

}  // namespace viper::cli

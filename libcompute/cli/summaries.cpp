// The closing summaries of DEM and SPH runs; each simulator has its own measures, the frame of
// the summary (clock, output, throughput) is common.
#include "libcompute/cli/summaries.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"

namespace viper::cli {

namespace {

double squared(const Float3& v) {
    return double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z;
}

// m g·x summed, the potential energy of gravity relative to the origin.
double potential_energy(const ObjectGroup& group, const Float3& gravity) {
    const auto& mass = group.attribute("mass");
    double potential = 0;
    for (std::size_t i = 0; i < group.size(); ++i) {
        const auto x = dem::centre(group, i);
        potential -= mass.at<float>(i) * (gravity.x * x[0] + gravity.y * x[1] + gravity.z * x[2]);
    }
    return potential;
}

void print_dem_measures(const DataSet& set, const dem::DemSimulator& simulator) {
    const auto& spheres = set.group(dem::kSpheres);
    const auto& velocity = spheres.attribute("velocity");
    const auto& angular = spheres.attribute("angular_velocity");
    const auto& mass = spheres.attribute("mass");
    const auto& radius = spheres.attribute("radius");
    const auto& overlap = spheres.attribute("max_overlap");
    double kinetic = 0, rotational = 0, max_overlap = 0, max_speed = 0;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const double m = mass.at<float>(i);
        const double r = radius.at<float>(i);
        const double v2 = squared(velocity.at<Float3>(i));
        kinetic += 0.5 * m * v2;
        rotational += 0.5 * 0.4 * m * r * r * squared(angular.at<Float3>(i));
        max_overlap = std::max(max_overlap, double(overlap.at<float>(i)));
        max_speed = std::max(max_speed, std::sqrt(v2));
    }
    const double potential = potential_energy(spheres, set.parameters().as<Float3>("gravity"));
    std::printf("  spheres              %zu\n", spheres.size());
    std::printf("  kinetic energy       %.6g J (translational %.6g, rotational %.6g)\n",
                kinetic + rotational, kinetic, rotational);
    std::printf("  potential energy     %.6g J (gravity, relative to the origin)\n", potential);
    std::printf("  max overlap          %.4g %% of a radius\n", 100 * max_overlap);
    std::printf("  max velocity         %.6g m/s\n", max_speed);
    std::printf("  outside the domain   %u spheres\n", simulator.spheres_outside_domain());
    if (labsphere::sink_count(set) > 0) {
        std::printf("  captured in sinks   ");
        for (const auto count : labsphere::captured_counts(set))
            std::printf(" %u", count);
        std::printf(" (of %zu spheres)\n", spheres.size());
    }
    const auto& policy = simulator.rebuild_schedule().policy();
    std::printf("  neighbour search     %s, rebuild %s, offset %.3g r_max: %llu builds",
                std::string(simulator.broadphase().name()).c_str(),
                std::string(rebuild_rule_name(policy.rule)).c_str(), policy.offset_fraction,
                static_cast<unsigned long long>(simulator.neighbour_builds()));
    if (policy.rule == RebuildRule::fixed_skip)
        std::printf(", %llu late (v_max %.3g m/s exceeded)",
                    static_cast<unsigned long long>(simulator.rebuild_schedule().late_rebuilds()),
                    policy.max_speed);
    std::printf("\n");
}

void print_sph_measures(const DataSet& set, const sph::SphSimulator& simulator) {
    const auto& fluid = set.group(sph::kFluid);
    double kinetic = 0, max_speed = 0, max_pressure = 0;
    double min_density = INFINITY, max_density = 0, sum_density = 0;
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        const double m = fluid.attribute("mass").at<float>(i);
        const double v2 = squared(fluid.attribute("velocity").at<Float3>(i));
        kinetic += 0.5 * m * v2;
        max_speed = std::max(max_speed, std::sqrt(v2));
        const double rho = fluid.attribute("density").at<float>(i);
        min_density = std::min(min_density, rho);
        max_density = std::max(max_density, rho);
        sum_density += rho;
        max_pressure = std::max(max_pressure, double(fluid.attribute("pressure").at<float>(i)));
    }
    const double potential = potential_energy(fluid, set.parameters().as<Float3>("gravity"));
    const auto& d = simulator.diagnostics();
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
}

}  // namespace

void print_preamble(const DataSet& set, const std::string& simulator) {
    if (simulator != "sph")
        return;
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

void print_summary(const ParticleSimulator& simulator, const RunReport& report) {
    const DataSet& set = simulator.data_sets().active();
    std::printf("summary after step %llu (t = %.6g s):\n",
                static_cast<unsigned long long>(simulator.steps()), simulator.time());
    std::size_t particles = 0;
    if (const auto* dem = dynamic_cast<const dem::DemSimulator*>(&simulator)) {
        print_dem_measures(set, *dem);
        particles = set.group(dem::kSpheres).size();
    } else if (const auto* sph = dynamic_cast<const sph::SphSimulator*>(&simulator)) {
        print_sph_measures(set, *sph);
        particles = set.group(sph::kFluid).size();
    }
    std::printf("  output               %s\n", report.output.c_str());
    if (report.seconds > 0 && report.steps_run > 0)
        std::printf("  throughput           %.0f steps/s, %.3g particle-steps/s (%.2f s)\n",
                    double(report.steps_run) / report.seconds,
                    double(report.steps_run) * double(particles) / report.seconds, report.seconds);
}

}  // namespace viper::cli

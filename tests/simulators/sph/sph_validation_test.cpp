// Specification: the SPH model reproduces physics it must — a lattice at rest density, the
// hydrostatic pressure of a column at rest, conservation of linear momentum, and the collapse
// of a water column measured by Martin & Moyce (1952) — with the OpenCL simulator (readable
// program) and, where cheap, the CPU reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "libcompute/simulators/sph/sph_reference.hpp"
#include "libcompute/simulators/sph/sph_scenes.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"
#include "support/test_context.hpp"

namespace viper::sph {
namespace {

constexpr double kGravity = 9.81;

// The long validation runs use the fast program by default (viper run's, 5–6× the readable
// one); VIPER_SPH_PROGRAM=readable runs them on the readable program.
SphOptions chosen_program() {
    const char* chosen = std::getenv("VIPER_SPH_PROGRAM");
    SphOptions options;
    options.program = chosen ? chosen : "fast";
    return options;
}

// ---- rest density -------------------------------------------------------------------------

// docs/sph.md: with m = ρ0 s³ and h = 1.9 s, a particle inside a cubic lattice has ρ = ρ0
// within 1% (the lattice sum gives 0.9983 ρ0). 9³ particles: the centre one has all its
// neighbours (h < 2 s from it, 4 s to the block's face). The generators' fluids then scale m by
// 1/0.9983 so that the lattice is at ρ0 to float precision.
TEST(SphRestDensity, InteriorLatticeParticleIsWithinOnePercentOfRestDensity) {
    const double s = 0.01;
    DataSets sets;
    auto& set = sets.add("lattice");
    auto fluid = fluid_for_spacing(s, 10.0);
    EXPECT_NEAR(fluid.particle_mass * lattice_density_sum(kSmoothingRatio) / (s * s * s), 1000,
                1e-9);
    fluid.particle_mass = fluid.rest_density * s * s * s;  // the plain mass of the check
    fluid.gravity = {0, 0, 0};
    fluid.domain_min = {-1, -1, -1};
    fluid.domain_max = {1, 1, 1};
    make_sph_data_set(set, fluid);
    add_lattice_block(set, {0, 0, 0}, {9 * s, 9 * s, 9 * s}, s);
    const std::size_t centre = 4 + 9 * (4 + 9 * 4);

    auto reference = SphReference<double>::from(set);
    reference.evaluate_forces();
    EXPECT_NEAR(reference.densities()[centre] / fluid.rest_density, 1.0, 0.01);
    EXPECT_NEAR(reference.densities()[centre] / fluid.rest_density, 0.9983, 1e-4);  // the sum
    EXPECT_EQ(reference.neighbours()[centre].size(), 26u);

    SphSimulator simulator(testing::test_context(), std::move(sets));  // primes ρ on the device
    simulator.copy_to_host();
    const auto& device = simulator.data_sets().active().group(kFluid);
    EXPECT_NEAR(device.attribute("density").at<float>(centre) / fluid.rest_density, 1.0, 0.01);

    // The generators' mass: ρ = ρ0 to float rounding of the 27-term sum (~1e-6).
    DataSets calibrated_sets;
    auto& calibrated = calibrated_sets.add("calibrated lattice");
    auto calibrated_fluid = fluid_for_spacing(s, 10.0);
    calibrated_fluid.gravity = {0, 0, 0};
    calibrated_fluid.domain_min = {-1, -1, -1};
    calibrated_fluid.domain_max = {1, 1, 1};
    make_sph_data_set(calibrated, calibrated_fluid);
    add_lattice_block(calibrated, {0, 0, 0}, {9 * s, 9 * s, 9 * s}, s);
    auto calibrated_reference = SphReference<double>::from(calibrated);
    calibrated_reference.evaluate_forces();
    EXPECT_NEAR(calibrated_reference.densities()[centre] / calibrated_fluid.rest_density, 1.0,
                1e-6);
}

// ---- momentum -----------------------------------------------------------------------------

Double3 momentum_of(const ObjectGroup& fluid) {
    Double3 total{};
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        const auto v = fluid.attribute("velocity").at<Float3>(i);
        const double m = fluid.attribute("mass").at<float>(i);
        total[0] += m * v.x, total[1] += m * v.y, total[2] += m * v.z;
    }
    return total;
}

// A block of fluid with random velocities (zero total momentum up to rounding) in a closed box
// without gravity, far enough from the walls that none acts during the run: every force is
// internal, each pair's two contributions cancel bit for bit (docs/sph.md), so Σ m v changes only
// by the rounding of per-particle sums and kicks: ~1e-7 relative per step, random in sign. The
// bound 1e-5 of Σ m |v| is 100× the float precision of one step; a force that is not pairwise
// antisymmetric (e.g. p_i alone instead of p_i + p_j) breaks it by ~1e-2.
TEST(SphMomentum, IsConservedInAClosedBoxWithoutGravityToFloatPrecision) {
    const double s = 0.01;
    DataSets sets;
    auto& set = sets.add("closed box");
    auto fluid = fluid_for_spacing(s, 10.0, 1000, EquationOfState::IdealGas);
    fluid.gravity = {0, 0, 0};
    fluid.domain_min = {-0.2, -0.2, -0.2};
    fluid.domain_max = {0.32, 0.32, 0.32};
    fluid.clamp_negative_pressure = false;  // pressure acts both ways
    make_sph_data_set(set, fluid);
    add_lattice_block(set, {0, 0, 0}, {12 * s, 12 * s, 12 * s}, s);
    auto& velocity = set.group(kFluid).attribute("velocity");
    std::mt19937 random(3);
    std::uniform_real_distribution<float> component(-0.5f, 0.5f);
    for (std::size_t i = 0; i < velocity.size(); ++i)
        velocity.set(i, Float3{component(random), component(random), component(random)});
    // Compress the block a little so pressure forces are strong from the start.
    auto& position = set.group(kFluid).attribute("position");
    for (std::size_t i = 0; i < position.size(); ++i) {
        const auto x = position.at<Float3>(i);
        position.set(i, Float3{0.95f * x.x, 0.95f * x.y, 0.95f * x.z});
    }

    SphSimulator simulator(testing::test_context(), std::move(sets));
    simulator.copy_to_host();
    const auto& group = simulator.data_sets().active().group(kFluid);
    const Double3 before = momentum_of(group);
    double scale = 0;
    for (std::size_t i = 0; i < group.size(); ++i) {
        const auto v = group.attribute("velocity").at<Float3>(i);
        scale += group.attribute("mass").at<float>(i) * std::hypot(v.x, v.y, v.z);
    }
    simulator.run_iterations(300);
    simulator.copy_to_host();
    const Double3 after = momentum_of(group);
    for (int c = 0; c < 3; ++c)
        EXPECT_LT(std::abs(after[c] - before[c]) / scale, 1e-5) << "component " << c;
    // No particle came within the walls' range (else walls would have changed the momentum).
    for (std::size_t i = 0; i < group.size(); ++i) {
        const auto x = group.attribute("position").at<Float3>(i);
        ASSERT_GT(std::min({x.x, x.y, x.z}), -0.2 + fluid.wall_distance) << "particle " << i;
        ASSERT_LT(std::max({x.x, x.y, x.z}), 0.32 - fluid.wall_distance) << "particle " << i;
    }
    // The flow did something: kinetic energy changed by more than rounding.
    EXPECT_GT(simulator.diagnostics().max_acceleration, 1.0);
}

// ---- hydrostatic column -----------------------------------------------------------------

// A column H = 0.1 m (20 × 20 × 20 particles, the tank's walls touching it) settles to
// p = ρ0 g (H − y). Weakly compressible SPH rings: the free surface's missing neighbours start an
// acoustic oscillation whose pressure amplitude ρ0 c0 |v| is 40% of ρ0 g H at only 3 cm/s, and
// the fluid's viscosity damps it over seconds. So the test settles the column by dynamic relaxation
// (v ← 0.8 v every 10 steps for 0.2 s, ~15 acoustic periods; statics do not depend on how the state
// was reached), then runs it free for 0.05 s and reads the pressure averaged over that time and
// over horizontal layers two spacings thick (WCSPH has ±50% particle-to-particle pressure noise,
// and alternate lattice layers differ by ±3%),
// away from the side walls (2h), the floor (2h) and the surface (4h, where the surface's density
// deficit and clamped pressure reach). The bound 5% is the issue's; measured 0.6–1.3% (without
// the generators' pressure-gradient scale, docs/sph.md "Lattice spacing", 7–8%).
TEST(SphHydrostatic, ColumnSettlesToRhoGDepthWithinFivePercent) {
    DataSets sets;
    auto& set = sets.add("hydrostatic");
    HydrostaticSpec spec;
    spec.width = 0.1;
    build_hydrostatic_column(set, spec);
    const auto fluid = fluid_parameters(set);
    SphSimulator simulator(testing::test_context(), std::move(sets), chosen_program());
    const auto steps_of = [&](double seconds) {
        return static_cast<std::uint64_t>(seconds / fluid.dt);
    };
    for (std::uint64_t step = 0; step < steps_of(0.2); step += 10) {
        simulator.submit(commands::ModifyAttribute{kFluid, "velocity", Op::Mul, Value{0.8f}, {}});
        simulator.run_iterations(10);
    }
    const double h = fluid.smoothing_length;
    const double s = 2 * spec.spacing;  // layer thickness
    const auto layers = static_cast<std::size_t>(spec.height / s);
    std::vector<double> pressure_sum(layers, 0), expected_sum(layers, 0);
    std::vector<int> samples(layers, 0);
    const auto& group = simulator.data_sets().active().group(kFluid);
    for (int sample = 0; sample < 10; ++sample) {
        simulator.run_iterations(steps_of(0.005));
        simulator.copy_to_host();
        for (std::size_t i = 0; i < group.size(); ++i) {
            const auto x = dem::centre(group, i);
            if (x[0] < 2 * h || x[0] > spec.width - 2 * h || x[2] < 2 * h ||
                x[2] > spec.width - 2 * h)
                continue;
            if (x[1] < 2 * h || x[1] > spec.height - 4 * h)
                continue;
            const auto layer = std::min(static_cast<std::size_t>(x[1] / s), layers - 1);
            pressure_sum[layer] += group.attribute("pressure").at<float>(i);
            expected_sum[layer] += fluid.rest_density * kGravity * (spec.height - x[1]);
            ++samples[layer];
        }
    }
    int compared = 0;
    for (std::size_t layer = 0; layer < layers; ++layer) {
        if (samples[layer] < 200)
            continue;
        EXPECT_NEAR(pressure_sum[layer] / expected_sum[layer], 1.0, 0.05)
            << "layer at y = " << (layer + 0.5) * s << " (" << samples[layer] << " samples)";
        ++compared;
    }
    EXPECT_GE(compared, 3);
    EXPECT_TRUE(simulator.command_errors().empty());
    EXPECT_LT(simulator.diagnostics().max_speed, 0.1);  // at rest: free fall reaches √(2gH) = 1.4
}

// ---- dam break: Martin & Moyce (1952) ------------------------------------------------------

struct FrontPoint {
    double T, Z;
};

std::vector<FrontPoint> martin_moyce() {
    std::ifstream file(std::string(VIPER_TEST_DATA_DIR) + "/martin_moyce_1952_n2_2.csv");
    EXPECT_TRUE(file) << "tests/data/martin_moyce_1952_n2_2.csv";
    std::vector<FrontPoint> points;
    std::string line;
    while (std::getline(file, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 'T')
            continue;
        std::istringstream row(line);
        FrontPoint p{};
        char comma = 0;
        row >> p.T >> comma >> p.Z;
        points.push_back(p);
    }
    return points;
}

// Z of the simulated front at T, interpolated linearly between samples.
double front_at(const std::vector<FrontPoint>& simulated, double T) {
    for (std::size_t k = 1; k < simulated.size(); ++k)
        if (simulated[k].T >= T) {
            const auto& a = simulated[k - 1];
            const auto& b = simulated[k];
            return a.Z + (b.Z - a.Z) * (T - a.T) / (b.T - a.T);
        }
    return simulated.back().Z;
}

// The front Z = x/a of a column a = 0.1 m, 2a high (n² = 2), s = a/20 (4800 particles in a
// 6-particle-deep channel with frictionless side walls: the flow is two-dimensional, as in the
// experiment), against T = t √(2g/a). The front is the foremost particle's x plus s/2 (the
// fluid's edge, so Z = 1 at T = 0). The bound: within 10% for T ≤ 3 once the front has
// left the column (Z > 1.1, the first mark of the experiment). Writes the simulated curve to
// $VIPER_SPH_FRONT_CSV when set (docs/sph_dam_break.png is plotted from it).
TEST(SphDamBreak, FrontFollowsMartinAndMoyceWithinTenPercent) {
    DataSets sets;
    auto& set = sets.add("dam break");
    DamBreakSpec spec;
    build_dam_break(set, spec);
    const auto fluid = fluid_parameters(set);
    const double a = spec.column_width;
    const double time_unit = std::sqrt(a / (2 * kGravity));  // t = T · time_unit
    SphSimulator simulator(testing::test_context(), std::move(sets), chosen_program());
    const auto& group = simulator.data_sets().active().group(kFluid);

    std::vector<FrontPoint> simulated;
    const auto sample_every = static_cast<std::uint64_t>(0.05 * time_unit / fluid.dt) + 1;
    while (simulator.time() < 3.2 * time_unit) {
        simulator.copy_to_host();
        double front = 0;
        for (std::size_t i = 0; i < group.size(); ++i)
            front = std::max(front, dem::centre(group, i)[0]);
        simulated.push_back({simulator.time() / time_unit, (front + 0.5 * spec.spacing) / a});
        simulator.run_iterations(sample_every);
    }
    if (const char* path = std::getenv("VIPER_SPH_FRONT_CSV")) {
        std::ofstream out(path);
        out << "T,Z\n";
        for (const auto& p : simulated)
            out << p.T << ',' << p.Z << '\n';
    }
    EXPECT_NEAR(simulated.front().Z, 1.0, 1e-6);
    int compared = 0;
    for (const auto& experiment : martin_moyce()) {
        if (experiment.T > 3.0)
            continue;
        const double Z = front_at(simulated, experiment.T);
        EXPECT_NEAR(Z / experiment.Z, 1.0, 0.10)
            << "T = " << experiment.T << ": simulated Z = " << Z
            << ", experiment Z = " << experiment.Z;
        ++compared;
    }
    EXPECT_GE(compared, 12);
    EXPECT_EQ(simulator.diagnostics().particles_outside, 0u);
    const auto& d = simulator.diagnostics();
    EXPECT_EQ(d.checks_over_limit, 0u)
        << "of " << d.checks << " checks; last: max |v| " << d.max_speed << ", max |a| "
        << d.max_acceleration << ", limits cfl " << d.last_limits.cfl << " force "
        << d.last_limits.force << " viscous " << d.last_limits.viscous << " wall "
        << d.last_limits.wall << ", dt " << fluid.dt;
}

}  // namespace
}  // namespace viper::sph

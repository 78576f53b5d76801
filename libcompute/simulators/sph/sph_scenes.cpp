#include "libcompute/simulators/sph/sph_scenes.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "libcompute/runtime/error.hpp"

namespace viper::sph {

namespace {

constexpr double kGravity = 9.81;

double sound_speed_for(double given, double height) {
    return given > 0 ? given : 10 * std::sqrt(2 * kGravity * height);
}

FluidParameters fluid_in_tank(double spacing, double c0, EquationOfState eos, const Double3& min,
                              const Double3& max) {
    FluidParameters fluid = fluid_for_spacing(spacing, c0, 1000, eos);
    fluid.gravity = {0, -kGravity, 0};
    fluid.domain_min = min;
    fluid.domain_max = max;
    return fluid;
}

void require(bool condition, const char* message) {
    if (!condition)
        throw Error(message);
}

// Every derived parameter stored as float must be 0 or a normal float: a spacing of 1e-300
// would otherwise give a particle mass of 0 and a time step of 0, refused as if the user had
// set 'dt'.
void require_float_range(const FluidParameters& f) {
    const std::pair<const char*, double> derived[] = {{"smoothing_length", f.smoothing_length},
                                                      {"particle_mass", f.particle_mass},
                                                      {"dt", f.dt},
                                                      {"gas_constant", f.gas_constant},
                                                      {"tait_stiffness", f.tait_stiffness},
                                                      {"viscosity", f.viscosity},
                                                      {"surface_threshold", f.surface_threshold},
                                                      {"wall_distance", f.wall_distance},
                                                      {"wall_stiffness", f.wall_stiffness},
                                                      {"wall_damping", f.wall_damping}};
    for (const auto& [name, value] : derived)
        if (value != 0 && !(std::abs(value) >= FLT_MIN && std::abs(value) <= FLT_MAX))
            throw DerivedParameterError(name, value);
    for (const Double3* corner : {&f.domain_min, &f.domain_max})
        for (const double c : *corner)
            if (!(std::abs(c) <= FLT_MAX))
                throw DerivedParameterError("domain_max", c);
}

// The cells of add_lattice_block along an extent.
double lattice_cells(double extent, double spacing) {
    return extent > 0 ? std::floor(extent / spacing + 1e-9) : 0;
}

}  // namespace

namespace {
std::string short_text(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}
}  // namespace

DerivedParameterError::DerivedParameterError(std::string name, double v)
    : Error("the SPH parameter " + name + " = " + short_text(v) +
            ", outside the range of a 32-bit float (1.17549e-38 to 3.40282e+38)"),
      parameter(std::move(name)),
      value(v) {}

double dam_break_particles(const DamBreakSpec& s) {
    return lattice_cells(s.column_width, s.spacing) *
           lattice_cells(s.height_ratio * s.column_width, s.spacing) *
           lattice_cells(s.depth, s.spacing);
}

double hydrostatic_column_particles(const HydrostaticSpec& s) {
    const double columns = lattice_cells(s.width, s.spacing);
    return columns * columns * std::max(std::floor(s.height / s.spacing + 0.05), 0.0);
}

double drop_into_tank_particles(const DropSpec& s) {
    const double pool = lattice_cells(s.tank_width, s.spacing);
    const double drop = lattice_cells(s.drop_size, s.spacing);
    return pool * pool * lattice_cells(s.pool_depth, s.spacing) + drop * drop * drop;
}

std::size_t build_dam_break(DataSet& set, const DamBreakSpec& s) {
    require(s.column_width > 0 && s.height_ratio > 0 && s.depth > 0 && s.spacing > 0,
            "dam break: column_width, height_ratio, depth and spacing must be > 0");
    const double height = s.height_ratio * s.column_width;
    require(s.tank_length > s.column_width && s.tank_height > height,
            "dam break: the tank must be longer and higher than the column");
    auto fluid =
        fluid_in_tank(s.spacing, sound_speed_for(s.speed_of_sound, height), s.equation_of_state,
                      {0, 0, 0}, {s.tank_length, s.tank_height, s.depth});
    fluid.viscosity = artificial_viscosity(s.artificial_viscosity, fluid.rest_density,
                                           speed_of_sound(fluid), fluid.smoothing_length);
    fluid.dt =
        std::min(fluid.dt, time_step_limits(fluid, speed_of_sound(fluid) / 10, 9.81).smallest());
    require_float_range(fluid);
    make_sph_data_set(set, fluid);
    return add_lattice_block(set, {0, 0, 0}, {s.column_width, height, s.depth}, s.spacing);
}

std::size_t build_hydrostatic_column(DataSet& set, const HydrostaticSpec& s) {
    require(s.width > 0 && s.height > 0 && s.spacing > 0,
            "hydrostatic column: width, height and spacing must be > 0");
    const auto fluid =
        fluid_in_tank(s.spacing, sound_speed_for(s.speed_of_sound, s.height), s.equation_of_state,
                      {0, 0, 0}, {s.width, 2 * s.height, s.width});
    require_float_range(fluid);
    make_sph_data_set(set, fluid);
    // Layers from the surface down, each compressed to the density the EOS gives the
    // hydrostatic pressure at its depth, so the column starts near equilibrium (a lattice at ρ0
    // would fall by g H/c0² · H and ring for many sound crossings).
    const auto columns = static_cast<std::size_t>(std::floor(s.width / s.spacing + 1e-9));
    double y = s.height - 0.5 * s.spacing;
    std::size_t added = 0;
    while (y > 0.45 * s.spacing) {
        const double p = fluid.rest_density * kGravity * (s.height - y);
        const double ratio = fluid.equation_of_state == EquationOfState::Tait
                                 ? std::pow(1 + p / fluid.tait_stiffness, 1 / fluid.tait_exponent)
                                 : 1 + p / (fluid.gas_constant * fluid.rest_density);
        for (std::size_t k = 0; k < columns; ++k)
            for (std::size_t i = 0; i < columns; ++i) {
                add_particle(set,
                             {(double(i) + 0.5) * s.spacing, y, (double(k) + 0.5) * s.spacing});
                ++added;
            }
        y -= s.spacing / ratio;
    }
    return added;
}

std::size_t build_drop_into_tank(DataSet& set, const DropSpec& s) {
    require(s.tank_width > s.drop_size && s.tank_height > s.drop_height + s.drop_size &&
                s.drop_height > s.pool_depth && s.spacing > 0,
            "drop into tank: the drop must fit in the tank above the pool");
    const auto fluid =
        fluid_in_tank(s.spacing, sound_speed_for(s.speed_of_sound, s.drop_height + s.drop_size),
                      s.equation_of_state, {0, 0, 0}, {s.tank_width, s.tank_height, s.tank_width});
    require_float_range(fluid);
    make_sph_data_set(set, fluid);
    std::size_t n =
        add_lattice_block(set, {0, 0, 0}, {s.tank_width, s.pool_depth, s.tank_width}, s.spacing);
    const double x0 = 0.5 * (s.tank_width - s.drop_size);
    n += add_lattice_block(set, {x0, s.drop_height, x0},
                           {x0 + s.drop_size, s.drop_height + s.drop_size, x0 + s.drop_size},
                           s.spacing);
    return n;
}

}  // namespace viper::sph

// sph_scenes.hpp — generators of the SPH verification and demonstration scenes (docs/sph.md).
//
// All are quasi-2D or 3D boxes of fluid on a cubic lattice in a tank whose floor is y = 0
// (gravity −y). The fluid's parameters come from fluid_for_spacing with a speed of sound ten
// times the fastest expected flow, c0 = 10 √(2 g H) (density errors ~ (v/c0)² = 1%).
#pragma once

#include <cstddef>
#include <string>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/sph/sph_data.hpp"

namespace viper::sph {

// A parameter the generators derive (from the spacing and the speed of sound) that a 32-bit
// float, in which the data model stores it, cannot hold: the scene blames the key the user set.
class DerivedParameterError : public Error {
  public:
    DerivedParameterError(std::string parameter, double value);
    std::string parameter;
    double value;
};

// Martin & Moyce (1952): a column of width a and height n² a at the end x = 0 of a tank, the
// front Z = x/a against T = t √(2 g/a). `depth` across z; a thin depth with frictionless walls
// makes the flow two-dimensional as in the experiment's channel.
struct DamBreakSpec {
    double column_width = 0.1;  // a
    double height_ratio = 2;    // n²: column height = n² a
    double depth = 0.03;        // z extent of tank and column
    double tank_length = 0.5;   // x extent of the tank
    double tank_height = 0.3;   // y extent of the tank
    double spacing = 0.005;     // lattice spacing s (h = 1.9 s)
    double speed_of_sound = 0;  // 0: 10 √(2 g n² a)
    // α of artificial_viscosity. 0.2, not the general 0.05: the experiment's front starts late
    // (the gate is pulled in finite time, the floor is no-slip) and the free-slip walls here
    // make the simulated front lead it. Front at T = 1.19 against the experiment's 1.44:
    // α = 0.05: +13%, 0.1: +11%, 0.2: +8% (docs/sph.md, "Dam break").
    double artificial_viscosity = 0.2;
    EquationOfState equation_of_state = EquationOfState::Tait;
};
// Fills an empty data set; returns the number of particles.
std::size_t build_dam_break(DataSet& data_set, const DamBreakSpec& spec);
// The particles it would make, computed without allocating (for the memory check).
double dam_break_particles(const DamBreakSpec& spec);

// A column at rest of height H in a tank of its own footprint (walls touch the fluid): it
// settles to p = ρ0 g (H − y).
struct HydrostaticSpec {
    double width = 0.05;  // x and z extent
    double height = 0.1;  // H
    double spacing = 0.005;
    double speed_of_sound = 0;  // 0: 10 √(2 g H)
    EquationOfState equation_of_state = EquationOfState::Tait;
};
std::size_t build_hydrostatic_column(DataSet& data_set, const HydrostaticSpec& spec);
// Its particles at rest density: the layers' compression (ρ g H / K, about 1 % with the default
// c0) adds under 1 % more layers.
double hydrostatic_column_particles(const HydrostaticSpec& spec);

// A cube of fluid dropped from `drop_height` above a pool of depth `pool_depth`.
struct DropSpec {
    double tank_width = 0.2;  // x and z
    double tank_height = 0.3;
    double pool_depth = 0.06;
    double drop_size = 0.05;    // edge of the falling cube
    double drop_height = 0.12;  // of the cube's lower face above the floor
    double spacing = 0.005;
    double speed_of_sound = 0;  // 0: 10 √(2 g (drop_height + drop_size))
    EquationOfState equation_of_state = EquationOfState::Tait;
};
std::size_t build_drop_into_tank(DataSet& data_set, const DropSpec& spec);
double drop_into_tank_particles(const DropSpec& spec);

}  // namespace viper::sph

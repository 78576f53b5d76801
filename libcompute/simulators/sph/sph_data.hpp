// sph_data.hpp — builds SPH data sets with the layout of docs/sph.md.
//
// The one place that knows the SPH attribute and parameter names: scenes, tests, the CPU
// reference and the OpenCL simulator create and read fluids through these functions.
//
//   DataSet set("dam break");
//   sph::make_sph_data_set(set, sph::fluid_for_spacing(0.005, 20.0));
//   sph::add_lattice_block(set, {0, 0, 0}, {0.1, 0.2, 0.03}, 0.005);
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "kernels/common/viper_shared.h"
#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/particle/moving_boundary.hpp"

namespace viper::sph {

using dem::Double3;

inline constexpr const char* kFluid = "fluid";  // default particle group name

enum class EquationOfState : std::uint32_t {
    IdealGas = VP_SPH_IDEAL_GAS,  // p = k (ρ − ρ0), Müller et al. eq. 12
    Tait = VP_SPH_TAIT,           // p = B ((ρ/ρ0)^γ − 1), weakly compressible
};
// "ideal_gas" / "tait"; an unknown name throws Error naming both.
EquationOfState equation_of_state_from_string(std::string_view name);
std::string_view to_string(EquationOfState eos);

// The parameters of a fluid and its tank (docs/sph.md, "Data layout").
struct FluidParameters {
    double dt = 1e-4;
    Double3 gravity{0, -9.81, 0};
    // Newtons added to every particle's force (thesis §6.4 "push": like gravity, but a force,
    // so the acceleration is external_force / m).
    Double3 external_force{0, 0, 0};
    Double3 domain_min{0, 0, 0};  // the tank: penalty walls on its six faces
    Double3 domain_max{1, 1, 1};
    double particle_mass = 0.125;     // m
    double smoothing_length = 0.095;  // h
    double rest_density = 1000;       // ρ0
    EquationOfState equation_of_state = EquationOfState::Tait;
    double gas_constant = 400;      // k (m²/s²)
    double tait_stiffness = 57143;  // B (Pa)
    double tait_exponent = 7;       // γ
    bool clamp_negative_pressure = true;
    double viscosity = 9.5;          // μ (Pa·s); here an artificial viscosity (fluid_for_spacing)
    double surface_tension = 0;      // σ (0: off)
    double surface_threshold = 2.1;  // l: |n| (1/m) below which no surface force acts (0.2/h)
    double wall_distance = 0.025;    // d_w
    double wall_stiffness = 6.4e5;   // k_w (1/s²)
    double wall_damping = 800;       // c_w (1/s)
    // Multiplies ∇W_spiky in the pressure force: 1/lattice_gradient_sum for a lattice fluid, so
    // that the discrete gradient of a linear pressure field is exact on the lattice.
    double pressure_gradient_scale = 1;
};

// h/s of fluid_for_spacing: 26 neighbours at rest (docs/sph.md, "Lattice spacing and h").
inline constexpr double kSmoothingRatio = 1.9;
// Σ_j W_poly6(|x_j|) s³ over a cubic lattice of spacing s for h = ratio · s: the density of a
// lattice particle in units of m/s³ (0.9983 for h = 1.9 s).
double lattice_density_sum(double ratio);
// Σ_j s³ (x_j·e)² |∇W_spiky(x_j)|/|x_j| over the same lattice: the discrete first moment of the
// spiky gradient, 1 in the continuum, 0.9394 for h = 1.9 s (docs/sph.md).
double lattice_gradient_sum(double ratio);

// A fluid sampled on a cubic lattice of spacing s with speed of sound c0 (docs/sph.md):
// h = 1.9 s, m = ρ0 s³ / lattice_density_sum, so that the lattice is exactly at ρ0 (the 0.17%
// deficit of the plain m = ρ0 s³ would shift the pressure by −0.0017 ρ0 c0², a third of the
// hydrostatic pressure at the bottom of the generators' columns), k = c0², B = ρ0 c0²/γ,
// d_w = s/2, k_w = (c0/d_w)², c_w = c0/d_w,
// μ = α ρ0 c0 h / 10 (the 3D equivalent of Monaghan's artificial viscosity, α = 0.05), dt from
// time_step_limits with v_max = c0/10. The tank, gravity and the EOS are the caller's.
FluidParameters fluid_for_spacing(double spacing, double speed_of_sound, double rest_density = 1000,
                                  EquationOfState eos = EquationOfState::Tait);

// μ = α ρ0 c0 h / 10: Müller's viscosity acting as the artificial viscosity α of Monaghan's
// (3D equivalence ν = α c h/10); fluid_for_spacing uses α = 0.05.
double artificial_viscosity(double alpha, double rest_density, double speed_of_sound,
                            double smoothing_length);

// Speed of sound of the EOS at rest density: √k or √(γ B/ρ0).
double speed_of_sound(const FluidParameters& fluid);

// The time-step conditions of docs/sph.md for given peak speed and acceleration.
struct TimeStepLimits {
    double cfl = 0;      // 0.25 h/(c + v_max)
    double force = 0;    // 0.25 √(h/a_max)
    double viscous = 0;  // 0.125 h² ρ0/μ
    double wall = 0;     // 0.5/√k_w
    double smallest() const;
};
TimeStepLimits time_step_limits(const FluidParameters& fluid, double max_speed,
                                double max_acceleration);

// Adds the SPH parameters (the moving boundary's at rest among them) and an empty particle
// group named kFluid to `data_set`. Errors name the invalid field. Returns the data set for
// chaining.
DataSet& make_sph_data_set(DataSet& data_set, const FluidParameters& fluid);
ObjectGroup& add_fluid_group(DataSet& data_set, std::string name = kFluid);
// The fluid's parameters (a data set without external_force, made before it existed, has 0).
FluidParameters fluid_parameters(const DataSet& data_set);
// The device view of the parameters for `count` particles, the tank displaced by `boundary` and
// its walls moving with the boundary's velocity.
vp_sph_params device_parameters(const FluidParameters& fluid, std::uint32_t count,
                                const MovingBoundary& boundary = {});
// The tank's corners displaced by the boundary: domain + (offset + offset_low), summed in double
// (the device and the CPU reference round this sum once).
struct Tank {
    Double3 min, max;
};
Tank displaced_tank(const FluidParameters& fluid, const MovingBoundary& boundary);

// The rules of an SPH data set that was not built through make_sph_data_set and add_particle (a
// checkpoint): the parameters as make_sph_data_set checks them (and the moving boundary's,
// moving_boundary_problem), finite particle positions
// (hi + lo), velocities, forces, densities and pressures, mass and radius > 0. Error naming the
// data set, group, attribute, element and reason (dem::validate_dem_data_set's form).
void validate_sph_data_set(const DataSet& data_set, std::string_view fluid = kFluid);

// Appends one particle (mass and radius from the parameters); returns its index.
std::size_t add_particle(DataSet& data_set, const Double3& position, const Double3& velocity = {},
                         std::string_view group = kFluid);
// Fills the box [min, max] with particles on a cubic lattice of spacing s, the first at
// min + s/2 (so the block's faces lie half a spacing beyond the outer particles, as in a
// continuous fluid). Returns the number added.
std::size_t add_lattice_block(DataSet& data_set, const Double3& min, const Double3& max,
                              double spacing, const Double3& velocity = {},
                              std::string_view group = kFluid);

}  // namespace viper::sph

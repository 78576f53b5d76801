#include "libcompute/simulators/sph/sph_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/sph/smoothing_kernels_reference.hpp"

namespace viper::sph {

namespace {

constexpr BufferFlags kSim = BufferFlags::Simulation;
constexpr BufferFlags kSimViz = BufferFlags::Simulation | BufferFlags::Visualization;
constexpr double kArtificialViscosity = 0.05;  // α of fluid_for_spacing

Float3 to_float3(const Double3& v) {
    return Float3{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}
Double3 to_double3(const Float3& v) {
    return {double(v.x), double(v.y), double(v.z)};
}

void require_positive(double value, const char* field) {
    if (!(value > 0) || !std::isfinite(value))
        throw Error(std::string("SPH parameter '") + field + "' must be > 0 (got " +
                    std::to_string(value) + ")");
}
void require_non_negative(double value, const char* field) {
    if (!(value >= 0) || !std::isfinite(value))
        throw Error(std::string("SPH parameter '") + field + "' must be >= 0 (got " +
                    std::to_string(value) + ")");
}

void require_finite(const Double3& v, const char* field) {
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
        throw Error(std::string("SPH parameter '") + field + "' must be finite (got [" +
                    std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " +
                    std::to_string(v[2]) + "])");
}

void validate(const FluidParameters& f) {
    require_positive(f.dt, "dt");
    require_positive(f.particle_mass, "particle_mass");
    require_positive(f.smoothing_length, "smoothing_length");
    require_positive(f.rest_density, "rest_density");
    require_non_negative(f.gas_constant, "gas_constant");
    require_non_negative(f.tait_stiffness, "tait_stiffness");
    require_positive(f.tait_exponent, "tait_exponent");
    require_non_negative(f.viscosity, "viscosity");
    require_non_negative(f.surface_tension, "surface_tension");
    require_non_negative(f.surface_threshold, "surface_threshold");
    require_non_negative(f.wall_distance, "wall_distance");
    require_non_negative(f.wall_stiffness, "wall_stiffness");
    require_non_negative(f.wall_damping, "wall_damping");
    require_positive(f.pressure_gradient_scale, "pressure_gradient_scale");
    require_finite(f.gravity, "gravity");
    require_finite(f.external_force, "external_force");
    // The walls mirror the fluid across the nearer face (docs/sph.md, "Walls"): a tank narrower
    // than 2h would let one particle's neighbours see different faces.
    for (int axis = 0; axis < 3; ++axis)
        if (!(f.domain_max[axis] - f.domain_min[axis] >= 2 * f.smoothing_length))
            throw Error(
                "SPH parameters 'domain_min'/'domain_max': the tank must be at least 2 "
                "smoothing lengths (" +
                std::to_string(2 * f.smoothing_length) + ") wide on every axis");
}

}  // namespace

namespace {

// Σ over the points x_j of the cubic lattice of spacing 1 within the support h = ratio of
// term(x_j, |x_j|), with the kernels of the CPU reference (smoothing_kernels_reference.hpp).
template <class Term>
double lattice_sum(double ratio, Term term) {
    require_positive(ratio, "smoothing ratio");
    const int reach = static_cast<int>(std::ceil(ratio));
    double sum = 0;
    for (int k = -reach; k <= reach; ++k)
        for (int j = -reach; j <= reach; ++j)
            for (int i = -reach; i <= reach; ++i) {
                const double r = std::sqrt(double(i * i + j * j + k * k));
                if (r < ratio)
                    sum += term(j, r);
            }
    return sum;
}

}  // namespace

double lattice_density_sum(double ratio) {
    const reference::SmoothingKernels<double> kernels{ratio};
    return lattice_sum(ratio, [&](int, double r) { return kernels.poly6(r); });
}

double lattice_gradient_sum(double ratio) {
    const reference::SmoothingKernels<double> kernels{ratio};
    return lattice_sum(ratio, [&](int y, double r) {
        return r > 0 ? double(y * y) / r * -kernels.spiky_derivative(r) : 0.0;
    });
}

EquationOfState equation_of_state_from_string(std::string_view name) {
    if (name == "ideal_gas")
        return EquationOfState::IdealGas;
    if (name == "tait")
        return EquationOfState::Tait;
    throw Error("unknown equation of state '" + std::string(name) + "' (ideal_gas, tait)");
}

std::string_view to_string(EquationOfState eos) {
    return eos == EquationOfState::IdealGas ? "ideal_gas" : "tait";
}

double artificial_viscosity(double alpha, double rest_density, double c0, double h) {
    return alpha * rest_density * c0 * h / 10;
}

double speed_of_sound(const FluidParameters& f) {
    if (f.equation_of_state == EquationOfState::IdealGas)
        return std::sqrt(f.gas_constant);
    return std::sqrt(f.tait_exponent * f.tait_stiffness / f.rest_density);
}

double TimeStepLimits::smallest() const {
    return std::min({cfl, force, viscous, wall});
}

TimeStepLimits time_step_limits(const FluidParameters& f, double max_speed,
                                double max_acceleration) {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    const double h = f.smoothing_length;
    TimeStepLimits limits;
    limits.cfl = 0.25 * h / (speed_of_sound(f) + max_speed);
    limits.force = max_acceleration > 0 ? 0.25 * std::sqrt(h / max_acceleration) : kInfinity;
    limits.viscous = f.viscosity > 0 ? 0.125 * h * h * f.rest_density / f.viscosity : kInfinity;
    limits.wall = f.wall_stiffness > 0 ? 0.5 / std::sqrt(f.wall_stiffness) : kInfinity;
    return limits;
}

FluidParameters fluid_for_spacing(double spacing, double c0, double rest_density,
                                  EquationOfState eos) {
    require_positive(spacing, "spacing");
    require_positive(c0, "speed_of_sound");
    FluidParameters f;
    f.rest_density = rest_density;
    f.smoothing_length = kSmoothingRatio * spacing;
    f.particle_mass =
        rest_density * spacing * spacing * spacing / lattice_density_sum(kSmoothingRatio);
    f.pressure_gradient_scale = 1 / lattice_gradient_sum(kSmoothingRatio);
    f.equation_of_state = eos;
    f.gas_constant = c0 * c0;
    f.tait_stiffness = rest_density * c0 * c0 / f.tait_exponent;
    f.viscosity = artificial_viscosity(kArtificialViscosity, rest_density, c0, f.smoothing_length);
    f.wall_distance = spacing / 2;
    f.wall_stiffness = (c0 / f.wall_distance) * (c0 / f.wall_distance);
    f.wall_damping = c0 / f.wall_distance;
    // |n| is ~0 inside the fluid and ~1/h at a free surface (the colour field drops from 1 to
    // 0 over about h): a fifth of that separates them (Müller §4.4 uses a fixed l).
    f.surface_threshold = 0.2 / f.smoothing_length;
    f.dt = time_step_limits(f, c0 / 10, 9.81).smallest();
    return f;
}

DataSet& make_sph_data_set(DataSet& data_set, const FluidParameters& f) {
    validate(f);
    auto& p = data_set.parameters();
    p.add("dt", static_cast<float>(f.dt), kSim);
    p.add("gravity", to_float3(f.gravity), kSim);
    p.add("external_force", to_float3(f.external_force), kSim);
    p.add("domain_min", to_float3(f.domain_min), kSim);
    p.add("domain_max", to_float3(f.domain_max), kSim);
    p.add("particle_mass", static_cast<float>(f.particle_mass), kSim);
    p.add("smoothing_length", static_cast<float>(f.smoothing_length), kSim);
    p.add("rest_density", static_cast<float>(f.rest_density), kSim);
    p.add("equation_of_state", static_cast<std::uint32_t>(f.equation_of_state), kSim);
    p.add("gas_constant", static_cast<float>(f.gas_constant), kSim);
    p.add("tait_stiffness", static_cast<float>(f.tait_stiffness), kSim);
    p.add("tait_exponent", static_cast<float>(f.tait_exponent), kSim);
    p.add("clamp_negative_pressure", static_cast<std::uint32_t>(f.clamp_negative_pressure), kSim);
    p.add("viscosity", static_cast<float>(f.viscosity), kSim);
    p.add("surface_tension", static_cast<float>(f.surface_tension), kSim);
    p.add("surface_threshold", static_cast<float>(f.surface_threshold), kSim);
    p.add("wall_distance", static_cast<float>(f.wall_distance), kSim);
    p.add("wall_stiffness", static_cast<float>(f.wall_stiffness), kSim);
    p.add("wall_damping", static_cast<float>(f.wall_damping), kSim);
    p.add("pressure_gradient_scale", static_cast<float>(f.pressure_gradient_scale), kSim);
    add_moving_boundary_parameters(p);
    add_fluid_group(data_set);
    return data_set;
}

ObjectGroup& add_fluid_group(DataSet& data_set, std::string name) {
    // A particle added later with the group's defaults (steering, thesis §6.6) is the particle
    // add_particle makes: ρ0, m and h/2 from the parameters when the set has them.
    const auto& p = data_set.parameters();
    const auto parameter = [&p](const char* key, float fallback) {
        return p.has(key) && p.get(key).type() == ElementType::Float ? p.as<float>(key) : fallback;
    };
    auto& fluid = data_set.add_group(std::move(name), ObjectType::SphParticle);
    fluid.add_attribute("position", ElementType::Float3, Float3{}, kSimViz);
    fluid.add_attribute("position_low", ElementType::Float3, Float3{}, kSim);
    fluid.add_attribute("velocity", ElementType::Float3, Float3{}, kSimViz);
    fluid.add_attribute("force", ElementType::Float3, Float3{}, kSim);
    fluid.add_attribute("density", ElementType::Float, parameter("rest_density", 0.f), kSimViz);
    fluid.add_attribute("pressure", ElementType::Float, 0.f, kSimViz);
    fluid.add_attribute("mass", ElementType::Float, parameter("particle_mass", 1.f), kSim);
    fluid.add_attribute("radius", ElementType::Float, 0.5f * parameter("smoothing_length", 1.f),
                        kSimViz);
    dem::add_selection_attribute(fluid);
    fluid.share_mutex({"position", "position_low"});
    return fluid;
}

FluidParameters fluid_parameters(const DataSet& data_set) {
    const auto& p = data_set.parameters();
    FluidParameters f;
    f.dt = p.as<float>("dt");
    f.gravity = to_double3(p.as<Float3>("gravity"));
    if (p.has("external_force"))
        f.external_force = to_double3(p.as<Float3>("external_force"));
    f.domain_min = to_double3(p.as<Float3>("domain_min"));
    f.domain_max = to_double3(p.as<Float3>("domain_max"));
    f.particle_mass = p.as<float>("particle_mass");
    f.smoothing_length = p.as<float>("smoothing_length");
    f.rest_density = p.as<float>("rest_density");
    const auto eos = p.as<std::uint32_t>("equation_of_state");
    if (eos > VP_SPH_TAIT)
        throw Error("SPH parameter 'equation_of_state' must be 0 (ideal_gas) or 1 (tait), got " +
                    std::to_string(eos));
    f.equation_of_state = static_cast<EquationOfState>(eos);
    f.gas_constant = p.as<float>("gas_constant");
    f.tait_stiffness = p.as<float>("tait_stiffness");
    f.tait_exponent = p.as<float>("tait_exponent");
    f.clamp_negative_pressure = p.as<std::uint32_t>("clamp_negative_pressure") != 0;
    f.viscosity = p.as<float>("viscosity");
    f.surface_tension = p.as<float>("surface_tension");
    f.surface_threshold = p.as<float>("surface_threshold");
    f.wall_distance = p.as<float>("wall_distance");
    f.wall_stiffness = p.as<float>("wall_stiffness");
    f.wall_damping = p.as<float>("wall_damping");
    f.pressure_gradient_scale = p.as<float>("pressure_gradient_scale");
    return f;
}

Tank displaced_tank(const FluidParameters& f, const MovingBoundary& boundary) {
    const double offset[3] = {double(boundary.offset.x) + double(boundary.offset_low.x),
                              double(boundary.offset.y) + double(boundary.offset_low.y),
                              double(boundary.offset.z) + double(boundary.offset_low.z)};
    Tank tank;
    for (int c = 0; c < 3; ++c) {
        tank.min[c] = f.domain_min[c] + offset[c];
        tank.max[c] = f.domain_max[c] + offset[c];
    }
    return tank;
}

vp_sph_params device_parameters(const FluidParameters& f, std::uint32_t count,
                                const MovingBoundary& boundary) {
    vp_sph_params d{};
    const auto f4 = [](const Double3& v) {
        return vp_float4{
            {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), 0.f}};
    };
    // At rest (offset 0) the corners are the parameters' floats exactly: the same bits as a tank
    // that cannot move.
    const Tank tank = displaced_tank(f, boundary);
    d.gravity = f4(f.gravity);
    d.domain_min = f4(tank.min);
    d.domain_max = f4(tank.max);
    d.external_force = f4(f.external_force);
    d.boundary_velocity = f4(to_double3(boundary.velocity));
    d.dt = static_cast<float>(f.dt);
    d.half_dt = 0.5f * d.dt;
    d.mass = static_cast<float>(f.particle_mass);
    d.smoothing_length = static_cast<float>(f.smoothing_length);
    d.rest_density = static_cast<float>(f.rest_density);
    d.gas_constant = static_cast<float>(f.gas_constant);
    d.tait_stiffness = static_cast<float>(f.tait_stiffness);
    d.tait_exponent = static_cast<float>(f.tait_exponent);
    d.viscosity = static_cast<float>(f.viscosity);
    d.surface_tension = static_cast<float>(f.surface_tension);
    d.surface_threshold = static_cast<float>(f.surface_threshold);
    d.wall_distance = static_cast<float>(f.wall_distance);
    d.wall_stiffness = static_cast<float>(f.wall_stiffness);
    d.wall_damping = static_cast<float>(f.wall_damping);
    d.pressure_gradient_scale = static_cast<float>(f.pressure_gradient_scale);
    d.equation_of_state = static_cast<vp_uint>(f.equation_of_state);
    d.clamp_negative_pressure = f.clamp_negative_pressure ? 1u : 0u;
    d.particle_count = count;
    return d;
}

std::size_t add_particle(DataSet& data_set, const Double3& position, const Double3& velocity,
                         std::string_view group_name) {
    auto& fluid = data_set.group(group_name);
    for (const double v : position)
        if (!std::isfinite(v))
            throw Error("group '" + std::string(group_name) + "': particle " +
                        std::to_string(fluid.size()) + ": position must be finite");
    const auto& p = data_set.parameters();
    const auto index = fluid.add_objects(1);
    Float3 hi, lo;
    float* hi_parts[3] = {&hi.x, &hi.y, &hi.z};
    float* lo_parts[3] = {&lo.x, &lo.y, &lo.z};
    for (int c = 0; c < 3; ++c) {
        const auto [h, l] = dem::split(position[c]);
        *hi_parts[c] = h;
        *lo_parts[c] = l;
    }
    fluid.attribute("position").set(index, hi);
    fluid.attribute("position_low").set(index, lo);
    fluid.attribute("velocity").set(index, to_float3(velocity));
    fluid.attribute("density").set(index, p.as<float>("rest_density"));
    fluid.attribute("mass").set(index, p.as<float>("particle_mass"));
    fluid.attribute("radius").set(index, 0.5f * p.as<float>("smoothing_length"));
    return index;
}

std::size_t add_lattice_block(DataSet& data_set, const Double3& min, const Double3& max,
                              double spacing, const Double3& velocity, std::string_view group) {
    require_positive(spacing, "spacing");
    std::size_t counts[3];
    for (int axis = 0; axis < 3; ++axis) {
        const double extent = max[axis] - min[axis];
        counts[axis] =
            extent > 0 ? static_cast<std::size_t>(std::floor(extent / spacing + 1e-9)) : 0;
    }
    std::size_t added = 0;
    for (std::size_t k = 0; k < counts[2]; ++k)
        for (std::size_t j = 0; j < counts[1]; ++j)
            for (std::size_t i = 0; i < counts[0]; ++i) {
                const Double3 x{min[0] + (double(i) + 0.5) * spacing,
                                min[1] + (double(j) + 0.5) * spacing,
                                min[2] + (double(k) + 0.5) * spacing};
                add_particle(data_set, x, velocity, group);
                ++added;
            }
    return added;
}

void validate_sph_data_set(const DataSet& set, std::string_view fluid_name) {
    const std::string where = "data set '" + set.name() + "', ";
    try {
        validate(fluid_parameters(set));  // the rules of make_sph_data_set
    } catch (const Error& error) {
        throw Error(where + "parameters: " + error.what());
    }
    if (const auto problem = moving_boundary_problem(set.parameters()); !problem.parameter.empty())
        throw Error(where + "parameters: SPH parameter '" + problem.parameter + "' " +
                    problem.problem);
    const auto& fluid = set.group(fluid_name);
    const auto fail = [&](const char* attribute, std::size_t i, const std::string& problem) {
        throw Error(where + "group '" + fluid.name() + "', attribute '" + attribute +
                    "', element " + std::to_string(i) + ": " + problem);
    };
    for (std::size_t i = 0; i < fluid.size(); ++i) {
        const Double3 x = dem::centre(fluid, i);
        if (const auto problem = dem::finite_problem(x); !problem.empty())
            fail("position", i, problem + " (position + position_low)");
        for (const char* attribute : {"velocity", "force"}) {
            const auto v = fluid.attribute(attribute).at<Float3>(i);
            const double components[] = {v.x, v.y, v.z};
            if (const auto problem = dem::finite_problem(components); !problem.empty())
                fail(attribute, i, problem);
        }
        for (const char* attribute : {"density", "pressure"}) {
            const double value = fluid.attribute(attribute).at<float>(i);
            if (const auto problem = dem::finite_problem({&value, 1}); !problem.empty())
                fail(attribute, i, problem);
        }
        for (const char* attribute : {"mass", "radius"})
            if (const auto problem = dem::positive_problem(fluid.attribute(attribute).at<float>(i));
                !problem.empty())
                fail(attribute, i, problem);
    }
}

}  // namespace viper::sph

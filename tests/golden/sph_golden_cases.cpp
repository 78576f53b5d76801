#include "golden/sph_golden_cases.hpp"

#include "libcompute/simulators/sph/sph_scenes.hpp"

namespace viper::golden {

namespace {

// 4 × 8 × 4 = 128 particles collapsing in a 0.06 × 0.05 × 0.02 m tank: pressure, viscosity,
// the mirrored walls on every face and the penalty walls all act within 100 steps.
DataSet small_dam_break(const char* name, sph::EquationOfState eos, float surface_tension) {
    DataSet set(name);
    sph::DamBreakSpec spec;
    spec.column_width = 0.02;
    spec.depth = 0.02;
    spec.tank_length = 0.06;
    spec.tank_height = 0.05;
    spec.equation_of_state = eos;
    sph::build_dam_break(set, spec);
    set.parameters().set("surface_tension", Value{surface_tension});
    return set;
}

DataSet tait() {
    return small_dam_break("sph_dam_break_small", sph::EquationOfState::Tait, 0.f);
}
// The ideal-gas law and surface tension.
DataSet ideal_gas_with_surface_tension() {
    return small_dam_break("sph_dam_break_surface", sph::EquationOfState::IdealGas, 0.0728f);
}

}  // namespace

const std::vector<Case>& sph_cases() {
    static const std::vector<Case> list = {
        {"sph_dam_break_small", 100, 25, &tait},
        {"sph_dam_break_surface", 100, 25, &ideal_gas_with_surface_tension},
    };
    return list;
}

Frame sph_frame_of(const sph::SphReference<double>& reference, int step) {
    Frame frame{step, {}};
    const double m = reference.fluid().particle_mass;
    for (std::size_t i = 0; i < reference.size(); ++i) {
        for (int k = 0; k < 3; ++k)
            frame.values.push_back(reference.centres()[i][k]);
        for (int k = 0; k < 3; ++k)
            frame.values.push_back(reference.velocities()[i][k]);
        for (int k = 0; k < 3; ++k)
            frame.values.push_back(reference.forces()[i][k] / m);
    }
    return frame;
}

}  // namespace viper::golden

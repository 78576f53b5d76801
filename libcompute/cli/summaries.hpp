// summaries.hpp — what `viper run` prints about a particle simulation before and after it runs.
#pragma once

#include <cstdint>
#include <string>

#include "libcompute/simulators/particle/particle_simulator.hpp"

namespace viper::cli {

// Before the run (stderr): SPH's fluid parameters and time-step limits; nothing for DEM, whose
// scene summary says it all.
void print_preamble(const DataSet& set, const std::string& simulator);

// After the run (stdout), from the host copy of the active data set: energies, extremes, the
// guards' findings, the neighbour search, where the output went and the throughput.
struct RunReport {
    double seconds = 0;
    std::uint64_t steps_run = 0;
    std::string output;  // "11 frames in output/ (ParaView: output/default.pvd)"
};
void print_summary(const ParticleSimulator& simulator, const RunReport& report);

}  // namespace viper::cli

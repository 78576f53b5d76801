// sph_golden_cases.hpp — the SPH golden trajectories (README.md): a small dam break computed by
// the double CPU reference (libcompute/simulators/sph/sph_reference.hpp).
//
// Same file format as the DEM cases (golden_cases.hpp), nine values per particle:
// x y z, vx vy vz, and the acceleration F/m (ax ay az) in place of DEM's angular velocity.
#pragma once

#include <vector>

#include "golden/golden_cases.hpp"
#include "libcompute/simulators/sph/sph_reference.hpp"

namespace viper::golden {

const std::vector<Case>& sph_cases();

// The frame of the reference's state after `step` steps.
Frame sph_frame_of(const sph::SphReference<double>& reference, int step);

}  // namespace viper::golden

// make_golden — regenerates tests/golden/*.golden and checksums.txt from the double CPU
// reference. A deliberate act, never part of a test run (tests/golden/README.md):
//
//   cmake --build build/release --target make_golden && build/release/bin/make_golden tests/golden
#include <cstdio>
#include <fstream>

#include "golden/golden_cases.hpp"
#include "golden/sph_golden_cases.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_reference.hpp"
#include "libcompute/simulators/labsphere/labsphere_reference.hpp"

namespace viper::golden {
namespace {

Frame frame_of(const dem::ReferenceSystem<double>& system, int step) {
    Frame frame{step, {}};
    for (std::size_t i = 0; i < system.size(); ++i) {
        const auto c = system.centre(i);
        for (const auto* v : {&c, &system.velocity[i], &system.angular_velocity[i]})
            for (int k = 0; k < 3; ++k)
                frame.values.push_back((*v)[k]);
    }
    return frame;
}

int generate(const std::filesystem::path& directory) {
    std::ofstream checksums(directory / "checksums.txt");
    for (const auto& c : cases()) {
        const DataSet data_set = c.build();
        auto system = dem::load_reference<double>(data_set);
        // Without LabSphere objects these are dem::prime and dem::step (docs/labsphere.md).
        auto objects = labsphere::load_labsphere<double>(data_set);
        labsphere::prime(system, objects);
        Trajectory trajectory{c.name, system.size(), {}};
        trajectory.frames.push_back(frame_of(system, 0));
        for (int step = 1; step <= c.steps; ++step) {
            labsphere::step(system, objects);
            if (step % c.every == 0)
                trajectory.frames.push_back(frame_of(system, step));
        }
        write_golden(directory, trajectory, checksums);
    }
    for (const auto& c : sph_cases()) {  // SPH: x, v and F/m per particle
        auto reference = sph::SphReference<double>::from(c.build());
        reference.evaluate_forces();
        Trajectory trajectory{c.name, reference.size(), {}};
        trajectory.frames.push_back(sph_frame_of(reference, 0));
        for (int step = 1; step <= c.steps; ++step) {
            reference.step();
            if (step % c.every == 0)
                trajectory.frames.push_back(sph_frame_of(reference, step));
        }
        write_golden(directory, trajectory, checksums);
    }
    return 0;
}

}  // namespace
}  // namespace viper::golden

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_golden <tests/golden directory>\n");
        return 2;
    }
    try {
        return viper::golden::generate(argv[1]);
    } catch (const viper::Error& error) {
        std::fprintf(stderr, "make_golden: %s\n", error.what());
        return 1;
    }
}

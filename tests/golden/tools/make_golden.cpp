// make_golden — regenerates tests/golden/*.golden and checksums.txt from the double CPU
// reference. A deliberate act, never part of a test run (tests/golden/README.md):
//
//   cmake --build build/release --target make_golden && build/release/bin/make_golden tests/golden
#include <cstdio>
#include <fstream>

#include "golden/golden_cases.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_reference.hpp"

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
        dem::prime(system);
        Trajectory trajectory{c.name, system.size(), {}};
        trajectory.frames.push_back(frame_of(system, 0));
        for (int step = 1; step <= c.steps; ++step) {
            dem::step(system);
            if (step % c.every == 0)
                trajectory.frames.push_back(frame_of(system, step));
        }
        const auto text = format_trajectory(trajectory);
        const auto file = c.name + ".golden";
        std::ofstream(directory / file, std::ios::binary) << text;
        checksums << checksum(text) << "  " << file << "\n";
        std::printf("%s: %zu spheres, %zu frames, %zu bytes\n", file.c_str(), system.size(),
                    trajectory.frames.size(), text.size());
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

// golden_cases.hpp — the golden-trajectory cases: which scene, how many steps, which frames.
//
// Shared by the generator (tools/make_golden.cpp, run by hand) and the test (golden_test.cpp,
// run by CI), so both build exactly the same scenes. Changing a case means regenerating its
// file (README.md); the checksums make an accidental edit of a file fail loudly.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"

namespace viper::golden {

inline constexpr int kFormatVersion = 1;

struct Case {
    std::string name;  // file tests/golden/<name>.golden
    int steps = 100;   // ≤ 100: the float error bounds hold without chaotic growth
    int every = 25;    // a frame every `every` steps, and at step 0
    DataSet (*build)();
};

const std::vector<Case>& cases();

// One frame: the state of every sphere after `step` steps.
struct Frame {
    int step = 0;
    std::vector<double> values;  // per sphere: x y z vx vy vz wx wy wz
};
inline constexpr int kValuesPerSphere = 9;

struct Trajectory {
    std::string name;
    std::size_t spheres = 0;
    std::vector<Frame> frames;
};

// Text format, one number per field with 17 significant digits (exact for doubles).
std::string format_trajectory(const Trajectory& trajectory);
Trajectory parse_trajectory(const std::string& text, const std::string& source);

// FNV-1a 64 of a file's bytes, as 16 hex digits (checksums.txt: "<hash>  <file>").
std::string checksum(const std::string& bytes);
std::string read_file(const std::filesystem::path& path);
// checksums.txt of `directory`: file name → hash.
std::map<std::string, std::string> recorded_checksums(const std::filesystem::path& directory);
// Writes <directory>/<name>.golden and appends its line to `checksums` (make_golden).
void write_golden(const std::filesystem::path& directory, const Trajectory& trajectory,
                  std::ostream& checksums);

}  // namespace viper::golden

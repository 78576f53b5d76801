#include "golden/golden_cases.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/labsphere/labsphere_scene.hpp"
#include "simulators/dem/dem_scenarios.hpp"

namespace viper::golden {

namespace {

DataSet random_at_origin() {
    dem::scenarios::SceneOptions o;
    o.count = 200;
    o.seed = 11;
    return dem::scenarios::random_scene(o);
}

DataSet dense_lattice_at_1000() {
    dem::scenarios::SceneOptions o;
    o.count = 256;
    o.seed = 12;
    o.offset = {1000, 0, -1000};
    return dem::scenarios::dense_lattice_scene(o);
}

DataSet walls_polydisperse_at_1000() {
    dem::scenarios::SceneOptions o;
    o.count = 200;
    o.seed = 13;
    o.offset = {1000, 1000, 0};
    o.radius_ratio = 2;
    return dem::scenarios::wall_contact_scene(o);
}

// The LabSphere maze (docs/labsphere.md, seed 7: 19 wedges, 2 sinks, the double sphere) with
// its 3 players thrown at the southern cap and the meridian walls of the start cell, so wedge,
// boundary and sphere contacts all act within the 100 steps.
DataSet labsphere_maze() {
    const auto maze = labsphere::generate_maze({.seed = 7});
    DataSet set("labsphere_maze");
    dem::StepParameters parameters;
    parameters.dt = maze.settings.dt;
    parameters.gravity = {0, -maze.settings.gravity, 0};
    dem::make_dem_data_set(set, parameters);
    dem::add_material(set, maze.settings.material);
    labsphere::add_maze(set, maze);
    auto& spheres = set.group(dem::kSpheres);
    const double latitude = -46 * std::numbers::pi / 180;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const double longitude = (12 + 18 * double(i)) * std::numbers::pi / 180;
        const double shell = i % 2 ? 3.7 : 3.3;
        const double out[3] = {std::cos(latitude) * std::cos(longitude), std::sin(latitude),
                               std::cos(latitude) * std::sin(longitude)};
        const double south[3] = {std::sin(latitude) * std::cos(longitude), -std::cos(latitude),
                                 std::sin(latitude) * std::sin(longitude)};
        Float3 x{}, v{};
        float* xs[3] = {&x.x, &x.y, &x.z};
        float* vs[3] = {&v.x, &v.y, &v.z};
        for (int c = 0; c < 3; ++c) {
            *xs[c] = static_cast<float>(shell * out[c]);
            *vs[c] = static_cast<float>(4 * south[c] + (i % 2 ? 2 : -2) * out[c]);
        }
        spheres.attribute("position").set(i, x);
        spheres.attribute("position_low").set(i, Float3{});
        spheres.attribute("velocity").set(i, v);
    }
    return set;
}

}  // namespace

const std::vector<Case>& cases() {
    static const std::vector<Case> all = {
        {"random_origin", 100, 25, random_at_origin},
        {"dense_lattice_1000", 100, 25, dense_lattice_at_1000},
        {"walls_polydisperse_1000", 100, 25, walls_polydisperse_at_1000},
        {"labsphere_maze", 100, 25, labsphere_maze},
    };
    return all;
}

std::string format_trajectory(const Trajectory& t) {
    std::ostringstream out;
    out << "# viper golden trajectory (tests/golden/README.md)\n"
        << "version " << kFormatVersion << "\nname " << t.name << "\nspheres " << t.spheres
        << "\nframes " << t.frames.size() << "\n";
    char number[32];
    for (const auto& frame : t.frames) {
        out << "frame " << frame.step << "\n";
        for (std::size_t i = 0; i < t.spheres; ++i) {
            for (int k = 0; k < kValuesPerSphere; ++k) {
                std::snprintf(number, sizeof(number), "%.17g",
                              frame.values[i * kValuesPerSphere + std::size_t(k)]);
                out << (k ? " " : "") << number;
            }
            out << "\n";
        }
    }
    return out.str();
}

Trajectory parse_trajectory(const std::string& text, const std::string& source) {
    std::istringstream in(text);
    std::string line, key;
    auto fail = [&](const std::string& why) -> Trajectory { throw Error(source + ": " + why); };
    std::getline(in, line);  // comment
    int version = 0;
    std::size_t frames = 0;
    Trajectory t;
    if (!(in >> key >> version) || key != "version" || version != kFormatVersion)
        return fail("not a version " + std::to_string(kFormatVersion) + " golden trajectory");
    if (!(in >> key >> t.name) || key != "name")
        return fail("missing 'name'");
    if (!(in >> key >> t.spheres) || key != "spheres")
        return fail("missing 'spheres'");
    if (!(in >> key >> frames) || key != "frames")
        return fail("missing 'frames'");
    for (std::size_t f = 0; f < frames; ++f) {
        Frame frame;
        if (!(in >> key >> frame.step) || key != "frame")
            return fail("frame " + std::to_string(f) + ": missing header");
        frame.values.resize(t.spheres * kValuesPerSphere);
        for (auto& value : frame.values)
            if (!(in >> value))
                return fail("frame " + std::to_string(f) + ": truncated");
        t.frames.push_back(std::move(frame));
    }
    return t;
}

std::string checksum(const std::string& bytes) {
    std::uint64_t hash = 1469598103934665603ull;
    for (const char c : bytes) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 1099511628211ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
    return hex;
}

std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path.string() + ": cannot be read");
    std::ostringstream content;
    content << in.rdbuf();
    return content.str();
}

std::map<std::string, std::string> recorded_checksums(const std::filesystem::path& directory) {
    std::map<std::string, std::string> result;
    std::istringstream in(read_file(directory / "checksums.txt"));
    std::string hash, file;
    while (in >> hash >> file)
        result[file] = hash;
    return result;
}

void write_golden(const std::filesystem::path& directory, const Trajectory& trajectory,
                  std::ostream& checksums) {
    const auto text = format_trajectory(trajectory);
    const auto file = trajectory.name + ".golden";
    std::ofstream(directory / file, std::ios::binary) << text;
    checksums << checksum(text) << "  " << file << "\n";
    std::printf("%s: %zu objects, %zu frames, %zu bytes\n", file.c_str(), trajectory.spheres,
                trajectory.frames.size(), text.size());
}

}  // namespace viper::golden

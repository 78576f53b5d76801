// output_test_support.hpp — a small DEM data set and file helpers for the output tests.
#pragma once

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "libcompute/simulators/dem/dem_data.hpp"

namespace viper::output::test {

// A fresh, empty directory under the system's temporary folder, removed on destruction.
class TemporaryDirectory {
  public:
    explicit TemporaryDirectory(const std::string& name)
        : path_(std::filesystem::temp_directory_path() / ("viper_output_test_" + name)) {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TemporaryDirectory() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  private:
    std::filesystem::path path_;
};

inline std::string read_text(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream content;
    content << file.rdbuf();
    return content.str();
}

inline std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(text);
    while (std::getline(in, part, separator)) {
        parts.push_back(part);
    }
    return parts;
}

inline std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> result;
    std::istringstream in(line);
    for (std::string word; in >> word;) {
        result.push_back(word);
    }
    return result;
}

template <class T>
T parse_number(const std::string& text) {
    T value{};
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (result.ec != std::errc() || result.ptr != text.data() + text.size()) {
        throw std::runtime_error("not a number: '" + text + "'");
    }
    return value;
}

// A Python interpreter that can import ASE (Debian: python3-ase), or empty: the tests that read
// or write files with ASE skip without one.
inline std::string python_with_ase() {
    for (const char* python : {"/usr/bin/python3", "python3"}) {
        const std::string command = std::string(python) + " -c 'import ase.io' >/dev/null 2>&1";
        if (std::system(command.c_str()) == 0) {
            return python;
        }
    }
    return {};
}

// Three spheres far from the origin (where float32 alone would lose digits) with distinct
// values in every attribute, two materials, a domain and box walls.
inline DataSet make_spheres() {
    DataSet set("pour");
    dem::StepParameters parameters;
    parameters.domain_min = {-1, -2, -3};
    parameters.domain_max = {2000, 3000, 4000};
    dem::make_dem_data_set(set, parameters);
    dem::add_material(set, {2500, 1e5, 5, 5, 0.4f});
    dem::add_material(set, {7800, 2e5, 5, 5, 0.5f});
    for (int i = 0; i < 3; ++i) {
        dem::Sphere s;
        s.position = {1000.123456789 + i, 2000.000000123 - i, -0.1 * (i + 1)};
        s.velocity = {0.1 * i, -1.0 / 3.0, 1e-7};
        s.angular_velocity = {1, 2, 3.5 + i};
        s.radius = 0.5 + 0.01 * i;
        s.material = static_cast<std::uint32_t>(i % 2);
        dem::add_sphere(set, s);
    }
    auto& spheres = set.group(dem::kSpheres);
    spheres.attribute("force").set(2, Value{Float3{1.5f, -2.25f, 1e-30f}});
    dem::add_box_walls(set, parameters.domain_min, parameters.domain_max);
    return set;
}

}  // namespace viper::output::test

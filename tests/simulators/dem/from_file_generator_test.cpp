// from_file_generator_test.cpp — the "from_file" generator (dem/from_file_generator.hpp) through
// load_scene: a group starts from a frame viper wrote (each text format) or from a LAMMPS data
// file, with the file's radii and velocities, or the group's where the file has none; errors
// name the scene path and the particle file's line.
#include "libcompute/simulators/dem/from_file_generator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <string>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"
#include "libcompute/simulators/scene/scene.hpp"
#include "simulators/output/output_test_support.hpp"

namespace viper::dem {
namespace {

using output::test::TemporaryDirectory;
using ::testing::HasSubstr;

// A scene in `dir` whose one group is GROUP, in the domain of output::test::make_spheres.
std::filesystem::path write_scene(const TemporaryDirectory& dir, const std::string& group) {
    std::string text = R"({ "version": 1, "datasets": [ {
    "name": "restart", "parameters": { "dt": 1e-5 },
    "materials": [ { "name": "sand", "density": 2600, "stiffness": 1e5 } ],
    "domain": { "min": [-1, -2, -3], "max": [2000, 3000, 4000] },
    "groups": [ GROUP ] } ] })";
    text.replace(text.find("GROUP"), 5, group);
    auto path = dir / "scene.json";
    std::ofstream(path) << text;
    return path;
}

std::string error_of(const std::filesystem::path& scene) {
    try {
        scene::load_scene(scene);
    } catch (const Error& error) {
        return error.what();
    }
    return "(no error)";
}

void write_text(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

TEST(FromFileGenerator, AGroupStartsFromAFrameOfEachTextFormat) {
    TemporaryDirectory dir("from_file_frames");
    const DataSet written = output::test::make_spheres();
    const ObjectGroup& original = written.group(kSpheres);
    for (const output::Format format :
         {output::Format::LammpsDump, output::Format::ExtendedXyz, output::Format::Csv}) {
        SCOPED_TRACE(std::string(output::to_string(format)));
        const auto frame = output::make_writer(format, dir.path(), "pour")->write(written, {});
        // The file is named relative to the scene's folder.
        const scene::Scene scene = scene::load_scene(
            write_scene(dir, R"({ "generator": { "type": "from_file", "file": ")" +
                                 frame.filename().string() + R"(" } })"));
        const ObjectGroup& spheres = scene.data_sets.active().group(kSpheres);
        ASSERT_EQ(spheres.size(), original.size());
        ASSERT_EQ(scene.reports.size(), 1u);
        EXPECT_EQ(scene.reports[0].type, "from_file");
        EXPECT_EQ(scene.reports[0].placed, 3u);
        EXPECT_EQ(scene.reports[0].requested, 3u);
        for (std::size_t i = 0; i < spheres.size(); ++i) {
            // Bit for bit: the frames carry the shortest digits of every double and float.
            EXPECT_EQ(centre(spheres, i), centre(original, i)) << i;
            for (const char* attribute : {"radius"}) {
                EXPECT_EQ(spheres.attribute(attribute).at<float>(i),
                          original.attribute(attribute).at<float>(i));
            }
            for (const char* attribute : {"velocity", "angular_velocity"}) {
                const Float3 a = spheres.attribute(attribute).at<Float3>(i);
                const Float3 b = original.attribute(attribute).at<Float3>(i);
                EXPECT_EQ(a.x, b.x) << attribute;
                EXPECT_EQ(a.y, b.y) << attribute;
                EXPECT_EQ(a.z, b.z) << attribute;
            }
            // The material is the group's (one here), the mass follows from its density.
            EXPECT_EQ(spheres.attribute("material").at<std::uint32_t>(i), 0u);
            const double r = spheres.attribute("radius").at<float>(i);
            EXPECT_FLOAT_EQ(spheres.attribute("mass").at<float>(i),
                            static_cast<float>(4.0 / 3.0 * std::numbers::pi * r * r * r * 2600));
        }
    }
}

TEST(FromFileGenerator, ALammpsDataFileGivesDiametersAndVelocities) {
    TemporaryDirectory dir("from_file_data");
    write_text(dir / "bed.data",
               "LAMMPS data file\n\n2 atoms\n1 atom types\n\nAtoms # sphere\n\n"
               "1 1 1.0 2600 10 20 30\n2 1 0.5 2600 11 20 30\n\n"
               "Velocities\n\n2 0 -1 0 0 0 2\n1 1 0 0 0 0 0\n");
    const scene::Scene scene = scene::load_scene(
        write_scene(dir, R"({ "generator": { "type": "from_file", "file": "bed.data" } })"));
    const ObjectGroup& spheres = scene.data_sets.active().group(kSpheres);
    ASSERT_EQ(spheres.size(), 2u);
    EXPECT_EQ(centre(spheres, 1), (Double3{11, 20, 30}));
    EXPECT_EQ(spheres.attribute("radius").at<float>(0), 0.5f);
    EXPECT_EQ(spheres.attribute("radius").at<float>(1), 0.25f);
    EXPECT_EQ(spheres.attribute("velocity").at<Float3>(0).x, 1.f);
    EXPECT_EQ(spheres.attribute("velocity").at<Float3>(1).y, -1.f);
    EXPECT_EQ(spheres.attribute("angular_velocity").at<Float3>(1).z, 2.f);
}

TEST(FromFileGenerator, WhatTheFileLacksComesFromTheGroupAndTheGenerator) {
    TemporaryDirectory dir("from_file_defaults");
    write_text(dir / "points.txt", "x,y,z\n1,2,3\n4,5,6\n");
    const scene::Scene scene = scene::load_scene(write_scene(dir, R"({ "radius": 0.25,
        "generator": { "type": "from_file", "file": "points.txt", "format": "csv",
                       "velocity": [0, -2, 0], "angular_velocity": [0, 0, 3] } })"));
    const ObjectGroup& spheres = scene.data_sets.active().group(kSpheres);
    ASSERT_EQ(spheres.size(), 2u);
    EXPECT_EQ(centre(spheres, 1), (Double3{4, 5, 6}));
    EXPECT_EQ(spheres.attribute("radius").at<float>(1), 0.25f);
    EXPECT_EQ(spheres.attribute("velocity").at<Float3>(1).y, -2.f);
    EXPECT_EQ(spheres.attribute("angular_velocity").at<Float3>(0).z, 3.f);

    EXPECT_EQ(error_of(write_scene(dir, R"({ "generator": { "type": "from_file",
                  "file": "points.txt", "format": "csv" } })")),
              (dir / "scene.json").string() + ": datasets[0].groups[0]: the particle file '" +
                  (dir / "points.txt").string() + "' has no radii: give the group a \"radius\"");
}

TEST(FromFileGenerator, ErrorsNameTheScenePathAndTheFileLine) {
    TemporaryDirectory dir("from_file_errors");
    const std::string scene = (dir / "scene.json").string();
    const std::string at = scene + ": datasets[0].groups[0].generator.file: ";
    const auto with_file = [&](const std::string& file, const std::string& extra = "") {
        return write_scene(dir, R"({ "generator": { "type": "from_file", "file": ")" + file + "\"" +
                                    extra + " } }");
    };
    EXPECT_EQ(error_of(with_file("missing.csv")),
              at + (dir / "missing.csv").string() +
                  ": cannot open the particle file (No such file or directory)");
    write_text(dir / "bad.csv", "x,y,z,radius\n1,2,3,0.5\n1,abc,3,0.5\n");
    EXPECT_EQ(error_of(with_file("bad.csv")),
              at + (dir / "bad.csv").string() + ":3: column 2 (y): 'abc' is not a number");
    write_text(dir / "far.csv", "x,y,z,radius\n1,2,3,0.5\n1,2,-30,0.5\n");
    EXPECT_EQ(error_of(with_file("far.csv")),
              at + "'" + (dir / "far.csv").string() +
                  "': particle 2 at [1, 2, -30] lies outside the domain [-1, -2, -3] – [2000, "
                  "3000, 4000]");
    write_text(dir / "fast.csv", "x,y,z,radius,vx,vy,vz\n1,2,3,0.5,1e39,0,0\n");
    EXPECT_EQ(error_of(with_file("fast.csv")),
              at + "'" + (dir / "fast.csv").string() +
                  "': particle 1: the velocity [1e+39, 0, 0] does not fit a float");
    EXPECT_THAT(error_of(with_file("bad.csv", R"(, "format": "pdb")")),
                HasSubstr(scene + ": datasets[0].groups[0].generator.format: unknown particle "
                                  "file format 'pdb'"));
    EXPECT_EQ(error_of(with_file("")), at + "must not be empty");
    EXPECT_EQ(error_of(with_file("bad.csv", R"(, "count": 3)")),
              scene +
                  ": datasets[0].groups[0].generator: unknown key 'count' (valid keys for "
                  "from_file: angular_velocity, file, format, seed, type, velocity, "
                  "velocity_jitter)");
}

}  // namespace
}  // namespace viper::dem

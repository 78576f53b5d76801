// particle_files_test.cpp — particle files read back: viper's own frames (LAMMPS dump, extended
// XYZ, CSV) round-trip exactly, the usual columns of other programs are understood, and hostile
// or broken files are refused with the file, the line and the column.
#include "libcompute/simulators/scene/particle_files.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"
#include "simulators/output/output_test_support.hpp"

namespace viper::scene {
namespace {

using output::test::read_text;
using output::test::TemporaryDirectory;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using Format = ParticleFileFormat;

// The message parse_particle_file refuses `text` with, or "(no error)".
std::string error_of(const std::string& text, const std::string& source, Format format) {
    try {
        parse_particle_file(text, source, format);
    } catch (const Error& error) {
        return error.what();
    }
    return "(no error)";
}

using Double3 = std::array<double, 3>;

std::array<float, 3> float3_of(const ObjectGroup& spheres, const char* attribute, std::size_t i) {
    const Float3 v = spheres.attribute(attribute).at<Float3>(i);
    return {v.x, v.y, v.z};
}

std::array<float, 3> as_floats(const Double3& v) {
    return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

// ---- formats by name and extension ----

TEST(ParticleFileFormat, NamesAliasesAndExtensions) {
    EXPECT_EQ(particle_file_format_from_string("lammps_data"), Format::LammpsData);
    EXPECT_EQ(particle_file_format_from_string("DATA"), Format::LammpsData);
    EXPECT_EQ(particle_file_format_from_string("dump"), Format::LammpsDump);
    EXPECT_EQ(particle_file_format_from_string("lammps"), Format::LammpsDump);
    EXPECT_EQ(particle_file_format_from_string("extxyz"), Format::ExtendedXyz);
    EXPECT_EQ(particle_file_format_from_string("csv"), Format::Csv);
    for (const Format f :
         {Format::LammpsData, Format::LammpsDump, Format::ExtendedXyz, Format::Csv}) {
        EXPECT_EQ(particle_file_format_from_string(to_string(f)), f);
    }
    EXPECT_EQ(particle_file_format_of("a/b.lmp"), Format::LammpsData);
    EXPECT_EQ(particle_file_format_of("run.lammpstrj"), Format::LammpsDump);
    EXPECT_EQ(particle_file_format_of("pour_00000100.dump"), Format::LammpsDump);
    EXPECT_EQ(particle_file_format_of("frame.XYZ"), Format::ExtendedXyz);
    EXPECT_EQ(particle_file_format_of("grains.csv"), Format::Csv);
    EXPECT_THAT([] { particle_file_format_of("grains.txt"); },
                testing::ThrowsMessage<Error>(
                    "grains.txt: cannot tell the format from the extension '.txt' (.data, .lmp, "
                    ".dump, .lammpstrj, .xyz, .extxyz, .csv); name it with \"format\""));
    EXPECT_THAT([] { particle_file_format_from_string("pdb"); },
                testing::ThrowsMessage<Error>(HasSubstr("unknown particle file format 'pdb'")));
}

// ---- round trips through viper's writers ----

// Every writer uses the shortest decimal digits that read back to the same double (centres)
// or float (radii, velocities), so the round trip is exact, with no tolerance: centres as
// doubles, the float attributes once the double read is rounded to float, as the data set
// stores it (the digits of 0.51f read as a double are 0.51, not the double of 0.51f).
void expect_same_spheres(const ParticleFile& file, const ObjectGroup& spheres) {
    ASSERT_EQ(file.positions.size(), spheres.size());
    ASSERT_EQ(file.radii.size(), spheres.size());
    ASSERT_EQ(file.velocities.size(), spheres.size());
    ASSERT_EQ(file.angular_velocities.size(), spheres.size());
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        EXPECT_EQ(file.positions[i], dem::centre(spheres, i)) << i;
        EXPECT_EQ(static_cast<float>(file.radii[i]), spheres.attribute("radius").at<float>(i));
        EXPECT_EQ(as_floats(file.velocities[i]), float3_of(spheres, "velocity", i)) << i;
        EXPECT_EQ(as_floats(file.angular_velocities[i]), float3_of(spheres, "angular_velocity", i))
            << i;
    }
}

TEST(ParticleFileRoundTrip, ViperFramesReadBackExactly) {
    TemporaryDirectory dir("particle_round_trip");
    const DataSet set = output::test::make_spheres();  // centres far from 0: 13+ digits matter
    for (const output::Format format :
         {output::Format::LammpsDump, output::Format::ExtendedXyz, output::Format::Csv}) {
        SCOPED_TRACE(std::string(output::to_string(format)));
        const auto path = output::make_writer(format, dir.path(), "pour")->write(set, {100, 0.5});
        expect_same_spheres(read_particle_file(path), set.group("spheres"));
    }
}

// ---- LAMMPS data files ----

const char* const kDataFile = R"(LAMMPS data file via write_data, atom_style sphere

3 atoms
2 atom types

0 10 xlo xhi
0 20 ylo yhi
-5 5 zlo zhi

Masses

1 1
2 3

Atoms # sphere

3 2 1.0 2500 7 8 9 0 0 0
1 1 0.5 2500 1 2 3 0 0 0
2 1 2e-1 7800 4.5 5 -6   # a comment

Velocities

1 0.1 0.2 0.3 1 2 3
3 -1 -2 -3 4 5 6
2 0 0 0 0 0 -1
)";

TEST(ReadingLammpsData, AtomsAndVelocitiesOfAtomStyleSphere) {
    const ParticleFile file = parse_particle_file(kDataFile, "in.data", Format::LammpsData);
    // File order of the Atoms section; velocities matched by id.
    EXPECT_THAT(file.positions,
                ElementsAre(Double3{7, 8, 9}, Double3{1, 2, 3}, Double3{4.5, 5, -6}));
    EXPECT_THAT(file.radii, ElementsAre(0.5, 0.25, 0.1));  // diameter / 2
    EXPECT_THAT(file.velocities,
                ElementsAre(Double3{-1, -2, -3}, Double3{0.1, 0.2, 0.3}, Double3{0, 0, 0}));
    EXPECT_THAT(file.angular_velocities,
                ElementsAre(Double3{4, 5, 6}, Double3{1, 2, 3}, Double3{0, 0, -1}));
}

TEST(ReadingLammpsData, WithoutVelocitiesTheyStayEmpty) {
    std::string text = kDataFile;
    text.erase(text.find("Velocities"));
    const ParticleFile file = parse_particle_file(text, "in.data", Format::LammpsData);
    EXPECT_EQ(file.positions.size(), 3u);
    EXPECT_THAT(file.velocities, IsEmpty());
    EXPECT_THAT(file.angular_velocities, IsEmpty());
}

std::string data_with(const std::string& from, const std::string& to) {
    std::string text = kDataFile;
    text.replace(text.find(from), from.size(), to);
    return text;
}

TEST(ReadingLammpsData, BrokenFilesNameTheLineAndColumn) {
    const auto error = [](const std::string& text) {
        return error_of(text, "in.data", Format::LammpsData);
    };
    EXPECT_EQ(error(data_with("Atoms # sphere", "Atoms # atomic")),
              "in.data:15: Atoms # atomic: only atom_style sphere is read (id type diameter "
              "density x y z)");
    EXPECT_EQ(error(data_with("1 1 0.5 2500 1 2 3", "1 1 0.5 2500 1 nan 3")),
              "in.data:18: column 6 (y): 'nan' is not finite");
    EXPECT_EQ(error(data_with("1 1 0.5 2500 1 2 3", "1 1 0.5 2500 1 2,5 3")),
              "in.data:18: column 6 (y): '2,5' is not a number");
    EXPECT_EQ(error(data_with("1 1 0.5 2500 1 2 3", "1 1 0 2500 1 2 3")),
              "in.data:18: column 3 (diameter): a radius must be > 0 and fit a float (got 0)");
    EXPECT_EQ(error(data_with("1 1 0.5 2500 1 2 3 0 0 0", "3 1 0.5 2500 1 2 3")),
              "in.data:18: column 1 (id): atom 3 appears twice");
    EXPECT_EQ(error(data_with("1 1 0.5 2500 1 2 3 0 0 0", "1 1 0.5 2500 1 2")),
              "in.data:18: Atoms (sphere): expected 7 values (id type diameter density x y z) "
              "or 10 (with image flags), got 6");
    EXPECT_EQ(error(data_with("3 atoms", "4 atoms")),
              "in.data:15: Atoms: 3 rows, but the header declares 4 atoms");
    EXPECT_EQ(error(data_with("3 -1 -2 -3 4 5 6", "9 -1 -2 -3 4 5 6")),
              "in.data:24: Velocities: no atom with id 9");
    EXPECT_EQ(error(data_with("3 atoms", "3 atom")),
              "in.data:10: no 'N atoms' line in the header of the LAMMPS data file");
    EXPECT_EQ(error(data_with("Atoms # sphere", "Bonds")), "in.data:25: no Atoms section");
    EXPECT_EQ(error(""), "in.data:1: unexpected end of file: the title line is missing");
}

TEST(ReadingLammpsData, ADeclaredCountTheFileCannotHoldIsRefusedBeforeAllocating) {
    // 10⁸ atoms (the generators' limit) need at least 14 bytes each: far more than this file.
    EXPECT_EQ(error_of(data_with("3 atoms", "100000000 atoms"), "in.data", Format::LammpsData),
              "in.data:3: atoms: 100000000 particles declared, but the 239 bytes left in the "
              "file hold at most 17 rows of 7 values");
    EXPECT_EQ(error_of(data_with("3 atoms", "100000001 atoms"), "in.data", Format::LammpsData),
              "in.data:3: atoms: 100000001 is outside [0, 100000000]");
    EXPECT_EQ(
        error_of(data_with("3 atoms", "99999999999999999999 atoms"), "in.data", Format::LammpsData),
        "in.data:3: atoms: '99999999999999999999' is not an integer of 64 bits");
}

// ---- LAMMPS dumps ----

TEST(ReadingLammpsDump, NamedColumnsInAnyOrderWithDiameters) {
    const std::string text =
        "ITEM: TIMESTEP\n500\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n"
        "0 10\n0 10\n0 10\n"
        "ITEM: ATOMS type id vz vy vx z y x diameter mass omegaz omegay omegax\n"
        "1 1 3 2 1 0.3 0.2 0.1 1.5 7 6 5 4\n"
        "2 2 -3 -2 -1 9.5 9 8.5 0.5 7 0 0 0\n";
    const ParticleFile file = parse_particle_file(text, "a.dump", Format::LammpsDump);
    EXPECT_THAT(file.positions, ElementsAre(Double3{0.1, 0.2, 0.3}, Double3{8.5, 9, 9.5}));
    EXPECT_THAT(file.radii, ElementsAre(0.75, 0.25));
    EXPECT_THAT(file.velocities, ElementsAre(Double3{1, 2, 3}, Double3{-1, -2, -3}));
    EXPECT_THAT(file.angular_velocities, ElementsAre(Double3{4, 5, 6}, Double3{0, 0, 0}));
}

TEST(ReadingLammpsDump, ScaledCoordinatesUseTheBox) {
    // Box [−2, 6] × [0, 4] × [10, 11]: x = lo + xs (hi − lo); every value exact in binary.
    const std::string text =
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp ff ff\n"
        "-2 6\n0 4\n10 11\nITEM: ATOMS id xs ys zs radius\n1 0.25 0.5 0.75 0.125\n"
        "ITEM: TIMESTEP\n1\n(the next snapshot is not read)\n";
    const ParticleFile file = parse_particle_file(text, "s.dump", Format::LammpsDump);
    EXPECT_THAT(file.positions, ElementsAre(Double3{0, 2, 10.75}));
    EXPECT_THAT(file.radii, ElementsAre(0.125));
    EXPECT_THAT(file.velocities, IsEmpty());
}

TEST(ReadingLammpsDump, BrokenDumpsNameTheLineAndColumn) {
    const std::string head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\n";
    const std::string box = "ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n";
    const auto error = [](const std::string& text) {
        return error_of(text, "b.dump", Format::LammpsDump);
    };
    EXPECT_EQ(error(head + box + "ITEM: ATOMS id x y z\n1 0 0 0\n2 0 abc 0\n"),
              "b.dump:11: column 3 (y): 'abc' is not a number");
    EXPECT_EQ(error(head + box + "ITEM: ATOMS id x y z\n1 0 0 0\n2 0.0 0.0\n"),
              "b.dump:11: expected 4 values (id x y z), got 3");
    EXPECT_EQ(error(head + box + "ITEM: ATOMS id x y z\n1 0.00 0.00 0.00\n"),
              "b.dump:11: unexpected end of file: 2 atoms declared on line 4, 1 rows found");
    EXPECT_EQ(error(head + box + "ITEM: ATOMS id radius\n1 1\n2 1\n"),
              "b.dump:9: no position columns (needs x y z or xu yu zu or xs ys zs or xsu ysu "
              "zsu)");
    EXPECT_EQ(error(head + box + "ITEM: ATOMS id x y z vx vy\n1 0 0 0 0 0\n2 0 0 0 0 0\n"),
              "b.dump:9: velocity: the columns vx vy vz must come together");
    EXPECT_EQ(error(head + box + "ITEM: ATOMS id x y z x\n1 0 0 0 0\n2 0 0 0 0\n"),
              "b.dump:9: column 5 (x): the column name appears twice");
    EXPECT_EQ(error(head + "ITEM: ATOMS xs ys zs\n0 0 0\n0 0 0\n"),
              "b.dump:5: scaled coordinates (xs) need an orthogonal 'ITEM: BOX BOUNDS' before "
              "the atoms");
    EXPECT_EQ(error(head + box + "ITEM: ATOMS x y z radius\n0 0 0 1\n0 0 0 -1\n"),
              "b.dump:11: column 4 (radius): a radius must be > 0 and fit a float (got -1)");
    EXPECT_EQ(error("ITEM: TIMESTEP\n0\nITEM: ATOMS x y z\n"),
              "b.dump:3: 'ITEM: ATOMS' before 'ITEM: NUMBER OF ATOMS'");
    EXPECT_EQ(error("1 2 3\n"),
              "b.dump:1: a LAMMPS dump starts with 'ITEM: TIMESTEP' (or another ITEM: line)");
    EXPECT_EQ(error(head + "ITEM: BOX BOUNDS ff ff ff\n0 1\n0\n"),
              "b.dump:7: BOX BOUNDS: expected 2 numbers (lo hi), got 1");
    EXPECT_EQ(error("ITEM: NUMBER OF ATOMS\n5000000\nITEM: ATOMS x y z\n0 0 0\n"),
              "b.dump:2: NUMBER OF ATOMS: 5000000 particles declared, but the 6 bytes left in "
              "the file hold at most 1 rows of 3 values");
}

// ---- extended XYZ ----

TEST(ReadingExtendedXyz, PropertiesNameTheColumns) {
    // As ASE writes it: vel (not velo), quoted values, a key without quotes, a flag.
    const std::string text =
        "2\nLattice=\"10 0 0 0 10 0 0 0 10\" Properties=species:S:1:pos:R:3:vel:R:3:"
        "radius:R:1:tags:I:1 energy=-1.5 flag pbc=\"F F F\"\n"
        "Si 1 2 3 0.5 0.25 0.125 0.75 7\n"
        "Fe 4 5 6 0 0 -1 1e-3 8\n";
    const ParticleFile file = parse_particle_file(text, "a.xyz", Format::ExtendedXyz);
    EXPECT_THAT(file.positions, ElementsAre(Double3{1, 2, 3}, Double3{4, 5, 6}));
    EXPECT_THAT(file.velocities, ElementsAre(Double3{0.5, 0.25, 0.125}, Double3{0, 0, -1}));
    EXPECT_THAT(file.radii, ElementsAre(0.75, 1e-3));
    EXPECT_THAT(file.angular_velocities, IsEmpty());
}

TEST(ReadingExtendedXyz, PlainXyzHasPositionsOnly) {
    const ParticleFile file = parse_particle_file("1\nwater? no, a sphere\nH +1.5 -2 3e2\n",
                                                  "p.xyz", Format::ExtendedXyz);
    EXPECT_THAT(file.positions, ElementsAre(Double3{1.5, -2, 300}));
    EXPECT_THAT(file.radii, IsEmpty());
    EXPECT_THAT(file.velocities, IsEmpty());
}

TEST(ReadingExtendedXyz, BrokenFramesNameTheLineAndProperty) {
    const auto error = [](const std::string& text) {
        return error_of(text, "c.xyz", Format::ExtendedXyz);
    };
    EXPECT_EQ(error("2\nProperties=species:S:1:pos:R:3\nH 0 0 0\nH 0 inf 0\n"),
              "c.xyz:4: column 3 (pos[1]): 'inf' is not finite");
    EXPECT_EQ(error("1\nProperties=species:S:1:pos:R:3\nH 0.0 0.0\n"),
              "c.xyz:3: expected 4 values (Properties='species:S:1:pos:R:3'), got 3");
    EXPECT_EQ(error("1\nProperties=species:S:1:position:R:3\nH 0 0 0\n"),
              "c.xyz:2: Properties='species:S:1:position:R:3' has no pos:R:3");
    EXPECT_EQ(error("1\nProperties=species:S:1:pos:R\nH 0 0 0\n"),
              "c.xyz:2: Properties='species:S:1:pos:R': expected name:type:count triples (such "
              "as species:S:1:pos:R:3)");
    EXPECT_EQ(error("1\nProperties=species:S:1:pos:X:3\nH 0 0 0\n"),
              "c.xyz:2: Properties 'pos': type 'X' is not one of S, R, I, L");
    EXPECT_EQ(error("1\nProperties=species:S:1:pos:R:2\nH 0 0\n"),
              "c.xyz:2: Properties 'pos' (positions): expected type R and 3 columns");
    std::string many = "1\nProperties=pos:R:3";
    for (int i = 0; i < 10; ++i) {
        many += ":p" + std::to_string(i) + ":R:1000";
    }
    EXPECT_EQ(error(many + "\n"), "c.xyz:2: Properties: more than 10000 columns");
    EXPECT_EQ(error("1\nLattice=\"1 0 0 Properties=species:S:1:pos:R:3\nH 0 0 0\n"),
              "c.xyz:2: comment line: the value of 'Lattice' has no closing \"");
    EXPECT_EQ(error("two\n\nH 0 0 0\n"), "c.xyz:1: the atom count: 'two' is not an integer");
    EXPECT_EQ(error("1 2\n"),
              "c.xyz:1: an extended XYZ file starts with the number of atoms alone on its line");
    EXPECT_EQ(error("3\n\nH 0 0 0\n"),
              "c.xyz:1: the atom count: 3 particles declared, but the 8 bytes left in the file "
              "hold at most 1 rows of 4 values");
    EXPECT_EQ(error("2\n\nH 0 0 0                \n"),
              "c.xyz:4: unexpected end of file: 2 atoms declared on line 1, 1 rows found");
}

TEST(ReadingExtendedXyz, WhatAseWritesIsRead) {
    const std::string python = output::test::python_with_ase();
    if (python.empty()) {
        GTEST_SKIP() << "needs python3 with ASE (apt-get install python3-ase)";
    }
    TemporaryDirectory dir("particle_ase");
    const std::string command =
        python +
        " -c \"import ase, ase.io, numpy as np\n"
        "a = ase.Atoms('SiFe', positions=[[1/3, 2, 3], [4, 5, 6.125]], cell=[10, 10, 10])\n"
        "a.new_array('radius', np.array([0.5, 0.25]))\n"
        "a.new_array('vel', np.array([[0.1, 0.2, 0.3], [0, 0, -1/3]]))\n"
        "ase.io.write('" +
        (dir / "ase.xyz").string() + "', a, format='extxyz')\"";
    ASSERT_EQ(std::system(command.c_str()), 0);
    const ParticleFile file = read_particle_file(dir / "ase.xyz");
    // ASE writes 8 decimals (%16.8f): values agree to half a unit of the 8th, 5e-9.
    const double written = 5e-9;
    ASSERT_EQ(file.positions.size(), 2u);
    EXPECT_NEAR(file.positions[0][0], 1.0 / 3.0, written);
    EXPECT_EQ(file.positions[1], (Double3{4, 5, 6.125}));  // exact in 8 decimals
    EXPECT_THAT(file.radii, ElementsAre(0.5, 0.25));
    ASSERT_EQ(file.velocities.size(), 2u);
    EXPECT_NEAR(file.velocities[0][1], 0.2, written);
    EXPECT_NEAR(file.velocities[1][2], -1.0 / 3.0, written);
}

// ---- CSV ----

TEST(ReadingCsv, TheHeaderNamesTheColumns) {
    const std::string text =
        "id, \"x\", y, z, radius, vx, vy, vz, wx, wy, wz, colour\r\n"
        "0, 1, 2, 3, 0.5, 0.1, 0.2, 0.3, 1, 2, 3, red\r\n"
        "\r\n"
        "1, -1, -2, -3, 0.25, 0, 0, 0, 0, 0, 1, blue\r\n";
    const ParticleFile file = parse_particle_file(text, "g.csv", Format::Csv);
    EXPECT_THAT(file.positions, ElementsAre(Double3{1, 2, 3}, Double3{-1, -2, -3}));
    EXPECT_THAT(file.radii, ElementsAre(0.5, 0.25));
    EXPECT_THAT(file.velocities, ElementsAre(Double3{0.1, 0.2, 0.3}, Double3{0, 0, 0}));
    EXPECT_THAT(file.angular_velocities, ElementsAre(Double3{1, 2, 3}, Double3{0, 0, 1}));
}

TEST(ReadingCsv, BrokenRowsNameTheLineAndField) {
    const auto error = [](const std::string& text) { return error_of(text, "g.csv", Format::Csv); };
    EXPECT_EQ(error("x,y,z\n1,2,3\n1,2\n"), "g.csv:3: expected 3 fields (as the header), got 2");
    EXPECT_EQ(error("x,y,z\n1,,3\n"), "g.csv:2: field 2 (y) is empty");
    EXPECT_EQ(error("x,y,z,radius\n1,2,3,1e999\n"),
              "g.csv:2: column 4 (radius): '1e999' is out of the range of a double");
    EXPECT_EQ(error("x,y,z,diameter\n1,2,3,-nan\n"),
              "g.csv:2: column 4 (diameter): '-nan' is not finite");
    EXPECT_EQ(error("a,b,c\n1,2,3\n"), "g.csv:1: no position columns (needs x y z)");
    EXPECT_EQ(error("\n\n"), "g.csv:1: empty file: a CSV file needs a header row (x,y,z,radius,…)");
}

// ---- any damage ----

TEST(ParticleFiles, EveryTruncationIsReadOrRefusedWithAnError) {
    // A file cut anywhere (a partial download, a full disk) either still parses or gives a
    // viper::Error; nothing else may escape (no std::out_of_range, no crash).
    TemporaryDirectory dir("particle_truncation");
    const DataSet set = output::test::make_spheres();
    std::vector<std::pair<std::string, Format>> files = {{kDataFile, Format::LammpsData}};
    for (const output::Format format :
         {output::Format::LammpsDump, output::Format::ExtendedXyz, output::Format::Csv}) {
        const auto path = output::make_writer(format, dir.path(), "cut")->write(set, {});
        files.emplace_back(read_text(path), particle_file_format_of(path));
    }
    for (const auto& [text, format] : files) {
        std::size_t refused = 0;
        for (std::size_t length = 0; length <= text.size(); ++length) {
            try {
                parse_particle_file(std::string_view(text).substr(0, length), "cut", format);
            } catch (const Error& error) {
                EXPECT_THAT(error.what(), testing::StartsWith("cut:")) << length;
                ++refused;
            }
        }
        // The whole file parses; most prefixes (all that lose a row or a column) are refused.
        EXPECT_GT(refused, text.size() / 2) << to_string(format);
        EXPECT_NO_THROW(parse_particle_file(text, "whole", format)) << to_string(format);
    }
}

TEST(ParticleFiles, UnreadableFilesNameThePath) {
    TemporaryDirectory dir("particle_unreadable");
    EXPECT_THAT([&] { read_particle_file(dir / "missing.csv"); },
                testing::ThrowsMessage<Error>(
                    HasSubstr((dir / "missing.csv").string() + ": cannot open the particle file")));
    EXPECT_THAT(
        [&] { read_particle_file(dir.path(), Format::Csv); },
        testing::ThrowsMessage<Error>(HasSubstr(
            dir.path().string() + ": is not a regular file (a directory), not a particle file")));
    // A device would be read without end.
    EXPECT_THAT([] { read_particle_file("/dev/zero", Format::Csv); },
                testing::ThrowsMessage<Error>(
                    "/dev/zero: is not a regular file (a device or pipe), not a particle file"));
}

}  // namespace
}  // namespace viper::scene

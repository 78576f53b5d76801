// frame_writer_test.cpp — VTK XML (.vtp + .pvd), LAMMPS dump, extended XYZ and CSV frames:
// each file is parsed back and compared with the data set, to the last bit of every number.
#include "libcompute/simulators/output/frame_writer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/output/atomic_file.hpp"
#include "simulators/output/output_test_support.hpp"

namespace viper::output {
namespace {

using test::parse_number;
using test::read_text;
using test::TemporaryDirectory;
using test::words;
using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
        ++n;
    }
    return n;
}

// The value of attribute `name` in the first tag of `tag` that contains `marker`.
std::string xml_attribute(const std::string& xml, const std::string& marker,
                          const std::string& name) {
    const auto at = xml.find(marker);
    if (at == std::string::npos) {
        return "(no " + marker + ")";
    }
    const auto begin = xml.rfind('<', at);
    const auto end = xml.find('>', at);
    const std::string tag = xml.substr(begin, end - begin);
    const std::string key = " " + name + "=\"";
    const auto value = tag.find(key);
    if (value == std::string::npos) {
        return "(no " + name + ")";
    }
    const auto first = value + key.size();
    return tag.substr(first, tag.find('"', first) - first);
}

// The whitespace-separated values of the inline (ASCII) DataArray called `name`.
std::vector<std::string> ascii_array(const std::string& xml, const std::string& name) {
    const auto at = xml.find("Name=\"" + name + "\"");
    const auto begin = xml.find('>', at) + 1;
    const auto end = xml.find("</DataArray>", begin);
    return words(xml.substr(begin, end - begin));
}

// The raw bytes of the appended DataArray called `name` (after its UInt64 byte count).
std::string appended_array(const std::string& xml, const std::string& name) {
    const std::size_t offset =
        parse_number<std::size_t>(xml_attribute(xml, "Name=\"" + name + "\"", "offset"));
    const auto data = xml.find("<AppendedData encoding=\"raw\">");
    const auto start = xml.find('_', data) + 1;
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, xml.data() + start + offset, sizeof bytes);
    return xml.substr(start + offset + sizeof bytes, bytes);
}

template <class T>
std::vector<T> as_values(const std::string& bytes) {
    std::vector<T> values(bytes.size() / sizeof(T));
    std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
    return values;
}

void expect_well_formed_vtp(const std::string& xml, std::size_t points) {
    EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"", 0), 0u);
    EXPECT_THAT(xml, HasSubstr("byte_order=\"LittleEndian\" header_type=\"UInt64\""));
    EXPECT_EQ(xml_attribute(xml, "<Piece", "NumberOfPoints"), std::to_string(points));
    EXPECT_EQ(xml_attribute(xml, "<Piece", "NumberOfVerts"), std::to_string(points));
    for (const std::string tag :
         {"VTKFile", "PolyData", "FieldData", "Piece", "PointData", "Points", "Verts"}) {
        const std::string open = "<" + tag;
        EXPECT_EQ(count_of(xml, open + ">") + count_of(xml, open + " "), 1u) << tag;
        EXPECT_EQ(count_of(xml, "</" + tag + ">"), 1u) << tag;
    }
    // Every DataArray is closed: either inline (…</DataArray>) or self-closing (appended).
    EXPECT_EQ(count_of(xml, "<DataArray "),
              count_of(xml, "</DataArray>") + count_of(xml, "format=\"appended\" offset="));
    EXPECT_EQ(xml.substr(xml.size() - 11), "</VTKFile>\n");
}

// ---- formats by name ----

TEST(Format, NamesAndAliases) {
    EXPECT_EQ(format_from_string("vtp"), Format::Vtp);
    EXPECT_EQ(format_from_string("VTK"), Format::Vtp);
    EXPECT_EQ(format_from_string("lammps"), Format::LammpsDump);
    EXPECT_EQ(format_from_string("dump"), Format::LammpsDump);
    EXPECT_EQ(format_from_string("extxyz"), Format::ExtendedXyz);
    EXPECT_EQ(format_from_string("xyz"), Format::ExtendedXyz);
    EXPECT_EQ(format_from_string("csv"), Format::Csv);
    for (const Format f : {Format::Vtp, Format::LammpsDump, Format::ExtendedXyz, Format::Csv}) {
        EXPECT_EQ(format_from_string(to_string(f)), f);
    }
    EXPECT_EQ(extension(Format::LammpsDump), ".dump");
    EXPECT_THAT([] { format_from_string("pdb"); },
                ThrowsMessage<Error>(HasSubstr("unknown output format 'pdb' (valid: vtp")));
}

// ---- VTK XML PolyData ----

TEST(Vtp, AsciiFramesHoldEveryAttributeAndExactCentres) {
    TemporaryDirectory dir("vtp_ascii");
    const DataSet set = test::make_spheres();
    const ObjectGroup& spheres = set.group("spheres");
    write_vtp(dir / "a.vtp", spheres, {42, 0.125}, /*binary=*/false);
    const std::string xml = read_text(dir / "a.vtp");
    expect_well_formed_vtp(xml, 3);
    EXPECT_THAT(xml, HasSubstr("Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">0.125<"));
    EXPECT_THAT(xml, HasSubstr("Name=\"Step\" NumberOfTuples=\"1\" format=\"ascii\">42<"));
    EXPECT_THAT(xml, HasSubstr("<PointData Scalars=\"radius\">"));
    for (const char* name : {"velocity", "angular_velocity", "orientation", "force", "torque",
                             "radius", "mass", "material"}) {
        EXPECT_THAT(xml, HasSubstr("Name=\"" + std::string(name) + "\"")) << name;
    }
    EXPECT_THAT(xml, testing::Not(HasSubstr("Name=\"position_low\"")));
    EXPECT_EQ(xml_attribute(xml, "Name=\"velocity\"", "NumberOfComponents"), "3");
    EXPECT_EQ(xml_attribute(xml, "Name=\"orientation\"", "NumberOfComponents"), "4");
    EXPECT_EQ(xml_attribute(xml, "Name=\"material\"", "type"), "UInt32");
    EXPECT_EQ(xml_attribute(xml, "Name=\"Points\"", "type"), "Float64");

    const auto points = ascii_array(xml, "Points");
    ASSERT_EQ(points.size(), 9u);
    for (std::size_t i = 0; i < 3; ++i) {
        const auto centre = dem::centre(spheres, i);
        for (std::size_t c = 0; c < 3; ++c) {
            EXPECT_EQ(parse_number<double>(points[3 * i + c]), centre[c]) << i << "," << c;
        }
    }
    // The compensated centre keeps the digits float32 alone would lose.
    EXPECT_NEAR(parse_number<double>(points[0]), 1000.123456789, 1e-9);
    const auto velocity = ascii_array(xml, "velocity");
    ASSERT_EQ(velocity.size(), 9u);
    EXPECT_EQ(parse_number<float>(velocity[1]), static_cast<float>(-1.0 / 3.0));
    const auto force = ascii_array(xml, "force");
    EXPECT_EQ(parse_number<float>(force[8]), 1e-30f);
    EXPECT_THAT(ascii_array(xml, "material"), ElementsAre("0", "1", "0"));
    EXPECT_THAT(ascii_array(xml, "connectivity"), ElementsAre("0", "1", "2"));
    EXPECT_THAT(ascii_array(xml, "offsets"), ElementsAre("1", "2", "3"));
    const auto radius = ascii_array(xml, "radius");
    EXPECT_EQ(parse_number<float>(radius[2]), 0.52f);
}

TEST(Vtp, BinaryFramesAppendRawArrays) {
    TemporaryDirectory dir("vtp_binary");
    const DataSet set = test::make_spheres();
    const ObjectGroup& spheres = set.group("spheres");
    write_vtp(dir / "b.vtp", spheres, {7, 1.5}, /*binary=*/true);
    const std::string xml = read_text(dir / "b.vtp");
    expect_well_formed_vtp(xml, 3);
    EXPECT_EQ(count_of(xml, "format=\"ascii\""), 2u);  // only the field data

    const auto points = as_values<double>(appended_array(xml, "Points"));
    ASSERT_EQ(points.size(), 9u);
    for (std::size_t i = 0; i < 3; ++i) {
        const auto centre = dem::centre(spheres, i);
        for (std::size_t c = 0; c < 3; ++c) {
            EXPECT_EQ(points[3 * i + c], centre[c]);
        }
    }
    const auto velocity = as_values<float>(appended_array(xml, "velocity"));
    ASSERT_EQ(velocity.size(), 9u);  // 3 components, not the 16-byte Float3 layout
    for (std::size_t i = 0; i < 3; ++i) {
        const Float3 v = spheres.attribute("velocity").at<Float3>(i);
        EXPECT_EQ(velocity[3 * i], v.x);
        EXPECT_EQ(velocity[3 * i + 1], v.y);
        EXPECT_EQ(velocity[3 * i + 2], v.z);
    }
    EXPECT_THAT(as_values<std::uint32_t>(appended_array(xml, "material")), ElementsAre(0, 1, 0));
    EXPECT_THAT(as_values<std::int64_t>(appended_array(xml, "offsets")), ElementsAre(1, 2, 3));
    EXPECT_EQ(as_values<float>(appended_array(xml, "orientation")).size(), 12u);
    EXPECT_EQ(xml.substr(xml.size() - 30), "\n  </AppendedData>\n</VTKFile>\n");
}

TEST(Vtp, AnEmptyGroupGivesAValidFile) {
    TemporaryDirectory dir("vtp_empty");
    DataSet set("empty");
    dem::make_dem_data_set(set);
    write_vtp(dir / "e.vtp", set.group("spheres"), {}, true);
    expect_well_formed_vtp(read_text(dir / "e.vtp"), 0);
}

TEST(Pvd, ListsEveryFrameAndSurvivesARestart) {
    TemporaryDirectory dir("pvd");
    DataSet set = test::make_spheres();
    {
        auto writer = make_writer(Format::Vtp, dir.path(), "pour");
        EXPECT_EQ(writer->format(), Format::Vtp);
        EXPECT_EQ(writer->write(set, {0, 0.0}), dir / "pour_00000000.vtp");
        EXPECT_EQ(writer->write(set, {100, 0.01}), dir / "pour_00000100.vtp");
        EXPECT_EQ(writer->write(set, {200, 0.02}), dir / "pour_00000200.vtp");
    }
    const std::string pvd = read_text(dir / "pour.pvd");
    EXPECT_EQ(pvd.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\"", 0), 0u);
    EXPECT_EQ(count_of(pvd, "<DataSet "), 3u);
    EXPECT_THAT(pvd, HasSubstr("<DataSet timestep=\"0.01\" group=\"\" part=\"0\" "
                               "file=\"pour_00000100.vtp\"/>"));
    EXPECT_THAT(pvd, HasSubstr("</Collection>\n</VTKFile>\n"));
    for (const char* file : {"pour_00000000.vtp", "pour_00000100.vtp", "pour_00000200.vtp"}) {
        EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
    }
    // A new writer (a run resumed from a checkpoint at step 200) extends the series; writing
    // step 200 again replaces its entry.
    auto resumed = make_writer(Format::Vtp, dir.path(), "pour");
    resumed->write(set, {200, 0.02});
    resumed->write(set, {300, 0.03});
    const auto entries = read_pvd(dir / "pour.pvd");
    ASSERT_EQ(entries.size(), 4u);
    EXPECT_EQ(entries[0].file, "pour_00000000.vtp");
    EXPECT_EQ(entries[2].file, "pour_00000200.vtp");
    EXPECT_EQ(entries[3].file, "pour_00000300.vtp");
    EXPECT_EQ(entries[3].time, 0.03);
}

TEST(Vtp, TimesAreWrittenInDoubleToTheLastDigit) {
    TemporaryDirectory dir("vtp_time");
    const DataSet set = test::make_spheres();
    // 0.1 + 0.2 = 0.30000000000000004 needs all 17 digits: float32 would give 0.3 and a
    // fixed %.8g 0.30000000. 100 steps of a float dt of 1e-4 accumulate to 0.009999999747378752.
    const double times[] = {0.1 + 0.2, 100 * static_cast<double>(1e-4f)};
    auto writer = make_writer(Format::Vtp, dir.path(), "t", {.binary = false});
    writer->write(set, {1, times[0]});
    writer->write(set, {2, times[1]});
    const std::string first = read_text(dir / "t_00000001.vtp");
    EXPECT_THAT(first, HasSubstr("Name=\"TimeValue\" NumberOfTuples=\"1\" "
                                 "format=\"ascii\">0.30000000000000004<"));
    EXPECT_EQ(parse_number<double>(ascii_array(first, "TimeValue").at(0)), times[0]);
    EXPECT_EQ(
        parse_number<double>(ascii_array(read_text(dir / "t_00000002.vtp"), "TimeValue").at(0)),
        times[1]);
    const std::string pvd = read_text(dir / "t.pvd");
    EXPECT_THAT(pvd, HasSubstr("<DataSet timestep=\"0.30000000000000004\""));
    EXPECT_THAT(pvd, HasSubstr("<DataSet timestep=\"0.009999999747378752\""));
    const auto entries = read_pvd(dir / "t.pvd");
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].time, times[1]);  // sorted by time
    EXPECT_EQ(entries[1].time, times[0]);
}

TEST(FrameWriter, NamesFilesBySceneAndZeroPaddedStep) {
    TemporaryDirectory dir("names");
    auto writer = make_writer(Format::Csv, dir / "nested/deeper", "my scene/1");
    EXPECT_EQ(writer->frame_path(5), dir / "nested/deeper/my_scene_1_00000005.csv");
    EXPECT_EQ(writer->frame_path(123456789), dir / "nested/deeper/my_scene_1_123456789.csv");
    EXPECT_TRUE(std::filesystem::is_directory(dir / "nested/deeper"));
    EXPECT_EQ(make_writer(Format::LammpsDump, dir.path(), "x")->frame_path(1),
              dir / "x_00000001.dump");
}

TEST(FrameWriter, AMissingGroupIsAnErrorNamingIt) {
    TemporaryDirectory dir("missing_group");
    const DataSet set = test::make_spheres();
    auto writer = make_writer(Format::Csv, dir.path(), "s", {.group = "grains"});
    EXPECT_THAT([&] { writer->write(set, {}); },
                ThrowsMessage<Error>(HasSubstr("no group 'grains'")));
}

TEST(FrameWriter, AttributesOfTheWrongTypeAreRefused) {
    TemporaryDirectory dir("wrong_type");
    DataSet set("odd");
    ObjectGroup& spheres = set.add_group("spheres", ObjectType::Sphere, 2);
    spheres.add_attribute("position", ElementType::Float, Value{0.f});
    EXPECT_THAT([&] { write_csv(dir / "odd.csv", spheres); },
                ThrowsMessage<Error>(HasSubstr("group 'spheres': attribute 'position' is Float, "
                                               "the writers need Float3")));
}

TEST(FrameWriter, AFileInTheWayOfTheDirectoryIsAnError) {
    TemporaryDirectory dir("blocked");
    { std::ofstream(dir / "file") << "x"; }
    EXPECT_THAT([&] { make_writer(Format::Vtp, dir / "file", "s"); },
                ThrowsMessage<Error>(HasSubstr((dir / "file").string())));
}

TEST(FrameWriter, KeepsItsFolderToItselfWhileItLives) {
    TemporaryDirectory dir("writer_lock");
    {
        const auto writer = make_writer(Format::Vtp, dir.path(), "pour");
        EXPECT_TRUE(std::filesystem::exists(dir / ".viper.lock"));
        // Any second writer of the folder, of any format, would interleave frames and .pvd.
        EXPECT_THAT([&] { make_writer(Format::Csv, dir.path(), "other"); },
                    ThrowsMessage<Error>(HasSubstr("output folder '" + dir.path().string() +
                                                   "' is in use by process")));
    }
    EXPECT_FALSE(std::filesystem::exists(dir / ".viper.lock"));
    EXPECT_NO_THROW(make_writer(Format::Csv, dir.path(), "other"));
}

TEST(FrameWriter, RemovesTheTemporariesOfKilledRunsAtTheStart) {
    TemporaryDirectory dir("writer_leftovers");
    // 999999999 is above Linux's largest pid_max (2^22): that process has ended. Pid 1 runs.
    const auto ended = dir / "pour_00000100.vtp.tmp-999999999";
    const auto running = dir / "pour_00000200.vtp.tmp-1";
    std::ofstream(ended) << "torn";
    std::ofstream(running) << "being written";
    const auto writer = make_writer(Format::Vtp, dir.path(), "pour");
    EXPECT_THAT(writer->removed_leftovers(), ElementsAre(ended));
    EXPECT_FALSE(std::filesystem::exists(ended));
    EXPECT_TRUE(std::filesystem::exists(running));
}

// ---- LAMMPS dump ----

TEST(LammpsDump, HasTheItemsOvitoReads) {
    TemporaryDirectory dir("lammps");
    const DataSet set = test::make_spheres();
    const ObjectGroup& spheres = set.group("spheres");
    auto writer = make_writer(Format::LammpsDump, dir.path(), "pour");
    const auto path = writer->write(set, {1200, 0.12});
    const auto lines = test::split(read_text(path), '\n');
    ASSERT_EQ(lines.size(), 9u + 3u);
    EXPECT_EQ(lines[0], "ITEM: TIMESTEP");
    EXPECT_EQ(lines[1], "1200");
    EXPECT_EQ(lines[2], "ITEM: NUMBER OF ATOMS");
    EXPECT_EQ(lines[3], "3");
    EXPECT_EQ(lines[4], "ITEM: BOX BOUNDS ff ff ff");
    EXPECT_EQ(lines[5], "-1 2000");  // the domain
    EXPECT_EQ(lines[6], "-2 3000");
    EXPECT_EQ(lines[7], "-3 4000");
    EXPECT_EQ(lines[8],
              "ITEM: ATOMS id type x y z vx vy vz radius omegax omegay omegaz diameter mass");
    for (std::size_t i = 0; i < 3; ++i) {
        const auto row = words(lines[9 + i]);
        ASSERT_EQ(row.size(), 14u);
        EXPECT_EQ(parse_number<int>(row[0]), static_cast<int>(i + 1));
        EXPECT_EQ(parse_number<int>(row[1]), static_cast<int>(i % 2 + 1));
        const auto centre = dem::centre(spheres, i);
        for (std::size_t c = 0; c < 3; ++c) {
            EXPECT_EQ(parse_number<double>(row[2 + c]), centre[c]);
        }
        const Float3 v = spheres.attribute("velocity").at<Float3>(i);
        EXPECT_EQ(parse_number<float>(row[5]), v.x);
        EXPECT_EQ(parse_number<float>(row[6]), v.y);
        EXPECT_EQ(parse_number<float>(row[7]), v.z);
        EXPECT_EQ(parse_number<float>(row[8]), spheres.attribute("radius").at<float>(i));
        EXPECT_EQ(parse_number<float>(row[11]), static_cast<float>(3.5 + static_cast<double>(i)));
        // The granular columns: diameter = 2 radius exactly (a power of two), the stored mass.
        EXPECT_EQ(parse_number<float>(row[12]), 2 * spheres.attribute("radius").at<float>(i));
        EXPECT_EQ(parse_number<float>(row[13]), spheres.attribute("mass").at<float>(i));
    }
}

TEST(LammpsDump, WithoutADomainTheBoxBoundsTheSpheres) {
    TemporaryDirectory dir("lammps_box");
    DataSet set("free");
    dem::make_dem_data_set(set);  // domain ±1e30: infinite
    dem::add_material(set, {});
    dem::add_sphere(set, {.position = {1, 2, 3}, .radius = 0.5});
    dem::add_sphere(set, {.position = {-1, 0, 5}, .radius = 0.25});
    write_lammps_dump(dir / "f.dump", set, set.group("spheres"), {});
    const auto lines = test::split(read_text(dir / "f.dump"), '\n');
    EXPECT_EQ(lines[5], "-1.25 1.5");
    EXPECT_EQ(lines[6], "-0.25 2.5");
    EXPECT_EQ(lines[7], "2.5 5.25");
}

// ---- extended XYZ ----

TEST(ExtendedXyz, HasLatticePropertiesAndTime) {
    TemporaryDirectory dir("xyz");
    const DataSet set = test::make_spheres();
    const ObjectGroup& spheres = set.group("spheres");
    const auto path = make_writer(Format::ExtendedXyz, dir.path(), "pour")->write(set, {10, 0.5});
    const auto lines = test::split(read_text(path), '\n');
    ASSERT_EQ(lines.size(), 5u);
    EXPECT_EQ(lines[0], "3");
    EXPECT_EQ(lines[1],
              "Lattice=\"2001 0 0 0 3002 0 0 0 4003\" Origin=\"-1 -2 -3\" "
              "Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:angular_velocity:R:3:"
              "mass:R:1:material:I:1 Time=0.5 Step=10 pbc=\"F F F\"");
    for (std::size_t i = 0; i < 3; ++i) {
        const auto row = words(lines[2 + i]);
        ASSERT_EQ(row.size(), 1u + 3 + 3 + 1 + 3 + 1 + 1);
        EXPECT_EQ(row[0], i % 2 == 0 ? "H" : "He");
        const auto centre = dem::centre(spheres, i);
        for (std::size_t c = 0; c < 3; ++c) {
            EXPECT_EQ(parse_number<double>(row[1 + c]), centre[c]);
        }
        EXPECT_EQ(parse_number<float>(row[7]), spheres.attribute("radius").at<float>(i));
        EXPECT_EQ(parse_number<float>(row[11]), spheres.attribute("mass").at<float>(i));
        EXPECT_EQ(parse_number<int>(row[12]), static_cast<int>(i % 2));
    }
}

// The key=value pairs of an extended XYZ comment line ("…" values unquoted, a bare key → "").
std::map<std::string, std::string> xyz_comment_pairs(const std::string& line) {
    std::map<std::string, std::string> pairs;
    std::size_t i = 0;
    while (i < line.size()) {
        if (line[i] == ' ') {
            ++i;
            continue;
        }
        const std::size_t key_end = line.find_first_of("= ", i);
        const std::string key = line.substr(i, key_end - i);
        if (key_end == std::string::npos || line[key_end] == ' ') {
            pairs[key] = "";
            i = key_end;
            continue;
        }
        std::size_t value_begin = key_end + 1;
        std::size_t value_end;
        if (line[value_begin] == '"') {
            ++value_begin;
            value_end = line.find('"', value_begin);
            EXPECT_NE(value_end, std::string::npos) << "unterminated quote after " << key;
            i = value_end == std::string::npos ? line.size() : value_end + 1;
        } else {
            value_end = line.find(' ', value_begin);
            i = value_end;
        }
        pairs[key] = line.substr(value_begin, value_end - value_begin);
    }
    return pairs;
}

TEST(ExtendedXyz, TheCommentLineIsValidExtendedXyz) {
    TemporaryDirectory dir("xyz_comment");
    const DataSet set = test::make_spheres();
    const double time = 0.1 + 0.2;  // needs 17 digits
    write_extended_xyz(dir / "c.xyz", set, set.group("spheres"), {7, time});
    const auto lines = test::split(read_text(dir / "c.xyz"), '\n');
    const auto pairs = xyz_comment_pairs(lines.at(1));
    std::vector<std::string> keys;
    keys.reserve(pairs.size());
    for (const auto& [key, value] : pairs) {
        keys.push_back(key);
    }
    EXPECT_THAT(keys, ElementsAre("Lattice", "Origin", "Properties", "Step", "Time", "pbc"));
    // The lattice is the domain [-1, 2000] × [-2, 3000] × [-3, 4000]: a diagonal cell.
    EXPECT_THAT(words(pairs.at("Lattice")),
                ElementsAre("2001", "0", "0", "0", "3002", "0", "0", "0", "4003"));
    EXPECT_THAT(words(pairs.at("Origin")), ElementsAre("-1", "-2", "-3"));
    EXPECT_EQ(pairs.at("pbc"), "F F F");
    EXPECT_EQ(parse_number<double>(pairs.at("Time")), time);
    EXPECT_EQ(pairs.at("Step"), "7");
    // name:type:count triples whose counts add up to the columns of every row.
    const auto properties = test::split(pairs.at("Properties"), ':');
    ASSERT_EQ(properties.size() % 3, 0u);
    std::size_t columns = 0;
    for (std::size_t k = 0; k < properties.size(); k += 3) {
        EXPECT_THAT(std::string("SRIL"), HasSubstr(properties[k + 1])) << properties[k];
        columns += parse_number<std::size_t>(properties[k + 2]);
    }
    EXPECT_EQ(properties[0], "species");
    EXPECT_EQ(properties[3], "pos");
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(words(lines.at(2 + i)).size(), columns);
    }
}

TEST(ExtendedXyz, EachMaterialGetsItsChosenSpecies) {
    TemporaryDirectory dir("xyz_species");
    const DataSet set = test::make_spheres();  // materials 0, 1, 0 on spheres 0, 1, 2
    // The labels of data set "pour"; whitespace would split the column, so it becomes '_'.
    auto writer = make_writer(Format::ExtendedXyz, dir.path(), "pour",
                              {.species = {{"pour", {"glass", "wet sand"}}}});
    const auto lines = test::split(read_text(writer->write(set, {})), '\n');
    EXPECT_EQ(words(lines.at(2)).at(0), "glass");
    EXPECT_EQ(words(lines.at(3)).at(0), "wet_sand");
    EXPECT_EQ(words(lines.at(4)).at(0), "glass");
    // A data set without labels keeps the element symbols of atomic number material + 1.
    auto other = make_writer(Format::ExtendedXyz, dir / "other", "pour",
                             {.species = {{"another set", {"Si", "Fe"}}}});
    const auto fallback = test::split(read_text(other->write(set, {})), '\n');
    EXPECT_EQ(words(fallback.at(2)).at(0), "H");
    EXPECT_EQ(words(fallback.at(3)).at(0), "He");
}

TEST(ExtendedXyz, AseReadsSpeciesPositionsAndMasses) {
    const std::string python = test::python_with_ase();
    if (python.empty()) {
        GTEST_SKIP() << "needs python3 with ASE (apt-get install python3-ase)";
    }
    TemporaryDirectory dir("xyz_ase");
    const DataSet set = test::make_spheres();
    const ObjectGroup& spheres = set.group("spheres");
    const auto frame =
        make_writer(Format::ExtendedXyz, dir.path(), "pour", {.species = {{"pour", {"Si", "Fe"}}}})
            ->write(set, {5, 0.1 + 0.2});
    {
        std::ofstream script(dir / "read.py");
        script << "import sys, ase.io\n"
                  "a = ase.io.read(sys.argv[1], format='extxyz')\n"
                  "print(' '.join(a.get_chemical_symbols()))\n"
                  "for p in a.get_positions(): print(' '.join(repr(float(x)) for x in p))\n"
                  "print(' '.join(repr(float(m)) for m in a.arrays['mass']))\n"
                  "print(repr(float(a.info['Time'])))\n"
                  "print(' '.join(repr(float(x)) for x in a.cell.lengths()))\n"
                  "print(' '.join(str(b) for b in a.pbc))\n";
    }
    const std::string command = python + " " + (dir / "read.py").string() + " " + frame.string() +
                                " > " + (dir / "out.txt").string() + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << read_text(dir / "out.txt");
    const auto lines = test::split(read_text(dir / "out.txt"), '\n');
    ASSERT_EQ(lines.size(), 8u) << read_text(dir / "out.txt");
    EXPECT_EQ(lines[0], "Si Fe Si");
    for (std::size_t i = 0; i < 3; ++i) {
        // Python's float() reads the shortest round-trip digits back to the same double.
        const auto position = words(lines[1 + i]);
        const auto centre = dem::centre(spheres, i);
        for (std::size_t c = 0; c < 3; ++c) {
            EXPECT_EQ(parse_number<double>(position.at(c)), centre[c]) << i << "," << c;
        }
    }
    const auto masses = words(lines[4]);
    ASSERT_EQ(masses.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        // Written as the float's shortest digits, read as a double: exact once rounded to float.
        EXPECT_EQ(static_cast<float>(parse_number<double>(masses[i])),
                  spheres.attribute("mass").at<float>(i));
    }
    EXPECT_EQ(parse_number<double>(lines[5]), 0.1 + 0.2);
    EXPECT_THAT(words(lines[6]), ElementsAre("2001.0", "3002.0", "4003.0"));
    EXPECT_EQ(lines[7], "False False False");
}

// ---- CSV ----

TEST(Csv, HeaderRowThenOneRowPerSphere) {
    TemporaryDirectory dir("csv");
    const DataSet set = test::make_spheres();
    const ObjectGroup& spheres = set.group("spheres");
    const auto path = make_writer(Format::Csv, dir.path(), "pour")->write(set, {3, 0});
    EXPECT_EQ(path, dir / "pour_00000003.csv");
    const auto lines = test::split(read_text(path), '\n');
    ASSERT_EQ(lines.size(), 4u);
    // id, the centre, then every other attribute in the group's order (scenes and simulators
    // may add attributes; each becomes columns) but the steering selection.
    std::string expected = "id,x,y,z";
    for (const Attribute& attribute : spheres.attributes()) {
        if (attribute.name() == "position" || attribute.name() == "position_low" ||
            attribute.name() == dem::kSelected) {
            continue;
        }
        const std::size_t n = component_count(attribute.type());
        for (std::size_t c = 0; c < n; ++c) {
            expected += "," + attribute.name() + (n > 1 ? std::string("_") + "xyzw"[c] : "");
        }
    }
    EXPECT_EQ(lines[0], expected);
    EXPECT_THAT(lines[0],
                StartsWith("id,x,y,z,velocity_x,velocity_y,velocity_z,angular_velocity_x,"
                           "angular_velocity_y,angular_velocity_z,orientation_x,orientation_y,"
                           "orientation_z,orientation_w,force_x,force_y,force_z,torque_x,torque_y,"
                           "torque_z,radius,mass,material"));
    const auto header = test::split(lines[0], ',');
    for (std::size_t i = 0; i < 3; ++i) {
        const auto row = test::split(lines[1 + i], ',');
        ASSERT_EQ(row.size(), header.size());
        std::map<std::string, std::string> field;
        for (std::size_t k = 0; k < header.size(); ++k) {
            field[header[k]] = row[k];
        }
        EXPECT_EQ(field["id"], std::to_string(i));
        const auto centre = dem::centre(spheres, i);
        EXPECT_EQ(parse_number<double>(field["x"]), centre[0]);
        EXPECT_EQ(parse_number<double>(field["y"]), centre[1]);
        EXPECT_EQ(parse_number<double>(field["z"]), centre[2]);
        EXPECT_EQ(parse_number<float>(field["velocity_y"]), static_cast<float>(-1.0 / 3.0));
        EXPECT_EQ(parse_number<float>(field["orientation_w"]), 1.f);
        EXPECT_EQ(parse_number<float>(field["radius"]), spheres.attribute("radius").at<float>(i));
        EXPECT_EQ(field["material"], std::to_string(i % 2));
    }
}

// ---- atomic replacement ----

TEST(AtomicFile, ReplacesWholeFilesAndLeavesNoTemporaries) {
    TemporaryDirectory dir("atomic");
    write_file_atomically(dir / "f.txt", std::string_view("old"));
    write_file_atomically(dir / "f.txt", std::string_view("new content"), Durability::Sync);
    EXPECT_EQ(read_text(dir / "f.txt"), "new content");
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        ++files;
        EXPECT_EQ(entry.path().filename(), "f.txt");
    }
    EXPECT_EQ(files, 1u);
}

TEST(AtomicFile, AFailedWriteKeepsWhatWasThere) {
    TemporaryDirectory dir("atomic_fail");
    // A non-empty directory cannot be replaced by a file: the rename fails.
    std::filesystem::create_directories(dir / "frame.csv/keep");
    EXPECT_THAT([&] { write_file_atomically(dir / "frame.csv", std::string_view("x")); },
                ThrowsMessage<Error>(AllOf(HasSubstr((dir / "frame.csv").string()),
                                           HasSubstr("previous file, if any, is unchanged"))));
    EXPECT_TRUE(std::filesystem::is_directory(dir / "frame.csv/keep"));
    // And a missing folder is reported, not created behind the caller's back.
    EXPECT_THAT([&] { write_file_atomically(dir / "no/such/f.txt", std::string_view("x")); },
                ThrowsMessage<Error>(HasSubstr("no/such/f.txt")));
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        ++files;
    }
    EXPECT_EQ(files, 1u);  // no temporary left behind
}

}  // namespace
}  // namespace viper::output

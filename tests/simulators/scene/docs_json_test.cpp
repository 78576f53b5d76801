// docs_json_test.cpp — every JSON example of the documentation loads as written.
//
// The ```json blocks of docs/*.md are found when the test runs, so a new block is covered
// without touching this file; docs/examples/*.json are loaded as files. Each scene is loaded and
// its simulator started for one step, as `viper run` would. A block that is
// deliberately a piece of a scene (a section such as "labsphere": {...}) is marked by the line
// `<!-- fragment -->` just before its fence: it must still be valid JSON once wrapped in { }.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/labsphere/labsphere_data.hpp"
#include "libcompute/simulators/scene/json_reader.hpp"
#include "libcompute/simulators/scene/scene.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"
#include "support/test_context.hpp"

namespace viper::scene {
namespace {

const std::filesystem::path kDocs =
    std::filesystem::path(VIPER_TEST_DATA_DIR) / ".." / ".." / "docs";
constexpr std::string_view kFragmentMark = "<!-- fragment -->";

struct JsonBlock {
    std::string where;  // "scene-format.md:11"
    std::string text;
    bool fragment = false;
};

std::string trimmed(const std::string& line) {
    const auto begin = line.find_first_not_of(" \t");
    const auto end = line.find_last_not_of(" \t\r");
    return begin == std::string::npos ? std::string() : line.substr(begin, end - begin + 1);
}

// The ```json fences of a markdown file (indented fences inside lists included).
std::vector<JsonBlock> json_blocks(const std::filesystem::path& markdown) {
    std::ifstream file(markdown);
    std::vector<JsonBlock> blocks;
    std::string line;
    std::string previous;  // the last non-empty line before a fence
    std::size_t number = 0;
    JsonBlock* open = nullptr;
    while (std::getline(file, line)) {
        ++number;
        const std::string text = trimmed(line);
        if (open) {
            if (text == "```") {
                open = nullptr;
                previous = text;
            } else {
                open->text += line + "\n";
            }
            continue;
        }
        if (text == "```json") {
            blocks.push_back({markdown.filename().string() + ":" + std::to_string(number), "",
                              previous == kFragmentMark});
            open = &blocks.back();
        } else if (!text.empty()) {
            previous = text;
        }
    }
    return blocks;
}

// Starts the scene's simulator on its data sets with the scene's program and runs one step, as
// `viper run` would: the simulators refuse what the loader cannot know about (a DEM sphere group
// other than "spheres", the fast program for LabSphere objects).
// The program is the scene's, else viper run's default: fast, thesis for LabSphere objects.
void run_one_step(Scene scene) {
    bool labsphere = false;
    for (const DataSet& set : scene.data_sets.all()) {
        labsphere = labsphere || labsphere::has_labsphere_objects(set);
    }
    const std::string name = scene.run.program.value_or(labsphere ? "thesis" : "fast");
    if (scene.simulator == "sph") {
        const auto& steps = program_steps(sph::SphSimulator::named_programs(), name, "SPH");
        sph::SphSimulator simulator(testing::test_context(), std::move(scene.data_sets));
        simulator.control_sequence().program(steps);
        simulator.run_iterations(1);
        return;
    }
    const auto& steps = program_steps(dem::DemSimulator::named_programs(), name, "DEM");
    dem::DemSimulator simulator(testing::test_context(), std::move(scene.data_sets));
    simulator.control_sequence().program(steps);
    simulator.run_iterations(1);
}

std::string error_of(const JsonBlock& block) {
    try {
        if (block.fragment) {
            parse_json("{" + block.text + "}", block.where);
        } else {
            run_one_step(parse_scene(block.text, block.where));
        }
    } catch (const Error& error) {
        return error.what();
    }
    return "";
}

TEST(DocsJson, EveryJsonBlockOfTheDocsLoads) {
    std::size_t scenes = 0;
    std::size_t fragments = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kDocs)) {
        if (entry.path().extension() != ".md") {
            continue;
        }
        for (const JsonBlock& block : json_blocks(entry.path())) {
            (block.fragment ? fragments : scenes) += 1;
            EXPECT_EQ(error_of(block), "")
                << block.where
                << ": this ```json block does not load and run as a scene. Fix it, or, "
                << "if it is deliberately a piece of a scene, put the line `" << kFragmentMark
                << "` before its fence (it must then be valid JSON inside { }).";
        }
    }
    // docs/scene-format.md has a DEM and an SPH scene, docs/labsphere.md a section: the test
    // would pass vacuously if the fences were no longer found.
    EXPECT_GE(scenes, 2u);
    EXPECT_GE(fragments, 1u);
}

TEST(DocsJson, EveryExampleSceneFileLoads) {
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kDocs / "examples")) {
        if (entry.path().extension() != ".json") {
            continue;
        }
        ++files;
        EXPECT_NO_THROW(run_one_step(load_scene(entry.path()))) << entry.path();
    }
    EXPECT_GE(files, 4u);  // labsphere, sph_dam_break, sph_drop, sph_hydrostatic
}

TEST(DocsJson, TheFragmentMarkIsTheLineBeforeTheFence) {
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "viper_docs_test.md";
    {
        std::ofstream out(file);
        out << "text\n\n<!-- fragment -->\n```json\n\"a\": 1\n```\n\n```json\n{\"b\": 2}\n```\n";
    }
    const auto blocks = json_blocks(file);
    std::filesystem::remove(file);
    ASSERT_EQ(blocks.size(), 2u);
    EXPECT_TRUE(blocks[0].fragment);
    EXPECT_EQ(blocks[0].text, "\"a\": 1\n");
    EXPECT_EQ(blocks[0].where, "viper_docs_test.md:4");
    EXPECT_FALSE(blocks[1].fragment);
    EXPECT_EQ(error_of(blocks[0]), "");
}

}  // namespace
}  // namespace viper::scene

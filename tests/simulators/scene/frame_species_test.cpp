// frame_species_test.cpp — run.output.species: the labels of the materials in extended XYZ
// frames (scene::frame_species), the material's name unless the scene chooses another.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "libcompute/simulators/scene/scene.hpp"
#include "simulators/scene/scene_errors.hpp"

namespace viper::scene {
namespace {

using test_support::error_of;
using ::testing::ElementsAre;

// Two data sets (the second adds a material to its base's) and OUTPUT as run.output.
std::string scene_with_output(const std::string& output) {
    std::string text = R"({ "version": 1, "datasets": [
    { "name": "dry", "materials": [ { "name": "glass", "density": 2500, "stiffness": 1e5 },
                                    { "name": "steel", "density": 7800, "stiffness": 2e5 } ] },
    { "name": "wet", "base": "dry",
      "materials": [ { "name": "wet sand", "density": 2000, "stiffness": 1e5 } ] } ],
  "run": { "output": OUTPUT } })";
    text.replace(text.find("OUTPUT"), 6, output);
    return text;
}

TEST(FrameSpecies, MaterialsAreLabelledByNameUnlessTheSceneChooses) {
    const Scene named = parse_scene(scene_with_output(R"({ "format": "xyz" })"), "scene.json");
    const auto names = frame_species(named);
    EXPECT_THAT(names.at("dry"), ElementsAre("glass", "steel"));
    EXPECT_THAT(names.at("wet"), ElementsAre("glass", "steel", "wet sand"));

    const Scene chosen = parse_scene(
        scene_with_output(R"({ "format": "xyz", "species": { "glass": "Si", "wet sand": "O" } })"),
        "scene.json");
    const auto labels = frame_species(chosen);
    EXPECT_THAT(labels.at("dry"), ElementsAre("Si", "steel"));
    EXPECT_THAT(labels.at("wet"), ElementsAre("Si", "steel", "O"));
}

TEST(FrameSpecies, UnknownMaterialsAndLabelsThatAreNotOneWordAreRefused) {
    EXPECT_EQ(error_of(scene_with_output(R"({ "species": { "gold": "Au" } })")),
              "scene.json: run.output.species.gold: unknown material 'gold' (known materials: "
              "glass, steel, wet sand)");
    EXPECT_EQ(error_of(scene_with_output(R"({ "species": { "glass": "S i" } })")),
              "scene.json: run.output.species.glass: a species must be one word without quotes "
              "(such as \"Si\"), got \"S i\"");
    EXPECT_EQ(error_of(scene_with_output(R"({ "species": { "glass": "" } })")),
              "scene.json: run.output.species.glass: a species must be one word without quotes "
              "(such as \"Si\"), got \"\"");
    EXPECT_EQ(error_of(scene_with_output(R"({ "species": ["Si"] })")),
              "scene.json: run.output.species: expected an object {\"material name\": "
              "\"species\", …}, got an array");
}

}  // namespace
}  // namespace viper::scene

// language_vocabulary_test.cpp — vocabulary_of(): the words of the active data set (issue 15
// §1): object types with their attributes, which types can be added, material attributes,
// parameters with their spoken names, and every data set's name.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "language_vocabularies.hpp"
#include "libcompute/steering/language.hpp"

namespace viper::steering {
namespace {

std::vector<std::string> keys(const std::vector<Word>& words) {
    std::vector<std::string> out;
    for (const Word& w : words)
        out.push_back(w.key);
    return out;
}
const Vocabulary::Type* type(const Vocabulary& v, const std::string& name) {
    for (const auto& t : v.types)
        if (t.name == name)
            return &t;
    return nullptr;
}

// A hand-made pair of data sets: the active one decides the words.
DataSets hand_sets() {
    DataSets sets;
    auto& a = sets.add("first");
    a.parameters().add("dt", 0.01f);
    a.parameters().add("bins", 8u);
    a.materials().add_attribute("density", ElementType::Float, 1.f);
    auto& balls = a.add_group("balls", ObjectType::Sphere);
    balls.add_attribute("radius", ElementType::Float, 1.f);
    balls.add_attribute("selected", ElementType::UInt, 0u);
    // A second group of the same type adds its attributes to the same type.
    auto& more = a.add_group("more balls", ObjectType::Sphere);
    more.add_attribute("radius", ElementType::Float, 1.f);
    more.add_attribute("charge", ElementType::Int, 0);
    a.add_group("crates", ObjectType::Box).add_attribute("size", ElementType::Float3, Float3{});
    auto& b = sets.add("second");
    b.parameters().add("gravity", Float3{});
    b.add_group("fluid", ObjectType::SphParticle)
        .add_attribute("pressure", ElementType::Float, 0.f);
    return sets;
}

TEST(LanguageVocabulary, TheActiveDataSetsWordsAndEveryDataSetsName) {
    DataSets sets = hand_sets();
    Vocabulary v = vocabulary_of(sets);
    EXPECT_EQ(v.data_sets, (std::vector<std::string>{"first", "second"}));
    ASSERT_EQ(v.types.size(), 2u);  // sphere (two groups) and box
    EXPECT_EQ(v.types[0].name, "sphere");
    EXPECT_EQ(keys(v.types[0].attributes),
              (std::vector<std::string>{"radius", "selected", "charge"}));
    EXPECT_EQ(v.types[0].attributes[2].type, ElementType::Int);
    EXPECT_TRUE(v.types[0].can_add);
    EXPECT_EQ(v.types[1].name, "box");
    EXPECT_FALSE(v.types[1].can_add);  // placement (§6.6) exists for spheres and SPH only
    EXPECT_EQ(keys(v.material_attributes), (std::vector<std::string>{"density"}));
    EXPECT_EQ(keys(v.parameters), (std::vector<std::string>{"bins", "dt"}));  // sorted by name
    EXPECT_EQ(v.parameters[1].spoken, (std::vector<std::string>{"time step", "delta t"}));
    EXPECT_EQ(v.parameters[0].type, ElementType::UInt);

    sets.switch_to("second");
    v = vocabulary_of(sets);
    ASSERT_EQ(v.types.size(), 1u);
    EXPECT_EQ(v.types[0].name, "sph_particle");
    EXPECT_TRUE(v.types[0].can_add);
    EXPECT_EQ(keys(v.parameters), (std::vector<std::string>{"gravity"}));
    EXPECT_TRUE(v.material_attributes.empty());
    // The words follow the switch: "double the time step" is no phrase of "second".
    EXPECT_FALSE(parse("double the time step", v).command);
    EXPECT_TRUE(parse("double the gravity", v).command);
}

TEST(LanguageVocabulary, NoDataSetsNoWords) {
    const Vocabulary v = vocabulary_of(DataSets{});
    EXPECT_TRUE(v.types.empty());
    EXPECT_TRUE(v.parameters.empty());
    EXPECT_TRUE(v.data_sets.empty());
}

TEST(LanguageVocabulary, TheSimulatorsDataSets) {
    const Vocabulary dem = vocabularies::dem_words();
    ASSERT_TRUE(type(dem, "sphere"));
    ASSERT_TRUE(type(dem, "plane"));  // the walls
    EXPECT_TRUE(type(dem, "sphere")->can_add);
    EXPECT_FALSE(type(dem, "plane")->can_add);
    EXPECT_EQ(keys(dem.material_attributes),
              (std::vector<std::string>{"density", "stiffness", "normal_damping",
                                        "tangential_damping", "friction"}));
    EXPECT_EQ(
        keys(dem.parameters),
        (std::vector<std::string>{"boundary_max_speed", "boundary_offset", "boundary_offset_low",
                                  "boundary_response_time", "boundary_target", "boundary_velocity",
                                  "domain_max", "domain_min", "dt", "external_force", "gravity"}));
    const Vocabulary sph = vocabularies::sph_words();
    ASSERT_TRUE(type(sph, "sph_particle"));
    EXPECT_TRUE(type(sph, "sph_particle")->can_add);
    const auto& attributes = keys(type(sph, "sph_particle")->attributes);
    EXPECT_NE(std::find(attributes.begin(), attributes.end(), "pressure"), attributes.end());
    const Vocabulary lab = vocabularies::labsphere_words();
    EXPECT_TRUE(type(lab, "wedge") && type(lab, "sink"));
    EXPECT_FALSE(type(lab, "wedge")->can_add);
}

}  // namespace
}  // namespace viper::steering

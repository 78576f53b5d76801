// language_errors_test.cpp — every error message of the command language, word for word
// (issue 15 §1): a phrase that does not parse, names an unknown type, attribute, parameter or
// data set, or does not fit the data model's types yields no command and one line naming the
// word and what would be valid.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "language_vocabularies.hpp"
#include "libcompute/steering/language.hpp"

namespace viper::steering {
namespace {

enum class Words { Dem, LabSphere, Hand, WallsOnly };

Vocabulary words_of(Words w) {
    switch (w) {
        case Words::Dem:
            return vocabularies::dem_words();
        case Words::LabSphere:
            return vocabularies::labsphere_words();
        case Words::Hand:
            return vocabularies::hand_words();
        case Words::WallsOnly: {
            Vocabulary v;
            v.types = {{"plane", {{"normal", {}, ElementType::Float3}}, false}};
            return v;
        }
    }
    return {};
}

std::string repeated(const std::string& word, int n) {
    std::string out;
    for (int i = 0; i < n; ++i)
        out += word;
    return out;
}

struct ErrorCase {
    Words words;
    std::string phrase;
    std::string error;
};

const std::vector<ErrorCase>& error_cases() {
    static const std::vector<ErrorCase> cases = {
        // ---- not a phrase of the grammar: the word where it stops, what would fit there ----
        {Words::Dem, "", "empty phrase; say help for the commands"},
        {Words::Dem, "please", "empty phrase; say help for the commands"},
        {Words::Dem, "foo",
         "'foo' is not a command (help, what, start, run, go, resume, continue, pause, halt, "
         "stop, step, do, ...; say help)"},
        {Words::Dem, "select 16 spheres bigger one",
         "'bigger' does not fit after 'select 16 spheres'; expected with, whose, where or the "
         "end"},
        {Words::Dem, "select 16",
         "'select 16' is incomplete; expected random, of, the, an object type (spheres), "
         "objects or everything"},
        {Words::Dem, "select 16 spheres with velocity dot x larger",
         "'select 16 spheres with velocity dot x larger' is incomplete; expected than"},
        {Words::Dem, "double",
         "'double' is incomplete; expected the, material or a parameter or attribute "
         "(boundary max speed, boundary offset, boundary offset low, boundary response time, "
         "boundary target, ...)"},
        {Words::Dem, "set the time step to",
         "'set the time step to' is incomplete; expected numbers with commas or a number"},
        {Words::Dem, "increase the time step",
         "'increase the time step' is incomplete; expected dot, by or to"},
        {Words::Dem, "double the gravity dot y dot x",
         "'dot' does not fit after 'double the gravity dot y'; expected the end"},
        {Words::Dem, "gravity.y", "'dot' does not fit after 'gravity'; expected follows or follow"},
        {Words::Dem, "select all spheres with radius larger than 1 please now",
         "'please' does not fit after 'select all spheres with radius larger than 1'; expected "
         "the end"},
        {Words::Dem, "switch to data set",
         "'switch to data set' is incomplete; expected next or a data set (pour, drop)"},
        {Words::Dem, "visualize unicorns",
         "'unicorns' does not fit after 'visualize'; expected nothing, none, the, material or an "
         "attribute (position, position low, velocity, angular velocity, orientation, ...)"},
        {Words::Hand, "switch to lab",
         "'lab' does not fit after 'switch to'; expected the, next, data, dataset or a data set "
         "('lab, wet', lab 2, Pour)"},
        {Words::Dem, "set dt to zero point one two three four five six seven",
         "'seven' does not fit after 'set dt to zero point one two three four five six'; numbers "
         "have at most six decimals"},
        {Words::Dem, std::string(1001, 'a'), "phrase too long (1001 characters; at most 1000)"},
        {Words::Dem, repeated("step ", 65), "phrase too long (65 words; at most 64)"},
        {Words::Dem, "set dt to 1e999", "'1e999' is not a finite number"},
        {Words::Dem, "set dt to nan", "'nan' is not a finite number"},
        {Words::Dem, "select all spheres with radius larger than 1e999",
         "'1e999' is not a finite number"},
        // ---- unknown names, with "did you mean" ----
        {Words::Dem, "select all sphers",
         "no object type 'sphers'; did you mean spheres? (spheres)"},
        {Words::Dem, "select 16 spheres with radus larger than 1",
         "no attribute 'radus' on spheres; did you mean radius? (radius, mass, angular velocity, "
         "force, torque, ...)"},
        {Words::Dem, "double the time stpe",
         "no parameter, attribute or material attribute 'time stpe'; did you mean time step? (dt, "
         "torque, mass, selected, density, ...)"},
        {Words::Dem, "print the radus",
         "no parameter, attribute or material attribute 'radus'; did you mean radius? (radius, "
         "mass, dt, gravity, angular velocity, ...)"},
        {Words::Dem, "set material densty to 5",
         "no material attribute 'densty'; did you mean density? (density, friction, stiffness, "
         "normal damping, tangential damping)"},
        {Words::Dem, "double the material radius",
         "no material attribute 'radius' (density, friction, stiffness, normal damping, "
         "tangential damping)"},
        {Words::Dem, "visualize material velocity",
         "no material attribute 'velocity' (density, friction, stiffness, normal damping, "
         "tangential damping)"},
        {Words::Dem, "switch to data set por",
         "no data set 'por'; did you mean pour? (pour, drop)"},
        {Words::LabSphere, "select all spheres with strength larger than 1",
         "no attribute 'strength' on spheres (angular velocity, selected, velocity, force, "
         "torque, ...)"},
        // ---- types that cannot be selected or added ----
        {Words::Dem, "select all planes", "planes cannot be selected; select spheres or objects"},
        {Words::Dem, "select all walls", "walls cannot be selected; select spheres or objects"},
        {Words::Hand, "select all planes",
         "planes cannot be selected; select spheres, boxes or objects"},
        {Words::Dem, "add 3 walls", "walls cannot be added; add spheres or objects"},
        {Words::WallsOnly, "select all objects", "no object type of this data set can be selected"},
        {Words::WallsOnly, "add 2 objects", "no object type of this data set can be added"},
        // ---- values that do not fit the data model's types ----
        {Words::Dem, "set radius dot x to 1",
         "'dot x' on radius, a float; only vectors have components (position, position low, "
         "velocity, angular velocity, orientation, ...)"},
        {Words::Dem, "set gravity dot w to 1",
         "'dot w' on gravity, a float3; its components are x, y and z"},
        {Words::Dem, "set gravity to 1, 2",
         "'1, 2' does not fit gravity, a float3; give 3 numbers separated by commas"},
        {Words::Dem, "set gravity to 1, 2, 3, 4",
         "'1, 2, 3, 4' does not fit gravity, a float3; give 3 numbers separated by commas"},
        {Words::Dem, "set dt to 1, 2, 3", "'1, 2, 3' does not fit dt, a float; give one number"},
        {Words::Dem, "set orientation dot x to 1, 2",
         "'1, 2' does not fit orientation dot x, a float; give one number"},
        {Words::Dem, "set material to 0.5",
         "'0.5' does not fit material, a uint; give a whole number from 0 to 4294967295"},
        {Words::Dem, "set material to -1",
         "'-1' does not fit material, a uint; give a whole number from 0 to 4294967295"},
        {Words::Dem, "add 0.5 to material",
         "'0.5' does not fit material, a uint; give a whole number from -4294967295 to "
         "4294967295"},
        {Words::Hand, "set charge to 0.5",
         "'0.5' does not fit charge, an int; give a whole number from -2147483648 to 2147483647"},
        {Words::Dem, "set dt to 1e39",
         "'1e39' does not fit dt, a float; give a number of magnitude below 3.4e38"},
        {Words::Dem, "divide dt by 0", "'0' cannot divide dt; give a number other than 0"},
        {Words::Dem, "set selected to 1", "'selected' changes with select and select none only"},
        {Words::Dem, "fine tune selected", "'selected' changes with select and select none only"},
        {Words::Dem, "fine tune material",
         "'material' is a uint; fine tune needs a float value or vector"},
        {Words::Dem, "visualize radius from 2 to 1",
         "'from 2 to 1' is no range; the first number must be below the second"},
        // ---- counts ----
        {Words::Dem, "step 2.5",
         "'2.5' does not fit a step count; give a whole number from 1 to 1000000000"},
        {Words::Dem, "step zero",
         "'zero' does not fit a step count; give a whole number from 1 to 1000000000"},
        {Words::Dem, "step -3",
         "'-3' does not fit a step count; give a whole number from 1 to 1000000000"},
        {Words::Dem, "select 1.5 spheres",
         "'1.5' does not fit a selection count; give a whole number from 0 to 1000000000"},
        {Words::Dem, "add 0 spheres",
         "'0' does not fit the number of objects to add; give a whole number from 1 to 1000000"},
        {Words::Dem, "add -2 spheres",
         "'-2' does not fit the number of objects to add; give a whole number from 1 to 1000000"},
        {Words::Dem, "add 2000000 spheres",
         "'2000000' does not fit the number of objects to add; give a whole number from 1 to "
         "1000000"},
        {Words::Dem, "add 10 spheres with at most 0 tries",
         "'0' does not fit the number of tries; give a whole number from 1 to 10000"},
    };
    return cases;
}

TEST(LanguageErrors, EveryErrorIsOneLineNamingTheWordAndWhatWouldBeValid) {
    for (const ErrorCase& c : error_cases()) {
        const ParseResult r = parse(c.phrase, words_of(c.words), {.seed = 7});
        EXPECT_FALSE(r.command) << c.phrase << " → " << describe(*r.command);
        EXPECT_EQ(r.error, c.error) << "phrase: " << c.phrase.substr(0, 80);
        EXPECT_EQ(r.error.find('\n'), std::string::npos);
    }
}

// The brief's example, verbatim in its shape.
TEST(LanguageErrors, AMisspeltAttributeIsAnsweredWithDidYouMean) {
    const ParseResult r =
        parse("select 16 spheres with radus larger than 1", vocabularies::dem_words());
    ASSERT_FALSE(r.command);
    EXPECT_EQ(r.error.rfind("no attribute 'radus' on spheres; did you mean radius? (radius, ", 0),
              0u)
        << r.error;
}

}  // namespace
}  // namespace viper::steering

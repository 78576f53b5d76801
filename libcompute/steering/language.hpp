// language.hpp — the command language: one grammar, from which the typed parser, the speech
// recogniser's grammar (JSGF) and the help text are all made, so they cannot disagree
// (thesis §5.3, §6; docs/steering.md).
//
// The words a phrase may use for types, attributes, parameters and data sets come from the
// simulation (Vocabulary), so "select sixteen spheres with radius larger than one" parses against
// a DEM scene and "no attribute 'radus' on spheres; did you mean radius? (radius, velocity, ...)"
// is the answer to a typo. Numbers are digits or English words ("sixteen", "zero point five",
// "minus two thousand and twelve"), at most six decimals (§5.3).
//
//   const Vocabulary words = vocabulary_of(simulator.data_sets());
//   ParseResult result = parse("double the time step", words, {.seed = 7});
//   if (result.command) session.submit(*result.command); else show(result.error);
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"
#include "libcompute/steering/command.hpp"

namespace viper::steering {

// A name the language knows, with the data model's key and its element type.
struct Word {
    std::string key;                  // "dt", "radius", "gravity"
    std::vector<std::string> spoken;  // "time step"; the key with '_' as ' ' is always accepted
    ElementType type = ElementType::Float;
};
// What a phrase may name: taken from the active data set (and the names of all data sets).
// A type with a "selected" attribute (operations.hpp) can be selected; "selected" itself is
// changed by select / select none only, so it is no target of set, double, fine tune (it can be
// visualized, printed and filtered on). Names resolve parameter first, then attribute, then
// material attribute; "material density" asks for the material attribute.
struct Vocabulary {
    struct Type {
        std::string name;  // to_string(ObjectType): "sphere", "sph_particle"
        std::vector<Word> attributes;
        bool can_add = false;  // "add <n> <type>" places new objects of this type
    };
    std::vector<Type> types;  // the object types present in the active data set
    std::vector<Word> material_attributes;
    std::vector<Word> parameters;
    std::vector<std::string> data_sets;
};
Vocabulary vocabulary_of(const DataSets& data_sets);

// Select{random}.seed and AddObjects.seed are `seed` (describe() leaves seeds out, so
// parse(describe(c), words, {.seed = s}) == c for every c parsed with seed s).
struct ParseOptions {
    std::uint64_t seed = 0;  // for Select{random} and AddObjects
};
struct ParseResult {
    std::optional<Command> command;  // set when the phrase parsed and fits the vocabulary
    std::string error;               // else one line naming the word and what would be valid
};
ParseResult parse(std::string_view phrase, const Vocabulary& words, ParseOptions options = {});

// The JSGF grammar of every phrase parse() accepts with these words (numbers included), for
// the speech recogniser (speech.hpp). Names appear by their spoken forms where they have any
// ("time step", "s p h particles"), else by their keys; a few typed words the recogniser's
// dictionary lacks ("unfreeze", "deselect") have spoken twins ("thaw", "select none").
std::string jsgf(const Vocabulary& words);
// The `help` text: every phrase form with an example, and the words of this vocabulary.
std::string help_text(const Vocabulary& words);
// The grammar as Markdown, for docs/steering.md (tests check that the file holds it).
std::string grammar_markdown();

// English number words (§5.3): "minus two thousand and twelve point five" → -2012.5; none when
// the words are not a number or carry more than six decimals. number_words(-2012.5) inverts it.
std::optional<double> parse_number_words(std::string_view words);
std::string number_words(double value);

}  // namespace viper::steering

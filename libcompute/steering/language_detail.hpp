// language_detail.hpp — internals shared by the files of the command language (not installed
// for users: language.hpp is the interface). grammar.cpp holds the phrase forms; the number
// words and the spoken names of types and parameters live beside it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace viper::steering::detail {

// The words of a phrase as the parser sees them: lowercase, '_' and '-' as spaces, "gravity.y"
// as "gravity dot y", ',' as "comma", '%' as "percent"; other punctuation dropped. Tokens that
// are numbers in digits ("-9.81", "1e-4") keep their spelling.
struct Token {
    std::string text;
    std::optional<double> number;  // set for a finite number in digits
    bool non_finite = false;       // digits that overflow ("1e999"), nan, inf
};
std::vector<Token> tokenize(std::string_view phrase);
std::string join(const std::vector<std::string>& words, std::string_view separator = " ");
// A name (a key, a spoken form, a data set) as the words it is spoken with: tokenize() and
// "comma" dropped, digits as number words.
std::vector<std::string> name_words(std::string_view name);

// Number words (§5.3): true when `word` may occur in a number ("minus", "point", "seven", ...).
bool is_number_word(std::string_view word);
// The number the words words[first, last) spell, or none.
std::optional<double> number_from_words(const std::vector<std::string>& words, std::size_t first,
                                        std::size_t last);
// The JSGF rules <number> and <integer> (and their parts) for the number words.
std::string number_jsgf_rules();
// The number grammar in the notation of help_text/grammar_markdown, one rule a line.
std::vector<std::string> number_grammar_lines();
// The shortest digits that read back as exactly `value` ("0.1", "1e-05", "-9.81").
std::string digits(double value);

// Spoken forms of an object type's name (ObjectType's to_string): singular forms first, each
// also in the plural; "sph_particle": "sph particle", "s p h particle", "fluid particle", ...
std::vector<std::string> type_forms(std::string_view type);
// The plural of a spoken type form: "sphere" → "spheres", "box" → "boxes".
std::string plural(std::string_view form);
// Spoken forms of well-known parameter and attribute keys ("dt": "time step").
std::vector<std::string> spoken_forms_of_key(std::string_view key);

// Optimal string alignment distance (Levenshtein with transpositions), for "did you mean".
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace viper::steering::detail

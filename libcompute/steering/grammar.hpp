// grammar.hpp — the internals of the command language shared by its files (not part of the
// interface; language.hpp is). grammar.cpp holds the grammar itself: the table of phrase forms
// and what each means (its builder); language_parse.cpp matches phrases against it,
// language_print.cpp prints it as JSGF, help and Markdown.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/steering/language.hpp"
#include "libcompute/steering/language_detail.hpp"

namespace viper::steering::detail {

struct Match;
struct Context;
// Makes the form's command from a match, or says in ctx.error why the words do not fit.
using Builder = bool (*)(const Match&, Context&, Command&);

struct RuleText {
    std::string_view name;  // also the JSGF rule name: lowercase letters only
    std::string_view pattern;
    std::string_view meaning;  // for help and docs
};
struct FormText {
    std::string_view id;  // also the JSGF rule name
    std::string_view pattern;
    std::string_view example;
    std::string_view meaning;
    Builder build;
};

// ---- compiled patterns ----
enum class SlotKind : std::uint8_t {
    Number,
    Count,
    Vector,
    Selectable,
    Addable,
    Target,
    Attribute,
    DataSet
};
struct SlotInfo {
    std::string_view name;
    SlotKind kind;
    std::string_view shown;  // in help
};
inline constexpr SlotInfo kSlots[] = {
    {"number", SlotKind::Number, "<number>"},
    {"count", SlotKind::Count, "<count>"},
    {"vector", SlotKind::Vector, "<x, y[, z[, w]]>"},
    {"selectable", SlotKind::Selectable, "<type>"},
    {"addable", SlotKind::Addable, "<type>"},
    {"target", SlotKind::Target, "<name>"},
    {"attribute", SlotKind::Attribute, "<name>"},
    {"dataset", SlotKind::DataSet, "<data set>"},
};
inline constexpr std::size_t kSlotCount = std::size(kSlots);

struct Node {
    enum class Kind : std::uint8_t { Word, Seq, Alt, Opt, Rule, Slot } kind = Kind::Seq;
    std::string text;  // Word: the word; Slot: the capture name
    std::string tag;   // Word: its tag
    bool typed_only = false;
    std::size_t index = 0;  // Rule: into kRules; Slot: into kSlots
    std::vector<Node> children;
};

// The table compiled once: rules[i] is rule_texts[i]'s pattern, forms[i] form_texts[i]'s.
struct Grammar {
    std::span<const RuleText> rule_texts;
    std::span<const FormText> form_texts;
    std::vector<Node> rules;
    std::vector<Node> forms;
};
const Grammar& grammar();

// ---- the words of a vocabulary, as the parser matches them ----
struct Named {
    std::string key;
    std::vector<std::string> forms;  // every form the parser accepts; front(): the key with spaces
    ElementType type = ElementType::Float;
};
struct TypeEntry {
    std::string name;
    std::string shown;  // "spheres", "sph particles"
    std::vector<std::string> forms;
    bool selectable = false;
    bool can_add = false;
    std::vector<Named> attributes;
};
struct Lexicon {
    std::vector<TypeEntry> types;
    std::vector<Named> parameters, materials, data_sets;
    // The forms each name slot may match (several entries may share a form).
    std::vector<std::string> slot_forms[kSlotCount];
    std::vector<std::size_t> slot_form_words[kSlotCount];  // words of each form
    std::size_t most_words[kSlotCount] = {};

    explicit Lexicon(const Vocabulary& words);
};

// How far a misspelt name may be from a known one to still be read as that name (and answered
// with "did you mean"): none for the shortest names, then about one edit in four letters.
inline std::size_t tolerance(std::size_t length) {
    return length <= 3 ? 0 : length <= 5 ? 1 : length <= 9 ? 2 : 3;
}

// ---- a match of a form, for its builder ----
struct Capture {
    std::string name;
    std::size_t begin = 0, end = 0;
    std::vector<double> numbers;
};
struct Match {
    const std::vector<Token>* tokens = nullptr;
    std::vector<std::string_view> tags;
    std::vector<Capture> captures;

    bool has(std::string_view tag) const {
        return std::find(tags.begin(), tags.end(), tag) != tags.end();
    }
    const Capture* capture(std::string_view name) const {
        for (const Capture& c : captures)
            if (c.name == name)
                return &c;
        return nullptr;
    }
    std::string text(const Capture& c) const {
        std::string out;
        for (std::size_t i = c.begin; i < c.end; ++i) {
            if (!out.empty() && (*tokens)[i].text != "comma")
                out += ' ';
            out += (*tokens)[i].text == "comma" ? "," : (*tokens)[i].text;
        }
        return out;
    }
};

// What a builder works with: the vocabulary's words, the options, and where it says why not.
struct Context {
    const Lexicon& lexicon;
    ParseOptions options;
    std::string error;
};

// The words of tokens[begin, end) as a data set's name is matched (name_words): commas dropped,
// digits as number words.
std::string data_set_words(const std::vector<Token>& tokens, std::size_t begin, std::size_t end);

// ---- message helpers ----
// "a, b, c, d, e, ..." of at most `most` names; "none" for none.
std::string list_of(const std::vector<std::string>& names, std::size_t most = 5);
std::vector<std::string> unique_in_order(const std::vector<std::string>& names);
std::string key_form(const std::string& key);  // "angular_velocity" → "angular velocity"
std::string type_name(ElementType type);       // "float3", "uint"
std::string with_article(const std::string& noun);

}  // namespace viper::steering::detail

// language_print.cpp — the grammar of grammar.cpp printed: the JSGF for the speech recogniser
// (PocketSphinx 0.8, §5.3), the help text with this vocabulary's words, and the Markdown of
// docs/steering.md. Same table as the parser, so they cannot disagree.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "libcompute/steering/grammar.hpp"

namespace viper::steering {
namespace detail {
namespace {

// The pattern as help shows it (tags and '#' dropped, slots by what they stand for).
std::string shown(const Node& n, bool top = true) {
    switch (n.kind) {
        case Node::Kind::Word:
            return n.text;
        case Node::Kind::Seq: {
            std::string out;
            for (const Node& c : n.children)
                out += (out.empty() ? "" : " ") + shown(c, false);
            return out;
        }
        case Node::Kind::Alt: {
            std::string out;
            for (const Node& c : n.children)
                out += (out.empty() ? "" : " | ") + shown(c, false);
            return top ? out : "(" + out + ")";
        }
        case Node::Kind::Opt:
            return "[" + shown(n.children.front(), true) + "]";
        case Node::Kind::Rule:
            return "<" + n.text + ">";
        case Node::Kind::Slot:
            return std::string(kSlots[n.index].shown);
    }
    return "";
}

// The words of the table marked '#': typed, never heard (not in the recogniser's dictionary).
void collect_typed_only(const Node& n, std::vector<std::string>& out) {
    if (n.kind == Node::Kind::Word && n.typed_only &&
        std::find(out.begin(), out.end(), n.text) == out.end())
        out.push_back(n.text);
    for (const Node& c : n.children)
        collect_typed_only(c, out);
}
std::string typed_only_words() {
    std::vector<std::string> out;
    for (const Node& f : grammar().forms)
        collect_typed_only(f, out);
    return join(out, ", ");
}

// JSGF words: lowercase letters only (the recogniser's dictionary has no others).
bool speakable(const std::string& form) {
    if (form.empty())
        return false;
    return std::all_of(form.begin(), form.end(),
                       [](char c) { return (c >= 'a' && c <= 'z') || c == ' '; });
}

struct JsgfWriter {
    std::vector<std::string> slot_alternatives[std::size(kSlots)];

    explicit JsgfWriter(const Vocabulary& words) {
        const auto add = [&](SlotKind kind, const std::string& form) {
            auto& list = slot_alternatives[static_cast<std::size_t>(kind)];
            if (speakable(form) && std::find(list.begin(), list.end(), form) == list.end())
                list.push_back(form);
        };
        const auto spoken = [](const Word& w) {
            std::vector<std::string> forms;
            for (const std::string& s : w.spoken)
                forms.push_back(join(detail::name_words(s)));
            if (forms.empty())
                forms.push_back(join(detail::name_words(w.key)));
            return forms;
        };
        for (const Vocabulary::Type& t : words.types) {
            const bool selectable = std::any_of(t.attributes.begin(), t.attributes.end(),
                                                [](const Word& w) { return w.key == "selected"; });
            for (const std::string& f : detail::type_forms(t.name)) {
                if (selectable)
                    add(SlotKind::Selectable, f);
                if (t.can_add)
                    add(SlotKind::Addable, f);
            }
            for (const Word& w : t.attributes)
                for (const std::string& f : spoken(w)) {
                    if (w.key != "selected")
                        add(SlotKind::Target, f);
                    add(SlotKind::Attribute, f);
                }
        }
        for (const Word& w : words.parameters)
            for (const std::string& f : spoken(w))
                add(SlotKind::Target, f);
        for (const Word& w : words.material_attributes)
            for (const std::string& f : spoken(w)) {
                add(SlotKind::Target, f);
                add(SlotKind::Attribute, f);
            }
        for (const std::string& name : words.data_sets)
            add(SlotKind::DataSet, join(detail::name_words(name)));
    }

    // The expansion of `n`; none: it can match nothing here (typed-only word, empty list);
    // "": it matches only the empty phrase.
    std::optional<std::string> expansion(const Node& n, bool top = true) const {
        switch (n.kind) {
            case Node::Kind::Word:
                if (n.typed_only)
                    return std::nullopt;
                return n.text;
            case Node::Kind::Seq: {
                std::string out;
                for (const Node& c : n.children) {
                    const auto e = expansion(c, false);
                    if (!e)
                        return std::nullopt;
                    if (!e->empty())
                        out += (out.empty() ? "" : " ") + *e;
                }
                return out;
            }
            case Node::Kind::Alt: {
                std::vector<std::string> parts;
                bool empty = false;
                for (const Node& c : n.children) {
                    const auto e = expansion(c, false);
                    if (!e)
                        continue;
                    if (e->empty())
                        empty = true;
                    else
                        parts.push_back(*e);
                }
                if (parts.empty())
                    return empty ? std::optional<std::string>("") : std::nullopt;
                const std::string body = join(parts, " | ");
                if (empty)
                    return "[" + body + "]";
                return top || parts.size() == 1 ? body : "(" + body + ")";
            }
            case Node::Kind::Opt: {
                const auto e = expansion(n.children.front(), true);
                if (!e || e->empty())
                    return std::string();
                return "[" + *e + "]";
            }
            case Node::Kind::Rule: {
                const auto e = expansion(grammar().rules[n.index], true);
                if (!e)
                    return std::nullopt;
                return e->empty() ? "" : "<" + n.text + ">";
            }
            case Node::Kind::Slot: {
                const SlotInfo& info = kSlots[n.index];
                if (info.kind == SlotKind::Number || info.kind == SlotKind::Count ||
                    info.kind == SlotKind::Vector)
                    return "<" + std::string(info.name) + ">";
                if (slot_alternatives[n.index].empty())
                    return std::nullopt;
                return "<" + std::string(info.name) + ">";
            }
        }
        return std::nullopt;
    }
};

std::string word_list(const std::vector<Word>& words) {
    std::vector<std::string> out;
    for (const Word& w : words) {
        std::string entry = key_form(w.key);
        std::vector<std::string> spoken;
        for (const std::string& s : w.spoken)
            if (join(detail::name_words(s)) != entry)
                spoken.push_back(s);
        if (!spoken.empty())
            entry += " (" + join(spoken, ", ") + ")";
        out.push_back(entry + " " + type_name(w.type));
    }
    return out.empty() ? "none" : join(out, ", ");
}

// "<name>" and "<name> = body;\n" (appends: GCC 12 -Wrestrict misreads operator+ here).
std::string reference(std::string_view name) {
    std::string out("<");
    out.append(name).append(">");
    return out;
}
std::string rule_line(std::string_view name, const std::string& body) {
    std::string out = reference(name);
    out.append(" = ").append(body).append(";\n");
    return out;
}

}  // namespace
}  // namespace detail

using namespace detail;  // this file's own internals

std::string jsgf(const Vocabulary& words) {
    const JsgfWriter writer(words);
    const Grammar& g = grammar();
    std::string rules;
    std::vector<std::string> public_parts;
    for (std::size_t f = 0; f < g.forms.size(); ++f) {
        const auto e = writer.expansion(g.forms[f]);
        if (!e || e->empty())
            continue;
        public_parts.push_back(reference(g.form_texts[f].id));
        rules += rule_line(g.form_texts[f].id, *e);
    }
    for (std::size_t r = 0; r < g.rules.size(); ++r) {
        const auto e = writer.expansion(g.rules[r]);
        if (e && !e->empty())
            rules += rule_line(g.rule_texts[r].name, *e);
    }
    for (std::size_t s = 0; s < std::size(kSlots); ++s)
        if (!writer.slot_alternatives[s].empty())
            rules += rule_line(kSlots[s].name, join(writer.slot_alternatives[s], " | "));
    rules += "<count> = <integer>;\n";
    rules += "<vector> = <number> comma <number> [comma <number> [comma <number>]];\n";
    rules += detail::number_jsgf_rules();
    return "#JSGF V1.0;\n\ngrammar viper;\n\npublic <command> = [please] (" +
           join(public_parts, " | ") + ") [please];\n\n" + rules;
}

std::string help_text(const Vocabulary& words) {
    const Grammar& g = grammar();
    std::string out =
        "Commands (typed or said; [optional], (a | b) alternatives, \"please\" allowed):\n";
    for (std::size_t f = 0; f < g.forms.size(); ++f)
        out += "  " + shown(g.forms[f]) + "\n      e.g. \"" + std::string(g.form_texts[f].example) +
               "\": " + std::string(g.form_texts[f].meaning) + "\n";
    out += "where\n";
    for (std::size_t r = 0; r < g.rules.size(); ++r)
        out += "  <" + std::string(g.rule_texts[r].name) + "> = " + shown(g.rules[r]) + "  (" +
               std::string(g.rule_texts[r].meaning) + ")\n";
    for (const std::string& line : detail::number_grammar_lines())
        out += "  " + line + "\n";
    out += "  <count> = a whole <number>; <x, y[, z[, w]]> = numbers separated by commas\n";
    out += "  typed only (the recogniser does not hear them): " + typed_only_words() + "\n";
    out += "Words of this data set:\n";
    std::vector<std::string> types;
    for (const Vocabulary::Type& t : words.types) {
        const Lexicon one(Vocabulary{{t}, {}, {}, {}});
        std::string entry = one.types.front().shown;
        std::vector<std::string> can;
        if (one.types.front().selectable)
            can.push_back("select");
        if (t.can_add)
            can.push_back("add");
        if (!can.empty())
            entry += " (" + join(can, ", ") + ")";
        types.push_back(entry);
    }
    out += "  <type>: " + (types.empty() ? std::string("none") : join(types, ", ")) + "\n";
    for (const Vocabulary::Type& t : words.types)
        out += "  attributes of " + detail::plural(key_form(t.name)) + ": " +
               word_list(t.attributes) + "\n";
    out += "  material attributes: " + word_list(words.material_attributes) + "\n";
    out += "  parameters: " + word_list(words.parameters) + "\n";
    out += "  data sets: " +
           (words.data_sets.empty() ? std::string("none") : join(words.data_sets, ", ")) + "\n";
    return out;
}

std::string grammar_markdown() {
    const Grammar& g = grammar();
    const auto escape = [](std::string s) {
        for (std::size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2)
            s.replace(p, 1, "\\|");
        return s;
    };
    std::string out =
        "| Phrase | Example | Command |\n"
        "|---|---|---|\n";
    for (std::size_t f = 0; f < g.forms.size(); ++f)
        out += "| `" + escape(shown(g.forms[f])) + "` | " + std::string(g.form_texts[f].example) +
               " | " + std::string(g.form_texts[f].meaning) + " |\n";
    out += "\nwhere\n\n";
    for (std::size_t r = 0; r < g.rules.size(); ++r)
        out += "- `<" + std::string(g.rule_texts[r].name) + "> = " + shown(g.rules[r]) +
               "`: " + std::string(g.rule_texts[r].meaning) + "\n";
    for (const std::string& line : detail::number_grammar_lines())
        out +=
            "- `" + line.substr(0, line.find(", or digits")) + "`" +
            (line.find(", or digits") != std::string::npos ? line.substr(line.find(", or digits"))
                                                           : std::string()) +
            "\n";
    out +=
        "- `<count>`: a whole `<number>`; `<x, y[, z[, w]]>`: two to four numbers separated by "
        "commas (\"comma\" when spoken)\n"
        "- `<type>`, `<name>`, `<data set>`: the object types, attributes, material attributes, "
        "parameters and data sets of the active data set (`help` lists them); a name is said "
        "with spaces for underscores (`time step` or `dt`, `angular velocity`)\n"
        "- typed only (not in the recogniser's grammar, whose words are all in its dictionary): " +
        typed_only_words() + "\n";
    return out;
}

}  // namespace viper::steering

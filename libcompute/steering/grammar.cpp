// grammar.cpp — the one grammar of the command language (thesis §5.3, §6) from which parse(),
// jsgf(), help_text() and grammar_markdown() are all made (language_parse.cpp,
// language_print.cpp).
//
// The grammar is data: kRules and kForms below are patterns in a small notation,
//   word          a literal word            word:tag   a literal that marks the match with `tag`
//   #word         typed only (not in JSGF: the word is not in the recogniser's dictionary)
//   [ ... ]       optional                  ( a | b )  alternatives
//   <rule>        a rule of kRules           <slot> / <slot:name>  words of the vocabulary or a
//   number
// Slots: number, count (a number that must be whole), vector (2 to 4 numbers with commas),
// selectable / addable (object types), target (parameter, attribute or material attribute),
// attribute (attribute or material attribute), dataset (a data set's name).
// The parser matches a form's pattern against the words of the phrase with backtracking and
// hands the tags and slot captures to the form's builder, which resolves names against the
// Vocabulary and checks them against the data model's types. The JSGF text and the help are
// the same patterns printed, so the recogniser hears exactly the phrases the parser reads.
#include "libcompute/steering/grammar.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace viper::steering::detail {
namespace {

// ---------------------------------------------------------------------------------------------
// The grammar
// ---------------------------------------------------------------------------------------------

// Parts shared by several forms.
constexpr RuleText kRules[] = {
    {"component", "dot (x:x | y:y | z:z | w:w)", "a vector's component"},
    {"thing", "[the] [material:material] <target> [<component>]",
     "a parameter, an attribute of the selected objects, or (after \"material\") a material "
     "attribute of theirs"},
    {"property", "[the] [material:material] <attribute> [<component>]",
     "an attribute, or (after \"material\") a material attribute"},
    {"comparison",
     "[is] ((smaller:smaller | less:smaller | lower:smaller | larger:larger | greater:larger | "
     "bigger:larger | higher:larger) than | equal:equal [to])",
     "how the filter compares"},
    {"filter", "(with | whose | where) <property> <comparison> <number>",
     "vectors compare by magnitude unless a component is named"},
    {"amount", "<number> [percent:percent]", "a modifier; p percent scales by (1 ± p/100)"},
};

// Builders (defined below the matcher).
// A command without words to resolve: "help", "start", "pause", "reset", "exit", "next data set".
template <class T>
bool build_plain(const Match&, Context&, Command& out) {
    out = T{};
    return true;
}
bool build_step(const Match&, Context&, Command&);
bool build_switch_to(const Match&, Context&, Command&);
bool build_select_all(const Match&, Context&, Command&);
bool build_select(const Match&, Context&, Command&);
bool build_double(const Match&, Context&, Command&);
bool build_halve(const Match&, Context&, Command&);
bool build_set(const Match&, Context&, Command&);
bool build_increase(const Match&, Context&, Command&);
bool build_multiply(const Match&, Context&, Command&);
bool build_divide(const Match&, Context&, Command&);
bool build_add_to(const Match&, Context&, Command&);
bool build_subtract(const Match&, Context&, Command&);
bool build_add_objects(const Match&, Context&, Command&);
bool build_print(const Match&, Context&, Command&);
bool build_visualize_nothing(const Match&, Context&, Command&);
bool build_visualize(const Match&, Context&, Command&);
bool build_gravity(const Match&, Context&, Command&);
bool build_gravity_follows(const Match&, Context&, Command&);
bool build_push(const Match&, Context&, Command&);
bool build_move_boundary(const Match&, Context&, Command&);
bool build_fine_tune(const Match&, Context&, Command&);
bool build_camera(const Match&, Context&, Command&);
bool build_stop(const Match&, Context&, Command&);

// Every phrase form, tried in this order (the first whose builder succeeds wins).
constexpr FormText kForms[] = {
    {"help", "help [me] | what can i say", "help", "Help: list the commands", build_plain<Help>},
    {"start", "(start | run | go | resume | continue) [the simulation]", "start",
     "Start the simulation", build_plain<Start>},
    {"pause", "(pause | halt) [the simulation] | stop the simulation", "pause",
     "Pause the simulation", build_plain<Pause>},
    {"step", "step [once:once | <count> [times | steps]]", "step ten times",
     "Step: advance n iterations (1 when no number is said)", build_step},
    {"steps", "(do | run | make) <count> steps", "do five steps", "Step n iterations", build_step},
    {"reset", "(reset | restart) [the simulation]", "reset",
     "Reset the data set to its initial state", build_plain<Reset>},
    {"exit", "exit | quit", "exit", "Exit", build_plain<Exit>},
    {"switchnext",
     "[switch [to]] [the] next (data set | dataset) | switch to (data set | dataset) next",
     "switch to the next data set", "SwitchDataSet to the next one, wrapping around",
     build_plain<SwitchDataSet>},
    {"switchto", "switch to [the] [data set | dataset] <dataset>", "switch to data set pour",
     "SwitchDataSet by name", build_switch_to},
    {"selectnone", "select (none | nothing) | #deselect [all | everything] | clear [the] selection",
     "select none", "SelectNone: clear the selection", build_plain<SelectNone>},
    {"selectall", "select (all:objects | everything:objects)", "select all",
     "Select every object of every selectable type", build_select_all},
    {"select",
     "select [all:all | every:all | [the] [first] <count> [random:random]] [of] [the] "
     "(<selectable> | "
     "objects:objects | everything:objects) [<filter>]",
     "select sixteen of the spheres with radius larger than zero point one",
     "Select the first n (or n random, or all) matching objects; \"objects\" spreads the count "
     "over every selectable type",
     build_select},
    {"double", "double <thing>", "double the time step", "Modify: v = 2 v", build_double},
    {"halve", "halve <thing>", "halve the radius", "Modify: v = v / 2", build_halve},
    {"set", "set <thing> [to | equal to] (<vector> | <amount>)", "set gravity to 0, -9.81, 0",
     "Modify: v = m (a vector for vector values; p percent: v = v p/100)", build_set},
    {"increase",
     "(increase:up | raise:up | decrease:down | lower:down | reduce:down) <thing> (by <amount> | "
     "to:to <number>)",
     "increase the time step by 10 percent",
     "Modify: v = v ± m, v = v (1 ± p/100), or v = m with \"to\"", build_increase},
    {"multiply", "multiply <thing> by <amount>", "multiply velocity dot y by 2", "Modify: v = v m",
     build_multiply},
    {"divide", "divide <thing> by <amount>", "divide the material density by 2",
     "Modify: v = v / m", build_divide},
    {"addto", "add <amount> to <thing>", "add 2 to velocity dot y", "Modify: v = v + m",
     build_add_to},
    {"subtract", "subtract <amount> from <thing>", "subtract one from gravity dot y",
     "Modify: v = v − m", build_subtract},
    {"addobjects",
     "add (a:one | an:one | <count>) [more | new] (<addable> | objects:objects | object:objects) "
     "[with at most <count:tries> tries]",
     "add ten spheres",
     "AddObjects at random positions in the domain (after the tries: the least intersecting "
     "one); \"objects\" spreads them over the types that can be added",
     build_add_objects},
    {"remove", "(remove | delete) [the] (selected | selection) [objects]", "remove selected",
     "RemoveSelected: delete the selected objects", build_plain<RemoveSelected>},
    {"print", "(print | what is) <thing>", "print the time step",
     "Print a parameter, or an attribute's mean over the selection", build_print},
    {"visualizenothing", "(visualize | #visualise | color by | colour by) (nothing | none)",
     "visualize nothing", "Visualize nothing: the default colours", build_visualize_nothing},
    {"visualize",
     "(visualize | #visualise | color by | colour by) <property> [from <number:from>] [to "
     "<number:to>]",
     "visualize velocity from 0 to 2",
     "Visualize an attribute by colour, over the data's range or the one given", build_visualize},
    {"summarize", "(summarize | #summarise) [the] materials", "summarize materials",
     "SummarizeMaterials: fuse identical, drop unused", build_plain<SummarizeMaterials>},
    {"gravity",
     "(enable:enable | disable:disable | freeze:freeze | #unfreeze:unfreeze | thaw:unfreeze | "
     "release:unfreeze) [the] gravity | turn [the] gravity (on:enable | off:disable) | turn "
     "(on:enable | off:disable) [the] gravity",
     "freeze gravity", "Gravity: enable, disable, freeze in world space, unfreeze", build_gravity},
    {"gravityfollows", "[the] gravity (follows | follow) [the] camera [on:on | off:off]",
     "gravity follows camera off", "GravityFollowsCamera on or off", build_gravity_follows},
    {"push", "push", "push", "Pointer mode: push objects along the hand's offset", build_push},
    {"moveboundary", "move [the] boundary", "move boundary",
     "Pointer mode: pull the boundary toward the hand", build_move_boundary},
    {"finetune", "fine tune <thing>", "fine tune gravity",
     "Pointer mode: the hand's motion adjusts a value", build_fine_tune},
    {"camera",
     "camera [mode] (two hands:two | one hand:one | shoulders:shoulders) | use (two hands:two | "
     "one hand:one | [the] shoulders:shoulders) for [the] camera",
     "camera two hands", "Pointer mode: one of the three camera modes", build_camera},
    {"stop", "stop", "stop", "Pointer mode none: the pointer moves the camera only", build_stop},
};

// ---------------------------------------------------------------------------------------------
// Patterns, compiled once
// ---------------------------------------------------------------------------------------------

Node make(Node::Kind kind) {
    Node n;
    n.kind = kind;
    return n;
}

class PatternReader {
  public:
    explicit PatternReader(std::string_view text) {
        std::string word;
        const auto flush = [&] {
            if (!word.empty())
                tokens_.push_back(word);
            word.clear();
        };
        for (std::size_t i = 0; i < text.size(); ++i) {
            const char c = text[i];
            if (c == ' ') {
                flush();
            } else if (c == '(' || c == ')' || c == '[' || c == ']' || c == '|') {
                flush();
                tokens_.emplace_back(1, c);
            } else if (c == '<') {
                flush();
                const std::size_t end = text.find('>', i);
                if (end == std::string_view::npos)
                    throw std::logic_error("grammar: unclosed '<' in " + std::string(text));
                tokens_.emplace_back(text.substr(i, end - i + 1));
                i = end;
            } else {
                word += c;
            }
        }
        flush();
    }
    Node read() {
        Node node = alternatives();
        if (pos_ != tokens_.size())
            throw std::logic_error("grammar: unexpected '" + tokens_[pos_] + "'");
        return node;
    }

  private:
    Node alternatives() {
        Node alt = make(Node::Kind::Alt);
        alt.children.push_back(sequence());
        while (pos_ < tokens_.size() && tokens_[pos_] == "|") {
            ++pos_;
            alt.children.push_back(sequence());
        }
        if (alt.children.size() == 1)
            return std::move(alt.children.front());
        return alt;
    }
    Node sequence() {
        Node seq = make(Node::Kind::Seq);
        while (pos_ < tokens_.size() && tokens_[pos_] != "|" && tokens_[pos_] != ")" &&
               tokens_[pos_] != "]")
            seq.children.push_back(item());
        if (seq.children.empty())
            throw std::logic_error("grammar: empty sequence");
        return seq;
    }
    Node item() {
        const std::string token = tokens_[pos_++];
        if (token == "(" || token == "[") {
            Node inner = alternatives();
            const char close = token == "(" ? ')' : ']';
            if (pos_ >= tokens_.size() || tokens_[pos_][0] != close)
                throw std::logic_error("grammar: unclosed " + token);
            ++pos_;
            if (token == "(")
                return inner;
            Node opt = make(Node::Kind::Opt);
            opt.children.push_back(std::move(inner));
            return opt;
        }
        if (token.front() == '<') {
            const std::string body = token.substr(1, token.size() - 2);
            const std::size_t colon = body.find(':');
            const std::string name = body.substr(0, colon);
            for (std::size_t r = 0; r < std::size(kRules); ++r)
                if (kRules[r].name == name)
                    return Node{Node::Kind::Rule, name, "", false, r, {}};
            for (std::size_t s = 0; s < std::size(kSlots); ++s)
                if (kSlots[s].name == name)
                    return Node{Node::Kind::Slot,
                                colon == std::string::npos ? name : body.substr(colon + 1),
                                "",
                                false,
                                s,
                                {}};
            throw std::logic_error("grammar: unknown rule " + token);
        }
        Node word = make(Node::Kind::Word);
        std::string text = token;
        if (text.front() == '#') {
            word.typed_only = true;
            text.erase(text.begin());
        }
        const std::size_t colon = text.find(':');
        word.text = text.substr(0, colon);
        if (colon != std::string::npos)
            word.tag = text.substr(colon + 1);
        return word;
    }

    std::vector<std::string> tokens_;
    std::size_t pos_ = 0;
};

}  // namespace

const Grammar& grammar() {
    static const Grammar g = [] {
        Grammar out{kRules, kForms, {}, {}};
        for (const RuleText& r : kRules)
            out.rules.push_back(PatternReader(r.pattern).read());
        for (const FormText& f : kForms)
            out.forms.push_back(PatternReader(f.pattern).read());
        return out;
    }();
    return g;
}

// ---- message helpers ----
std::string list_of(const std::vector<std::string>& names, std::size_t most) {
    if (names.empty())
        return "none";
    std::vector<std::string> shown(
        names.begin(), names.begin() + static_cast<std::ptrdiff_t>(std::min(most, names.size())));
    if (names.size() > most)
        shown.push_back("...");
    return join(shown, ", ");
}
std::vector<std::string> unique_in_order(const std::vector<std::string>& names) {
    std::vector<std::string> out;
    for (const std::string& n : names)
        if (std::find(out.begin(), out.end(), n) == out.end())
            out.push_back(n);
    return out;
}
std::string key_form(const std::string& key) {
    return join(detail::name_words(key));
}
// "float3", "uint": the element type as the messages name it.
std::string with_article(const std::string& noun) {
    return (noun == "int" ? "an " : "a ") + noun;
}
std::string type_name(ElementType type) {
    std::string out(to_string(type));
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Builders: resolve names, check types
// ---------------------------------------------------------------------------------------------

// The names sorted by closeness to `word`; with "did you mean" when the closest is near.
std::string unknown(const std::string& what, const std::string& word,
                    const std::vector<std::pair<std::string, std::string>>& candidates,
                    const std::string& owner = "") {
    // candidates: (form, shown name); sorted by the distance of their closest form.
    std::vector<std::pair<std::size_t, std::string>> ranked;  // distance, shown
    std::string best_form;
    std::size_t best = std::numeric_limits<std::size_t>::max();
    for (const auto& candidate : candidates) {
        // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
        const std::string& form = candidate.first;
        const std::string& shown = candidate.second;
        const std::size_t d = detail::edit_distance(word, form);
        if (d < best) {
            best = d;
            best_form = form;
        }
        auto it = std::find_if(ranked.begin(), ranked.end(),
                               [&](const auto& r) { return r.second == shown; });
        if (it == ranked.end())
            ranked.emplace_back(d, shown);
        else
            it->first = std::min(it->first, d);
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> names;
    for (const auto& r : ranked)
        names.push_back(r.second);
    std::string out = "no " + what + " '" + word + "'" + (owner.empty() ? "" : " on " + owner);
    if (!best_form.empty() && best <= tolerance(best_form.size()))
        out += "; did you mean " + best_form + "?";
    return out + " (" + list_of(names) + ")";
}

void add_candidates(std::vector<std::pair<std::string, std::string>>& out,
                    const std::vector<Named>& names) {
    for (const Named& n : names)
        for (const std::string& f : n.forms)
            out.emplace_back(f, n.forms.front());
}
const Named* find(const std::vector<Named>& names, const std::string& form) {
    for (const Named& n : names)
        if (std::find(n.forms.begin(), n.forms.end(), form) != n.forms.end())
            return &n;
    return nullptr;
}

// A resolved <thing> or <property>.
struct Resolved {
    Target target = Target::Parameter;
    std::string key;   // the base key
    std::string name;  // with the view: "gravity.y"
    std::string shown;
    ElementType type = ElementType::Float;  // of the view when a component is named
    int component = -1;
};

int component_of(const Match& m) {
    static constexpr std::string_view kLetters[] = {"x", "y", "z", "w"};
    for (int i = 0; i < 4; ++i)
        if (m.has(kLetters[i]))
            return i;
    return -1;
}

std::vector<std::string> vector_names(const std::vector<const std::vector<Named>*>& lists);

// The component named in the match ("dot y") applied to r; the names of vectors in `searched`
// are the valid ones when the value is no vector.
bool apply_component(const Match& m, Context& ctx, Resolved& r,
                     const std::vector<const std::vector<Named>*>& searched) {
    r.component = component_of(m);
    r.name = r.key;
    if (r.component < 0)
        return true;
    const char letter = "xyzw"[r.component];
    if (!is_vector(r.type)) {
        ctx.error = "'dot " + std::string(1, letter) + "' on " + r.shown + ", " +
                    with_article(type_name(r.type)) + "; only vectors have components (" +
                    list_of(vector_names(searched)) + ")";
        return false;
    }
    const std::size_t count = component_count(r.type);
    if (static_cast<std::size_t>(r.component) >= count) {
        std::string letters;
        for (std::size_t i = 0; i < count; ++i)
            letters += (i == 0 ? "" : i + 1 == count ? " and " : ", ") + std::string(1, "xyzw"[i]);
        ctx.error = "'dot " + std::string(1, letter) + "' on " + r.shown + ", " +
                    with_article(type_name(r.type)) + "; its components are " + letters;
        return false;
    }
    r.name = r.key + "." + letter;
    r.shown += std::string(" dot ") + letter;
    r.type = component_type(r.type);
    return true;
}

std::vector<std::string> vector_names(const std::vector<const std::vector<Named>*>& lists) {
    std::vector<std::string> out;
    for (const auto* list : lists)
        for (const Named& n : *list)
            if (is_vector(n.type))
                out.push_back(n.forms.front());
    return unique_in_order(out);
}

// <thing>: parameter, then attribute of a present type, then material attribute; "material"
// forces the material attribute (§6.5).
// After "material": the material attribute `word`, or false with the error naming the valid
// ones.
bool find_material_attribute(const std::string& word, Context& ctx, const Named*& found) {
    found = find(ctx.lexicon.materials, word);
    if (found)
        return true;
    std::vector<std::pair<std::string, std::string>> candidates;
    add_candidates(candidates, ctx.lexicon.materials);
    ctx.error = unknown("material attribute", word, candidates);
    return false;
}

bool resolve_thing(const Match& m, Context& ctx, Resolved& r) {
    const Capture& c = *m.capture("target");
    const std::string word = m.text(c);
    const Lexicon& lex = ctx.lexicon;
    std::vector<const std::vector<Named>*> searched;
    const Named* found = nullptr;
    if (m.has("material")) {
        if (!find_material_attribute(word, ctx, found))
            return false;
        r.target = Target::MaterialAttribute;
        searched = {&lex.materials};
    } else {
        if ((found = find(lex.parameters, word))) {
            r.target = Target::Parameter;
            searched = {&lex.parameters};
        }
        for (const TypeEntry& t : lex.types) {
            if (found)
                break;
            if ((found = find(t.attributes, word))) {
                r.target = Target::Attribute;
                for (const TypeEntry& u : lex.types)
                    searched.push_back(&u.attributes);
            }
        }
        if (!found && (found = find(lex.materials, word))) {
            r.target = Target::MaterialAttribute;
            searched = {&lex.materials};
        }
        if (!found) {
            std::vector<std::pair<std::string, std::string>> candidates;
            add_candidates(candidates, lex.parameters);
            for (const TypeEntry& t : lex.types)
                add_candidates(candidates, t.attributes);
            add_candidates(candidates, lex.materials);
            ctx.error = unknown("parameter, attribute or material attribute", word, candidates);
            return false;
        }
    }
    r.key = found->key;
    r.shown = found->forms.front();
    r.type = found->type;
    return apply_component(m, ctx, r, searched);
}

// <property> of objects of `type` (empty: of any present type; `selectable_only` for filters).
bool resolve_property(const Match& m, Context& ctx, const std::string& type, bool selectable_only,
                      Resolved& r) {
    const Capture& c = *m.capture("attribute");
    const std::string word = m.text(c);
    const Lexicon& lex = ctx.lexicon;
    const Named* found = nullptr;
    std::vector<const std::vector<Named>*> searched;
    std::string owner = "objects";
    if (m.has("material")) {
        if (!find_material_attribute(word, ctx, found))
            return false;
        r.target = Target::MaterialAttribute;
        searched = {&lex.materials};
    } else {
        for (const TypeEntry& t : lex.types) {
            if ((!type.empty() && t.name != type) || (selectable_only && !t.selectable))
                continue;
            if (!type.empty())
                owner = t.shown;
            searched.push_back(&t.attributes);
            if (!found && (found = find(t.attributes, word)))
                r.target = Target::Attribute;
        }
        if (!found && (found = find(lex.materials, word))) {
            r.target = Target::MaterialAttribute;
            searched = {&lex.materials};
        }
        if (!found) {
            std::vector<std::pair<std::string, std::string>> candidates;
            for (const auto* list : searched)
                add_candidates(candidates, *list);
            ctx.error = unknown("attribute", word, candidates, owner);
            return false;
        }
    }
    r.key = found->key;
    r.shown = found->forms.front();
    r.type = found->type;
    return apply_component(m, ctx, r, searched);
}

// An object type (or "objects": empty) that can be selected / added.
bool resolve_type(const Match& m, Context& ctx, bool for_add, std::string& type) {
    const Lexicon& lex = ctx.lexicon;
    const auto able = [&](const TypeEntry& t) { return for_add ? t.can_add : t.selectable; };
    std::vector<std::string> able_names;
    for (const TypeEntry& t : lex.types)
        if (able(t))
            able_names.push_back(t.shown);
    if (m.has("objects")) {
        if (able_names.empty()) {
            ctx.error = for_add ? "no object type of this data set can be added"
                                : "no object type of this data set can be selected";
            return false;
        }
        type.clear();
        return true;
    }
    const std::string word = m.text(*m.capture(for_add ? "addable" : "selectable"));
    for (const TypeEntry& t : lex.types) {
        if (std::find(t.forms.begin(), t.forms.end(), word) == t.forms.end())
            continue;
        if (!able(t)) {
            ctx.error = word +
                        (for_add ? " cannot be added; add " : " cannot be selected; select ") +
                        (able_names.empty() ? "nothing here" : list_of(able_names) + " or objects");
            return false;
        }
        type = t.name;
        return true;
    }
    std::vector<std::pair<std::string, std::string>> candidates;
    for (const TypeEntry& t : lex.types)
        if (able(t))
            for (const std::string& f : t.forms)
                candidates.emplace_back(f, t.shown);
    ctx.error = unknown("object type", word, candidates);
    return false;
}

constexpr double kMaxCount = 1e9;
constexpr double kMaxAdd = 1e6;
constexpr double kMaxTries = 1e4;

bool whole(const Match& m, Context& ctx, const Capture& c, const char* what, double low,
           double high, std::uint64_t& out) {
    const double v = c.numbers.front();
    if (v != std::floor(v) || v < low || v > high) {
        ctx.error = "'" + m.text(c) + "' does not fit " + what + "; give a whole number from " +
                    std::to_string(static_cast<std::uint64_t>(low)) + " to " +
                    std::to_string(static_cast<std::uint64_t>(high));
        return false;
    }
    out = static_cast<std::uint64_t>(v);
    return true;
}

bool build_step(const Match& m, Context& ctx, Command& out) {
    Step step;
    if (const Capture* c = m.capture("count"))
        if (!whole(m, ctx, *c, "a step count", 1, kMaxCount, step.count))
            return false;
    out = step;
    return true;
}
bool build_switch_to(const Match& m, Context& ctx, Command& out) {
    const Capture& c = *m.capture("dataset");
    const std::string word = data_set_words(*m.tokens, c.begin, c.end);
    if (const Named* d = find(ctx.lexicon.data_sets, word)) {
        out = SwitchDataSet{d->key};
        return true;
    }
    std::vector<std::pair<std::string, std::string>> candidates;
    for (const Named& d : ctx.lexicon.data_sets)
        candidates.emplace_back(d.forms.front(),
                                d.key.find(',') == std::string::npos ? d.key : "'" + d.key + "'");
    ctx.error = unknown("data set", word, candidates);
    return false;
}
bool build_select_all(const Match& m, Context& ctx, Command& out) {
    std::string type;  // "objects": every selectable type
    if (!resolve_type(m, ctx, false, type))
        return false;
    out = Select{};
    return true;
}
bool build_select(const Match& m, Context& ctx, Command& out) {
    Select select;
    if (!resolve_type(m, ctx, false, select.type))
        return false;
    if (const Capture* c = m.capture("count")) {
        std::uint64_t count = 0;
        if (!whole(m, ctx, *c, "a selection count", 0, kMaxCount, count))
            return false;
        select.count = count;
    }
    if (m.has("random")) {
        select.random = true;
        select.seed = ctx.options.seed;
    }
    if (m.capture("attribute")) {
        Resolved r;
        if (!resolve_property(m, ctx, select.type, true, r))
            return false;
        Filter filter;
        filter.target = r.target;
        filter.name = r.key;
        filter.component = r.component;
        filter.comparison = m.has("smaller") ? Comparison::Smaller
                            : m.has("equal") ? Comparison::Equal
                                             : Comparison::Larger;
        filter.value = m.capture("number")->numbers.front();
        select.filter = filter;
    }
    out = select;
    return true;
}

// v = v (op) m on <thing>, with the checks of the data model's types (§6.5).
bool modify(const Match& m, Context& ctx, Op op, std::vector<double> modifier, Command& out,
            const Capture* value = nullptr) {
    Resolved r;
    if (!resolve_thing(m, ctx, r))
        return false;
    if (r.target == Target::Attribute && r.key == "selected") {
        ctx.error = "'selected' changes with select and select none only";
        return false;
    }
    const std::string text = value ? m.text(*value) : detail::digits(modifier.front());
    const std::string fits =
        "'" + text + "' does not fit " + r.shown + ", " + with_article(type_name(r.type)) + "; ";
    const std::size_t components = component_count(r.type);
    if (modifier.size() > 1 && modifier.size() != components) {
        ctx.error = fits + (components == 1 ? "give one number"
                                            : "give " + std::to_string(components) +
                                                  " numbers separated by commas");
        return false;
    }
    if (op == Op::Div && modifier.front() == 0) {
        ctx.error = "'" + text + "' cannot divide " + r.shown + "; give a number other than 0";
        return false;
    }
    const ElementType scalar = component_type(r.type);
    if (scalar == ElementType::Float) {
        for (const double v : modifier)
            if (std::fabs(v) > std::numeric_limits<float>::max()) {
                ctx.error = fits + "give a number of magnitude below 3.4e38";
                return false;
            }
    } else if (op == Op::Assign || op == Op::Add || op == Op::Sub) {
        const bool is_uint = scalar == ElementType::UInt;
        const double low = is_uint ? (op == Op::Assign ? 0.0 : -4294967295.0) : -2147483648.0;
        const double high = is_uint ? 4294967295.0 : 2147483647.0;
        for (const double v : modifier)
            if (v != std::floor(v) || v < low || v > high) {
                ctx.error = fits + "give a whole number from " + detail::digits(low) + " to " +
                            detail::digits(high);
                return false;
            }
    }
    out = Modify{r.target, r.name, op, std::move(modifier)};
    return true;
}

double amount(const Match& m) {
    return m.capture("number")->numbers.front();
}
bool percent(const Match& m) {
    return m.has("percent");
}

bool build_double(const Match& m, Context& ctx, Command& out) {
    return modify(m, ctx, Op::Mul, {2}, out);
}
bool build_halve(const Match& m, Context& ctx, Command& out) {
    return modify(m, ctx, Op::Div, {2}, out);
}
bool build_set(const Match& m, Context& ctx, Command& out) {
    if (const Capture* v = m.capture("vector"))
        return modify(m, ctx, Op::Assign, v->numbers, out, v);
    const Capture* c = m.capture("number");
    if (percent(m))
        return modify(m, ctx, Op::Mul, {amount(m) / 100}, out, c);
    return modify(m, ctx, Op::Assign, {amount(m)}, out, c);
}
bool build_increase(const Match& m, Context& ctx, Command& out) {
    const Capture* c = m.capture("number");
    if (m.has("to"))
        return modify(m, ctx, Op::Assign, {amount(m)}, out, c);
    const bool up = m.has("up");
    if (percent(m))
        return modify(m, ctx, Op::Mul, {1 + (up ? 1 : -1) * amount(m) / 100}, out, c);
    return modify(m, ctx, up ? Op::Add : Op::Sub, {amount(m)}, out, c);
}
bool build_multiply(const Match& m, Context& ctx, Command& out) {
    return modify(m, ctx, Op::Mul, {percent(m) ? amount(m) / 100 : amount(m)}, out,
                  m.capture("number"));
}
bool build_divide(const Match& m, Context& ctx, Command& out) {
    return modify(m, ctx, Op::Div, {percent(m) ? amount(m) / 100 : amount(m)}, out,
                  m.capture("number"));
}
bool build_add_to(const Match& m, Context& ctx, Command& out) {
    if (percent(m))
        return modify(m, ctx, Op::Mul, {1 + amount(m) / 100}, out, m.capture("number"));
    return modify(m, ctx, Op::Add, {amount(m)}, out, m.capture("number"));
}
bool build_subtract(const Match& m, Context& ctx, Command& out) {
    if (percent(m))
        return modify(m, ctx, Op::Mul, {1 - amount(m) / 100}, out, m.capture("number"));
    return modify(m, ctx, Op::Sub, {amount(m)}, out, m.capture("number"));
}
bool build_add_objects(const Match& m, Context& ctx, Command& out) {
    AddObjects add;
    if (!resolve_type(m, ctx, true, add.type))
        return false;
    if (const Capture* c = m.capture("count"))
        if (!whole(m, ctx, *c, "the number of objects to add", 1, kMaxAdd, add.count))
            return false;
    if (const Capture* c = m.capture("tries")) {
        std::uint64_t tries = 0;
        if (!whole(m, ctx, *c, "the number of tries", 1, kMaxTries, tries))
            return false;
        add.max_tries = static_cast<std::uint32_t>(tries);
    }
    add.seed = ctx.options.seed;
    out = add;
    return true;
}
bool build_print(const Match& m, Context& ctx, Command& out) {
    Resolved r;
    if (!resolve_thing(m, ctx, r))
        return false;
    out = Print{r.target, r.name};
    return true;
}
bool build_visualize_nothing(const Match&, Context&, Command& out) {
    out = Visualize{};
    return true;
}
bool build_visualize(const Match& m, Context& ctx, Command& out) {
    Resolved r;
    if (!resolve_property(m, ctx, "", false, r))
        return false;
    Visualize v{r.target, r.name, std::nullopt, std::nullopt};
    const Capture* from = m.capture("from");
    const Capture* to = m.capture("to");
    if (from)
        v.from = from->numbers.front();
    if (to)
        v.to = to->numbers.front();
    if (from && to && !(*v.from < *v.to)) {
        ctx.error = "'from " + m.text(*from) + " to " + m.text(*to) +
                    "' is no range; the first number must be below the second";
        return false;
    }
    out = v;
    return true;
}
bool build_gravity(const Match& m, Context&, Command& out) {
    out = Gravity{m.has("disable")    ? GravityChange::Disable
                  : m.has("freeze")   ? GravityChange::Freeze
                  : m.has("unfreeze") ? GravityChange::Unfreeze
                                      : GravityChange::Enable};
    return true;
}
bool build_gravity_follows(const Match& m, Context&, Command& out) {
    out = GravityFollowsCamera{!m.has("off")};
    return true;
}
bool build_push(const Match&, Context&, Command& out) {
    out = Pointer{PointerMode::Push, Target::Parameter, ""};
    return true;
}
bool build_move_boundary(const Match&, Context&, Command& out) {
    out = Pointer{PointerMode::MoveBoundary, Target::Parameter, ""};
    return true;
}
bool build_fine_tune(const Match& m, Context& ctx, Command& out) {
    Resolved r;
    if (!resolve_thing(m, ctx, r))
        return false;
    if (r.target == Target::Attribute && r.key == "selected") {
        ctx.error = "'selected' changes with select and select none only";
        return false;
    }
    if (component_type(r.type) != ElementType::Float) {
        ctx.error = "'" + r.shown + "' is " + with_article(type_name(r.type)) +
                    "; fine tune needs a float value or vector";
        return false;
    }
    out = Pointer{PointerMode::FineTune, r.target, r.name};
    return true;
}
bool build_camera(const Match& m, Context&, Command& out) {
    out = Pointer{m.has("two")   ? PointerMode::CameraTwoHands
                  : m.has("one") ? PointerMode::CameraOneHand
                                 : PointerMode::CameraShoulders,
                  Target::Parameter, ""};
    return true;
}
bool build_stop(const Match&, Context&, Command& out) {
    out = Pointer{};
    return true;
}

}  // namespace
}  // namespace viper::steering::detail

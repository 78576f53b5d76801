// language_parse.cpp — parse(): the phrase's words matched against every form of the grammar
// (grammar.cpp) with backtracking, the tags and slot captures handed to the form's builder
// (thesis §5.3, §6). The first form whose builder makes a command wins; else the first
// builder's reason, else the word where the furthest match stopped and what would fit there.
#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "libcompute/steering/grammar.hpp"

namespace viper::steering {
namespace detail {
namespace {

// Every form the parser accepts for a name: its key with spaces, and its spoken forms.
std::vector<std::string> forms_of(const Word& word) {
    std::vector<std::string> forms{join(detail::name_words(word.key))};
    for (const std::string& s : word.spoken)
        forms.push_back(join(detail::name_words(s)));
    return forms;
}

}  // namespace

Lexicon::Lexicon(const Vocabulary& words) {
    for (const Vocabulary::Type& t : words.types) {
        TypeEntry entry;
        entry.name = t.name;
        const std::string key = join(detail::name_words(t.name));
        entry.shown = detail::plural(key);
        entry.forms = {entry.shown, key};  // the plural first: "did you mean spheres?"
        for (const std::string& f : detail::type_forms(t.name))
            entry.forms.push_back(f);
        entry.can_add = t.can_add;
        for (const Word& w : t.attributes) {
            entry.attributes.push_back({w.key, forms_of(w), w.type});
            if (w.key == "selected")
                entry.selectable = true;
        }
        types.push_back(std::move(entry));
    }
    for (const Word& w : words.parameters)
        parameters.push_back({w.key, forms_of(w), w.type});
    for (const Word& w : words.material_attributes)
        materials.push_back({w.key, forms_of(w), w.type});
    for (const std::string& name : words.data_sets) {
        const std::string form = join(detail::name_words(name));
        if (!form.empty())
            data_sets.push_back({name, {form}, ElementType::UInt});
    }
    const auto add = [&](SlotKind kind, const std::vector<std::string>& forms) {
        auto& list = slot_forms[static_cast<std::size_t>(kind)];
        list.insert(list.end(), forms.begin(), forms.end());
    };
    for (const TypeEntry& t : types) {
        // Every type, so that "select all walls" is answered "walls cannot be selected".
        add(SlotKind::Selectable, t.forms);
        add(SlotKind::Addable, t.forms);
        for (const Named& a : t.attributes) {
            add(SlotKind::Target, a.forms);
            add(SlotKind::Attribute, a.forms);
        }
    }
    for (const Named& p : parameters)
        add(SlotKind::Target, p.forms);
    for (const Named& m : materials) {
        add(SlotKind::Target, m.forms);
        add(SlotKind::Attribute, m.forms);
    }
    for (const Named& d : data_sets)
        add(SlotKind::DataSet, d.forms);
    for (std::size_t k = 0; k < std::size(kSlots); ++k) {
        auto& list = slot_forms[k];
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
        for (const std::string& f : list) {
            const auto count = static_cast<std::size_t>(std::count(f.begin(), f.end(), ' ')) + 1;
            slot_form_words[k].push_back(count);
            most_words[k] = std::max(most_words[k], count);
        }
    }
}

std::string data_set_words(const std::vector<Token>& tokens, std::size_t begin, std::size_t end) {
    std::string out;
    for (std::size_t i = begin; i < end; ++i) {
        if (tokens[i].text == "comma")
            continue;
        if (!out.empty())
            out += ' ';
        out += tokens[i].number ? number_words(*tokens[i].number) : tokens[i].text;
    }
    return out;
}

namespace {

// A non-owning callable reference for the matcher's continuations.
class Continuation {
  public:
    template <class F>
    Continuation(F& f)  // NOLINT: implicit by design
        : object_(&f), call_([](void* o, std::size_t p) { return (*static_cast<F*>(o))(p); }) {}
    bool operator()(std::size_t pos) const { return call_(object_, pos); }

  private:
    void* object_;
    bool (*call_)(void*, std::size_t);
};

class Matcher {
  public:
    Matcher(const std::vector<Token>& tokens, const Lexicon& lexicon)
        : tokens_(tokens),
          lexicon_(lexicon),
          number_memo_(tokens.size() + 1),
          span_memo_(tokens.size() + 1) {
        match_.tokens = &tokens;
        for (const Token& t : tokens)
            words_.push_back(t.text);
    }

    // Enumerates every way `node` matches from `pos`; stops when `next` returns true.
    bool node(const Node& n, std::size_t pos, Continuation next) {
        switch (n.kind) {
            case Node::Kind::Word:
                if (pos < tokens_.size() && !tokens_[pos].number && tokens_[pos].text == n.text) {
                    if (!n.tag.empty())
                        match_.tags.push_back(n.tag);
                    const bool done = next(pos + 1);
                    if (!n.tag.empty())
                        match_.tags.pop_back();
                    return done;
                }
                expect(pos, n.text);
                return false;
            case Node::Kind::Seq:
                return sequence(n.children, 0, pos, next);
            case Node::Kind::Alt:
                for (const Node& child : n.children)
                    if (node(child, pos, next))
                        return true;
                return false;
            case Node::Kind::Opt:
                return node(n.children.front(), pos, next) || next(pos);
            case Node::Kind::Rule:
                return node(grammar().rules[n.index], pos, next);
            case Node::Kind::Slot:
                return slot(n, pos, next);
        }
        return false;
    }

    Match& match() { return match_; }
    std::size_t furthest() const { return furthest_; }
    const std::vector<std::string>& expected() const { return expected_; }
    void expect(std::size_t pos, const std::string& what) {
        if (pos > furthest_) {
            furthest_ = pos;
            expected_.clear();
        }
        if (pos == furthest_ &&
            std::find(expected_.begin(), expected_.end(), what) == expected_.end())
            expected_.push_back(what);
    }

  private:
    bool sequence(const std::vector<Node>& items, std::size_t i, std::size_t pos,
                  Continuation next) {
        if (i == items.size())
            return next(pos);
        auto rest = [&](std::size_t p) { return sequence(items, i + 1, p, next); };
        return node(items[i], pos, rest);
    }

    bool with_capture(const Node& n, std::size_t begin, std::size_t end,
                      std::vector<double> numbers, Continuation next) {
        match_.captures.push_back({n.text, begin, end, std::move(numbers)});
        const bool done = next(end);
        match_.captures.pop_back();
        return done;
    }

    // The numbers that start at `pos`, longest first: one token in digits, or number words.
    const std::vector<std::pair<std::size_t, double>>& numbers_at(std::size_t pos) {
        if (!number_memo_[pos])
            number_memo_[pos] = find_numbers(pos);
        return *number_memo_[pos];
    }
    std::vector<std::pair<std::size_t, double>> find_numbers(std::size_t pos) const {
        std::vector<std::pair<std::size_t, double>> out;
        if (pos >= tokens_.size())
            return out;
        if (tokens_[pos].number) {
            out.emplace_back(pos + 1, *tokens_[pos].number);
            return out;
        }
        std::size_t run = pos;
        while (run < tokens_.size() && !tokens_[run].number &&
               detail::is_number_word(tokens_[run].text))
            ++run;
        if (run == pos)
            return out;
        for (std::size_t end = run; end > pos; --end)
            if (const auto value = detail::number_from_words(words_, pos, end))
                out.emplace_back(end, *value);
        return out;
    }

    bool vector_from(const Node& n, std::size_t begin, std::size_t pos,
                     std::vector<double>& numbers, Continuation next) {
        for (const auto& [end, value] : numbers_at(pos)) {
            numbers.push_back(value);
            if (numbers.size() < 4 && end < tokens_.size() && tokens_[end].text == "comma" &&
                vector_from(n, begin, end + 1, numbers, next))
                return true;
            if (numbers.size() >= 2 && with_capture(n, begin, end, numbers, next))
                return true;
            numbers.pop_back();
        }
        return false;
    }

    bool slot(const Node& n, std::size_t pos, Continuation next) {
        const SlotInfo& info = kSlots[n.index];
        switch (info.kind) {
            case SlotKind::Number:
            case SlotKind::Count: {
                const auto found = numbers_at(pos);
                if (found.empty())
                    expect(pos, info.kind == SlotKind::Count ? "a count" : "a number");
                for (const auto& [end, value] : found)
                    if (with_capture(n, pos, end, {value}, next))
                        return true;
                return false;
            }
            case SlotKind::Vector: {
                std::vector<double> numbers;
                if (vector_from(n, pos, pos, numbers, next))
                    return true;
                expect(pos, "numbers with commas");
                return false;
            }
            default:
                return name_slot(n, info, pos, next);
        }
    }

    // Spans that are a known name (longest first), then spans close to one.
    std::vector<std::pair<std::size_t, bool>> name_spans(const SlotInfo& info,
                                                         std::size_t pos) const {
        const auto k = static_cast<std::size_t>(info.kind);
        const auto& forms = lexicon_.slot_forms[k];
        const auto& form_words = lexicon_.slot_form_words[k];
        // Names have at most most_words words (data sets: digits may become several).
        const std::size_t longest = info.kind == SlotKind::DataSet ? 8 : lexicon_.most_words[k];
        std::vector<std::pair<std::size_t, bool>> spans;  // end, exact
        std::string span;
        for (std::size_t end = pos; end < tokens_.size() && end - pos < longest; ++end) {
            if (info.kind == SlotKind::DataSet) {
                // A data set's name may hold commas and digits ("lab, wet", "lab 2").
                if (end == pos && tokens_[end].text == "comma")
                    break;
                span = data_set_words(tokens_, pos, end + 1);
            } else {
                if (tokens_[end].number || tokens_[end].text == "comma")
                    break;
                if (!span.empty())
                    span += ' ';
                span += tokens_[end].text;
            }
            const bool exact = std::binary_search(forms.begin(), forms.end(), span);
            bool near = false;
            if (!exact)
                for (std::size_t i = 0; i < forms.size(); ++i) {
                    // A misspelt name keeps its number of words ("time stpe").
                    if (info.kind != SlotKind::DataSet && form_words[i] != end + 1 - pos)
                        continue;
                    const std::string& f = forms[i];
                    const std::size_t allowed = tolerance(f.size());
                    // The length difference bounds the distance from below: skip cheaply.
                    if (span.size() > f.size() + allowed || f.size() > span.size() + allowed)
                        continue;
                    if (detail::edit_distance(span, f) <= allowed) {
                        near = true;
                        break;
                    }
                }
            if (exact || near)
                spans.emplace_back(end + 1, exact);
        }
        std::stable_sort(spans.begin(), spans.end(), [](const auto& a, const auto& b) {
            return a.second != b.second ? a.second : a.second && a.first > b.first;
        });
        return spans;
    }

    // Spans that are a known name (longest first), then spans close to one (for "did you
    // mean"); the builder resolves and checks them.
    bool name_slot(const Node& n, const SlotInfo& info, std::size_t pos, Continuation next) {
        auto& memo = span_memo_[pos][n.index];
        if (!memo)
            memo = name_spans(info, pos);
        const auto& spans = *memo;
        for (const auto& [end, exact] : spans)
            if (with_capture(n, pos, end, {}, next))
                return true;
        if (spans.empty())
            expect(pos, slot_description(info.kind));
        return false;
    }

    std::string slot_description(SlotKind kind) const;

    const std::vector<Token>& tokens_;
    const Lexicon& lexicon_;
    Match match_;
    std::size_t furthest_ = 0;
    std::vector<std::string> expected_;
    std::vector<std::string> words_;  // the tokens' texts, for number_from_words
    // What numbers_at and name_spans found at each position (backtracking asks again).
    std::vector<std::optional<std::vector<std::pair<std::size_t, double>>>> number_memo_;
    std::vector<
        std::array<std::optional<std::vector<std::pair<std::size_t, bool>>>, std::size(kSlots)>>
        span_memo_;
};

// "a, b, c, d, e, ..." of at most five names.

std::string Matcher::slot_description(SlotKind kind) const {
    std::vector<std::string> names;
    switch (kind) {
        case SlotKind::Selectable:
        case SlotKind::Addable:
            for (const TypeEntry& t : lexicon_.types)
                if (kind == SlotKind::Selectable ? t.selectable : t.can_add)
                    names.push_back(t.shown);
            return "an object type (" + list_of(names) + ")";
        case SlotKind::Target:
            for (const Named& p : lexicon_.parameters)
                names.push_back(p.forms.front());
            for (const TypeEntry& t : lexicon_.types)
                for (const Named& a : t.attributes)
                    names.push_back(a.forms.front());
            return "a parameter or attribute (" + list_of(unique_in_order(names)) + ")";
        case SlotKind::Attribute:
            for (const TypeEntry& t : lexicon_.types)
                for (const Named& a : t.attributes)
                    names.push_back(a.forms.front());
            for (const Named& m : lexicon_.materials)
                names.push_back(m.forms.front());
            return "an attribute (" + list_of(unique_in_order(names)) + ")";
        case SlotKind::DataSet:
            for (const Named& d : lexicon_.data_sets)
                names.push_back(d.key.find(',') == std::string::npos ? d.key : "'" + d.key + "'");
            return "a data set (" + list_of(names) + ")";
        default:
            return "a number";
    }
}

bool same_words(const std::vector<Word>& a, const std::vector<Word>& b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].key != b[i].key || a[i].type != b[i].type || a[i].spoken != b[i].spoken)
            return false;
    return true;
}
bool same_vocabulary(const Vocabulary& a, const Vocabulary& b) {
    if (a.types.size() != b.types.size() || a.data_sets != b.data_sets ||
        !same_words(a.parameters, b.parameters) ||
        !same_words(a.material_attributes, b.material_attributes))
        return false;
    for (std::size_t i = 0; i < a.types.size(); ++i)
        if (a.types[i].name != b.types[i].name || a.types[i].can_add != b.types[i].can_add ||
            !same_words(a.types[i].attributes, b.types[i].attributes))
            return false;
    return true;
}

// The Lexicon of the vocabulary last parsed against on this thread, made again when the
// vocabulary differs (comparing costs far less than building: one parse is a few microseconds).
const Lexicon& lexicon_of(const Vocabulary& words) {
    struct Cached {
        Vocabulary words;
        std::optional<Lexicon> lexicon;
    };
    thread_local Cached cache;
    if (!cache.lexicon || !same_vocabulary(cache.words, words)) {
        cache.lexicon.reset();
        cache.words = words;
        cache.lexicon.emplace(words);
    }
    return *cache.lexicon;
}

}  // namespace
}  // namespace detail

using namespace detail;  // this file's own internals

ParseResult parse(std::string_view phrase, const Vocabulary& words, ParseOptions options) {
    constexpr std::size_t kMaxLength = 1000;
    constexpr std::size_t kMaxWords = 64;
    ParseResult result;
    if (phrase.size() > kMaxLength) {
        result.error = "phrase too long (" + std::to_string(phrase.size()) +
                       " characters; at most " + std::to_string(kMaxLength) + ")";
        return result;
    }
    std::vector<Token> tokens = detail::tokenize(phrase);
    // Politeness is allowed at either end.
    while (!tokens.empty() && tokens.front().text == "please" && !tokens.front().number)
        tokens.erase(tokens.begin());
    while (!tokens.empty() && tokens.back().text == "please" && !tokens.back().number)
        tokens.pop_back();
    if (tokens.empty()) {
        result.error = "empty phrase; say help for the commands";
        return result;
    }
    if (tokens.size() > kMaxWords) {
        result.error = "phrase too long (" + std::to_string(tokens.size()) + " words; at most " +
                       std::to_string(kMaxWords) + ")";
        return result;
    }
    for (const Token& t : tokens)
        if (t.non_finite) {
            result.error = "'" + t.text + "' is not a finite number";
            return result;
        }

    const Lexicon& lexicon = lexicon_of(words);
    Context ctx{lexicon, options, {}};
    Matcher matcher(tokens, lexicon);
    std::string first_error;
    bool matched = false;
    const Grammar& g = grammar();
    for (std::size_t f = 0; f < g.forms.size() && !result.command; ++f) {
        auto finish = [&](std::size_t pos) {
            if (pos != tokens.size()) {
                matcher.expect(pos, "the end");
                return false;
            }
            matched = true;
            Command command;
            ctx.error.clear();
            if (g.form_texts[f].build(matcher.match(), ctx, command)) {
                result.command = std::move(command);
                return true;
            }
            if (first_error.empty())
                first_error = ctx.error;
            return false;
        };
        matcher.node(g.forms[f], 0, finish);
    }
    if (result.command)
        return result;
    if (matched) {
        result.error = first_error;
        return result;
    }
    // No form matched: name the word where the furthest attempt stopped.
    const std::size_t at = matcher.furthest();
    std::vector<std::string> before;
    for (std::size_t i = 0; i < at && i < tokens.size(); ++i)
        before.push_back(tokens[i].text == "comma" ? "," : tokens[i].text);
    std::vector<std::string> expected = matcher.expected();
    if (at == 0) {
        std::vector<std::string> firsts;
        for (const std::string& e : expected)
            if (std::find(firsts.begin(), firsts.end(), e) == firsts.end())
                firsts.push_back(e);
        result.error = "'" + tokens.front().text + "' is not a command (" + list_of(firsts, 12) +
                       "; say help)";
        return result;
    }
    std::string prefix = join(before);
    for (std::size_t p; (p = prefix.find(" ,")) != std::string::npos;)
        prefix.erase(p, 1);
    std::string wanted;
    for (std::size_t i = 0; i < expected.size(); ++i)
        wanted += (i == 0 ? "" : i + 1 == expected.size() ? " or " : ", ") + expected[i];
    // "point one two three four five six seven": say why the seventh digit does not fit.
    const auto digit = [&](std::size_t i) {
        return !tokens[i].number && detail::is_number_word(tokens[i].text) &&
               parse_number_words(tokens[i].text).value_or(10) < 10;
    };
    bool seventh_decimal = at < tokens.size() && at >= 7 && tokens[at - 7].text == "point";
    for (std::size_t i = at - std::min<std::size_t>(at, 6); seventh_decimal && i <= at; ++i)
        seventh_decimal = digit(i);
    if (seventh_decimal)
        result.error = "'" + tokens[at].text + "' does not fit after '" + prefix +
                       "'; numbers have at most six decimals";
    else if (at >= tokens.size())
        result.error = "'" + prefix + "' is incomplete; expected " + wanted;
    else
        result.error =
            "'" + tokens[at].text + "' does not fit after '" + prefix + "'; expected " + wanted;
    return result;
}

}  // namespace viper::steering

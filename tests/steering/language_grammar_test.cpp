// language_grammar_test.cpp — the recogniser's grammar (JSGF), the help text and the Markdown
// grammar come from the same table as the parser (issue 15 §1): every table phrase, spoken, is
// in the JSGF; every phrase the JSGF generates is one the parser reads; every help example
// parses; every JSGF word is in PocketSphinx's dictionary.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "language_cases.hpp"
#include "libcompute/steering/language.hpp"

namespace viper::steering {
namespace {

// ---- a tiny JSGF reader and matcher (the subset jsgf() writes) ----
struct Expr {
    enum Kind { Word, Ref, Seq, Alt, Opt } kind = Seq;
    std::string text;
    std::vector<Expr> children;
};

class Jsgf {
  public:
    explicit Jsgf(const std::string& text) {
        std::istringstream in(text);
        std::string line, body;
        std::getline(in, line);
        header_ = line;
        while (std::getline(in, line))
            body += line + "\n";
        std::size_t start = 0;
        for (std::size_t end; (end = body.find(';', start)) != std::string::npos; start = end + 1) {
            std::string statement = body.substr(start, end - start);
            const std::size_t first = statement.find_first_not_of(" \n");
            if (first == std::string::npos)
                continue;
            statement = statement.substr(first);
            if (statement.rfind("grammar ", 0) == 0) {
                name_ = statement.substr(8);
                continue;
            }
            bool is_public = false;
            if (statement.rfind("public ", 0) == 0) {
                is_public = true;
                statement = statement.substr(7);
            }
            const std::size_t eq = statement.find('=');
            std::string rule = trim(statement.substr(0, eq));
            rule = rule.substr(1, rule.size() - 2);  // "<name>"
            if (is_public)
                public_ = rule;
            tokens_ = split(statement.substr(eq + 1));
            pos_ = 0;
            rules_[rule] = alternatives();
            if (pos_ != tokens_.size())
                throw std::runtime_error("unexpected " + tokens_[pos_] + " in " + rule);
        }
    }
    const std::string& header() const { return header_; }
    const std::string& name() const { return name_; }
    const std::string& public_rule() const { return public_; }
    const std::map<std::string, Expr>& rules() const { return rules_; }

    bool accepts(const std::vector<std::string>& words) const {
        const auto ends = match(rules_.at(public_), {0}, words);
        return ends.count(words.size()) > 0;
    }
    std::vector<std::string> generate(std::mt19937& random) const {
        std::vector<std::string> out;
        expand(rules_.at(public_), random, out);
        return out;
    }
    // Every word that a rule body holds.
    std::set<std::string> words() const {
        std::set<std::string> out;
        for (const auto& [name, e] : rules_)
            collect(e, out);
        return out;
    }
    std::set<std::string> references() const {
        std::set<std::string> out;
        for (const auto& [name, e] : rules_)
            refs(e, out);
        return out;
    }

  private:
    static std::string trim(std::string s) {
        while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
            s.pop_back();
        while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
            s.erase(s.begin());
        return s;
    }
    static std::vector<std::string> split(const std::string& s) {
        std::vector<std::string> out;
        std::string word;
        for (std::size_t i = 0; i < s.size(); ++i) {
            const char c = s[i];
            if (std::isspace(static_cast<unsigned char>(c))) {
                if (!word.empty())
                    out.push_back(word);
                word.clear();
            } else if (c == '(' || c == ')' || c == '[' || c == ']' || c == '|') {
                if (!word.empty())
                    out.push_back(word);
                word.clear();
                out.emplace_back(1, c);
            } else {
                word += c;
            }
        }
        if (!word.empty())
            out.push_back(word);
        return out;
    }
    Expr alternatives() {
        Expr alt{Expr::Alt, "", {}};
        alt.children.push_back(sequence());
        while (pos_ < tokens_.size() && tokens_[pos_] == "|") {
            ++pos_;
            alt.children.push_back(sequence());
        }
        return alt;
    }
    Expr sequence() {
        Expr seq{Expr::Seq, "", {}};
        while (pos_ < tokens_.size() && tokens_[pos_] != "|" && tokens_[pos_] != ")" &&
               tokens_[pos_] != "]") {
            const std::string t = tokens_[pos_++];
            if (t == "(" || t == "[") {
                Expr inner = alternatives();
                if (pos_ >= tokens_.size() || tokens_[pos_] != (t == "(" ? ")" : "]"))
                    throw std::runtime_error("unclosed " + t);
                ++pos_;
                if (t == "[")
                    inner = Expr{Expr::Opt, "", {inner}};
                seq.children.push_back(inner);
            } else if (t.front() == '<') {
                seq.children.push_back({Expr::Ref, t.substr(1, t.size() - 2), {}});
            } else {
                seq.children.push_back({Expr::Word, t, {}});
            }
        }
        if (seq.children.empty())
            throw std::runtime_error("empty expansion");
        return seq;
    }
    std::set<std::size_t> match(const Expr& e, const std::set<std::size_t>& from,
                                const std::vector<std::string>& w) const {
        std::set<std::size_t> out;
        switch (e.kind) {
            case Expr::Word:
                for (const std::size_t p : from)
                    if (p < w.size() && w[p] == e.text)
                        out.insert(p + 1);
                return out;
            case Expr::Ref:
                return match(rules_.at(e.text), from, w);
            case Expr::Seq:
                out = from;
                for (const Expr& c : e.children)
                    out = match(c, out, w);
                return out;
            case Expr::Alt:
                for (const Expr& c : e.children)
                    for (const std::size_t p : match(c, from, w))
                        out.insert(p);
                return out;
            case Expr::Opt:
                out = match(e.children.front(), from, w);
                out.insert(from.begin(), from.end());
                return out;
        }
        return out;
    }
    void expand(const Expr& e, std::mt19937& random, std::vector<std::string>& out) const {
        switch (e.kind) {
            case Expr::Word:
                out.push_back(e.text);
                return;
            case Expr::Ref:
                expand(rules_.at(e.text), random, out);
                return;
            case Expr::Seq:
                for (const Expr& c : e.children)
                    expand(c, random, out);
                return;
            case Expr::Alt:
                expand(e.children[random() % e.children.size()], random, out);
                return;
            case Expr::Opt:
                if (random() % 2)
                    expand(e.children.front(), random, out);
                return;
        }
    }
    static void collect(const Expr& e, std::set<std::string>& out) {
        if (e.kind == Expr::Word)
            out.insert(e.text);
        for (const Expr& c : e.children)
            collect(c, out);
    }
    static void refs(const Expr& e, std::set<std::string>& out) {
        if (e.kind == Expr::Ref)
            out.insert(e.text);
        for (const Expr& c : e.children)
            refs(c, out);
    }

    std::string header_, name_, public_;
    std::map<std::string, Expr> rules_;
    std::vector<std::string> tokens_;
    std::size_t pos_ = 0;
};

// A typed phrase as it is spoken: digits as number words, "gravity.y" as "gravity dot y",
// ',' as "comma", '%' as "percent", lowercase, no punctuation.
std::vector<std::string> spoken(const std::string& phrase) {
    std::string spaced;
    for (const char c : phrase) {
        if (c == ',')
            spaced += " comma ";
        else if (c == '%')
            spaced += " percent ";
        else if (c == '(' || c == ')' || c == '!' || c == '?')
            spaced += ' ';
        else
            spaced += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    std::vector<std::string> out;
    std::istringstream in(spaced);
    for (std::string word; in >> word;) {
        char* end = nullptr;
        const double value = std::strtod(word.c_str(), &end);
        if (end == word.c_str() + word.size()) {
            std::istringstream number(number_words(value));
            for (std::string w; number >> w;)
                out.push_back(w);
            continue;
        }
        std::string piece;
        for (const char c : word + " ") {
            if (c == '.' || c == '_' || c == '-' || c == ' ') {
                if (!piece.empty())
                    out.push_back(piece);
                piece.clear();
                if (c == '.' && &c != &word.back())
                    out.push_back("dot");
            } else {
                piece += c;
            }
        }
    }
    // A trailing '.' ("Start.") is no "dot".
    if (!out.empty() && out.back() == "dot")
        out.pop_back();
    return out;
}

std::string joined(const std::vector<std::string>& words) {
    std::string out;
    for (const auto& w : words)
        out += (out.empty() ? "" : " ") + w;
    return out;
}

bool is_syntax_error(const std::string& error) {
    return error.find("does not fit after") != std::string::npos ||
           error.find("is not a command") != std::string::npos ||
           error.find("is incomplete") != std::string::npos;
}

TEST(LanguageGrammar, JsgfIsWellFormedAndEveryRuleIsDefinedAndUsed) {
    for (const auto& table : cases::tables()) {
        const std::string text = jsgf(table.words());
        const Jsgf grammar(text);
        EXPECT_EQ(grammar.header(), "#JSGF V1.0;");
        EXPECT_EQ(grammar.name(), "viper");
        EXPECT_EQ(grammar.public_rule(), "command");
        const std::set<std::string> used = grammar.references();
        for (const std::string& r : used)
            EXPECT_TRUE(grammar.rules().count(r)) << table.name << ": <" << r << "> is not defined";
        for (const auto& [name, e] : grammar.rules())
            EXPECT_TRUE(name == "command" || used.count(name))
                << table.name << ": <" << name << "> is never used";
        // Words: lowercase letters only (PocketSphinx's dictionary has no digits or '_').
        for (const std::string& w : grammar.words())
            for (const char c : w)
                EXPECT_TRUE(c >= 'a' && c <= 'z') << table.name << ": word '" << w << "'";
    }
}

TEST(LanguageGrammar, EveryJsgfWordIsInThePocketSphinxDictionary) {
    const std::filesystem::path dictionary =
        "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict";
    if (!std::filesystem::exists(dictionary))
        GTEST_SKIP() << dictionary << " is not installed (Debian pocketsphinx-en-us)";
    std::set<std::string> known;
    std::ifstream in(dictionary);
    for (std::string line; std::getline(in, line);)
        known.insert(line.substr(0, line.find(' ')));
    ASSERT_GT(known.size(), 100000u);
    for (const Vocabulary& words :
         {vocabularies::dem_words(), vocabularies::sph_words(), vocabularies::labsphere_words()})
        for (const std::string& w : Jsgf(jsgf(words)).words())
            EXPECT_TRUE(known.count(w)) << "'" << w << "' is not in " << dictionary;
}

// Every phrase of the tables that a speaker can say is a sentence of the JSGF.
TEST(LanguageGrammar, EverySpokenTablePhraseIsInTheJsgf) {
    std::size_t checked = 0;
    for (const auto& table : cases::tables()) {
        const Jsgf grammar(jsgf(table.words()));
        for (const cases::Case& c : table.cases()) {
            if (c.typed)
                continue;
            const auto words = spoken(c.phrase);
            EXPECT_TRUE(grammar.accepts(words)) << table.name << ": '" << joined(words) << "'";
            ++checked;
        }
    }
    EXPECT_GT(checked, 150u);
}

// The other direction: random sentences of the JSGF are phrases of the parser's grammar (they
// parse, or are refused for their values — "step zero", "dot w" of a float3 — never for syntax).
TEST(LanguageGrammar, EveryJsgfSentenceIsAPhraseThePaserReads) {
    std::mt19937 random(17);
    for (const auto& table : cases::tables()) {
        const Vocabulary words = table.words();
        const Jsgf grammar(jsgf(words));
        std::size_t commands = 0;
        for (int i = 0; i < 1000; ++i) {
            const std::string sentence = joined(grammar.generate(random));
            const ParseResult r = parse(sentence, words);
            EXPECT_FALSE(!r.command && is_syntax_error(r.error))
                << table.name << ": '" << sentence << "': " << r.error;
            commands += r.command ? 1 : 0;
        }
        EXPECT_GT(commands, 500u) << table.name;  // most are commands, not value errors
    }
}

std::vector<std::string> help_examples(const std::string& help) {
    std::vector<std::string> out;
    const std::string marker = "e.g. \"";
    for (std::size_t p = 0; (p = help.find(marker, p)) != std::string::npos;) {
        p += marker.size();
        out.push_back(help.substr(p, help.find('"', p) - p));
    }
    return out;
}

TEST(LanguageGrammar, EveryHelpExampleParsesAndHelpHasOneFormPerJsgfForm) {
    const Vocabulary words = vocabularies::dem_words();
    const std::string help = help_text(words);
    const auto examples = help_examples(help);
    ASSERT_GE(examples.size(), 30u);
    for (const std::string& e : examples) {
        const ParseResult r = parse(e, words);
        EXPECT_TRUE(r.command) << "help example '" << e << "': " << r.error;
    }
    // For the DEM words every form is speakable: the public rule lists one rule per form.
    const std::string text = jsgf(words);
    const std::string public_line = text.substr(text.find("public <command>"));
    const std::string alternatives = public_line.substr(0, public_line.find(';'));
    std::size_t forms = 0;
    for (std::size_t p = 0; (p = alternatives.find('<', p)) != std::string::npos; ++p)
        ++forms;
    EXPECT_EQ(forms - 1, examples.size());  // minus <command> itself
    // The help names this data set's words.
    for (const char* word : {"time step", "radius", "density", "spheres (select, add)", "pour"})
        EXPECT_NE(help.find(word), std::string::npos) << word;
}

TEST(LanguageGrammar, TheMarkdownGrammarHoldsEveryFormOfTheHelp) {
    const std::string markdown = grammar_markdown();
    const auto examples = help_examples(help_text(vocabularies::dem_words()));
    std::size_t rows = 0;
    for (std::size_t p = 0; (p = markdown.find("\n| `", p)) != std::string::npos; ++p)
        ++rows;
    EXPECT_EQ(rows, examples.size());
    for (const std::string& e : examples)
        EXPECT_NE(markdown.find("| " + e + " |"), std::string::npos) << e;
    EXPECT_NE(markdown.find("<filter>"), std::string::npos);
    EXPECT_NE(markdown.find("at most six decimals"), std::string::npos);
}

TEST(LanguageGrammar, FormsWithoutWordsInThisVocabularyLeaveTheJsgf) {
    // No type can be added: the recogniser is not offered "add ten spheres" (nor <addable>);
    // no data sets: the form that names one is gone.
    Vocabulary words = vocabularies::dem_words();
    for (auto& t : words.types)
        t.can_add = false;
    words.data_sets.clear();
    const Jsgf grammar(jsgf(words));
    EXPECT_FALSE(grammar.rules().count("addable"));
    EXPECT_FALSE(grammar.rules().count("switchto"));
    EXPECT_FALSE(grammar.accepts(spoken("add ten spheres")));
    EXPECT_FALSE(grammar.accepts(spoken("switch to data set pour")));
    EXPECT_TRUE(grammar.accepts(spoken("switch to next data set")));
    EXPECT_TRUE(grammar.accepts(spoken("select ten spheres")));
}

}  // namespace
}  // namespace viper::steering

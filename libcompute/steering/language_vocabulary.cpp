// language_vocabulary.cpp — the words of the command language that come from the simulation:
// tokens, the names of types, attributes, parameters and data sets, their spoken forms, and the
// edit distance behind "did you mean" (thesis §5.3, §6).
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <span>
#include <string>
#include <system_error>

#include "libcompute/runtime/data/object_group.hpp"
#include "libcompute/steering/language.hpp"
#include "libcompute/steering/language_detail.hpp"

namespace viper::steering {
namespace detail {
namespace {

bool is_trailing_punctuation(char c) {
    return c == '.' || c == '!' || c == '?' || c == ';' || c == ':' || c == ')' || c == ']' ||
           c == '"' || c == '\'';
}

// A piece without ',' or spaces: a number in digits (with '%': percent), or words.
void add_piece(std::string piece, std::vector<Token>& out) {
    while (!piece.empty() && (piece.front() == '(' || piece.front() == '[' ||
                              piece.front() == '"' || piece.front() == '\''))
        piece.erase(piece.begin());
    while (!piece.empty() && is_trailing_punctuation(piece.back()))
        piece.pop_back();
    if (piece.empty())
        return;
    bool percent = false;
    if (piece.size() > 1 && piece.back() == '%') {
        percent = true;
        piece.pop_back();
    }
    const std::size_t skip = piece.front() == '+' && piece.size() > 1 ? 1 : 0;
    double value = 0;
    const char* begin = piece.data() + skip;
    const char* end = piece.data() + piece.size();
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    const bool starts_like_number =
        std::isdigit(static_cast<unsigned char>(*begin)) || *begin == '-' || *begin == '.';
    if (ptr == end && (ec == std::errc{} || ec == std::errc::result_out_of_range)) {
        Token token{piece, std::nullopt, false};
        if (ec == std::errc{} && std::isfinite(value))
            token.number = value;
        else
            token.non_finite = true;
        out.push_back(token);
        if (percent)
            out.push_back({"percent", std::nullopt, false});
        return;
    }
    if (ptr == end && !starts_like_number) {  // from_chars read "nan" or "inf"
        out.push_back({piece, std::nullopt, true});
        return;
    }
    if (percent)
        piece += '%';
    std::string word;
    const auto flush = [&] {
        if (!word.empty())
            out.push_back({word, std::nullopt, false});
        word.clear();
    };
    for (const char c : piece) {
        if (c == '_' || c == '-') {
            flush();
        } else if (c == '.') {
            flush();
            out.push_back({"dot", std::nullopt, false});
        } else if (c == '%') {
            flush();
            out.push_back({"percent", std::nullopt, false});
        } else if (std::isalnum(static_cast<unsigned char>(c)) ||
                   static_cast<unsigned char>(c) >= 0x80) {
            word += c;
        }
    }
    flush();
    // "gravity.y." or ".5" leave a stray "dot" at an end: drop it.
    while (!out.empty() && out.back().text == "dot" && piece.back() == '.')
        out.pop_back();
}

}  // namespace

std::vector<Token> tokenize(std::string_view phrase) {
    std::vector<Token> out;
    std::string piece;
    const auto flush = [&] {
        add_piece(piece, out);
        piece.clear();
    };
    for (const char raw : phrase) {
        const auto c = static_cast<char>(std::tolower(static_cast<unsigned char>(raw)));
        if (c == ',') {
            flush();
            out.push_back({"comma", std::nullopt, false});
        } else if (std::isspace(static_cast<unsigned char>(c)) ||
                   static_cast<unsigned char>(c) < 0x20) {
            flush();
        } else {
            piece += c;
        }
    }
    flush();
    return out;
}

std::string join(const std::vector<std::string>& words, std::string_view separator) {
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (i)
            out += separator;
        out += words[i];
    }
    return out;
}

std::vector<std::string> name_words(std::string_view name) {
    std::vector<std::string> words;
    for (const Token& token : tokenize(name)) {
        if (token.text == "comma")
            continue;
        if (token.number) {
            for (const Token& w : tokenize(number_words(*token.number)))
                words.push_back(w.text);
        } else {
            words.push_back(token.text);
        }
    }
    return words;
}

std::string plural(std::string_view form) {
    std::string out(form);
    if (out.ends_with("s") || out.ends_with("x") || out.ends_with("ch") || out.ends_with("sh"))
        return out + "es";
    return out + "s";
}

std::vector<std::string> type_forms(std::string_view type) {
    // Speakable names: every word is in the recogniser's dictionary ("sph" is spelled out).
    static const std::map<std::string, std::vector<std::string>, std::less<>> kSpoken = {
        {"sphere", {"sphere", "ball"}},
        {"plane", {"plane", "wall"}},
        {"sph_particle", {"s p h particle", "fluid particle", "particle"}},
        {"lbm_cell", {"l b m cell", "lattice cell"}},
    };
    std::vector<std::string> singular;
    if (const auto it = kSpoken.find(type); it != kSpoken.end())
        singular = it->second;
    else
        singular = {join(name_words(type))};
    std::vector<std::string> forms;
    for (const std::string& s : singular) {
        forms.push_back(s);
        forms.push_back(plural(s));
    }
    return forms;
}

std::vector<std::string> spoken_forms_of_key(std::string_view key) {
    static const std::map<std::string, std::vector<std::string>, std::less<>> kSpoken = {
        {"dt", {"time step", "delta t"}},
        {"domain_min", {"domain minimum"}},
        {"domain_max", {"domain maximum"}},
        {"max_overlap", {"maximum overlap"}},
        {"angular_velocity", {"angular velocity", "spin"}},
        {"double_sphere_centre", {"double sphere centre", "double sphere center"}},
    };
    if (const auto it = kSpoken.find(key); it != kSpoken.end())
        return it->second;
    return {};
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    const std::size_t n = a.size(), m = b.size();
    // Three rows; on the stack for names of ordinary length.
    constexpr std::size_t kStack = 64;
    std::array<std::size_t, 3 * kStack> stack{};
    std::vector<std::size_t> heap;
    std::size_t* rows = stack.data();
    if (m + 1 > kStack) {
        heap.resize(3 * (m + 1));
        rows = heap.data();
    }
    const std::size_t width = m + 1 > kStack ? m + 1 : kStack;
    std::span<std::size_t> prev2(rows, m + 1), prev(rows + width, m + 1),
        row(rows + 2 * width, m + 1);
    for (std::size_t j = 0; j <= m; ++j)
        prev[j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        row[0] = i;
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            row[j] = std::min({prev[j] + 1, row[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                row[j] = std::min(row[j], prev2[j - 2] + 1);
        }
        std::swap(prev2, prev);
        std::swap(prev, row);
    }
    return prev[m];
}

}  // namespace detail

namespace {

Word word_of(const Attribute& attribute) {
    return {attribute.name(), detail::spoken_forms_of_key(attribute.name()), attribute.type()};
}

}  // namespace

Vocabulary vocabulary_of(const DataSets& data_sets) {
    Vocabulary words;
    words.data_sets = data_sets.names();
    if (data_sets.size() == 0)
        return words;
    const DataSet& active = data_sets.active();
    for (const ObjectGroup& group : active.groups()) {
        const std::string name(to_string(group.type()));
        auto it = std::find_if(words.types.begin(), words.types.end(),
                               [&](const Vocabulary::Type& t) { return t.name == name; });
        if (it == words.types.end()) {
            words.types.push_back({name, {}, false});
            it = words.types.end() - 1;
            // Placement of new objects (§6.6) exists for spheres and SPH particles.
            it->can_add =
                group.type() == ObjectType::Sphere || group.type() == ObjectType::SphParticle;
        }
        for (const Attribute& attribute : group.attributes()) {
            const bool known =
                std::any_of(it->attributes.begin(), it->attributes.end(),
                            [&](const Word& w) { return w.key == attribute.name(); });
            if (!known)
                it->attributes.push_back(word_of(attribute));
        }
    }
    for (const Attribute& attribute : active.materials().attributes())
        words.material_attributes.push_back(word_of(attribute));
    for (const Attribute& parameter : active.parameters().all())
        words.parameters.push_back(word_of(parameter));
    return words;
}

}  // namespace viper::steering

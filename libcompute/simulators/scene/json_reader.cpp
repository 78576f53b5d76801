// json_reader.cpp — see json_reader.hpp.
#include "libcompute/simulators/scene/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>

#include "libcompute/runtime/error.hpp"

namespace viper::scene {

namespace {

// Where the parser is while it reads, to name the path of a duplicate key.
struct Frame {
    bool array = false;
    std::size_t next_index = 0;  // arrays: index of the next element
    std::string key;             // objects: the key being read
    std::set<std::string> keys;  // objects: keys seen so far
};

std::string path_of(const std::vector<Frame>& frames) {
    std::string path;
    for (const Frame& frame : frames) {
        if (frame.array) {
            path += '[';
            path += std::to_string(frame.next_index == 0 ? 0 : frame.next_index - 1);
            path += ']';
        } else {
            if (!path.empty()) {
                path += '.';
            }
            path += frame.key;
        }
    }
    return path;
}

// The path of the value being read when the parser stopped: unlike path_of, the innermost
// array names the element that has not begun yet (a number that failed never began).
std::string failing_path(const std::vector<Frame>& frames) {
    std::vector<Frame> copy = frames;
    if (!copy.empty() && copy.back().array) {
        ++copy.back().next_index;
    }
    return path_of(copy);
}

// The text between the first pair of single quotes of `what` ("" if none).
std::string quoted(const std::string& what) {
    const auto open = what.find('\'');
    const auto close = open == std::string::npos ? open : what.find('\'', open + 1);
    return close == std::string::npos ? "" : what.substr(open + 1, close - open - 1);
}

struct DuplicateKey {
    std::string path;
    std::string key;
};

// nlohmann's parse_error text is "[json.exception.parse_error.101] parse error at line 3,
// column 7: syntax error while parsing …"; keep the part after the position.
std::string parse_error_reason(const std::string& what) {
    std::string reason = what;
    if (const auto bracket = reason.find("] "); bracket != std::string::npos) {
        reason = reason.substr(bracket + 2);
    }
    if (const auto column = reason.find("column "); column != std::string::npos) {
        if (const auto colon = reason.find(": ", column); colon != std::string::npos) {
            reason = reason.substr(colon + 2);
        }
    }
    return reason;
}

}  // namespace

std::string join(const std::vector<std::string>& names) {
    if (names.empty()) {
        return "none";
    }
    std::string text;
    for (const auto& name : names) {
        text += (text.empty() ? "" : ", ") + name;
    }
    return text;
}

std::string join(std::span<const std::string_view> names) {
    return join(std::vector<std::string>(names.begin(), names.end()));
}

std::string text(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

std::string text(const std::array<double, 3>& v) {
    // Appended piece by piece: "[" + std::string&& trips GCC 12's -Wrestrict (a false alarm).
    std::string out = "[";
    for (std::size_t i = 0; i < 3; ++i) {
        out += (i == 0 ? "" : ", ") + text(v[i]);
    }
    return out + "]";
}

double positive(const JsonNode& node) {
    const double value = node.number();
    if (!(value > 0)) {
        node.fail("must be > 0 (got " + node.describe() + ")");
    }
    return value;
}

double non_negative(const JsonNode& node) {
    const double value = node.number();
    if (!(value >= 0)) {
        node.fail("must be >= 0 (got " + node.describe() + ")");
    }
    return value;
}

float positive_float(const JsonNode& node) {
    positive(node);
    return node.float_value();
}

float non_negative_float(const JsonNode& node) {
    non_negative(node);
    return node.float_value();
}

TextPosition text_position(std::string_view text, std::size_t offset) {
    TextPosition position;
    offset = std::min(offset, text.size());
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++position.line;
            position.column = 1;
        } else {
            ++position.column;
        }
    }
    return position;
}

namespace {

// A first pass over the text without building anything: it finds duplicate keys and the path of
// the value the parser fails at. (nlohmann's callback parser, which would do both while building
// the document, rescans an array after each element ends: a list of 10^6 spheres took hours.)
class KeyChecker : public nlohmann::json_sax<Json> {
  public:
    std::optional<DuplicateKey> duplicate;
    struct Failure {
        std::size_t position = 0;  // bytes read when the parser stopped
        std::string token;         // the last token read
        std::string what;          // the exception's text
        int id = 0;                // nlohmann's exception id (1xx parse error, 406 number overflow)
        std::string path;
    };
    std::optional<Failure> failure;

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t&) override { return value(); }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override {
        begin_element();
        frames_.push_back(Frame{});
        return true;
    }
    bool key(string_t& key) override {
        Frame& frame = frames_.back();
        frame.key = key;
        if (!frame.keys.insert(key).second) {
            frame.key.clear();
            std::string parent = path_of(frames_);
            if (!parent.empty() && parent.back() == '.') {
                parent.pop_back();
            }
            duplicate = DuplicateKey{parent, key};
            return false;
        }
        return true;
    }
    bool end_object() override { return end(); }
    bool start_array(std::size_t) override {
        begin_element();
        frames_.push_back(Frame{true, 0, {}, {}});
        return true;
    }
    bool end_array() override { return end(); }
    bool parse_error(std::size_t position, const std::string& token,
                     const nlohmann::detail::exception& error) override {
        failure = Failure{position, token, error.what(), error.id, failing_path(frames_)};
        return false;
    }

  private:
    void begin_element() {
        if (!frames_.empty() && frames_.back().array) {
            ++frames_.back().next_index;
        }
    }
    bool value() {
        begin_element();
        return true;
    }
    bool end() {
        if (!frames_.empty()) {
            frames_.pop_back();
        }
        return true;
    }

    std::vector<Frame> frames_;
};

}  // namespace

Json parse_json(std::string_view text, const std::string& source) {
    KeyChecker checker;
    const bool valid = Json::sax_parse(text.begin(), text.end(), &checker,
                                       nlohmann::detail::input_format_t::json, /*strict=*/true,
                                       /*ignore_comments=*/true);
    if (checker.duplicate) {
        const DuplicateKey& duplicate = *checker.duplicate;
        throw InputError(source + ": " + (duplicate.path.empty() ? "" : duplicate.path + ": ") +
                         "duplicate key '" + duplicate.key + "'");
    }
    if (checker.failure) {
        const KeyChecker::Failure& failure = *checker.failure;
        if (failure.id == 406) {
            // A number beyond the range of a double (1e400, -1e400, 1e309): the parser has read
            // the whole token, so it starts token.size() bytes before the position.
            const std::string token = quoted(failure.what);
            const std::size_t start =
                failure.position >= token.size() ? failure.position - token.size() : 0;
            const TextPosition position = text_position(text, start);
            throw InputError(source + ":" + std::to_string(position.line) + ":" +
                             std::to_string(position.column) + ": " +
                             (failure.path.empty() ? "" : failure.path + ": ") + "number " +
                             (token.empty() ? std::string() : token + " ") +
                             "is beyond the range of a double (about ±1.8e308)");
        }
        if (failure.id >= 100 && failure.id < 200) {
            // The position counts from 1 and points at the character that could not be read.
            const std::size_t offset = failure.position == 0 ? 0 : failure.position - 1;
            const TextPosition position = text_position(text, offset);
            throw InputError(source + ":" + std::to_string(position.line) + ":" +
                             std::to_string(position.column) +
                             ": JSON syntax error: " + parse_error_reason(failure.what));
        }
        throw InputError(source + ": " + (failure.path.empty() ? "" : failure.path + ": ") +
                         "cannot read JSON: " + parse_error_reason(failure.what));
    }
    if (!valid) {
        throw InputError(source + ": cannot read JSON");
    }
    // The text is valid JSON without duplicate keys: build the document.
    try {
        return Json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/true,
                           /*ignore_comments=*/true);
    } catch (const Json::exception& error) {
        throw InputError(source + ": cannot read JSON: " + parse_error_reason(error.what()));
    }
}

// ---- JsonNode ----

void JsonNode::fail(const std::string& message) const {
    throw InputError(*source_ + ": " + (path_.empty() ? "" : path_ + ": ") + message);
}

std::string JsonNode::describe() const {
    switch (value_->type()) {
        case Json::value_t::object:
            return "an object";
        case Json::value_t::array:
            return "an array";
        case Json::value_t::null:
            return "null";
        case Json::value_t::boolean:
            return value_->get<bool>() ? "true" : "false";
        case Json::value_t::string: {
            std::string text = value_->dump();
            return text.size() > 40 ? text.substr(0, 37) + "...\"" : text;
        }
        default:
            return value_->dump();
    }
}

void JsonNode::wrong_type(std::string_view expected) const {
    fail("expected " + std::string(expected) + ", got " + describe());
}

void JsonNode::check_keys(std::initializer_list<std::string_view> valid,
                          std::string_view what) const {
    check_keys(std::vector<std::string>(valid.begin(), valid.end()), what);
}

void JsonNode::check_keys(const std::vector<std::string>& valid, std::string_view what) const {
    if (!value_->is_object()) {
        wrong_type("an object");
    }
    for (const auto& item : value_->items()) {
        if (std::find(valid.begin(), valid.end(), item.key()) == valid.end()) {
            std::vector<std::string> sorted = valid;
            std::sort(sorted.begin(), sorted.end());
            fail("unknown key '" + item.key() + "' (valid keys" +
                 (what.empty() ? std::string() : " for " + std::string(what)) + ": " +
                 join(sorted) + ")");
        }
    }
}

bool JsonNode::has(std::string_view key) const {
    return value_->is_object() && value_->contains(key);
}

std::optional<JsonNode> JsonNode::find(std::string_view key) const {
    if (!value_->is_object()) {
        wrong_type("an object");
    }
    const auto found = value_->find(key);
    if (found == value_->end()) {
        return std::nullopt;
    }
    return JsonNode(*found, (path_.empty() ? "" : path_ + ".") + std::string(key), *source_);
}

JsonNode JsonNode::at(std::string_view key) const {
    if (auto found = find(key)) {
        return *found;
    }
    fail("missing required key '" + std::string(key) + "'");
}

std::size_t JsonNode::size() const {
    if (!value_->is_array()) {
        wrong_type("an array");
    }
    return value_->size();
}

JsonNode JsonNode::at(std::size_t index) const {
    if (index >= size()) {
        fail("index " + std::to_string(index) + " out of range");
    }
    return JsonNode((*value_)[index], path_ + "[" + std::to_string(index) + "]", *source_);
}

std::vector<JsonNode> JsonNode::elements() const {
    std::vector<JsonNode> result;
    for (std::size_t i = 0; i < size(); ++i) {
        result.push_back(at(i));
    }
    return result;
}

double JsonNode::number() const {
    if (!value_->is_number()) {
        wrong_type("a number");
    }
    const double value = value_->get<double>();
    if (!std::isfinite(value)) {
        fail("must be finite (got " + describe() + ")");
    }
    return value;
}

float JsonNode::float_value() const {
    const double value = number();
    if (std::abs(value) > static_cast<double>(std::numeric_limits<float>::max())) {
        fail("does not fit a 32-bit float (got " + describe() + ")");
    }
    // Below the smallest normal float a value loses its digits or becomes 0 (a radius of 1e-50
    // would be stored as 0).
    if (value != 0 && std::abs(value) < static_cast<double>(std::numeric_limits<float>::min())) {
        fail("does not fit a 32-bit float (got " + describe() +
             "; nonzero values need a magnitude of at least 1.17549e-38)");
    }
    return static_cast<float>(value);
}

std::uint64_t JsonNode::count() const {
    if (value_->is_number_unsigned()) {
        return value_->get<std::uint64_t>();
    }
    if (value_->is_number_integer()) {
        fail("must be >= 0 (got " + describe() + ")");
    }
    if (value_->is_number_float()) {
        const double value = value_->get<double>();
        if (value >= 0 && value < 1.8e19 && value == std::floor(value)) {
            return static_cast<std::uint64_t>(value);
        }
        fail("expected a non-negative integer, got " + describe());
    }
    wrong_type("a non-negative integer");
}

bool JsonNode::boolean() const {
    if (!value_->is_boolean()) {
        wrong_type("true or false");
    }
    return value_->get<bool>();
}

std::string JsonNode::string() const {
    if (!value_->is_string()) {
        wrong_type("a string");
    }
    return value_->get<std::string>();
}

namespace {

template <std::size_t N>
std::array<double, N> read_vector(const JsonNode& node) {
    static constexpr const char* kExpected[] = {"", "", "", "an array of 3 numbers [x, y, z]",
                                                "an array of 4 numbers [x, y, z, w]"};
    if (!node.is_array() || node.json().size() != N) {
        node.fail(
            "expected " + std::string(kExpected[N]) + ", got " + node.describe() +
            (node.is_array() ? " of " + std::to_string(node.json().size()) + " elements" : ""));
    }
    std::array<double, N> result{};
    for (std::size_t i = 0; i < N; ++i) {
        result[i] = node.at(i).number();
    }
    return result;
}

}  // namespace

std::array<double, 3> JsonNode::vec3() const {
    return read_vector<3>(*this);
}

std::array<double, 4> JsonNode::vec4() const {
    return read_vector<4>(*this);
}

double JsonNode::number(std::string_view key, double fallback) const {
    const auto found = find(key);
    return found ? found->number() : fallback;
}

std::uint64_t JsonNode::count(std::string_view key, std::uint64_t fallback) const {
    const auto found = find(key);
    return found ? found->count() : fallback;
}

std::string JsonNode::string(std::string_view key, std::string fallback) const {
    const auto found = find(key);
    return found ? found->string() : std::move(fallback);
}

std::array<double, 3> JsonNode::vec3(std::string_view key, std::array<double, 3> fallback) const {
    const auto found = find(key);
    return found ? found->vec3() : fallback;
}

}  // namespace viper::scene

// json_reader.hpp — reading JSON input with errors that name the file, the JSON path and why.
//
// Scene files are written by hand, so every complaint points at the value to fix:
//   scene.json: datasets[0].groups[1].radius: must be > 0 (got -0.5)
//   scene.json: datasets[0].materials[0]: unknown key 'densty' (valid keys: density, friction, …)
//   scene.json:12:7: JSON syntax error: syntax error while parsing object - unexpected '}'
// A JsonNode is a value plus its path; its accessors check the type and range and throw
// viper::Error in that format. Objects are checked for unknown keys before they are read
// (check_keys), and parse_json refuses duplicate keys, which plain JSON parsers silently merge.
#pragma once

#include <array>
#include <cstdint>
#include <exception>
#include <initializer_list>
#include <new>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "libcompute/runtime/error.hpp"

namespace viper::scene {

using Json = nlohmann::json;

// The Error of bad input: its message already names the file and the JSON path.
class InputError : public Error {
  public:
    using Error::Error;
};

// Parses `text` (JSON with // and /* */ comments). Syntax errors give "source:line:column: JSON
// syntax error: …"; duplicate keys give "source: path: duplicate key 'k'".
Json parse_json(std::string_view text, const std::string& source);

// Line and column (both 1-based) of byte `offset` (0-based) in `text`.
struct TextPosition {
    std::size_t line = 1;
    std::size_t column = 1;
};
TextPosition text_position(std::string_view text, std::size_t offset);

class JsonNode {
  public:
    JsonNode(const Json& value, std::string path, const std::string& source)
        : value_(&value), path_(std::move(path)), source_(&source) {}

    const Json& json() const { return *value_; }
    const std::string& path() const { return path_; }
    const std::string& source() const { return *source_; }

    // InputError "source: path: message" (or "source: message" at the root).
    [[noreturn]] void fail(const std::string& message) const;

    // ---- objects ----
    // Requires an object whose keys are all in `valid` (else Error listing the valid keys).
    void check_keys(std::initializer_list<std::string_view> valid,
                    std::string_view what = "") const;
    void check_keys(const std::vector<std::string>& valid, std::string_view what = "") const;
    bool has(std::string_view key) const;
    JsonNode at(std::string_view key) const;  // Error "path: missing required key 'key'"
    std::optional<JsonNode> find(std::string_view key) const;

    // ---- arrays ----
    std::size_t size() const;              // requires an array
    JsonNode at(std::size_t index) const;  // requires an array
    std::vector<JsonNode> elements() const;

    // ---- leaves (the node itself) ----
    bool is_object() const { return value_->is_object(); }
    bool is_array() const { return value_->is_array(); }
    bool is_number() const { return value_->is_number(); }
    double number() const;        // any finite JSON number
    float float_value() const;    // a number that fits a float
    std::uint64_t count() const;  // a non-negative integer (1e4 is accepted)
    bool boolean() const;
    std::string string() const;
    std::array<double, 3> vec3() const;  // [x, y, z], finite
    std::array<double, 4> vec4() const;  // [x, y, z, w], finite

    // ---- convenience: optional keys with defaults ----
    double number(std::string_view key, double fallback) const;
    std::uint64_t count(std::string_view key, std::uint64_t fallback) const;
    std::string string(std::string_view key, std::string fallback) const;
    std::array<double, 3> vec3(std::string_view key, std::array<double, 3> fallback) const;

    // A short description of the value for messages: `"abc"`, `-1`, `an object`, `an array`.
    std::string describe() const;

  private:
    [[noreturn]] void wrong_type(std::string_view expected) const;

    const Json* value_;
    std::string path_;
    const std::string* source_;
};

// ---- checked numbers (messages "must be > 0 (got -1)") ----
double positive(const JsonNode& node);
double non_negative(const JsonNode& node);
float positive_float(const JsonNode& node);  // > 0 and fits a float
float non_negative_float(const JsonNode& node);

// Runs `build`, turning errors of the layers below (which know no JSON paths) into errors at
// `node`; errors that already name a path pass unchanged. Whatever else a library throws while
// the input is read (std::bad_alloc of a huge request, nlohmann's type_error, std::out_of_range,
// std::filesystem errors) also becomes an InputError at `node`, so bad input never escapes as a
// foreign exception.
template <class F>
auto at_node(const JsonNode& node, F&& build) {
    try {
        return build();
    } catch (const InputError&) {
        throw;
    } catch (const Error& error) {
        node.fail(error.what());
    } catch (const std::bad_alloc&) {
        node.fail(
            "out of memory while building this entry (the input asks for more than the "
            "machine can allocate)");
    } catch (const std::exception& error) {
        node.fail(std::string("cannot read this entry: ") + error.what());
    }
}

// ---- text for messages ----
// "a, b, c" — for the lists of valid names in error messages.
std::string join(const std::vector<std::string>& names);
std::string join(std::span<const std::string_view> names);
// Numbers with 6 significant digits: "0.254158", "[0, 2, 0]".
std::string text(double value);
std::string text(const std::array<double, 3>& v);

}  // namespace viper::scene

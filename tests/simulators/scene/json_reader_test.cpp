// json_reader_test.cpp — the checks every scene reader shares (scene/json_reader.hpp): positive
// and non-negative numbers, floats that fit, number text, and errors that name their JSON path.
#include "libcompute/simulators/scene/json_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <string>

#include "libcompute/runtime/error.hpp"

namespace viper::scene {
namespace {

using ::testing::HasSubstr;

TEST(JsonReaderChecks, PositiveNonNegativeAndText) {
    const Json values = Json::parse(R"({"zero": 0, "minus": -2, "big": 1e39, "half": 0.5})");
    const std::string source = "v.json";
    const JsonNode root(values, "", source);
    EXPECT_EQ(positive(root.at("half")), 0.5);
    EXPECT_EQ(non_negative(root.at("zero")), 0.0);
    EXPECT_THAT([&] { positive(root.at("zero")); },
                testing::ThrowsMessage<InputError>("v.json: zero: must be > 0 (got 0)"));
    EXPECT_THAT([&] { non_negative(root.at("minus")); },
                testing::ThrowsMessage<InputError>("v.json: minus: must be >= 0 (got -2)"));
    EXPECT_THAT([&] { positive_float(root.at("big")); },
                testing::ThrowsMessage<InputError>(HasSubstr("does not fit a 32-bit float")));
    EXPECT_EQ(text(0.1 + 0.2), "0.3");
    EXPECT_EQ(text(std::array<double, 3>{0, -1.5, 1e7}), "[0, -1.5, 1e+07]");
}

TEST(JsonReaderChecks, AtNodeNamesThePathOfLowerLayerErrors) {
    const Json values = Json::parse(R"({"entry": {}})");
    const std::string source = "v.json";
    const JsonNode entry = JsonNode(values, "", source).at("entry");
    EXPECT_THAT([&] { at_node(entry, []() -> int { throw Error("too small"); }); },
                testing::ThrowsMessage<InputError>("v.json: entry: too small"));
    // An error that already names its path passes unchanged.
    EXPECT_THAT([&] { at_node(entry, [&]() -> int { entry.fail("inner"); }); },
                testing::ThrowsMessage<InputError>("v.json: entry: inner"));
    EXPECT_EQ(at_node(entry, [] { return 7; }), 7);
}

// nlohmann refuses numbers beyond a double with out_of_range rather than a parse error: the
// message still names the file, the line and column of the number, and the JSON path.
TEST(JsonReaderParse, NumbersBeyondTheRangeOfADoubleNameTheirPath) {
    EXPECT_THAT([] { parse_json(R"({"version": 1e400})", "s.json"); },
                testing::ThrowsMessage<InputError>(
                    "s.json:1:13: version: number 1e400 is beyond the range of a double (about "
                    "±1.8e308)"));
    EXPECT_THAT([] { parse_json("{\"a\": {\"b\": [1, 2,\n -1e400]}}", "s.json"); },
                testing::ThrowsMessage<InputError>(
                    "s.json:2:2: a.b[2]: number -1e400 is beyond the range of a double (about "
                    "±1.8e308)"));
    // The same token twice: the position is that of the one that failed.
    EXPECT_THAT([] { parse_json(R"({"x": [1e30, 1e309, 1e309]})", "s.json"); },
                testing::ThrowsMessage<InputError>(
                    "s.json:1:14: x[1]: number 1e309 is beyond the range of a double (about "
                    "±1.8e308)"));
}

// A long array is read in linear time (nlohmann's callback parser rescanned the array after each
// element: 10^6 spheres took hours). 2·10^5 objects: about 0.3 s in an optimised build; the
// quadratic rescans would need 2·10^10 steps.
TEST(JsonReaderParse, ALongArrayOfObjectsIsReadInLinearTime) {
    std::string text = "{\"spheres\": [";
    for (int i = 0; i < 200'000; ++i) {
        text += (i == 0 ? "" : ",") + std::string("{\"position\": [1, 2, 3]}");
    }
    text += "]}";
    const auto start = std::chrono::steady_clock::now();
    const Json parsed = parse_json(text, "long.json");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(parsed.at("spheres").size(), 200'000u);
    // Far above any linear run (13 s seen under ASan on a loaded 2-core machine), far below
    // the quadratic one (hours): the bound tells the two apart whatever the machine is doing.
    EXPECT_LT(seconds, 120.0);
}

TEST(JsonReaderChecks, FloatsRefuseValuesThatUnderflow) {
    const Json values = Json::parse(R"({"tiny": 1e-50, "zero": 0})");
    const std::string source = "v.json";
    const JsonNode root(values, "", source);
    EXPECT_THAT([&] { positive_float(root.at("tiny")); },
                testing::ThrowsMessage<InputError>(
                    "v.json: tiny: does not fit a 32-bit float (got 1e-50; nonzero values need a "
                    "magnitude of at least 1.17549e-38)"));
    EXPECT_EQ(non_negative_float(root.at("zero")), 0.f);
}

// Whatever a library throws while an entry is read becomes an InputError at that entry.
TEST(JsonReaderChecks, AtNodeTurnsForeignExceptionsIntoInputErrors) {
    const Json values = Json::parse(R"({"entry": {"n": 1}})");
    const std::string source = "v.json";
    const JsonNode entry = JsonNode(values, "", source).at("entry");
    EXPECT_THAT([&] { at_node(entry, []() -> int { throw std::bad_alloc(); }); },
                testing::ThrowsMessage<InputError>(
                    "v.json: entry: out of memory while building this entry (the input asks for "
                    "more than the machine can allocate)"));
    EXPECT_THAT([&] { at_node(entry, [&] { return entry.json().at("n").get<std::string>(); }); },
                testing::ThrowsMessage<InputError>(HasSubstr(
                    "v.json: entry: cannot read this entry: [json.exception.type_error")));
    EXPECT_THAT([&] { at_node(entry, [] { return std::stoi("99999999999"); }); },
                testing::ThrowsMessage<InputError>(
                    HasSubstr("v.json: entry: cannot read this entry: stoi")));
}

}  // namespace
}  // namespace viper::scene

// json_reader_test.cpp — the checks every scene reader shares (scene/json_reader.hpp): positive
// and non-negative numbers, floats that fit, number text, and errors that name their JSON path.
#include "libcompute/simulators/scene/json_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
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

}  // namespace
}  // namespace viper::scene

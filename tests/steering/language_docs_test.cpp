// language_docs_test.cpp — docs/steering.md holds the grammar as grammar_markdown() makes it,
// between its grammar:begin and grammar:end markers, so the documentation cannot drift from
// the parser (issue 15: "docs/steering.md: the grammar (generated)").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "libcompute/steering/language.hpp"

namespace viper::steering {
namespace {

TEST(LanguageDocs, TheSteeringDocumentHoldsTheGeneratedGrammar) {
    const std::filesystem::path doc =
        std::filesystem::path(VIPER_TEST_DATA_DIR) / ".." / ".." / "docs" / "steering.md";
    std::ifstream in(doc);
    ASSERT_TRUE(in) << doc;
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    const std::size_t begin = text.find("<!-- grammar:begin");
    const std::size_t end = text.find("<!-- grammar:end -->");
    ASSERT_NE(begin, std::string::npos) << doc << " has no grammar:begin marker";
    ASSERT_NE(end, std::string::npos) << doc << " has no grammar:end marker";
    const std::size_t first = text.find('\n', begin) + 1;
    ASSERT_LE(first, end);
    EXPECT_EQ(text.substr(first, end - first), grammar_markdown())
        << doc << ": put grammar_markdown() between the markers";
}

}  // namespace
}  // namespace viper::steering

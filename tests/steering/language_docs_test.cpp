// language_docs_test.cpp — docs/steering.md holds the grammar as grammar_markdown() makes it,
// so the documentation cannot drift from the parser (issue 15: "docs/steering.md: the grammar
// (generated)").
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
    if (!std::filesystem::exists(doc))
        GTEST_SKIP() << doc << " is not written yet";
    std::ifstream in(doc);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find(grammar_markdown()), std::string::npos)
        << doc << " lacks the generated grammar; paste this:\n"
        << grammar_markdown();
}

}  // namespace
}  // namespace viper::steering

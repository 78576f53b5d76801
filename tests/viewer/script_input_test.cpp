// Specification: the scripted input file (viewer/script_input.hpp) against a hostile sender,
// the cases the fuzzer (fuzz/viewer_script_fuzzer.cpp) checks: a bounded number of events,
// zooms whose product stays finite, names from the file shown escaped and short, a folder
// refused and a pipe read. No window: these run without a display (--gtest_filter='Script*').
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "viewer/script_input.hpp"

namespace viper {
namespace {

std::string error_of(const std::string& text) {
    try {
        viewer::parse_script(text, "s.jsonl");
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

std::string lines(std::size_t count, const std::string& line) {
    std::string text;
    text.reserve(count * (line.size() + 1));
    for (std::size_t i = 0; i < count; ++i)
        text += line + "\n";
    return text;
}

// 100 000 events (~28 minutes of one per frame at 60 Hz) are read; one more is refused, naming
// its line, so that 16 MiB of tiny events cannot fill the memory with 424-byte events. The
// refusal comes at the 100 001st event, not before, and comments and blank lines do not count:
// line 100 003 is that event here. (One parse of 100 001 events: 0.2 s, 2.6 s under ASan.)
TEST(Script, HoldsAtMostAHundredThousandEvents) {
    const std::string event = R"({"frame": 1, "zoom": 1})";
    const std::string half = lines(viewer::kMaxScriptEvents / 2, event);
    EXPECT_EQ(error_of(half + "# a comment\n\n" + half + event),
              "s.jsonl:100003: more than 100000 events");
}

// Each zoom is at most 1e3, but zooms multiply: 13 of them, in one frame or one a frame, would
// put the camera at an infinite distance (float's largest is 3.4e38). The product of all that
// the script hands over stays within [1e-6, 1e6]; a zoom back is applied in full. Expected
// factors are exact powers of ten up to float rounding (relative 1e-6).
TEST(Script, TheProductOfItsZoomsStaysWithinAMillionfold) {
    viewer::ScriptInput one_frame(viewer::parse_script(
        lines(13, R"({"frame": 0, "zoom": 1000})") + R"({"frame": 1, "zoom": 0.001})", "s"));
    auto first = one_frame.read(0);
    ASSERT_TRUE(first.has_value());
    EXPECT_NEAR(first->actions.zoom, 1e6, 1e6 * 1e-6);
    auto back = one_frame.read(0);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->actions.zoom, 1e-3, 1e-3 * 1e-6);

    std::string frames;
    for (int frame = 0; frame < 13; ++frame)
        frames += R"({"frame": )" + std::to_string(frame) + R"(, "zoom": 1000})" + "\n";
    for (int frame = 13; frame < 26; ++frame)
        frames += R"({"frame": )" + std::to_string(frame) + R"(, "zoom": 0.001})" + "\n";
    viewer::ScriptInput each_frame(viewer::parse_script(frames, "s"));
    double product = 1, largest = 1, smallest = 1;
    while (auto update = each_frame.read(0)) {
        ASSERT_TRUE(std::isfinite(update->actions.zoom));
        product *= update->actions.zoom;
        largest = std::max(largest, product);
        smallest = std::min(smallest, product);
    }
    EXPECT_NEAR(largest, 1e6, 1e6 * 1e-5);
    EXPECT_NEAR(smallest, 1e-6, 1e-6 * 1e-5);  // 1e6 down 13 times by 1e3, held at 1e-6
    EXPECT_NEAR(product, 1e-6, 1e-6 * 1e-5);
}

// An unknown field or key is shown with its bytes outside printable ASCII as \xNN and cut at 40
// characters: a file cannot put terminal escapes or a page of text into the message.
TEST(Script, NamesFromTheFileAreShownEscapedAndShort) {
    EXPECT_EQ(error_of(R"({"frame": 1, "\u001b[2Jx": 1})"),
              "s.jsonl:1: unknown field '\\x1b[2Jx' (fields: frame, and one of say, key, hand, "
              "left_hand, shoulders, orbit, zoom, screenshot, quit)");
    EXPECT_EQ(
        error_of(R"({"frame": 1, "key": "é"})").rfind("s.jsonl:1: unknown key '\\xc3\\xa9'", 0),
        0u);
    const std::string long_name(100, 'z');
    EXPECT_EQ(error_of(R"({"frame": 1, ")" + long_name + R"(": 1})")
                  .rfind("s.jsonl:1: unknown field '" + std::string(40, 'z') + "...' (fields:", 0),
              0u);
}

// A folder opens as a stream and reads as empty, which would be a script without events; a
// pipe (`--script <(generate)`) is read to its end.
TEST(Script, ReadScriptRefusesAFolderAndReadsAPipe) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("viper_script_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    try {
        viewer::read_script(dir.string());
        ADD_FAILURE() << "expected an Error";
    } catch (const Error& error) {
        EXPECT_EQ(std::string(error.what()),
                  "script " + dir.string() + ": is a folder, not a file");
    }
    const auto pipe = dir / "script.jsonl";
    ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
    std::thread writer([&] {
        std::ofstream(pipe) << R"({"frame": 2, "say": "start"})"
                            << "\n";
    });
    const auto events = viewer::read_script(pipe.string());
    writer.join();
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].actions.phrases, std::vector<std::string>{"start"});
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace viper

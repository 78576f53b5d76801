// script_input.hpp — a scripted input file (issue 15 §3): timed events as JSON lines, for tests
// and demos (`viper view --script FILE`, docs/viewer.md "Scripts"). One event per line:
//
//   {"frame": 10, "say": "select all spheres"}    a phrase of the command language
//   {"frame": 20, "key": "space"}                 a key as the keyboard binds it (input.hpp)
//   {"frame": 30, "hand": [0.3, 0.1, -0.4]}       the right hand's place in view space
//   {"frame": 30, "left_hand": [-0.3, 0, -0.3]}   the left hand's
//   {"frame": 30, "shoulders": [0.1, 0, 0]}       both shoulders moved from their rest places
//   {"frame": 40, "orbit": [0.5, 0.1]}            yaw and pitch, radians
//   {"frame": 40, "zoom": 0.8}                    a factor on the camera's distance
//   {"frame": 50, "screenshot": "after.png"}      a PNG of that frame, after what came before
//   {"frame": 60, "quit": true}
//
// Events happen at the first frame numbered `frame` or later (frames count from 0), those of
// one frame in the order of the file. Blank lines and lines starting with '#' are skipped.
// The reader is written for a hostile file: sizes are bounded, every value checked, and each
// error names the file, the line and the field.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "viewer/input.hpp"

namespace viper::viewer {

struct ScriptEvent {
    std::uint64_t frame = 0;
    std::size_t line = 0;  // in the file, from 1
    InputActions actions;  // what the event does, but for the body:
    std::optional<steering::Vec3> right_hand, left_hand, shoulders;  // the body's changes
};

inline constexpr std::size_t kMaxScriptBytes = 16u << 20;
inline constexpr std::size_t kMaxScriptLine = 4096;
inline constexpr std::size_t kMaxScriptEvents = 100'000;  // ~28 min of one event per frame at 60 Hz
inline constexpr std::uint64_t kMaxScriptFrame = 1'000'000'000;

// The events of a script's text, sorted by frame (stable). viper::Error "SOURCE:LINE: ..."
// naming the field and what would be valid.
std::vector<ScriptEvent> parse_script(std::string_view text, std::string_view source);
std::vector<ScriptEvent> read_script(const std::string& path);

// The script as an input system: each read hands over the events of the next frame that has
// any, to be taken at that frame. Zooms multiply, and the product of all the script's zooms
// stays within [1e-6, 1e6]: 13 zooms of 1e3 would make the camera's distance infinite.
class ScriptInput final : public InputSource {
  public:
    explicit ScriptInput(std::vector<ScriptEvent> events);
    std::string name() const override { return "script"; }
    std::optional<Update> read(std::uint64_t frame) override;

  private:
    std::vector<ScriptEvent> events_;
    std::size_t next_ = 0;
    steering::TrackedBody body_ = steering::rest_pose();
    double zoom_ = 1;  // the product of the zooms handed over
};

}  // namespace viper::viewer

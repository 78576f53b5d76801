#include "viewer/script_input.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "libcompute/runtime/error.hpp"

namespace viper::viewer {

namespace {

using nlohmann::json;

constexpr const char* kFields =
    "frame, and one of say, key, hand, left_hand, shoulders, orbit, zoom, screenshot, quit";
constexpr int kMaxDepth = 4;                                 // {"hand": [..]} is 2 deep
constexpr double kMinZoom = 1e-3, kMaxZoom = 1e3;            // one event's
constexpr double kMinTotalZoom = 1e-6, kMaxTotalZoom = 1e6;  // all the script's together

// A name from the file as an error shows it: printable ASCII as it is, other bytes as \xNN, at
// most 40 characters, so that a hostile name cannot garble the terminal or the overlay.
std::string shown(std::string_view name) {
    constexpr std::size_t kLongest = 40;
    std::string out;
    for (std::size_t i = 0; i < name.size() && i < kLongest; ++i) {
        const auto c = static_cast<unsigned char>(name[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += char(c);
        } else {
            constexpr const char* kHex = "0123456789abcdef";
            out += {'\\', 'x', kHex[c >> 4], kHex[c & 0xF]};
        }
    }
    return name.size() > kLongest ? out + "..." : out;
}

// The deepest nesting of brackets outside strings, counted before the parser sees the line.
int nesting(std::string_view line) {
    int depth = 0, deepest = 0;
    bool in_string = false, escaped = false;
    for (const char c : line) {
        if (in_string) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return deepest;
}

struct LineReader {
    std::string where;  // "script.jsonl:12"

    [[noreturn]] void fail(const std::string& problem) const {
        throw Error(where + ": " + problem);
    }

    double number(const json& value, const std::string& field, double lo, double hi) const {
        if (!value.is_number())
            fail("'" + field + "' must be a number");
        const double v = value.get<double>();
        if (!std::isfinite(v) || v < lo || v > hi)
            fail("'" + field + "' must be a finite number in [" + json(lo).dump() + ", " +
                 json(hi).dump() + "]");
        return v;
    }

    std::vector<double> numbers(const json& value, const std::string& field, std::size_t count,
                                double lo, double hi) const {
        if (!value.is_array() || value.size() != count)
            fail("'" + field + "' must be an array of " + std::to_string(count) + " numbers");
        std::vector<double> out;
        for (std::size_t i = 0; i < count; ++i)
            out.push_back(number(value[i], field + "[" + std::to_string(i) + "]", lo, hi));
        return out;
    }

    std::string text(const json& value, const std::string& field, std::size_t longest) const {
        if (!value.is_string())
            fail("'" + field + "' must be a string");
        const auto& s = value.get_ref<const std::string&>();
        if (s.empty() || s.size() > longest)
            fail("'" + field + "' must have 1 to " + std::to_string(longest) + " characters");
        for (const char c : s)
            if (static_cast<unsigned char>(c) < 0x20)
                fail("'" + field + "' holds a control character");
        return s;
    }

    steering::Vec3 vector(const json& value, const std::string& field, double bound) const {
        const auto v = numbers(value, field, 3, -bound, bound);
        return {v[0], v[1], v[2]};
    }
};

ScriptEvent parse_event(const json& object, const LineReader& in) {
    if (!object.is_object())
        in.fail("expected an object {\"frame\": N, ...} (fields: " + std::string(kFields) + ")");
    ScriptEvent event;
    if (!object.contains("frame"))
        in.fail("missing field 'frame' (fields: " + std::string(kFields) + ")");
    const json& frame = object.at("frame");
    // The parser stores whole numbers ≥ 0 as unsigned; negative and fractional ones are not.
    if (!frame.is_number_unsigned() || frame.get<std::uint64_t>() > kMaxScriptFrame)
        in.fail("'frame' must be a whole number from 0 to " + std::to_string(kMaxScriptFrame));
    event.frame = frame.get<std::uint64_t>();
    int actions = 0;
    for (const auto& [field, value] : object.items()) {
        if (field == "frame")
            continue;
        ++actions;
        if (field == "say") {
            event.actions.phrases.push_back(in.text(value, field, 1000));
        } else if (field == "key") {
            const std::string name = in.text(value, field, 16);
            if (!press_key(name, event.actions))
                in.fail("unknown key '" + shown(name) + "' (known: " + key_names() + ")");
        } else if (field == "hand") {
            event.right_hand = in.vector(value, field, 10);
        } else if (field == "left_hand") {
            event.left_hand = in.vector(value, field, 10);
        } else if (field == "shoulders") {
            event.shoulders = in.vector(value, field, 10);
        } else if (field == "orbit") {
            const auto v = in.numbers(value, field, 2, -7, 7);
            event.actions.orbit_yaw = float(v[0]);
            event.actions.orbit_pitch = float(v[1]);
        } else if (field == "zoom") {
            event.actions.zoom = float(in.number(value, field, kMinZoom, kMaxZoom));
        } else if (field == "screenshot") {
            event.actions.screenshots.push_back(in.text(value, field, 4096));
        } else if (field == "quit") {
            if (!value.is_boolean() || !value.get<bool>())
                in.fail("'quit' must be true");
            event.actions.quit = true;
        } else {
            in.fail("unknown field '" + shown(field) + "' (fields: " + std::string(kFields) + ")");
        }
    }
    if (actions != 1)
        in.fail(actions == 0 ? "no event besides 'frame' (one of: say, key, hand, left_hand, "
                               "shoulders, orbit, zoom, screenshot, quit)"
                             : "more than one event on a line (one per line)");
    return event;
}

}  // namespace

std::vector<ScriptEvent> parse_script(std::string_view text, std::string_view source) {
    if (text.size() > kMaxScriptBytes)
        throw Error(std::string(source) + ": larger than " + std::to_string(kMaxScriptBytes) +
                    " bytes");
    std::vector<ScriptEvent> events;
    std::size_t number = 0;
    while (!text.empty()) {
        const auto end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
        ++number;
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        LineReader in{std::string(source) + ":" + std::to_string(number)};
        const auto first = line.find_first_not_of(" \t");
        if (first == std::string_view::npos || line[first] == '#')
            continue;
        if (line.size() > kMaxScriptLine)
            in.fail("line longer than " + std::to_string(kMaxScriptLine) + " characters");
        if (nesting(line) > kMaxDepth)
            in.fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
        json object = json::parse(line.begin(), line.end(), nullptr, /*allow_exceptions=*/false);
        if (object.is_discarded())
            in.fail("not a JSON object (expected {\"frame\": N, \"say\": \"...\"} and the like)");
        if (events.size() == kMaxScriptEvents)
            in.fail("more than " + std::to_string(kMaxScriptEvents) + " events");
        ScriptEvent event = parse_event(object, in);
        event.line = number;
        events.push_back(std::move(event));
    }
    std::stable_sort(events.begin(), events.end(),
                     [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
    return events;
}

std::vector<ScriptEvent> read_script(const std::string& path) {
    // A folder opens and reads as empty: it would be a script without events. (A pipe is read:
    // `--script <(generate)`.)
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
        throw Error("script " + path + ": is a folder, not a file");
    std::ifstream file(path, std::ios::binary);
    if (!file)
        throw Error("script " + path + ": cannot be opened");
    std::string text;
    text.resize(kMaxScriptBytes + 1);
    file.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(file.gcount()));
    return parse_script(text, path);
}

ScriptInput::ScriptInput(std::vector<ScriptEvent> events) : events_(std::move(events)) {}

std::optional<InputSource::Update> ScriptInput::read(std::uint64_t) {
    if (next_ >= events_.size())
        return std::nullopt;
    Update update;
    update.not_before_frame = events_[next_].frame;
    bool body_moved = false;
    while (next_ < events_.size() && events_[next_].frame == update.not_before_frame) {
        ScriptEvent& event = events_[next_++];
        if (event.right_hand)
            body_.right_hand = *event.right_hand;
        if (event.left_hand)
            body_.left_hand = *event.left_hand;
        if (event.shoulders) {
            const steering::TrackedBody rest = steering::rest_pose();
            body_.left_shoulder = rest.left_shoulder + *event.shoulders;
            body_.right_shoulder = rest.right_shoulder + *event.shoulders;
        }
        body_moved |= event.right_hand || event.left_hand || event.shoulders;
        merge(update.actions, std::move(event.actions));
    }
    if (body_moved)
        update.actions.body = body_;
    // The zooms multiply (those of one frame here, those of all frames in the camera), so
    // their product is bounded, not each factor alone.
    const double zoom =
        std::clamp(zoom_ * double(update.actions.zoom), kMinTotalZoom, kMaxTotalZoom);
    update.actions.zoom = float(zoom / zoom_);
    zoom_ = zoom;
    return update;
}

}  // namespace viper::viewer

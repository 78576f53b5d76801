#include "libcompute/steering/record.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>

#include <nlohmann/json.hpp>

#include "libcompute/runtime/error.hpp"

namespace viper::steering {

namespace {

using Json = nlohmann::json;

constexpr std::size_t kMaxName = 256;    // longer than any key or data set name in use
constexpr std::size_t kMaxModifier = 4;  // a Float4 at most
constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 53;  // every count a double holds exactly

// ---- names of the enums, one table each, used both ways ----

constexpr std::pair<Target, const char*> kTargets[] = {
    {Target::Parameter, "parameter"},
    {Target::Attribute, "attribute"},
    {Target::MaterialAttribute, "material_attribute"}};
constexpr std::pair<Comparison, const char*> kComparisons[] = {
    {Comparison::Smaller, "smaller"}, {Comparison::Larger, "larger"}, {Comparison::Equal, "equal"}};
constexpr std::pair<Op, const char*> kOps[] = {
    {Op::Assign, "assign"}, {Op::Add, "add"}, {Op::Sub, "sub"}, {Op::Mul, "mul"}, {Op::Div, "div"}};
constexpr std::pair<GravityChange, const char*> kGravityChanges[] = {
    {GravityChange::Enable, "enable"},
    {GravityChange::Disable, "disable"},
    {GravityChange::Freeze, "freeze"},
    {GravityChange::Unfreeze, "unfreeze"}};
constexpr std::pair<PointerMode, const char*> kPointerModes[] = {
    {PointerMode::None, "none"},
    {PointerMode::Push, "push"},
    {PointerMode::MoveBoundary, "move_boundary"},
    {PointerMode::FineTune, "fine_tune"},
    {PointerMode::CameraTwoHands, "camera_two_hands"},
    {PointerMode::CameraOneHand, "camera_one_hand"},
    {PointerMode::CameraShoulders, "camera_shoulders"}};

template <class Enum, std::size_t N>
const char* name_of(const std::pair<Enum, const char*> (&table)[N], Enum value) {
    for (const auto& [v, name] : table)
        if (v == value)
            return name;
    return "?";
}

// The command kinds' keys in the JSON object {"<kind>": {fields}}, in the variant's order.
constexpr const char* kKinds[] = {"start",
                                  "pause",
                                  "step",
                                  "reset",
                                  "exit",
                                  "switch_data_set",
                                  "select",
                                  "select_none",
                                  "modify",
                                  "print",
                                  "summarize_materials",
                                  "add_objects",
                                  "remove_selected",
                                  "visualize",
                                  "gravity",
                                  "gravity_follows_camera",
                                  "pointer",
                                  "help"};
static_assert(std::size(kKinds) == std::variant_size_v<Command>);

// ---- writing ----

Json filter_json(const Filter& f) {
    return {{"target", name_of(kTargets, f.target)},
            {"name", f.name},
            {"component", f.component},
            {"comparison", name_of(kComparisons, f.comparison)},
            {"value", f.value}};
}

struct Writer {
    Json operator()(const Start&) const { return Json::object(); }
    Json operator()(const Pause&) const { return Json::object(); }
    Json operator()(const Step& c) const { return {{"count", c.count}}; }
    Json operator()(const Reset&) const { return Json::object(); }
    Json operator()(const Exit&) const { return Json::object(); }
    Json operator()(const SwitchDataSet& c) const { return {{"name", c.name}}; }
    Json operator()(const Select& c) const {
        Json j = {{"type", c.type}, {"random", c.random}, {"seed", c.seed}};
        if (c.count)
            j["count"] = *c.count;
        if (c.filter)
            j["filter"] = filter_json(*c.filter);
        return j;
    }
    Json operator()(const SelectNone&) const { return Json::object(); }
    Json operator()(const Modify& c) const {
        return {{"target", name_of(kTargets, c.target)},
                {"name", c.name},
                {"op", name_of(kOps, c.op)},
                {"modifier", c.modifier}};
    }
    Json operator()(const Print& c) const {
        return {{"target", name_of(kTargets, c.target)}, {"name", c.name}};
    }
    Json operator()(const SummarizeMaterials&) const { return Json::object(); }
    Json operator()(const AddObjects& c) const {
        return {{"type", c.type}, {"count", c.count}, {"seed", c.seed}, {"max_tries", c.max_tries}};
    }
    Json operator()(const RemoveSelected&) const { return Json::object(); }
    Json operator()(const Visualize& c) const {
        Json j = {{"target", name_of(kTargets, c.target)}, {"name", c.name}};
        if (c.from)
            j["from"] = *c.from;
        if (c.to)
            j["to"] = *c.to;
        return j;
    }
    Json operator()(const Gravity& c) const {
        return {{"change", name_of(kGravityChanges, c.change)}};
    }
    Json operator()(const GravityFollowsCamera& c) const { return {{"on", c.on}}; }
    Json operator()(const Pointer& c) const {
        return {{"mode", name_of(kPointerModes, c.mode)},
                {"target", name_of(kTargets, c.target)},
                {"name", c.name}};
    }
    Json operator()(const Help&) const { return Json::object(); }
};

Json command_json(const Command& command) {
    return {{kKinds[command.index()], std::visit(Writer{}, command)}};
}

// ---- reading: every value checked, every complaint names where ----

class Field {
  public:
    Field(const Json& value, std::string where) : value_(value), where_(std::move(where)) {}

    [[noreturn]] void fail(const std::string& message) const {
        throw Error(where_ + ": " + message);
    }
    Field at(const char* key) const {
        const auto found = value_.find(key);
        if (found == value_.end())
            fail(std::string("missing key '") + key + "'");
        return Field(*found, where_ + "." + key);
    }
    bool has(const char* key) const { return value_.contains(key); }
    Field element(std::size_t index) const {
        return Field(value_[index], where_ + "[" + std::to_string(index) + "]");
    }
    void check_keys(std::initializer_list<const char*> valid) const {
        if (!value_.is_object())
            fail("must be an object");
        for (const auto& [key, value] : value_.items()) {
            bool known = false;
            for (const char* name : valid)
                known = known || key == name;
            if (!known) {
                std::string list;
                for (const char* name : valid)
                    list += (list.empty() ? "" : ", ") + std::string(name);
                fail("unknown key '" + key.substr(0, kMaxName) +
                     "' (valid: " + (list.empty() ? "none" : list) + ")");
            }
        }
    }
    double number() const {
        if (!value_.is_number())
            fail("must be a number");
        const double v = value_.get<double>();
        if (!std::isfinite(v))
            fail("must be finite");
        return v;
    }
    std::uint64_t count(std::uint64_t max = kMaxCount) const {
        if (!value_.is_number_unsigned() && !value_.is_number_integer())
            fail("must be a whole number >= 0");
        if (value_.is_number_integer() && !value_.is_number_unsigned() &&
            value_.get<std::int64_t>() < 0)
            fail("must be >= 0");
        const std::uint64_t v = value_.get<std::uint64_t>();
        if (v > max)
            fail("must be at most " + std::to_string(max));
        return v;
    }
    std::uint64_t seed() const {
        if (!value_.is_number_unsigned() &&
            !(value_.is_number_integer() && value_.get<std::int64_t>() >= 0))
            fail("must be a whole number >= 0");
        return value_.get<std::uint64_t>();
    }
    bool boolean() const {
        if (!value_.is_boolean())
            fail("must be true or false");
        return value_.get<bool>();
    }
    std::string text() const {
        if (!value_.is_string())
            fail("must be a string");
        std::string s = value_.get<std::string>();
        if (s.size() > kMaxName)
            fail("longer than " + std::to_string(kMaxName) + " characters");
        return s;
    }
    template <class Enum, std::size_t N>
    Enum choice(const std::pair<Enum, const char*> (&table)[N]) const {
        const std::string s = text();
        std::string list;
        for (const auto& [v, name] : table) {
            if (s == name)
                return v;
            list += (list.empty() ? "" : ", ") + std::string(name);
        }
        fail("'" + s + "' is not one of " + list);
    }
    const Json& json() const { return value_; }

  private:
    const Json& value_;
    std::string where_;
};

Filter read_filter(const Field& f) {
    f.check_keys({"target", "name", "component", "comparison", "value"});
    Filter filter;
    filter.target = f.at("target").choice(kTargets);
    filter.name = f.at("name").text();
    const double component = f.at("component").number();
    if (component != -1 && component != 0 && component != 1 && component != 2)
        f.at("component").fail("must be -1 (magnitude), 0, 1 or 2");
    filter.component = static_cast<int>(component);
    filter.comparison = f.at("comparison").choice(kComparisons);
    filter.value = f.at("value").number();
    return filter;
}

// The commands without fields ({"start": {}}); the others are specialised below.
template <class T>
T read_kind(const Field& f) {
    static_assert(std::is_empty_v<T>, "a command with fields needs its own read_kind");
    f.check_keys({});
    return {};
}

template <>
Step read_kind<Step>(const Field& f) {
    f.check_keys({"count"});
    return {f.at("count").count()};
}
template <>
SwitchDataSet read_kind<SwitchDataSet>(const Field& f) {
    f.check_keys({"name"});
    return {f.at("name").text()};
}
template <>
Select read_kind<Select>(const Field& f) {
    f.check_keys({"type", "count", "random", "seed", "filter"});
    Select c;
    c.type = f.at("type").text();
    if (f.has("count"))
        c.count = f.at("count").count();
    c.random = f.at("random").boolean();
    c.seed = f.at("seed").seed();
    if (f.has("filter"))
        c.filter = read_filter(f.at("filter"));
    return c;
}
template <>
Modify read_kind<Modify>(const Field& f) {
    f.check_keys({"target", "name", "op", "modifier"});
    Modify c;
    c.target = f.at("target").choice(kTargets);
    c.name = f.at("name").text();
    c.op = f.at("op").choice(kOps);
    const Field modifier = f.at("modifier");
    if (!modifier.json().is_array() || modifier.json().empty() ||
        modifier.json().size() > kMaxModifier)
        modifier.fail("must be an array of 1 to " + std::to_string(kMaxModifier) + " numbers");
    for (std::size_t i = 0; i < modifier.json().size(); ++i)
        c.modifier.push_back(modifier.element(i).number());
    return c;
}
template <>
Print read_kind<Print>(const Field& f) {
    f.check_keys({"target", "name"});
    return {f.at("target").choice(kTargets), f.at("name").text()};
}
template <>
AddObjects read_kind<AddObjects>(const Field& f) {
    f.check_keys({"type", "count", "seed", "max_tries"});
    AddObjects c;
    c.type = f.at("type").text();
    c.count = f.at("count").count();
    c.seed = f.at("seed").seed();
    c.max_tries = static_cast<std::uint32_t>(f.at("max_tries").count(1000000));
    return c;
}
template <>
Visualize read_kind<Visualize>(const Field& f) {
    f.check_keys({"target", "name", "from", "to"});
    Visualize c;
    c.target = f.at("target").choice(kTargets);
    c.name = f.at("name").text();
    if (f.has("from"))
        c.from = f.at("from").number();
    if (f.has("to"))
        c.to = f.at("to").number();
    return c;
}
template <>
Gravity read_kind<Gravity>(const Field& f) {
    f.check_keys({"change"});
    return {f.at("change").choice(kGravityChanges)};
}
template <>
GravityFollowsCamera read_kind<GravityFollowsCamera>(const Field& f) {
    f.check_keys({"on"});
    return {f.at("on").boolean()};
}
template <>
Pointer read_kind<Pointer>(const Field& f) {
    f.check_keys({"mode", "target", "name"});
    return {f.at("mode").choice(kPointerModes), f.at("target").choice(kTargets),
            f.at("name").text()};
}

template <std::size_t I = 0>
Command read_alternative(std::size_t index, const Field& fields) {
    if constexpr (I < std::variant_size_v<Command>) {
        if (index == I)
            return read_kind<std::variant_alternative_t<I, Command>>(fields);
        return read_alternative<I + 1>(index, fields);
    } else {
        fields.fail("unknown command kind");
    }
}

Command read_command(const Field& f) {
    if (!f.json().is_object() || f.json().size() != 1)
        f.fail("must be an object with one key, the command kind");
    const std::string kind = f.json().begin().key();
    for (std::size_t i = 0; i < std::size(kKinds); ++i)
        if (kind == kKinds[i])
            return read_alternative(i, f.at(kKinds[i]));
    std::string list;
    for (const char* name : kKinds)
        list += (list.empty() ? "" : ", ") + std::string(name);
    f.fail("unknown command kind '" + kind.substr(0, kMaxName) + "' (valid: " + list + ")");
}

Json parse_line(std::string_view text, const std::string& where) {
    try {
        return Json::parse(text.begin(), text.end());
    } catch (const Json::exception& error) {
        throw Error(where + ": not JSON (" + error.what() + ")");
    }
}

}  // namespace

std::string to_json_text(const Command& command) {
    return command_json(command).dump();
}

Command command_from_json_text(std::string_view text, std::string_view source) {
    const std::string where(source);
    const Json json = parse_line(text, where);
    return read_command(Field(json, where));
}

CommandLog::CommandLog(std::string path, std::string scene_hash) : path_(std::move(path)) {
    file_.open(path_, std::ios::out | std::ios::trunc);
    if (!file_)
        throw Error("command log '" + path_ + "': cannot be created");
    file_ << Json{{"viper_command_log", 1}, {"scene_hash", scene_hash}}.dump() << '\n'
          << std::flush;
}

void CommandLog::append(std::uint64_t iteration, const Command& command) {
    const std::string line =
        Json{{"iteration", iteration}, {"command", command_json(command)}}.dump();
    const std::lock_guard lock(mutex_);
    file_ << line << '\n' << std::flush;
    if (!file_)
        throw Error("command log '" + path_ + "': write failed");
}

CommandLogContents parse_command_log(std::string_view text, std::string_view source) {
    CommandLogContents contents;
    std::size_t line_number = 0;
    bool header = false;
    std::uint64_t last_iteration = 0;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
        ++line_number;
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        if (line.find_first_not_of(" \t") == std::string_view::npos)
            continue;
        const std::string where = std::string(source) + ":" + std::to_string(line_number);
        const Json json = parse_line(line, where);
        const Field root(json, where);
        if (!header) {
            root.check_keys({"viper_command_log", "scene_hash"});
            if (root.at("viper_command_log").count() != 1)
                root.at("viper_command_log").fail("version must be 1");
            contents.scene_hash = root.at("scene_hash").text();
            header = true;
            continue;
        }
        root.check_keys({"iteration", "command"});
        LoggedCommand logged{root.at("iteration").count(), read_command(root.at("command"))};
        if (logged.iteration < last_iteration)
            root.at("iteration")
                .fail("goes back (" + std::to_string(logged.iteration) + " after " +
                      std::to_string(last_iteration) + ")");
        last_iteration = logged.iteration;
        contents.commands.push_back(std::move(logged));
    }
    if (!header)
        throw Error(std::string(source) + ": empty, not a viper command log");
    return contents;
}

CommandLogContents read_command_log(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file)
        throw Error("command log '" + path + "': cannot be opened");
    std::ostringstream text;
    text << file.rdbuf();
    return parse_command_log(text.str(), path);
}

}  // namespace viper::steering

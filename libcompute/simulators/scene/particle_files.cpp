// particle_files.cpp — see particle_files.hpp.
//
// Each format is read line by line through one Lines cursor that knows the line numbers, and
// every number goes through one checked conversion, so every message has the same shape.
#include "libcompute/simulators/scene/particle_files.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <unordered_map>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/scene/generators.hpp"
#include "libcompute/simulators/scene/json_reader.hpp"

namespace viper::scene {

namespace {

using Double3 = std::array<double, 3>;

constexpr ParticleFileFormat kFormats[] = {
    ParticleFileFormat::LammpsData, ParticleFileFormat::LammpsDump, ParticleFileFormat::ExtendedXyz,
    ParticleFileFormat::Csv};

std::string lower(std::string_view text) {
    std::string out(text);
    for (char& c : out) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
}

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view text) {
    while (!text.empty() && is_space(text.front())) {
        text.remove_prefix(1);
    }
    while (!text.empty() && is_space(text.back())) {
        text.remove_suffix(1);
    }
    return text;
}

std::vector<std::string_view> split_words(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_space(line[i])) {
            ++i;
        }
        const std::size_t begin = i;
        while (i < line.size() && !is_space(line[i])) {
            ++i;
        }
        if (i > begin) {
            words.push_back(line.substr(begin, i - begin));
        }
    }
    return words;
}

// A token quoted for a message: at most 40 characters, anything unprintable as '?', so a
// hostile file cannot fill a terminal or a log.
std::string shown(std::string_view token) {
    std::string out = "'";
    for (std::size_t i = 0; i < token.size() && i < 40; ++i) {
        const auto c = static_cast<unsigned char>(token[i]);
        out += std::isprint(c) ? static_cast<char>(c) : '?';
    }
    out += token.size() > 40 ? "…'" : "'";
    return out;
}

// The lines of a text with their 1-based numbers; "\n" and "\r\n" both end a line.
class Lines {
  public:
    Lines(std::string_view text, std::string_view source) : text_(text), source_(source) {}

    bool at_end() const { return next_ >= text_.size(); }
    std::size_t number() const { return number_; }  // of the line last returned
    std::size_t bytes_left() const { return text_.size() - std::min(next_, text_.size()); }

    // The next line (without its end), or nullopt at the end of the text.
    std::optional<std::string_view> next() {
        if (at_end()) {
            return std::nullopt;
        }
        const std::size_t end = std::min(text_.find('\n', next_), text_.size());
        std::string_view line = text_.substr(next_, end - next_);
        if (!line.empty() && line.back() == '\r') {
            line.remove_suffix(1);
        }
        next_ = end + 1;
        ++number_;
        return line;
    }
    // The next line; Error "<what> is missing" at the end of the text.
    std::string_view require(std::string_view what) {
        const auto line = next();
        if (!line) {
            fail_at(number_ + 1, "unexpected end of file: " + std::string(what) + " is missing");
        }
        return *line;
    }
    // The next line that is not blank, or nullopt.
    std::optional<std::string_view> next_content() {
        while (const auto line = next()) {
            if (!trim(*line).empty()) {
                return line;
            }
        }
        return std::nullopt;
    }

    [[noreturn]] void fail(const std::string& message) const { fail_at(number_, message); }
    [[noreturn]] void fail_at(std::size_t line, const std::string& message) const {
        throw Error(std::string(source_) + ":" + std::to_string(line) + ": " + message);
    }

  private:
    std::string_view text_;
    std::string_view source_;
    std::size_t next_ = 0;
    std::size_t number_ = 0;
};

// `token` as a finite double; Error naming the line and `field` ("column 3 (x)").
double finite_number(const Lines& lines, std::string_view token, const std::string& field) {
    std::string_view digits = token;
    if (!digits.empty() && digits.front() == '+') {  // from_chars refuses a leading '+'
        digits.remove_prefix(1);
    }
    double value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error == std::errc::result_out_of_range) {
        lines.fail(field + ": " + shown(token) + " is out of the range of a double");
    }
    if (error != std::errc() || end != digits.data() + digits.size() || digits.empty()) {
        lines.fail(field + ": " + shown(token) + " is not a number");
    }
    if (!std::isfinite(value)) {
        lines.fail(field + ": " + shown(token) + " is not finite");
    }
    return value;
}

// `token` as an integer in [min, max], on `line` (0: the line last read).
std::int64_t integer(const Lines& lines, std::string_view token, const std::string& field,
                     std::int64_t min, std::int64_t max, std::size_t line = 0) {
    const auto fail = [&](const std::string& message) {
        lines.fail_at(line == 0 ? lines.number() : line, message);
    };
    std::string_view digits = token;
    if (!digits.empty() && digits.front() == '+') {
        digits.remove_prefix(1);
    }
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size() || digits.empty()) {
        fail(field + ": " + shown(token) + " is not an integer" +
             (error == std::errc::result_out_of_range ? " of 64 bits" : ""));
    }
    if (value < min || value > max) {
        fail(field + ": " + std::to_string(value) + " is outside [" + std::to_string(min) + ", " +
             std::to_string(max) + "]");
    }
    return value;
}

// A declared particle count, refused when the rest of the file cannot hold that many rows of
// `columns` values (each needs at least a digit and a separator, but the file's last): a
// hostile header must not make us allocate.
// `line` is where the count stands (for the message).
std::size_t declared_count(const Lines& lines, std::size_t line, std::string_view token,
                           std::size_t columns, const std::string& field) {
    const std::int64_t count =
        integer(lines, token, field, 0, static_cast<std::int64_t>(kMaxGeneratedSpheres), line);
    const std::size_t row_bytes = 2 * std::max<std::size_t>(columns, 1);
    const std::size_t room = (lines.bytes_left() + 1) / row_bytes;  // the last row may lack its end
    if (static_cast<std::size_t>(count) > room) {
        lines.fail_at(line, field + ": " + std::to_string(count) + " particles declared, but the " +
                                std::to_string(lines.bytes_left()) +
                                " bytes left in the file hold at most " + std::to_string(room) +
                                " rows of " + std::to_string(columns) + " values");
    }
    return static_cast<std::size_t>(count);
}

// Row `row` of the `count` declared on line `count_line`: its words, exactly `columns` of them
// (`layout` names them in the message), or Error.
std::vector<std::string_view> next_row(Lines& lines, std::size_t row, std::size_t count,
                                       std::size_t count_line, std::size_t columns,
                                       const std::string& layout) {
    const auto line = lines.next();
    if (!line) {
        lines.fail_at(lines.number() + 1, "unexpected end of file: " + std::to_string(count) +
                                              " atoms declared on line " +
                                              std::to_string(count_line) + ", " +
                                              std::to_string(row) + " rows found");
    }
    auto values = split_words(*line);
    if (values.size() != columns) {
        lines.fail("expected " + std::to_string(columns) + " values (" + layout + "), got " +
                   std::to_string(values.size()));
    }
    return values;
}

// A radius from the file: > 0 and representable as the float the data set stores.
double checked_radius(const Lines& lines, double radius, const std::string& field) {
    if (!(radius > 0) || radius > static_cast<double>(std::numeric_limits<float>::max())) {
        lines.fail(field + ": a radius must be > 0 and fit a float (got " + text(radius) + ")");
    }
    return radius;
}

std::string column_name(std::size_t index, std::string_view name) {
    return "column " + std::to_string(index + 1) + " (" + std::string(name) + ")";
}

// Where the wanted quantities are among a row's columns (kAbsent: not in the file).
constexpr std::size_t kAbsent = std::numeric_limits<std::size_t>::max();
struct ColumnMap {
    std::array<std::size_t, 3> position{kAbsent, kAbsent, kAbsent};
    std::size_t radius = kAbsent;
    bool radius_is_diameter = false;
    std::array<std::size_t, 3> velocity{kAbsent, kAbsent, kAbsent};
    std::array<std::size_t, 3> angular_velocity{kAbsent, kAbsent, kAbsent};
};

bool present(const std::array<std::size_t, 3>& columns) {
    return columns[0] != kAbsent;
}

// Reads one row's values into `file` (the columns of `map`; `names` for messages).
void read_row(const Lines& lines, const std::vector<std::string_view>& values,
              const std::vector<std::string>& names, const ColumnMap& map, ParticleFile& file) {
    const auto value = [&](std::size_t column) {
        return finite_number(lines, values[column], column_name(column, names[column]));
    };
    const auto vector = [&](const std::array<std::size_t, 3>& columns) {
        return Double3{value(columns[0]), value(columns[1]), value(columns[2])};
    };
    file.positions.push_back(vector(map.position));
    if (map.radius != kAbsent) {
        const double r = value(map.radius) * (map.radius_is_diameter ? 0.5 : 1.0);
        file.radii.push_back(checked_radius(lines, r, column_name(map.radius, names[map.radius])));
    }
    if (present(map.velocity)) {
        file.velocities.push_back(vector(map.velocity));
    }
    if (present(map.angular_velocity)) {
        file.angular_velocities.push_back(vector(map.angular_velocity));
    }
}

// Column indices of named columns, with aliases for each quantity (x or xu …). Every vector
// needs all three components.
ColumnMap map_named_columns(const Lines& lines, const std::vector<std::string>& names,
                            const std::vector<std::array<std::string_view, 3>>& position_names,
                            const std::vector<std::array<std::string_view, 3>>& velocity_names,
                            const std::vector<std::array<std::string_view, 3>>& spin_names) {
    std::map<std::string, std::size_t, std::less<>> index;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (!index.emplace(lower(names[i]), i).second) {
            lines.fail(column_name(i, names[i]) + ": the column name appears twice");
        }
    }
    const auto find = [&index](std::string_view name) {
        const auto found = index.find(name);
        return found == index.end() ? kAbsent : found->second;
    };
    const auto vector = [&](const std::vector<std::array<std::string_view, 3>>& choices,
                            bool required, std::string_view what) {
        for (const auto& choice : choices) {
            const std::array<std::size_t, 3> at{find(choice[0]), find(choice[1]), find(choice[2])};
            const auto found = std::count(at.begin(), at.end(), kAbsent);
            if (found == 0) {
                return at;
            }
            if (found < 3) {
                lines.fail(std::string(what) + ": the columns " + std::string(choice[0]) + " " +
                           std::string(choice[1]) + " " + std::string(choice[2]) +
                           " must come together");
            }
        }
        if (required) {
            std::string valid;
            for (const auto& choice : choices) {
                valid += (valid.empty() ? "" : " or ") + std::string(choice[0]) + " " +
                         std::string(choice[1]) + " " + std::string(choice[2]);
            }
            lines.fail("no position columns (needs " + valid + ")");
        }
        return std::array<std::size_t, 3>{kAbsent, kAbsent, kAbsent};
    };
    ColumnMap map;
    map.position = vector(position_names, true, "position");
    map.velocity = vector(velocity_names, false, "velocity");
    map.angular_velocity = vector(spin_names, false, "angular velocity");
    map.radius = find("radius");
    if (map.radius == kAbsent) {
        map.radius = find("diameter");
        map.radius_is_diameter = map.radius != kAbsent;
    }
    return map;
}

// ---- LAMMPS dump ----

struct DumpBox {
    Double3 lo{};
    Double3 hi{};
    bool triclinic = false;
};

ParticleFile parse_lammps_dump(std::string_view text, std::string_view source) {
    Lines lines(text, source);
    std::optional<std::string> count_token;  // checked once the columns are known
    std::size_t count_line = 0;
    std::optional<DumpBox> box;
    const auto first = lines.next_content();
    if (!first || trim(*first).rfind("ITEM:", 0) != 0) {
        lines.fail("a LAMMPS dump starts with 'ITEM: TIMESTEP' (or another ITEM: line)");
    }
    std::string_view item = trim(trim(*first).substr(5));
    for (;;) {
        if (item.rfind("ATOMS", 0) == 0) {
            break;
        }
        if (item == "NUMBER OF ATOMS") {
            const auto words = split_words(lines.require("the number of atoms"));
            if (words.size() != 1) {
                lines.fail("expected the number of atoms alone on the line");
            }
            count_line = lines.number();
            count_token = std::string(words[0]);
        } else if (item.rfind("BOX BOUNDS", 0) == 0) {
            DumpBox b;
            b.triclinic = item.find("xy") != std::string_view::npos;
            for (std::size_t axis = 0; axis < 3; ++axis) {
                const auto words = split_words(lines.require("a BOX BOUNDS line"));
                if (words.size() != (b.triclinic ? 3u : 2u)) {
                    lines.fail("BOX BOUNDS: expected " + std::string(b.triclinic ? "3" : "2") +
                               " numbers (lo hi" + (b.triclinic ? " tilt" : "") + "), got " +
                               std::to_string(words.size()));
                }
                b.lo[axis] = finite_number(lines, words[0], "BOX BOUNDS lo");
                b.hi[axis] = finite_number(lines, words[1], "BOX BOUNDS hi");
            }
            box = b;
        }
        // Other items (TIMESTEP, TIME, UNITS, …): their lines are skipped up to the next ITEM.
        std::optional<std::string_view> line;
        while ((line = lines.next()) && trim(*line).rfind("ITEM:", 0) != 0) {
        }
        if (!line) {
            lines.fail_at(lines.number() + 1, "unexpected end of file: no 'ITEM: ATOMS' line");
        }
        item = trim(trim(*line).substr(5));
    }
    if (!count_token) {
        lines.fail("'ITEM: ATOMS' before 'ITEM: NUMBER OF ATOMS'");
    }
    std::vector<std::string> names;
    for (const std::string_view word : split_words(item.substr(5))) {
        names.emplace_back(word);
    }
    const ColumnMap map = map_named_columns(
        lines, names,
        {{"x", "y", "z"}, {"xu", "yu", "zu"}, {"xs", "ys", "zs"}, {"xsu", "ysu", "zsu"}},
        {{"vx", "vy", "vz"}}, {{"omegax", "omegay", "omegaz"}, {"wx", "wy", "wz"}});
    const bool scaled = names[map.position[0]].find('s') != std::string::npos;
    if (scaled && (!box || box->triclinic)) {
        lines.fail(std::string("scaled coordinates (") + names[map.position[0]] +
                   ") need an orthogonal 'ITEM: BOX BOUNDS' before the atoms" +
                   (box ? " (this box is triclinic)" : ""));
    }
    const std::size_t count =
        declared_count(lines, count_line, *count_token, names.size(), "NUMBER OF ATOMS");
    ParticleFile file;
    file.positions.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const auto values =
            next_row(lines, i, count, count_line, names.size(), std::string(trim(item.substr(5))));
        read_row(lines, values, names, map, file);
        if (scaled) {
            for (std::size_t c = 0; c < 3; ++c) {
                double& x = file.positions.back()[c];
                x = box->lo[c] + x * (box->hi[c] - box->lo[c]);
            }
        }
    }
    return file;
}

// ---- extended XYZ ----

// The value of the Properties key of an extended XYZ comment line (empty when absent).
std::string xyz_properties(const Lines& lines, std::string_view comment) {
    std::size_t i = 0;
    std::string properties;
    while (i < comment.size()) {
        while (i < comment.size() && is_space(comment[i])) {
            ++i;
        }
        const std::size_t key_begin = i;
        while (i < comment.size() && !is_space(comment[i]) && comment[i] != '=') {
            ++i;
        }
        const std::string_view key = comment.substr(key_begin, i - key_begin);
        if (i >= comment.size() || comment[i] != '=') {
            continue;  // a bare key (a flag)
        }
        ++i;
        std::string value;
        if (i < comment.size() && (comment[i] == '"' || comment[i] == '{')) {
            const char close = comment[i] == '"' ? '"' : '}';
            ++i;
            while (i < comment.size() && comment[i] != close) {
                if (comment[i] == '\\' && i + 1 < comment.size()) {
                    ++i;
                }
                value += comment[i++];
            }
            if (i >= comment.size()) {
                lines.fail("comment line: the value of '" + std::string(key) + "' has no closing " +
                           std::string(1, close));
            }
            ++i;
        } else {
            while (i < comment.size() && !is_space(comment[i])) {
                value += comment[i++];
            }
        }
        if (lower(key) == "properties") {
            properties = value;
        }
    }
    return properties;
}

constexpr std::size_t kMaxXyzColumns = 10'000;

struct XyzColumn {
    std::string name;
    char type;
    std::size_t count;
};

std::vector<XyzColumn> xyz_columns(const Lines& lines, const std::string& properties) {
    std::vector<std::string_view> parts;
    std::string_view rest = properties;
    for (std::size_t at; (at = rest.find(':')) != std::string_view::npos;) {
        parts.push_back(rest.substr(0, at));
        rest.remove_prefix(at + 1);
    }
    parts.push_back(rest);
    if (parts.size() % 3 != 0) {
        lines.fail("Properties=" + shown(properties) +
                   ": expected name:type:count triples (such as species:S:1:pos:R:3)");
    }
    std::vector<XyzColumn> columns;
    std::size_t total = 0;
    for (std::size_t i = 0; i < parts.size(); i += 3) {
        const std::string field = "Properties " + shown(parts[i]);
        if (parts[i].empty()) {
            lines.fail("Properties: an empty property name");
        }
        if (parts[i + 1].size() != 1 ||
            std::string_view("SRIL").find(parts[i + 1][0]) == std::string_view::npos) {
            lines.fail(field + ": type " + shown(parts[i + 1]) + " is not one of S, R, I, L");
        }
        const auto count = static_cast<std::size_t>(integer(lines, parts[i + 2], field, 1, 1000));
        // Each column gets a name below: a hostile line must not multiply into millions.
        total += count;
        if (total > kMaxXyzColumns) {
            lines.fail("Properties: more than " + std::to_string(kMaxXyzColumns) + " columns");
        }
        columns.push_back({lower(parts[i]), parts[i + 1][0], count});
    }
    return columns;
}

ParticleFile parse_extended_xyz(std::string_view text, std::string_view source) {
    Lines lines(text, source);
    const auto words = split_words(lines.require("the atom count"));
    if (words.size() != 1) {
        lines.fail("an extended XYZ file starts with the number of atoms alone on its line");
    }
    const std::string_view count_token = words[0];
    const std::size_t count_line = lines.number();
    std::string properties = xyz_properties(lines, lines.require("the comment line"));
    if (properties.empty()) {
        properties = "species:S:1:pos:R:3";  // plain XYZ
    }
    const std::vector<XyzColumn> columns = xyz_columns(lines, properties);
    // One value name per column, for messages and for the column map.
    std::vector<std::string> names;
    ColumnMap map;
    for (const XyzColumn& column : columns) {
        const std::size_t first = names.size();
        for (std::size_t c = 0; c < column.count; ++c) {
            names.push_back(column.count == 1 ? column.name
                                              : column.name + "[" + std::to_string(c) + "]");
        }
        const auto vector_at = [&](std::array<std::size_t, 3>& target, std::string_view what) {
            if (column.type != 'R' || column.count != 3) {
                lines.fail("Properties '" + column.name + "' (" + std::string(what) +
                           "): expected type R and 3 columns");
            }
            target = {first, first + 1, first + 2};
        };
        if (column.name == "pos") {
            vector_at(map.position, "positions");
        } else if (column.name == "velo" || column.name == "vel" || column.name == "velocities") {
            vector_at(map.velocity, "velocities");
        } else if (column.name == "angular_velocity" || column.name == "omega") {
            vector_at(map.angular_velocity, "angular velocities");
        } else if (column.name == "radius" || column.name == "radii") {
            if (column.type != 'R' || column.count != 1) {
                lines.fail("Properties '" + column.name + "': expected type R and 1 column");
            }
            map.radius = first;
        }
    }
    if (!present(map.position)) {
        lines.fail("Properties=" + shown(properties) + " has no pos:R:3");
    }
    const std::size_t count =
        declared_count(lines, count_line, count_token, names.size(), "the atom count");
    ParticleFile file;
    file.positions.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const auto values =
            next_row(lines, i, count, count_line, names.size(), "Properties=" + shown(properties));
        read_row(lines, values, names, map, file);
    }
    return file;
}

// ---- CSV ----

std::vector<std::string_view> split_fields(std::string_view line) {
    std::vector<std::string_view> fields;
    for (std::size_t at; (at = line.find(',')) != std::string_view::npos;) {
        fields.push_back(line.substr(0, at));
        line.remove_prefix(at + 1);
    }
    fields.push_back(line);
    for (std::string_view& field : fields) {
        field = trim(field);
        if (field.size() >= 2 && field.front() == '"' && field.back() == '"') {
            field = field.substr(1, field.size() - 2);
        }
    }
    return fields;
}

ParticleFile parse_csv(std::string_view text, std::string_view source) {
    Lines lines(text, source);
    const auto header = lines.next_content();
    if (!header) {
        lines.fail_at(1, "empty file: a CSV file needs a header row (x,y,z,radius,…)");
    }
    std::vector<std::string> names;
    for (const std::string_view field : split_fields(*header)) {
        names.emplace_back(field);
    }
    const ColumnMap map =
        map_named_columns(lines, names, {{"x", "y", "z"}},
                          {{"vx", "vy", "vz"}, {"velocity_x", "velocity_y", "velocity_z"}},
                          {{"wx", "wy", "wz"},
                           {"omegax", "omegay", "omegaz"},
                           {"angular_velocity_x", "angular_velocity_y", "angular_velocity_z"}});
    ParticleFile file;
    while (const auto line = lines.next()) {
        if (trim(*line).empty()) {
            continue;
        }
        const auto values = split_fields(*line);
        if (values.size() != names.size()) {
            lines.fail("expected " + std::to_string(names.size()) +
                       " fields (as the header), got " + std::to_string(values.size()));
        }
        if (file.positions.size() >= kMaxGeneratedSpheres) {
            lines.fail("more than " + std::to_string(kMaxGeneratedSpheres) + " rows");
        }
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (values[i].empty()) {
                lines.fail("field " + std::to_string(i + 1) + " (" + names[i] + ") is empty");
            }
        }
        read_row(lines, values, names, map, file);
    }
    return file;
}

// ---- LAMMPS data ----

// The text before a '#' (LAMMPS data files comment to the end of a line).
std::string_view without_comment(std::string_view line) {
    return line.substr(0, std::min(line.find('#'), line.size()));
}

bool starts_section(std::string_view line) {
    const std::string_view content = trim(without_comment(line));
    return !content.empty() && std::isalpha(static_cast<unsigned char>(content.front()));
}

// The next line of a LAMMPS data file with content (comment and blanks dropped), or nullopt at
// the end of the file or at a section keyword, whose whole line is then left in `section`.
std::optional<std::string_view> next_in_section(Lines& lines,
                                                std::optional<std::string_view>& section) {
    while (const auto line = lines.next()) {
        const std::string_view content = trim(without_comment(*line));
        if (content.empty()) {
            continue;
        }
        if (starts_section(content)) {
            section = *line;
            return std::nullopt;
        }
        return content;
    }
    return std::nullopt;
}

ParticleFile parse_lammps_data(std::string_view text, std::string_view source) {
    Lines lines(text, source);
    lines.require("the title line");  // the first line is a title, always skipped
    std::optional<std::size_t> count;
    std::optional<std::string_view> section;
    // Header: "N atoms", "N atom types", "xlo xhi", …, up to the first section keyword.
    while (const auto content = next_in_section(lines, section)) {
        const auto words = split_words(*content);
        if (words.size() == 2 && words[1] == "atoms") {
            count = declared_count(lines, lines.number(), words[0], 7, "atoms");
        }
    }
    if (!count) {
        lines.fail_at(std::max<std::size_t>(lines.number(), 1),
                      "no 'N atoms' line in the header of the LAMMPS data file");
    }
    ParticleFile file;
    std::unordered_map<std::int64_t, std::size_t> index_of_id;
    bool has_atoms = false;
    std::size_t velocity_rows = 0;
    std::vector<std::pair<std::int64_t, std::array<double, 6>>> velocities;
    std::vector<std::size_t> velocity_lines;
    while (section) {
        const std::string_view keyword = trim(without_comment(*section));
        const std::size_t comment = section->find('#');
        const std::string style = comment == std::string_view::npos
                                      ? ""
                                      : std::string(trim(section->substr(comment + 1)));
        const std::size_t section_line = lines.number();
        section.reset();
        const bool atoms = keyword == "Atoms";
        const bool velocity_section = keyword == "Velocities";
        if (atoms) {
            if (has_atoms) {
                lines.fail("a second Atoms section");
            }
            has_atoms = true;
            if (!style.empty() && style != "sphere") {
                lines.fail("Atoms # " + style +
                           ": only atom_style sphere is read (id type diameter density x y z)");
            }
            file.positions.reserve(*count);
            file.radii.reserve(*count);
        }
        std::size_t rows = 0;
        while (const auto content = next_in_section(lines, section)) {
            const auto words = split_words(*content);
            ++rows;
            if (atoms) {
                if (rows > *count) {
                    lines.fail("Atoms: more rows than the " + std::to_string(*count) +
                               " atoms of the header");
                }
                if (words.size() != 7 && words.size() != 10) {
                    lines.fail(
                        "Atoms (sphere): expected 7 values (id type diameter density x y z)"
                        " or 10 (with image flags), got " +
                        std::to_string(words.size()));
                }
                const std::int64_t id = integer(lines, words[0], "column 1 (id)", 1,
                                                std::numeric_limits<std::int64_t>::max());
                integer(lines, words[1], "column 2 (type)", 1,
                        std::numeric_limits<std::int32_t>::max());
                const double diameter = finite_number(lines, words[2], "column 3 (diameter)");
                finite_number(lines, words[3], "column 4 (density)");
                if (!index_of_id.emplace(id, file.positions.size()).second) {
                    lines.fail("column 1 (id): atom " + std::to_string(id) + " appears twice");
                }
                file.radii.push_back(checked_radius(lines, diameter / 2, "column 3 (diameter)"));
                file.positions.push_back({finite_number(lines, words[4], "column 5 (x)"),
                                          finite_number(lines, words[5], "column 6 (y)"),
                                          finite_number(lines, words[6], "column 7 (z)")});
            } else if (velocity_section) {
                if (++velocity_rows > *count) {
                    lines.fail("Velocities: more rows than the " + std::to_string(*count) +
                               " atoms of the header");
                }
                if (words.size() != 7) {
                    lines.fail(
                        "Velocities (sphere): expected 7 values (id vx vy vz omegax "
                        "omegay omegaz), got " +
                        std::to_string(words.size()));
                }
                static constexpr std::string_view kNames[] = {"vx",     "vy",     "vz",
                                                              "omegax", "omegay", "omegaz"};
                std::array<double, 6> v{};
                for (std::size_t c = 0; c < 6; ++c) {
                    v[c] = finite_number(lines, words[c + 1], column_name(c + 1, kNames[c]));
                }
                velocities.emplace_back(integer(lines, words[0], "column 1 (id)", 1,
                                                std::numeric_limits<std::int64_t>::max()),
                                        v);
                velocity_lines.push_back(lines.number());
            }
            // Rows of other sections (Masses, Bonds, …) are skipped.
        }
        if (atoms && rows != *count) {
            lines.fail_at(section_line, "Atoms: " + std::to_string(rows) +
                                            " rows, but the header "
                                            "declares " +
                                            std::to_string(*count) + " atoms");
        }
    }
    if (!has_atoms) {
        lines.fail_at(lines.number(), "no Atoms section");
    }
    if (!velocities.empty()) {
        file.velocities.assign(file.positions.size(), Double3{});
        file.angular_velocities.assign(file.positions.size(), Double3{});
        for (std::size_t k = 0; k < velocities.size(); ++k) {
            const auto& [id, v] = velocities[k];
            const auto found = index_of_id.find(id);
            if (found == index_of_id.end()) {
                lines.fail_at(velocity_lines[k],
                              "Velocities: no atom with id " + std::to_string(id));
            }
            file.velocities[found->second] = {v[0], v[1], v[2]};
            file.angular_velocities[found->second] = {v[3], v[4], v[5]};
        }
    }
    return file;
}

}  // namespace

std::string_view to_string(ParticleFileFormat format) {
    switch (format) {
        case ParticleFileFormat::LammpsData:
            return "lammps_data";
        case ParticleFileFormat::LammpsDump:
            return "lammps_dump";
        case ParticleFileFormat::ExtendedXyz:
            return "xyz";
        case ParticleFileFormat::Csv:
            return "csv";
    }
    return "invalid ParticleFileFormat";
}

ParticleFileFormat particle_file_format_from_string(std::string_view name) {
    const std::string key = lower(name);
    if (key == "data") {
        return ParticleFileFormat::LammpsData;
    }
    if (key == "dump" || key == "lammps") {
        return ParticleFileFormat::LammpsDump;
    }
    if (key == "extxyz") {
        return ParticleFileFormat::ExtendedXyz;
    }
    for (const ParticleFileFormat format : kFormats) {
        if (key == to_string(format)) {
            return format;
        }
    }
    throw Error("unknown particle file format " + shown(name) +
                " (valid: lammps_data, lammps_dump, xyz, csv; also data, dump, lammps, extxyz)");
}

ParticleFileFormat particle_file_format_of(const std::filesystem::path& path) {
    const std::string extension = lower(path.extension().string());
    if (extension == ".data" || extension == ".lmp") {
        return ParticleFileFormat::LammpsData;
    }
    if (extension == ".dump" || extension == ".lammpstrj") {
        return ParticleFileFormat::LammpsDump;
    }
    if (extension == ".xyz" || extension == ".extxyz") {
        return ParticleFileFormat::ExtendedXyz;
    }
    if (extension == ".csv") {
        return ParticleFileFormat::Csv;
    }
    throw Error(path.string() + ": cannot tell the format from the extension '" + extension +
                "' (.data, .lmp, .dump, .lammpstrj, .xyz, .extxyz, .csv); name it with \"format\"");
}

ParticleFile parse_particle_file(std::string_view text, std::string_view source_name,
                                 ParticleFileFormat format) {
    switch (format) {
        case ParticleFileFormat::LammpsData:
            return parse_lammps_data(text, source_name);
        case ParticleFileFormat::LammpsDump:
            return parse_lammps_dump(text, source_name);
        case ParticleFileFormat::ExtendedXyz:
            return parse_extended_xyz(text, source_name);
        case ParticleFileFormat::Csv:
            return parse_csv(text, source_name);
    }
    throw Error(std::string(source_name) + ": invalid particle file format");
}

ParticleFile read_particle_file(const std::filesystem::path& path,
                                std::optional<ParticleFileFormat> format) {
    const ParticleFileFormat chosen = format ? *format : particle_file_format_of(path);
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (error) {
        throw Error(path.string() + ": cannot open the particle file (" + error.message() + ")");
    }
    // Only regular files: /dev/zero or a pipe would be read without end.
    if (!std::filesystem::is_regular_file(status)) {
        throw Error(path.string() + ": is not a regular file (" +
                    (std::filesystem::is_directory(status) ? "a directory" : "a device or pipe") +
                    "), not a particle file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw Error(path.string() + ": cannot open the particle file");
    }
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) {
        throw Error(path.string() + ": cannot read the particle file");
    }
    return parse_particle_file(content.str(), path.string(), chosen);
}

}  // namespace viper::scene

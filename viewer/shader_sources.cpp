#include "viewer/shader_sources.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "libcompute/runtime/error.hpp"

namespace viper::viewer {

const std::vector<ShaderSource>& shader_sources() {
    static const std::vector<ShaderSource> sorted = [] {
        auto table = detail::embedded_shader_sources();
        std::sort(table.begin(), table.end(),
                  [](const ShaderSource& a, const ShaderSource& b) { return a.path < b.path; });
        return table;
    }();
    return sorted;
}

std::string_view shader_source(std::string_view path) {
    for (const auto& source : shader_sources())
        if (source.path == path)
            return source.text;
    std::string known;
    for (const auto& source : shader_sources())
        known += (known.empty() ? "" : ", ") + std::string(source.path);
    throw Error("unknown shader '" + std::string(path) + "' (embedded: " + known + ")");
}

namespace {

void append_expanded(std::string& out, std::string_view path, std::set<std::string>& included) {
    included.insert(std::string(path));
    std::istringstream lines{std::string(shader_source(path))};
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
        ++number;
        const auto first = line.find_first_not_of(" \t");
        if (first != std::string::npos && line.compare(first, 8, "#include") == 0) {
            const auto open = line.find('"', first);
            const auto close = open == std::string::npos ? open : line.find('"', open + 1);
            if (close == std::string::npos)
                throw Error("shader '" + std::string(path) + "' line " + std::to_string(number) +
                            ": malformed #include");
            const std::string name = line.substr(open + 1, close - open - 1);
            if (!included.count(name)) {
                try {
                    append_expanded(out, name, included);
                } catch (const Error& error) {
                    throw Error("shader '" + std::string(path) + "' line " +
                                std::to_string(number) + ": " + error.what());
                }
            }
            continue;
        }
        out += line;
        out += '\n';
    }
}

}  // namespace

std::string assemble_shader(std::string_view path, std::string_view defines) {
    std::string out = "#version 330 core\n";
    out += defines;
    if (!defines.empty() && defines.back() != '\n')
        out += '\n';
    std::set<std::string> included;
    append_expanded(out, path, included);
    return out;
}

}  // namespace viper::viewer

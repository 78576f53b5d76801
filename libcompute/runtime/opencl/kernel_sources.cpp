#include "libcompute/runtime/opencl/kernel_sources.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "libcompute/runtime/error.hpp"

namespace viper {

const std::vector<KernelSource>& kernel_sources() {
    static const std::vector<KernelSource> sorted = [] {
        std::vector<KernelSource> sources = detail::embedded_kernel_sources();
        std::sort(sources.begin(), sources.end(),
                  [](const KernelSource& a, const KernelSource& b) { return a.path < b.path; });
        return sources;
    }();
    return sorted;
}

std::string_view kernel_source(std::string_view path) {
    const auto& sources = kernel_sources();
    const auto found = std::lower_bound(
        sources.begin(), sources.end(), path,
        [](const KernelSource& source, std::string_view key) { return source.path < key; });
    if (found == sources.end() || found->path != path) {
        throw Error("kernel source '" + std::string(path) +
                    "' is not embedded in viper (known sources live under kernels/)");
    }
    return found->text;
}

namespace {

// Parses `#include "path"` (whitespace allowed around '#'); returns the path or empty.
std::string_view included_path(std::string_view line) {
    const auto hash = line.find_first_not_of(" \t");
    if (hash == std::string_view::npos || line[hash] != '#')
        return {};
    auto rest = line.substr(hash + 1);
    rest.remove_prefix(std::min(rest.find_first_not_of(" \t"), rest.size()));
    if (!rest.starts_with("include"))
        return {};
    const auto open = rest.find('"');
    const auto close = rest.find('"', open + 1);
    if (open == std::string_view::npos || close == std::string_view::npos)
        return {};
    return rest.substr(open + 1, close - open - 1);
}

void expand_into(std::ostringstream& out, std::string_view text, std::string_view name,
                 std::set<std::string, std::less<>>& seen) {
    out << "#line 1 \"" << name << "\"\n";
    std::size_t line_number = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
        const auto end = std::min(text.find('\n', start), text.size());
        const auto line = text.substr(start, end - start);
        ++line_number;
        if (const auto path = included_path(line); !path.empty()) {
            if (seen.insert(std::string(path)).second) {
                std::string_view included;
                try {
                    included = kernel_source(path);
                } catch (const Error& error) {
                    throw Error(std::string(name) + ":" + std::to_string(line_number) + ": " +
                                error.what());
                }
                expand_into(out, included, path, seen);
            }
            out << "#line " << line_number + 1 << " \"" << name << "\"\n";
        } else {
            out << line << '\n';
        }
        if (end == text.size())
            break;
        start = end + 1;
    }
}

}  // namespace

std::string expand_kernel_includes(std::string_view text, std::string_view name) {
    std::ostringstream out;
    std::set<std::string, std::less<>> seen;
    expand_into(out, text, name, seen);
    return out.str();
}

}  // namespace viper

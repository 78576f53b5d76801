// kernel_sources.hpp — the OpenCL C sources embedded into the library at build time.
//
// Every file under kernels/ is compiled into viper::compute (cmake/embed_kernels.cmake) and
// addressed by its path relative to kernels/, e.g. "common/self_check.cl". No file is read at
// run time. The same files are installed under share/viper/kernels.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace viper {

struct KernelSource {
    std::string_view path;  // relative to kernels/, e.g. "dem/contact.cl"
    std::string_view text;
};

// All embedded sources, sorted by path.
const std::vector<KernelSource>& kernel_sources();

// The text of one embedded source; throws viper::Error naming the path when it is unknown.
std::string_view kernel_source(std::string_view path);

// Resolves `#include "path"` lines against the embedded sources (each file once), emitting
// `#line` directives so compiler messages name the original file and line. Unknown includes
// throw viper::Error naming the including file and line.
std::string expand_kernel_includes(std::string_view text, std::string_view name);

namespace detail {
const std::vector<KernelSource>& embedded_kernel_sources();
}  // namespace detail

}  // namespace viper

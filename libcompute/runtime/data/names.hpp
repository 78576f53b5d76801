// names.hpp — formatting of name lists for error messages ("no attribute 'x' (attributes: a, b)").
#pragma once

#include <string>
#include <vector>

namespace viper {

// "a, b, c"; "none" for an empty list.
std::string join_names(const std::vector<std::string>& names);

}  // namespace viper

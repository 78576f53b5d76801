// names.cpp — see names.hpp.
#include "libcompute/runtime/data/names.hpp"

namespace viper {

std::string join_names(const std::vector<std::string>& names) {
    if (names.empty()) {
        return "none";
    }
    std::string text;
    for (const auto& name : names) {
        if (!text.empty()) {
            text += ", ";
        }
        text += name;
    }
    return text;
}

}  // namespace viper

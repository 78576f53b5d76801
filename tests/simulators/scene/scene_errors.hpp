// scene_errors.hpp — what the scene tests use to read the message a scene is refused with.
#pragma once

#include <string>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace viper::scene::test_support {

// The error parse_scene throws for `json` (named "scene.json"), or "(no error)".
inline std::string error_of(const std::string& json) {
    try {
        parse_scene(json, "scene.json");
    } catch (const Error& error) {
        return error.what();
    }
    return "(no error)";
}

}  // namespace viper::scene::test_support

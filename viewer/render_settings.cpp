#include "viewer/render_settings.hpp"

#include "libcompute/runtime/error.hpp"

namespace viper::viewer {

namespace {

bool* effect_flag(Effects& effects, std::string_view name) {
    if (name == "shadows")
        return &effects.shadows;
    if (name == "environment")
        return &effects.environment;
    if (name == "texture")
        return &effects.texture;
    if (name == "planes")
        return &effects.planes;
    if (name == "overlay")
        return &effects.overlay;
    if (name == "ssao")
        return &effects.ssao;
    if (name == "halo")
        return &effects.halo;
    if (name == "fluid")
        return &effects.fluid;
    std::string known;
    for (const char* effect : kEffectNames)
        known += (known.empty() ? "" : ", ") + std::string(effect);
    throw Error("unknown effect '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace

void set_effect(Effects& effects, std::string_view name, bool enabled) {
    *effect_flag(effects, name) = enabled;
}

bool effect_enabled(const Effects& effects, std::string_view name) {
    Effects copy = effects;
    return *effect_flag(copy, name);
}

StereoMode parse_stereo_mode(std::string_view name) {
    if (name == "off")
        return StereoMode::Off;
    if (name == "side-by-side")
        return StereoMode::SideBySide;
    if (name == "top-bottom")
        return StereoMode::TopBottom;
    if (name == "anaglyph")
        return StereoMode::Anaglyph;
    throw Error("unknown stereo mode '" + std::string(name) +
                "' (known: off, side-by-side, top-bottom, anaglyph)");
}

Effects parse_effects(std::string_view list) {
    Effects effects{false, false, false, false, false, false, false, false};
    if (list == "all") {
        for (const char* name : kEffectNames)
            set_effect(effects, name, true);
        return effects;
    }
    if (list == "none" || list.empty())
        return effects;
    while (!list.empty()) {
        const auto comma = list.find(',');
        set_effect(effects, list.substr(0, comma), true);
        list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
    }
    return effects;
}

}  // namespace viper::viewer

// render_settings.hpp — what the renderer draws and how: effects that can be switched at run time
// (thesis §4.2–4.4), attribute colouring (§6.2), lights and colours.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace viper::viewer {

// Each effect can be switched at run time (RenderCommand ToggleEffect, keys in docs/viewer.md).
struct Effects {
    bool shadows = true;      // shadow maps of both lights, 3×3 PCF
    bool environment = true;  // sky box + environment reflections
    bool texture = true;      // spherical checker texture, shows rotations
    bool planes = true;       // transparent walls clipped to the domain
    bool overlay = true;      // text: FPS, steps/s, messages
    bool ssao = false;        // screen-space ambient occlusion + separable blur (costly on CPUs)
    bool halo = true;         // the selection halo around selected objects
    bool fluid = true;        // SPH particles as a ray-marched fluid (§7.2); off: as spheres
};

// Names as the command line and the toggle commands use them.
inline constexpr const char* kEffectNames[] = {"shadows", "environment", "texture", "planes",
                                               "overlay", "ssao",        "halo",    "fluid"};
// "none", "all", or a comma-separated list of effect names (the others off). Error naming an
// unknown effect and listing the known ones.
Effects parse_effects(std::string_view list);
// Switches one effect by name; Error for unknown names.
void set_effect(Effects& effects, std::string_view name, bool enabled);
bool effect_enabled(const Effects& effects, std::string_view name);

// Attribute colouring (thesis §6.2): any attribute of the drawn groups, the magnitude for vectors,
// [min, max] mapped to the hue 240° (blue) … 0° (red). An empty attribute: material colour.
struct Colouring {
    std::string attribute;
    float min = 0.f;
    float max = 1.f;
    // `attribute` names a material attribute (thesis §6.5): each object is coloured by the value
    // of its material, found through its UInt attribute "material".
    bool material = false;
};

// Stereoscopy (thesis §4.6): two parallel cameras eye_separation apart, composed side by side,
// top and bottom, or as a red/cyan anaglyph.
enum class StereoMode { Off, SideBySide, TopBottom, Anaglyph };
// "off", "side-by-side", "top-bottom", "anaglyph"; Error listing them for anything else.
StereoMode parse_stereo_mode(std::string_view name);

struct DirectionalLight {
    glm::vec3 direction;  // the direction the light travels (normalised by the renderer)
    glm::vec3 colour;
};

struct RenderSettings {
    Effects effects;
    Colouring colouring;
    std::vector<DirectionalLight> lights = {  // at most two
        {{-0.35f, -1.f, -0.25f}, {0.78f, 0.76f, 0.72f}},
        {{0.6f, -0.45f, 0.7f}, {0.30f, 0.32f, 0.38f}}};
    float ambient = 0.22f;
    // A directory of six face images (px.png … nz.png, viewer/sky_box.hpp); empty: the built-in
    // sky. Loaded again when it changes.
    std::string sky_box;
    glm::vec3 material_colour{0.78f, 0.80f, 0.86f};  // uncoloured bodies
    glm::vec3 background{0.08f, 0.09f, 0.11f};       // without the sky box
    glm::vec3 sink_colour{0.10f, 0.75f, 0.35f};      // LabSphere sinks (thesis §7.1)
    glm::vec3 wedge_colour{0.62f, 0.50f, 0.38f};     // LabSphere wedges
    glm::vec3 plane_colour{0.70f, 0.72f, 0.76f};
    float plane_opacity = 0.22f;
    int shadow_map_size = 1024;
    float default_radius = 0.5f;  // for sphere-like groups without a "radius" attribute
    float ssao_radius = 0.f;      // world units; 0: the largest body radius
    // Objects whose attribute of this name is non-zero are selected (the steering layer sets it;
    // any scalar type). The halo reaches halo_radius pixels.
    std::string selection_attribute = "selected";
    glm::vec3 halo_colour{1.f, 0.62f, 0.1f};
    int halo_radius = 12;
    // The SPH fluid renderer (thesis §7.2, docs/viewer.md "Fluids"): the particles' smoothed
    // density ρ/ρ0 splatted into a view-frustum grid of fluid_grid_tile × fluid_grid_tile pixels
    // per cell and slices of fluid_slice_fraction · h in depth, ray marched per pixel.
    glm::vec3 fluid_colour{0.10f, 0.38f, 0.62f};
    float fluid_absorption = 0.12f;     // optical depth per smoothing length h of fluid at ρ0
    float fluid_iso_density = 0.5f;     // ρ/ρ0 of the surface
    int fluid_grid_tile = 4;            // pixels per grid cell (each direction)
    float fluid_slice_fraction = 0.5f;  // slice thickness in units of h
    // The splat's kernel radius in units of the simulation's h: a wider kernel smooths the
    // particle-scale bumps of a free surface (the thickness, a mass per area, stays the same).
    float fluid_kernel_scale = 1.5f;
    StereoMode stereo = StereoMode::Off;
    float eye_separation = 0.f;  // world units; 0: 1/30 of the camera distance
};

}  // namespace viper::viewer

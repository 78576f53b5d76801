// lighting.frag — the deferred shading pass (thesis §4.2): composes the image from the G-buffer
// (position, normal + colouring value, texture coordinates) with two lights, shadows, the
// environment and attribute colours; uncovered pixels show the sky box or the background.
#include "shading.glsl"
#include "colour_map.glsl"

uniform sampler2D g_position;
uniform sampler2D g_normal;
uniform sampler2D g_surface;
uniform sampler2D g_depth;
uniform sampler2D ambient_occlusion;
uniform bool ssao_enabled;
uniform sampler2D halo;
uniform bool halo_enabled;
uniform vec3 halo_colour;
uniform mat4 inverse_view_projection;
uniform vec3 material_colour;
uniform vec3 sink_colour;
uniform vec3 wedge_colour;
uniform vec3 background_colour;
uniform bool texture_enabled;

in vec2 screen_uv;
out vec4 out_colour;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(g_depth, pixel, 0).r;
    if (depth >= 1.0) {
        vec4 far = inverse_view_projection * vec4(screen_uv * 2.0 - 1.0, 1.0, 1.0);
        vec4 near = inverse_view_projection * vec4(screen_uv * 2.0 - 1.0, -1.0, 1.0);
        vec3 direction = normalize(far.xyz / far.w - near.xyz / near.w);
        vec3 background = environment_enabled ? sky(direction) : background_colour;
        if (halo_enabled)
            background = mix(background, halo_colour, texelFetch(halo, pixel, 0).r);
        out_colour = vec4(background, 1.0);
        return;
    }
    vec3 world = texelFetch(g_position, pixel, 0).xyz;
    vec4 normal_value = texelFetch(g_normal, pixel, 0);
    vec3 normal = normalize(normal_value.xyz);
    float t = normal_value.w;
    vec3 surface = texelFetch(g_surface, pixel, 0).xyz;
    bool sink = surface.z > 0.5 && surface.z < 1.5;
    bool wedge = surface.z > 1.5;
    vec3 albedo = wedge  ? wedge_colour
                  : sink ? sink_colour
                  : t < 0.0 ? material_colour
                            : value_colour(t);
    if (texture_enabled && !sink && !wedge) {
        // A checker pattern in the body frame: 12 × 6 tiles over azimuth × elevation.
        vec2 uv = surface.xy;
        float tile = mod(floor(uv.x * 12.0) + floor(uv.y * 6.0), 2.0);
        albedo *= mix(1.0, 0.72, tile);
    }
    vec3 colour = shade(world, normal, albedo, 0.35);
    if (ssao_enabled)
        colour *= texelFetch(ambient_occlusion, pixel, 0).r;
    if (halo_enabled)
        colour = mix(colour, halo_colour, texelFetch(halo, pixel, 0).r);
    out_colour = vec4(colour, 1.0);
}

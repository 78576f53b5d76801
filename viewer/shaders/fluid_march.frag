// fluid_march.frag — the fluid's ray march (thesis §7.2): per pixel, from the tile's front to
// its back depth (or the opaque surface there, whichever is nearer), one sample of the density
// grid per slice. The samples accumulate the thickness ∫ρ/ρ0 ds, which gives the opacity
// (Beer–Lambert), and the first crossing of the iso density is the surface, whose normal is the
// density gradient's. Shading: Fresnel-weighted environment reflection and specular highlights of
// both lights on the surface, over the fluid's body colour and what lies behind it.
//
// Output blended as (ONE, SRC_ALPHA): colour = reflected + (1 − F)(1 − T) body, alpha = (1 − F) T
// multiplies the image behind. Target 1 holds the surface normal (world) and the thickness.
#include "camera.glsl"
#include "shading.glsl"
#include "fluid_grid.glsl"

uniform sampler3D density_grid;
uniform sampler2D fluid_bounds;
uniform sampler2D g_position;  // the opaque surfaces (w = 1 where covered)
uniform mat4 view_to_world;
uniform vec3 fluid_colour;
uniform float absorption;   // optical depth per unit of ∫ρ/ρ0 ds (world units)
uniform float iso_density;  // ρ/ρ0 of the surface
uniform int slice_count;    // slices in use (of grid_size.z)

in vec2 screen_uv;
layout(location = 0) out vec4 out_colour;
layout(location = 1) out vec4 out_fluid;

float density_at(vec3 view) {
    return texture(density_grid, grid_coordinates(view)).r;
}

// Central differences of the density at the view-space point p across ±e (unnormalised).
vec3 density_gradient(vec3 p, float e) {
    return vec3(density_at(p + vec3(e, 0, 0)) - density_at(p - vec3(e, 0, 0)),
                density_at(p + vec3(0, e, 0)) - density_at(p - vec3(0, e, 0)),
                density_at(p + vec3(0, 0, e)) - density_at(p - vec3(0, 0, e)));
}

void main() {
    vec2 range = texture(fluid_bounds, screen_uv).xy;
    float front = -range.x, back = range.y;
    if (!(back > front))
        discard;
    vec4 opaque = texelFetch(g_position, ivec2(gl_FragCoord.xy), 0);
    float opaque_depth = opaque.w > 0.5 ? -(world_to_view * vec4(opaque.xyz, 1.0)).z : 1e30;
    float end = min(back, opaque_depth);
    if (!(end > front))
        discard;

    vec2 ndc = screen_uv * 2.0 - 1.0;
    float path_per_depth = length(view_point(ndc, 1.0));  // ds/dd along this pixel's ray
    float dz = slice_thickness();
    int steps = clamp(int(ceil((end - front) / dz)), 1, 2 * slice_count);
    float step_depth = (end - front) / float(steps);
    float inverse_range = 1.0 / (grid_far - grid_near);
    float integral = 0.0;  // ∫ρ/ρ0 dd
    float previous = 0.0, surface_depth = -1.0;
    for (int i = 0; i < steps; ++i) {
        float d = front + (float(i) + 0.5) * step_depth;
        float rho = texture(density_grid, vec3(screen_uv, (d - grid_near) * inverse_range)).r;
        integral += rho * step_depth;
        if (surface_depth < 0.0 && rho >= iso_density) {
            // Linear interpolation between this sample and the one before (or the range start).
            float before = i == 0 ? front : d - step_depth;
            surface_depth = mix(before, d, clamp((iso_density - previous) /
                                                 max(rho - previous, 1e-6), 0.0, 1.0));
        }
        previous = rho;
        if (surface_depth >= 0.0 && absorption * integral * path_per_depth > 8.0)
            break;  // opaque: what lies further back no longer shows (T < 0.04%)
    }
    float thickness = integral * path_per_depth;
    if (!(thickness > 0.0))
        discard;
    float transmittance = exp(-absorption * thickness);

    vec3 reflected = vec3(0.0);
    vec3 lit = vec3(ambient);
    vec3 normal = vec3(0.0);
    float fresnel = 0.0;
    float depth;
    if (surface_depth >= 0.0) {
        vec3 p = view_point(ndc, surface_depth);
        // Central differences across e = h/4 and 2e, combined (Richardson) to cancel the cubic
        // term: the density ramps over ±h at a surface, and a single difference over ±h/2
        // underestimates the larger gradient components (tilting normals by ~4° at 30°).
        float e = 0.5 * smoothing_length;
        vec3 gradient = (4.0 * density_gradient(p, e) - density_gradient(p, 2.0 * e)) / 3.0;
        vec3 world = (view_to_world * vec4(p, 1.0)).xyz;
        vec3 to_eye = normalize(eye_position - world);
        normal = length(gradient) > 1e-6 ? -normalize(mat3(view_to_world) * gradient) : to_eye;
        if (dot(normal, to_eye) < 0.0)
            normal = to_eye;  // a grazing sample of the gradient: face the viewer
        // Schlick's approximation with F0 = 0.02 (water).
        fresnel = 0.02 + 0.98 * pow(1.0 - clamp(dot(normal, to_eye), 0.0, 1.0), 5.0);
        reflected = fresnel * (environment_enabled ? sky(reflect(-to_eye, normal))
                                                   : vec3(ambient));
        for (int i = 0; i < light_count; ++i) {
            vec3 to_light = -light_direction[i];
            float diffuse = max(dot(normal, to_light), 0.0);
            if (diffuse <= 0.0)
                continue;
            float visible = 1.0;
            // The particles cast the fluid's shadows as spheres (radius < h) inside the
            // surface: looked up h above it, the surface does not shadow itself.
            vec3 lifted = world + smoothing_length * normal;
            if (shadows_enabled)
                visible = i == 0 ? shadow_visibility(shadow_map0, light_matrix[0], lifted, normal)
                                 : shadow_visibility(shadow_map1, light_matrix[1], lifted, normal);
            vec3 halfway = normalize(to_light + to_eye);
            reflected += visible * light_colour[i] * pow(max(dot(normal, halfway), 0.0), 96.0);
            lit += visible * light_colour[i] * diffuse;
        }
        depth = window_depth(world);
    } else {
        // Thin spray without a surface: a haze lit from all sides.
        for (int i = 0; i < light_count; ++i)
            lit += 0.5 * light_colour[i];
        depth = opaque.w > 0.5 ? window_depth(opaque.xyz) : 1.0;
    }
    vec3 body = fluid_colour * lit;
    out_colour = vec4(reflected + (1.0 - fresnel) * (1.0 - transmittance) * body,
                      (1.0 - fresnel) * transmittance);
    out_fluid = vec4(normal, thickness);
    gl_FragDepth = depth;
}

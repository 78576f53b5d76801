// fluid_grid.glsl — the view-frustum grid of the fluid renderer (thesis §7.2, after [6]): a cell
// is a tile of the screen times a slice of view depth, so every camera ray is a line of constant
// (u, v) through the grid and marching it steps only the slice coordinate. Shared by the splat,
// bounds and ray-march passes.
uniform mat4 world_to_view;
uniform vec2 projection_scale;  // P[0][0], P[1][1] of the (symmetric) perspective projection
uniform float grid_near;        // view depth of the front of slice 0
uniform float grid_far;         // view depth of the back of the last slice
uniform ivec3 grid_size;        // tiles × tiles × slices
uniform float smoothing_length;  // h of the particles drawn
uniform float particle_volume;   // m / ρ0: a particle's share of the normalised density ρ/ρ0

float slice_thickness() {
    return (grid_far - grid_near) / float(grid_size.z);
}

// Texture coordinates of a view-space point in the grid (view depth d = −z).
vec3 grid_coordinates(vec3 view) {
    float d = -view.z;
    vec2 ndc = projection_scale * view.xy / d;
    return vec3(ndc * 0.5 + 0.5, (d - grid_near) / (grid_far - grid_near));
}

// The view-space point at normalised device coordinates (x, y) and view depth d.
vec3 view_point(vec2 ndc, float d) {
    return vec3(ndc * d / projection_scale, -d);
}

// Müller et al. (2003) eq. 20, the kernel the SPH density uses: W = 315/(64π h³) (1 − r²/h²)³.
float poly6(float r2, float h) {
    float x = 1.0 - r2 / (h * h);
    if (x <= 0.0)
        return 0.0;
    return 315.0 / (64.0 * 3.14159265 * h * h * h) * x * x * x;
}

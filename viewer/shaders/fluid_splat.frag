// fluid_splat.frag — a particle's contribution (m/ρ0) W(|x − x_j|, h) to the normalised density
// ρ/ρ0 at this grid cell's centre; additive blending sums the particles (the SPH density sum,
// evaluated at the cell centres).
#include "fluid_grid.glsl"

flat in vec3 centre_view;
flat in float slice_depth;

layout(location = 0) out float out_density;

void main() {
    vec2 ndc = gl_FragCoord.xy / vec2(grid_size.xy) * 2.0 - 1.0;
    vec3 r = view_point(ndc, slice_depth) - centre_view;
    out_density = particle_volume * poly6(dot(r, r), smoothing_length);
}

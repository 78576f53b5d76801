// fluid_bounds.geom — the frontmost and backmost view depth of fluid per grid tile, stored at
// grid generation time (thesis §7.2) so the ray march covers only [front, back]: one quad per
// particle over the projection of its support sphere's view-space bounding box, widened by one
// tile (a pixel's ray samples the grid between tile centres).
#include "fluid_grid.glsl"

layout(points) in;
layout(triangle_strip, max_vertices = 4) out;

in vec3 particle_view[];

flat out vec2 depth_range;  // (front, back) view depths of the support sphere

void main() {
    vec3 c = particle_view[0];
    float h = smoothing_length;
    float front = -c.z - h, back = -c.z + h;
    if (back <= grid_near)
        return;  // behind the camera's near end of the grid
    vec2 lo = vec2(-1.0), hi = vec2(1.0);  // the camera inside the support: all of the screen
    if (front > 0.01 * h) {
        lo = vec2(1e30);
        hi = vec2(-1e30);
        for (int i = 0; i < 8; ++i) {
            vec3 corner = c + h * vec3(float(i & 1) * 2.0 - 1.0, float((i >> 1) & 1) * 2.0 - 1.0,
                                       float(i >> 2) * 2.0 - 1.0);
            vec2 ndc = projection_scale * corner.xy / -corner.z;
            lo = min(lo, ndc);
            hi = max(hi, ndc);
        }
        vec2 tile = 2.0 / vec2(grid_size.xy);
        lo -= tile;
        hi += tile;
    }
    for (int i = 0; i < 4; ++i) {
        depth_range = vec2(max(front, grid_near), back);
        gl_Position = vec4(i % 2 == 0 ? lo.x : hi.x, i < 2 ? lo.y : hi.y, 0.0, 1.0);
        EmitVertex();
    }
    EndPrimitive();
}

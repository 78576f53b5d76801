// fluid_splat.geom — splats a particle into the frustum grid (thesis §7.2): for every slice
// whose centre depth z_k lies within h of the particle, one quad on layer k that bounds the
// circle of radius √(h² − (z_k − d)²) the kernel's support cuts from that slice. Slices are at
// least 0.4 h thick (FluidRenderer), so a particle meets at most 6 of them; 10 are allowed.
#include "fluid_grid.glsl"

layout(points) in;
layout(triangle_strip, max_vertices = 40) out;

in vec3 particle_view[];

flat out vec3 centre_view;
flat out float slice_depth;

void main() {
    vec3 c = particle_view[0];
    float d = -c.z;
    float h = smoothing_length;
    float dz = slice_thickness();
    int first = max(0, int(ceil((d - h - grid_near) / dz - 0.5)));
    int last = min(grid_size.z - 1, int(floor((d + h - grid_near) / dz - 0.5)));
    last = min(last, first + 9);
    for (int k = first; k <= last; ++k) {
        float z = grid_near + (float(k) + 0.5) * dz;
        float cut = h * h - (z - d) * (z - d);
        if (cut <= 0.0 || z <= 0.0)
            continue;
        // Points of one depth project linearly: the circle's bounding square in NDC.
        vec2 centre = projection_scale * c.xy / z;
        vec2 half_size = projection_scale * sqrt(cut) / z;
        for (int i = 0; i < 4; ++i) {
            vec2 corner = vec2(float(i & 1) * 2.0 - 1.0, float(i >> 1) * 2.0 - 1.0);
            centre_view = c;
            slice_depth = z;
            gl_Layer = k;
            gl_Position = vec4(centre + corner * half_size, 0.0, 1.0);
            EmitVertex();
        }
        EndPrimitive();
    }
}

// fluid_particle.vert — one point per SPH particle, moved into view space for the grid passes.
#include "fluid_grid.glsl"

layout(location = 0) in vec4 in_position;  // Float3 attribute, 16 bytes per element

out vec3 particle_view;

void main() {
    particle_view = (world_to_view * vec4(in_position.xyz, 1.0)).xyz;
    gl_Position = vec4(particle_view, 1.0);
}

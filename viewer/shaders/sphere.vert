// sphere.vert — one point per sphere (thesis §4.2): centre, radius, orientation and the
// colouring value go to the geometry shader, which builds the quad.
#include "colour_map.glsl"

layout(location = 0) in vec4 in_position;     // Float3 attribute, 16 bytes per element
layout(location = 1) in float in_radius;
layout(location = 2) in vec4 in_orientation;  // Quaternion (x, y, z, w)
layout(location = 3) in vec4 in_value;        // the colouring attribute, raw components
layout(location = 5) in float in_selected;    // the selection attribute, 0: not selected
uniform bool selected_only;                   // the halo pass draws only the selected objects

out SphereVertex {
    vec3 centre;
    float radius;
    vec4 orientation;
    float value;
} vertex_out;

void main() {
    vertex_out.centre = in_position.xyz;
    vertex_out.radius = selected_only && in_selected == 0.0 ? 0.0 : in_radius;
    vertex_out.orientation = in_orientation;
    vertex_out.value = normalised_value(in_value);
    gl_Position = vec4(in_position.xyz, 1.0);
}

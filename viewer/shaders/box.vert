// box.vert — one point per box (thesis §4.3.2): centre, orientation, half extents, colouring value.
#include "colour_map.glsl"

layout(location = 0) in vec4 in_position;      // Float3
layout(location = 2) in vec4 in_orientation;   // Quaternion (x, y, z, w)
layout(location = 3) in vec4 in_value;
layout(location = 5) in float in_selected;     // 0: not selected
layout(location = 6) in vec4 in_half_extents;  // Float3
uniform bool selected_only;

out BoxVertex {
    vec3 centre;
    vec3 half_extents;
    vec4 orientation;
    float value;
} vertex_out;

void main() {
    vertex_out.centre = in_position.xyz;
    vertex_out.half_extents = selected_only && in_selected == 0.0 ? vec3(0.0) : in_half_extents.xyz;
    vertex_out.orientation = in_orientation;
    vertex_out.value = normalised_value(in_value);
    gl_Position = vec4(in_position.xyz, 1.0);
}

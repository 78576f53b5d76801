// capsule.vert — one point per capsule or cylinder (thesis §4.3.3): centre, orientation (the
// body's y axis is the main axis), radius r, half-length h of the cylindrical part, colouring value.
#include "colour_map.glsl"

layout(location = 0) in vec4 in_position;     // Float3
layout(location = 1) in float in_radius;
layout(location = 2) in vec4 in_orientation;  // Quaternion (x, y, z, w)
layout(location = 3) in vec4 in_value;
layout(location = 4) in float in_half_length;
layout(location = 5) in float in_selected;  // 0: not selected
uniform bool selected_only;

out CapsuleVertex {
    vec3 centre;
    float radius;
    vec4 orientation;
    float value;
    float half_length;
} vertex_out;

void main() {
    vertex_out.centre = in_position.xyz;
    vertex_out.radius = selected_only && in_selected == 0.0 ? 0.0 : in_radius;
    vertex_out.orientation = in_orientation;
    vertex_out.value = normalised_value(in_value);
    vertex_out.half_length = in_half_length;
    gl_Position = vec4(in_position.xyz, 1.0);
}

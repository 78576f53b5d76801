// box.frag — box faces into the G-buffer (rasterised depth is exact for flat faces), with the
// spherical texture mapping of the direction from the centre in the body frame (thesis §4.2).
#include "quaternion.glsl"

in BoxFragment {
    flat vec3 centre;
    flat vec3 normal;
    flat vec4 orientation;
    flat float value;
    vec3 world;
} fragment;

#ifndef DEPTH_ONLY
layout(location = 0) out vec4 out_position;
layout(location = 1) out vec4 out_normal;
layout(location = 2) out vec4 out_surface;
#endif

void main() {
#ifndef DEPTH_ONLY
    vec3 body = rotate(conjugate(fragment.orientation), normalize(fragment.world - fragment.centre));
    float u = atan(body.z, body.x) * (0.5 / 3.14159265) + 0.5;
    float v = acos(clamp(body.y, -1.0, 1.0)) / 3.14159265;
    out_position = vec4(fragment.world, 1.0);
    out_normal = vec4(fragment.normal, fragment.value);
    out_surface = vec4(u, v, 0.0, 0.0);
#endif
}

// wedge.frag — a wedge is the part of its triangle inside the outer boundary sphere (thesis §7.1,
// figure 27): fragments outside it are discarded. Two-sided: the normal faces the camera.
// Compiled with DEPTH_ONLY for the shadow maps.
#include "camera.glsl"

uniform vec3 boundary_centre;
uniform float boundary_radius;  // 0: no boundary sphere, the whole triangle

in WedgeFragment {
    flat vec3 normal;
    vec3 world;
} fragment;

#ifndef DEPTH_ONLY
layout(location = 0) out vec4 out_position;
layout(location = 1) out vec4 out_normal;
layout(location = 2) out vec4 out_surface;
#endif

void main() {
    vec3 d = fragment.world - boundary_centre;
    if (boundary_radius > 0.0 && dot(d, d) > boundary_radius * boundary_radius)
        discard;
#ifndef DEPTH_ONLY
    vec3 n = fragment.normal;
    vec3 to_camera = orthographic ? -view_direction : eye - fragment.world;
    if (dot(n, to_camera) < 0.0)
        n = -n;
    out_position = vec4(fragment.world, 1.0);
    out_normal = vec4(n, -1.0);
    out_surface = vec4(0.0, 0.0, 2.0, 0.0);  // kind 2: wedge material
#endif
}

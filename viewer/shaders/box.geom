// box.geom — a box as ordinary geometry (thesis §4.3.2: ray casting gains nothing for flat
// faces): the six faces as quads, built from the centre, the half extents and the orientation.
// Faces turned away from the camera are skipped (a box is convex).
#include "camera.glsl"
#include "quaternion.glsl"

layout(points) in;
layout(triangle_strip, max_vertices = 24) out;

in BoxVertex {
    vec3 centre;
    vec3 half_extents;
    vec4 orientation;
    float value;
} vertex_in[];

out BoxFragment {
    flat vec3 centre;
    flat vec3 normal;
    flat vec4 orientation;
    flat float value;
    vec3 world;
} fragment;

void main() {
    vec3 h = vertex_in[0].half_extents;
    if (!(h.x > 0.0 && h.y > 0.0 && h.z > 0.0))
        return;
    vec4 q = vertex_in[0].orientation;
    vec3 axes[3] = vec3[3](rotate(q, vec3(1.0, 0.0, 0.0)), rotate(q, vec3(0.0, 1.0, 0.0)),
                           rotate(q, vec3(0.0, 0.0, 1.0)));
    vec3 C = vertex_in[0].centre;
    for (int axis = 0; axis < 3; ++axis) {
        for (int side = -1; side <= 1; side += 2) {
            vec3 n = float(side) * axes[axis];
            vec3 face = C + n * h[axis];
            vec3 toward = orthographic ? -view_direction : eye - face;
            if (dot(n, toward) <= 0.0)
                continue;
            vec3 u = axes[(axis + 1) % 3] * h[(axis + 1) % 3];
            vec3 v = axes[(axis + 2) % 3] * h[(axis + 2) % 3];
            for (int k = 0; k < 4; ++k) {
                vec3 world = face + ((k & 1) == 0 ? -u : u) + ((k & 2) == 0 ? -v : v);
                fragment.centre = C;
                fragment.normal = n;
                fragment.orientation = q;
                fragment.value = vertex_in[0].value;
                fragment.world = world;
                gl_Position = view_projection * vec4(world, 1.0);
                EmitVertex();
            }
            EndPrimitive();
        }
    }
}

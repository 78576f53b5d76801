// sphere.geom — expands a sphere's point to the smallest screen-aligned quad that holds its
// silhouette (thesis §4.3.1, figures 14–15). With E the vector from the centre C to the camera,
// e = |E|, the silhouette circle lies in the plane perpendicular to E at C + (o/e) E with
// o = r²/e, and has radius r' = r·sqrt(1 − r²/e²); a quad of half-width r' there is exact and
// minimal even with the camera close (a quad of half-width r at C would cut the sphere off).
// Orthographic views (shadow maps) need no offset: the silhouette is the great circle.
#include "camera.glsl"

layout(points) in;
layout(triangle_strip, max_vertices = 4) out;

in SphereVertex {
    vec3 centre;
    float radius;
    vec4 orientation;
    float value;
} vertex_in[];

out SphereFragment {
    flat vec3 centre;
    flat float radius;
    flat vec4 orientation;
    flat float value;
    vec3 world;  // the quad point this fragment belongs to
} fragment;

void main() {
    vec3 centre = vertex_in[0].centre;
    float r = vertex_in[0].radius;
    if (!(r > 0.0))
        return;
    vec3 toward;  // unit vector from the centre toward the camera
    vec3 quad_centre = centre;
    float quad_radius = r;
    if (orthographic) {
        toward = -view_direction;
    } else {
        vec3 E = eye - centre;
        float e = length(E);
        if (e <= r * 1.0001)
            return;  // the camera is inside the sphere: nothing of it faces the camera
        toward = E / e;
        float o = r * r / e;
        quad_centre = centre + o * toward;
        quad_radius = r * sqrt(1.0 - (r * r) / (e * e));
    }
    vec3 right, up;
    quad_axes(toward, right, up);
    const vec2 corners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0),
                                    vec2(1.0, 1.0));
    for (int i = 0; i < 4; ++i) {
        vec3 world = quad_centre + quad_radius * (corners[i].x * right + corners[i].y * up);
        fragment.centre = centre;
        fragment.radius = r;
        fragment.orientation = vertex_in[0].orientation;
        fragment.value = vertex_in[0].value;
        fragment.world = world;
        gl_Position = view_projection * vec4(world, 1.0);
        EmitVertex();
    }
    EndPrimitive();
}

// capsule.geom — the quad of a capsule or cylinder (thesis §4.3.3, figure 17): the silhouettes of
// the two end spheres (centres C ± h N) by the rule of §4.3.1, each as a quad with one axis
// perpendicular to the main axis N; their eight corners projected (theorem of intersecting lines:
// central projection from the eye) onto the plane through C facing the camera; the quad is the
// bounding rectangle there, one axis along the projected main axis. The capsule is the convex hull
// of its end spheres, so this quad holds its silhouette; a cylinder lies inside its capsule and
// uses the same quad (as the thesis does). Where we differ: the plane faces the bisector of the
// directions from the eye to the two end spheres rather than the direction to C. Far away both
// are the same; with the camera close to one end, corners of that end's silhouette can lie
// behind a plane facing C (no central projection exists) but not behind the bisector's.
#include "camera.glsl"
#include "quaternion.glsl"

layout(points) in;
layout(triangle_strip, max_vertices = 4) out;

in CapsuleVertex {
    vec3 centre;
    float radius;
    vec4 orientation;
    float value;
    float half_length;
} vertex_in[];

out CapsuleFragment {
    flat vec3 centre;
    flat vec3 axis;
    flat float radius;
    flat float half_length;
    flat vec4 orientation;
    flat float value;
    vec3 world;
} fragment;

// Silhouette circle of a sphere as seen from the camera: centre and radius (§4.3.1).
bool silhouette(vec3 centre, float r, out vec3 circle_centre, out float circle_radius,
                out vec3 toward) {
    if (orthographic) {
        toward = -view_direction;
        circle_centre = centre;
        circle_radius = r;
        return true;
    }
    vec3 E = eye - centre;
    float e = length(E);
    if (e <= r * 1.0001)
        return false;
    toward = E / e;
    circle_centre = centre + (r * r / e) * toward;
    circle_radius = r * sqrt(1.0 - (r * r) / (e * e));
    return true;
}

void main() {
    vec3 C = vertex_in[0].centre;
    float r = vertex_in[0].radius;
    float h = max(vertex_in[0].half_length, 0.0);
    if (!(r > 0.0))
        return;
    vec3 N = normalize(rotate(vertex_in[0].orientation, vec3(0.0, 1.0, 0.0)));
    // The target plane: normal n, through `anchor`.
    vec3 n = -view_direction;
    vec3 anchor = C;
    if (!orthographic) {
        vec3 to_first = C + h * N - eye, to_second = C - h * N - eye;
        if (dot(to_first, to_first) <= r * r || dot(to_second, to_second) <= r * r)
            return;  // the camera is inside an end sphere
        n = -normalize(normalize(to_first) + normalize(to_second));
        anchor = eye + dot(C - eye, n) * n;
    }

    vec3 corners[8];
    for (int end = 0; end < 2; ++end) {
        vec3 centre = C + (end == 0 ? h : -h) * N;
        vec3 circle_centre, toward;
        float circle_radius;
        if (!silhouette(centre, r, circle_centre, circle_radius, toward))
            return;  // the camera is inside an end sphere
        vec3 right = cross(N, toward);
        vec3 up;
        if (dot(right, right) < 1e-12) {
            quad_axes(toward, right, up);
        } else {
            right = normalize(right);
            up = cross(toward, right);
        }
        for (int k = 0; k < 4; ++k) {
            vec2 s = vec2((k & 1) == 0 ? -1.0 : 1.0, (k & 2) == 0 ? -1.0 : 1.0);
            vec3 P = circle_centre + circle_radius * (s.x * right + s.y * up);
            // Onto the plane through C with normal n: along the view direction (orthographic)
            // or along the line from the eye through P (intersecting lines).
            if (orthographic) {
                P -= dot(P - anchor, n) * n;
            } else {
                float along = dot(P - eye, n);
                if (along >= -1e-6)
                    return;  // a corner behind the camera: it almost touches the body
                P = eye + (dot(anchor - eye, n) / along) * (P - eye);
            }
            corners[end * 4 + k] = P;
        }
    }
    vec3 u = N - dot(N, n) * n;
    vec3 v;
    if (dot(u, u) < 1e-12) {
        quad_axes(n, u, v);
    } else {
        u = normalize(u);
        v = cross(n, u);
    }
    vec2 lo = vec2(1e30), hi = vec2(-1e30);
    for (int i = 0; i < 8; ++i) {
        vec2 q = vec2(dot(corners[i] - anchor, u), dot(corners[i] - anchor, v));
        lo = min(lo, q);
        hi = max(hi, q);
    }
    for (int k = 0; k < 4; ++k) {
        vec2 q = vec2((k & 1) == 0 ? lo.x : hi.x, (k & 2) == 0 ? lo.y : hi.y);
        vec3 world = anchor + q.x * u + q.y * v;
        fragment.centre = C;
        fragment.axis = N;
        fragment.radius = r;
        fragment.half_length = h;
        fragment.orientation = vertex_in[0].orientation;
        fragment.value = vertex_in[0].value;
        fragment.world = world;
        gl_Position = view_projection * vec4(world, 1.0);
        EmitVertex();
    }
    EndPrimitive();
}

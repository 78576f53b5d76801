// sphere.frag — ray casts the sphere (thesis §4.3.1) and writes the true depth of the hit, so
// intersecting spheres occlude each other per pixel. The G-buffer variant also writes position,
// normal, the colouring value and spherical texture coordinates in the body frame (thesis §4.2:
// the surface point projected onto the bounding sphere, azimuth and elevation → u, v), which
// makes rotations visible. Compiled with DEPTH_ONLY for the shadow maps.
#include "camera.glsl"
#include "quaternion.glsl"

uniform float material_kind;  // 0: a body, 1: a LabSphere sink (its own material, thesis §7.1)

in SphereFragment {
    flat vec3 centre;
    flat float radius;
    flat vec4 orientation;
    flat float value;
    vec3 world;
} fragment;

#ifndef DEPTH_ONLY
layout(location = 0) out vec4 out_position;  // world position, w = 1 (covered)
layout(location = 1) out vec4 out_normal;    // world normal, w = colouring value t (< 0: none)
layout(location = 2) out vec4 out_surface;   // texture coordinates u, v; z = material kind
#endif

void main() {
    vec3 origin, direction;
    camera_ray(fragment.world, 2.0 * fragment.radius, origin, direction);
    // |O' + t D|² = r² with O' = O − C and |D| = 1: t² + 2 (O'·D) t + (O'·O' − r²) = 0.
    vec3 o = origin - fragment.centre;
    float b = dot(o, direction);
    float c = dot(o, o) - fragment.radius * fragment.radius;
    float discriminant = b * b - c;
    if (discriminant < 0.0)
        discard;
    float root = sqrt(discriminant);
    float t = -b - root;  // the nearer hit in front of the camera
    if (t < 0.0)
        t = -b + root;
    if (t < 0.0)
        discard;
    vec3 hit = origin + t * direction;
    gl_FragDepth = window_depth(hit);
#ifndef DEPTH_ONLY
    vec3 normal = (hit - fragment.centre) / fragment.radius;
    vec3 body = rotate(conjugate(fragment.orientation), normal);
    float u = atan(body.z, body.x) * (0.5 / 3.14159265) + 0.5;
    float v = acos(clamp(body.y, -1.0, 1.0)) / 3.14159265;
    out_position = vec4(hit, 1.0);
    out_normal = vec4(normal, fragment.value);
    out_surface = vec4(u, v, material_kind, 0.0);
#endif
}

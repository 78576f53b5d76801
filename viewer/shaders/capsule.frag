// capsule.frag — ray casts a capsule, or with CYLINDER a cylinder (thesis §4.3.3), and writes the
// true depth. First the infinite cylinder of radius r around the main axis N: with O' and D' the
// ray origin (relative to C) and direction with their N components removed,
// |O' + t D'|² = r². If the nearer hit lies on the cylindrical part (|height| ≤ h) it is the
// surface. Otherwise a capsule is hit on the end sphere on that side (§4.3.1); a cylinder on its
// cap, found by the theorem of intersecting lines: with h0, h1 the signed distances of the two
// infinite-cylinder hits beyond the cap plane, t = (h0 t1 − h1 t0) / (h0 − h1).
// Compiled with DEPTH_ONLY for the shadow maps.
#include "camera.glsl"
#include "quaternion.glsl"

in CapsuleFragment {
    flat vec3 centre;
    flat vec3 axis;
    flat float radius;
    flat float half_length;
    flat vec4 orientation;
    flat float value;
    vec3 world;
} fragment;

#ifndef DEPTH_ONLY
layout(location = 0) out vec4 out_position;
layout(location = 1) out vec4 out_normal;
layout(location = 2) out vec4 out_surface;
#endif

// Nearer hit in front of the origin of a ray with a sphere, or -1.
float sphere_hit(vec3 origin, vec3 direction, vec3 centre, float r) {
    vec3 o = origin - centre;
    float b = dot(o, direction);
    float c = dot(o, o) - r * r;
    float discriminant = b * b - c;
    if (discriminant < 0.0)
        return -1.0;
    float t = -b - sqrt(discriminant);
    return t;
}

void main() {
    vec3 N = fragment.axis;
    float r = fragment.radius, h = fragment.half_length;
    vec3 origin, direction;
    camera_ray(fragment.world, 2.0 * (r + h), origin, direction);
    vec3 o = origin - fragment.centre;
    vec3 op = o - dot(o, N) * N;
    vec3 dp = direction - dot(direction, N) * N;
    float a = dot(dp, dp);
    float t;
    vec3 normal;
    float side = dot(direction, N) < 0.0 ? 1.0 : -1.0;  // the end the ray meets first (parallel rays)
    bool on_side = false;
    float t0 = 0.0, t1 = 0.0;
    if (a > 1e-10) {
        float b = dot(op, dp);
        float c = dot(op, op) - r * r;
        float discriminant = b * b - a * c;
        if (discriminant < 0.0)
            discard;
        float root = sqrt(discriminant);
        t0 = (-b - root) / a;
        t1 = (-b + root) / a;
        float height = dot(o + t0 * direction, N);
        side = height >= 0.0 ? 1.0 : -1.0;
        on_side = abs(height) <= h && t0 >= 0.0;
        if (t0 < 0.0)  // the camera is inside the infinite cylinder, beyond an end
            side = dot(o, N) >= 0.0 ? 1.0 : -1.0;
    } else if (dot(op, op) > r * r) {
        discard;  // parallel to the axis and outside the cylinder
    }
    if (on_side) {
        t = t0;
        normal = normalize(op + t0 * dp);
    } else {
#ifdef CYLINDER
        if (a > 1e-10) {
            float h0 = side * dot(o + t0 * direction, N) - h;
            float h1 = side * dot(o + t1 * direction, N) - h;
            if (h0 * h1 > 0.0)
                discard;  // both hits beyond the same cap
            t = (h0 * t1 - h1 * t0) / (h0 - h1);
        } else {
            t = (side * h - dot(o, N)) / dot(direction, N);
        }
        normal = side * N;
#else
        vec3 end = fragment.centre + side * h * N;
        t = sphere_hit(origin, direction, end, r);
        if (t < 0.0)
            discard;
        normal = normalize(origin + t * direction - end);
#endif
    }
    if (t < 0.0)
        discard;
    vec3 hit = origin + t * direction;
    gl_FragDepth = window_depth(hit);
#ifndef DEPTH_ONLY
    vec3 body = rotate(conjugate(fragment.orientation), normalize(hit - fragment.centre));
    float u = atan(body.z, body.x) * (0.5 / 3.14159265) + 0.5;
    float v = acos(clamp(body.y, -1.0, 1.0)) / 3.14159265;
    out_position = vec4(hit, 1.0);
    out_normal = vec4(normal, fragment.value);
    out_surface = vec4(u, v, 0.0, 0.0);
#endif
}

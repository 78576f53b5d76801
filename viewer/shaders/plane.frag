// plane.frag — transparent planes clipped to the domain box (thesis §4.3.4: infinite, opaque
// planes would hide the simulation), lit and shadowed like the bodies; where the plane meets
// another face of the box a darker edge line outlines the domain.
#include "shading.glsl"

uniform vec3 domain_min;
uniform vec3 domain_max;
uniform vec3 plane_colour;
uniform float plane_opacity;
uniform float edge_width;

in PlaneFragment {
    flat vec3 normal;
    vec3 world;
} fragment;

out vec4 out_colour;

void main() {
    vec3 w = fragment.world;
    vec3 tolerance = (domain_max - domain_min) * 1e-4 + vec3(1e-6);
    if (any(lessThan(w, domain_min - tolerance)) || any(greaterThan(w, domain_max + tolerance)))
        discard;
    vec3 n = fragment.normal;
    if (dot(n, eye_position - w) < 0.0)
        n = -n;  // lit from the side the camera sees
    vec3 lit = shade(w, n, plane_colour, 0.0);
    vec3 d = min(abs(w - domain_min), abs(w - domain_max));
    int near_faces = int(d.x < edge_width) + int(d.y < edge_width) + int(d.z < edge_width);
    if (near_faces >= 2)
        out_colour = vec4(0.35 * lit, max(plane_opacity, 0.85));
    else
        out_colour = vec4(lit, plane_opacity);
}

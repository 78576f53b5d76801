// plane.geom — a plane as ordinary geometry (thesis §4.3.4): a quad in the plane, centred on the
// projection of the domain centre and as wide as the domain's diagonal, so it covers the plane's
// section with the domain box; plane.frag clips it to the box.
uniform mat4 view_projection;
uniform vec3 domain_min;
uniform vec3 domain_max;

layout(points) in;
layout(triangle_strip, max_vertices = 4) out;

in PlaneVertex {
    vec3 point;
    vec3 normal;
} vertex_in[];

out PlaneFragment {
    flat vec3 normal;
    vec3 world;
} fragment;

void main() {
    vec3 n = vertex_in[0].normal;
    vec3 centre = 0.5 * (domain_min + domain_max);
    centre -= dot(centre - vertex_in[0].point, n) * n;
    float half_width = length(domain_max - domain_min);
    vec3 a = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    vec3 right = normalize(cross(n, a));
    vec3 up = cross(n, right);
    const vec2 corners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0),
                                    vec2(1.0, 1.0));
    for (int i = 0; i < 4; ++i) {
        vec3 world = centre + half_width * (corners[i].x * right + corners[i].y * up);
        fragment.normal = n;
        fragment.world = world;
        gl_Position = view_projection * vec4(world, 1.0);
        EmitVertex();
    }
    EndPrimitive();
}

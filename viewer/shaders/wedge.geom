// wedge.geom — a wedge as one triangle from the geometry shader (thesis §7.1); wedge.frag clips
// it by the outer boundary sphere.
uniform mat4 view_projection;

layout(points) in;
layout(triangle_strip, max_vertices = 3) out;

in WedgeVertex {
    vec3 a, b, c;
} vertex_in[];

out WedgeFragment {
    flat vec3 normal;
    vec3 world;
} fragment;

void main() {
    vec3 corners[3] = vec3[3](vertex_in[0].a, vertex_in[0].b, vertex_in[0].c);
    vec3 n = cross(corners[1] - corners[0], corners[2] - corners[0]);
    if (dot(n, n) <= 0.0)
        return;
    n = normalize(n);
    for (int i = 0; i < 3; ++i) {
        fragment.normal = n;
        fragment.world = corners[i];
        gl_Position = view_projection * vec4(corners[i], 1.0);
        EmitVertex();
    }
    EndPrimitive();
}

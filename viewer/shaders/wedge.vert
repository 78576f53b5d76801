// wedge.vert — one point per LabSphere wedge (thesis §7.1): its three corners.
layout(location = 0) in vec4 in_a;  // Float3 corner_a
layout(location = 1) in vec4 in_b;  // Float3 corner_b
layout(location = 2) in vec4 in_c;  // Float3 corner_c

out WedgeVertex {
    vec3 a, b, c;
} vertex_out;

void main() {
    vertex_out.a = in_a.xyz;
    vertex_out.b = in_b.xyz;
    vertex_out.c = in_c.xyz;
    gl_Position = vec4(in_a.xyz, 1.0);
}

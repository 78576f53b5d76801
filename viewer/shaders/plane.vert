// plane.vert — one point per plane (wall): a point on it and its normal.
layout(location = 0) in vec4 in_point;   // Float3
layout(location = 1) in vec4 in_normal;  // Float3

out PlaneVertex {
    vec3 point;
    vec3 normal;
} vertex_out;

void main() {
    vertex_out.point = in_point.xyz;
    vertex_out.normal = normalize(in_normal.xyz);
    gl_Position = vec4(in_point.xyz, 1.0);
}

// plane.vert — one point per plane (wall): a point on it and its normal.
layout(location = 0) in vec4 in_point;   // Float3
layout(location = 1) in vec4 in_normal;  // Float3
// The moving boundary's displacement (parameters boundary_offset + boundary_offset_low): the
// simulators move every wall by it (docs/steering.md, "move boundary").
uniform vec3 boundary_offset;

out PlaneVertex {
    vec3 point;
    vec3 normal;
} vertex_out;

void main() {
    vertex_out.point = in_point.xyz + boundary_offset;
    vertex_out.normal = normalize(in_normal.xyz);
    gl_Position = vec4(vertex_out.point, 1.0);
}

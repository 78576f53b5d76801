// quaternion.glsl — rotations by unit quaternions (x, y, z, w), w the scalar part, as in the
// data model (libcompute/runtime/data/value.hpp) and kernels/common.
vec3 rotate(vec4 q, vec3 v) {
    vec3 t = 2.0 * cross(q.xyz, v);
    return v + q.w * t + cross(q.xyz, t);
}
vec4 conjugate(vec4 q) {
    return vec4(-q.xyz, q.w);
}

// camera.glsl — the camera every impostor pass shares (perspective or, for shadow maps,
// orthographic along view_direction).
uniform mat4 view_projection;
uniform vec3 eye;             // camera position (perspective)
uniform vec3 view_direction;  // unit forward vector
uniform vec3 camera_up;       // unit up vector of the view
uniform bool orthographic;

// Window-space depth of a world point, as the fixed pipeline would write it (glDepthRange 0..1):
// impostors write the depth of the ray-cast surface, not of their quad (thesis §4.2).
float window_depth(vec3 world) {
    vec4 clip = view_projection * vec4(world, 1.0);
    return clip.z / clip.w * 0.5 + 0.5;
}

// The ray through a fragment whose quad point is `world`. Orthographic rays start `back` behind
// the quad point so that they begin outside the object.
void camera_ray(vec3 world, float back, out vec3 origin, out vec3 direction) {
    if (orthographic) {
        direction = view_direction;
        origin = world - direction * back;
    } else {
        origin = eye;
        direction = normalize(world - eye);
    }
}

// Two unit vectors spanning the plane perpendicular to `toward` (screen aligned: `up` follows the
// camera's up vector where it can).
void quad_axes(vec3 toward, out vec3 right, out vec3 up) {
    right = cross(camera_up, toward);
    if (dot(right, right) < 1e-12)
        right = cross(vec3(1.0, 0.0, 0.0), toward);
    right = normalize(right);
    up = cross(toward, right);
}

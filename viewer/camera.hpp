// camera.hpp — the orbit camera of the viewer: it circles a target point (the domain centre by
// default), zooms by changing its distance and pans by moving the target.
//
//   Camera camera = fit_camera(box);          // whole domain in view
//   orbit(camera, 0.1f, 0.f);                 // 0.1 rad around the up axis
//   glm::mat4 clip = projection_matrix(camera, 16.f / 9.f) * view_matrix(camera);
#pragma once

#include <glm/glm.hpp>

namespace viper::viewer {

// An axis-aligned box: the simulation domain, used to clip planes and to aim the shadow maps.
struct SceneBox {
    glm::vec3 min{-1.f};
    glm::vec3 max{1.f};
    glm::vec3 centre() const { return 0.5f * (min + max); }
    float radius() const { return 0.5f * glm::length(max - min); }  // of the bounding sphere
};

struct Camera {
    glm::vec3 target{0.f};
    float distance = 10.f;
    float yaw = 0.6f;          // radians around +y, 0: the camera on the +z side of the target
    float pitch = 0.4f;        // radians above the target's horizontal plane, |pitch| < π/2
    float fov_y = 0.7853982f;  // vertical field of view, radians (45°)
    float near_plane = 0.05f;
    float far_plane = 1000.f;
};

glm::vec3 camera_eye(const Camera& camera);
glm::vec3 camera_forward(const Camera& camera);  // unit vector from the eye to the target
glm::mat4 view_matrix(const Camera& camera);
glm::mat4 projection_matrix(const Camera& camera, float aspect);  // aspect = width / height

// A camera at `eye` looking at `target` (pitch clamped short of the poles).
Camera camera_looking_at(const glm::vec3& eye, const glm::vec3& target, float fov_y = 0.7853982f);
// Looks at the box centre from a distance at which the box's bounding sphere fits the view.
Camera fit_camera(const SceneBox& box, float aspect = 16.f / 9.f);

void orbit(Camera& camera, float delta_yaw, float delta_pitch);
// Multiplies the distance by `factor` (< 1 moves closer); keeps the near plane in front.
void zoom(Camera& camera, float factor);
// Moves the target in the view plane by fractions of the visible height at the target.
void pan(Camera& camera, float right, float up);
// Turns the eye around the target by `angle` radians counter-clockwise about the world `axis`
// (a pointer camera mode, §6.3); the camera stays upright (world y up), so a turn about the
// view axis only moves it as far as its yaw and pitch can show.
void turn(Camera& camera, const glm::vec3& axis, float angle);
// The camera's axes in world space: right, up and back (from the target to the eye), as
// view_matrix() uses them.
struct CameraAxes {
    glm::vec3 right, up, back;
};
CameraAxes camera_axes(const Camera& camera);

}  // namespace viper::viewer

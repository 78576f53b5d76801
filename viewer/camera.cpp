#include "viewer/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace viper::viewer {

namespace {
constexpr float kMaxPitch = 1.55f;  // short of ±π/2, where the up vector would be undefined
}

glm::vec3 camera_eye(const Camera& camera) {
    const float c = std::cos(camera.pitch);
    const glm::vec3 offset{c * std::sin(camera.yaw), std::sin(camera.pitch),
                           c * std::cos(camera.yaw)};
    return camera.target + camera.distance * offset;
}

glm::vec3 camera_forward(const Camera& camera) {
    return glm::normalize(camera.target - camera_eye(camera));
}

glm::mat4 view_matrix(const Camera& camera) {
    return glm::lookAt(camera_eye(camera), camera.target, glm::vec3(0.f, 1.f, 0.f));
}

glm::mat4 projection_matrix(const Camera& camera, float aspect) {
    return glm::perspective(camera.fov_y, aspect, camera.near_plane, camera.far_plane);
}

Camera camera_looking_at(const glm::vec3& eye, const glm::vec3& target, float fov_y) {
    Camera camera;
    camera.target = target;
    const glm::vec3 offset = eye - target;
    camera.distance = glm::length(offset);
    camera.pitch = std::clamp(std::asin(std::clamp(offset.y / camera.distance, -1.f, 1.f)),
                              -kMaxPitch, kMaxPitch);
    camera.yaw = std::atan2(offset.x, offset.z);
    camera.fov_y = fov_y;
    camera.near_plane = std::max(1e-3f, 0.01f * camera.distance);
    camera.far_plane = 100.f * camera.distance;
    return camera;
}

Camera fit_camera(const SceneBox& box, float aspect) {
    Camera camera;
    camera.target = box.centre();
    const float radius = std::max(box.radius(), 1e-3f);
    const float half_fov = 0.5f * camera.fov_y * std::min(1.f, aspect);
    camera.distance = 1.15f * radius / std::sin(half_fov);
    camera.near_plane = std::max(1e-3f, 0.01f * camera.distance);
    camera.far_plane = camera.distance + 10.f * radius;
    return camera;
}

void orbit(Camera& camera, float delta_yaw, float delta_pitch) {
    camera.yaw += delta_yaw;
    camera.pitch = std::clamp(camera.pitch + delta_pitch, -kMaxPitch, kMaxPitch);
}

void zoom(Camera& camera, float factor) {
    if (!(factor > 0.f))
        return;
    camera.distance = std::max(camera.distance * factor, 1e-3f);
    camera.near_plane = std::max(1e-4f, 0.01f * camera.distance);
    camera.far_plane = std::max(camera.far_plane, 4.f * camera.distance);
}

void turn(Camera& camera, const glm::vec3& axis, float angle) {
    const float length = glm::length(axis);
    if (!(length > 0.f) || !std::isfinite(angle) || !std::isfinite(length))
        return;
    const glm::vec3 k = axis / length;
    const glm::vec3 v = camera_eye(camera) - camera.target;
    // Rodrigues: v cos θ + (k × v) sin θ + k (k · v)(1 − cos θ).
    const float c = std::cos(angle), s = std::sin(angle);
    const glm::vec3 turned = v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.f - c);
    const float distance = glm::length(turned);
    if (!(distance > 0.f))
        return;
    camera.pitch =
        std::clamp(std::asin(std::clamp(turned.y / distance, -1.f, 1.f)), -kMaxPitch, kMaxPitch);
    camera.yaw = std::atan2(turned.x, turned.z);
}

CameraAxes camera_axes(const Camera& camera) {
    const glm::vec3 forward = camera_forward(camera);
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.f, 1.f, 0.f)));
    return {right, glm::cross(right, forward), -forward};
}

void pan(Camera& camera, float right, float up) {
    const glm::vec3 forward = camera_forward(camera);
    const glm::vec3 side = glm::normalize(glm::cross(forward, glm::vec3(0.f, 1.f, 0.f)));
    const glm::vec3 above = glm::cross(side, forward);
    const float height = 2.f * camera.distance * std::tan(0.5f * camera.fov_y);
    camera.target += height * (right * side + up * above);
}

}  // namespace viper::viewer

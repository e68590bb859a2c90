#include "examples/scene_host/orbit_camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace lucid::scene {
namespace {

double framed_radius(const SceneBounds& bounds) {
    const double r = bounds.radius();
    return r > 0.0 && std::isfinite(r) ? r : 1.0;
}

}  // namespace

OrbitCamera OrbitCamera::framing(const SceneBounds& bounds, double yaw, double pitch, double fov_y) {
    OrbitCamera camera;
    camera.target = bounds.empty ? glm::dvec3(0.0) : bounds.center();
    camera.yaw = yaw;
    camera.pitch = pitch;
    camera.fov_y = fov_y;
    camera.distance = framed_radius(bounds) / std::sin(fov_y * 0.5);
    return camera;
}

glm::dvec3 OrbitCamera::eye() const {
    const double limit = glm::radians(89.9);
    const double p = std::clamp(pitch, -limit, limit);
    // yaw 0, pitch 0: the eye sits on +Z of the target, looking along -Z.
    const glm::dvec3 back(std::sin(yaw) * std::cos(p), std::sin(p), std::cos(yaw) * std::cos(p));
    return target + back * distance;
}

glm::dmat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, glm::dvec3(0.0, 1.0, 0.0)); }

ClipRange fit_clip_range(const SceneBounds& bounds, const glm::dvec3& eye) {
    const glm::dvec3 center = bounds.empty ? glm::dvec3(0.0) : bounds.center();
    const double r = framed_radius(bounds);
    const double d = glm::length(eye - center);
    ClipRange range;
    range.far_plane = (d + r) * 1.01;
    range.near_plane = std::max((d - r) * 0.99, range.far_plane * 1e-4);
    return range;
}

glm::dmat4 perspective(double fov_y, double aspect, const ClipRange& range) {
    return glm::perspective(fov_y, aspect, range.near_plane, range.far_plane);
}

glm::dmat4 camera_view(const SceneCamera& camera) { return glm::inverse(camera.world); }

glm::dmat4 camera_projection(const SceneCamera& camera, double viewport_aspect) {
    if (camera.kind == SceneCamera::Kind::orthographic)
        return glm::ortho(-camera.xmag, camera.xmag, -camera.ymag, camera.ymag, camera.znear, camera.zfar);
    const double aspect = camera.aspect > 0.0 ? camera.aspect : viewport_aspect;
    if (camera.zfar <= 0.0) return glm::infinitePerspective(camera.yfov, aspect, camera.znear);
    return glm::perspective(camera.yfov, aspect, camera.znear, camera.zfar);
}

}  // namespace lucid::scene

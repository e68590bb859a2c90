// Views of a scene: an orbit camera around a target, near/far planes fitted
// to the scene's bounds, and the file's own cameras. Everything is double:
// the renderer multiplies view * model in double before going to float, so
// a scene 1e6 units from the origin does not jitter.
#pragma once

#include <glm/glm.hpp>

#include "examples/scene_host/scene.hpp"

namespace lucid::scene {

struct OrbitCamera {
    glm::dvec3 target{0.0};
    double distance = 5.0;
    double yaw = 0.0;    // radians about +Y; 0 looks along -Z
    double pitch = 0.0;  // radians, positive looks down; kept inside +-89.9 degrees
    double fov_y = 0.8;  // radians

    // Looks at the centre of `bounds` from far enough that its bounding
    // sphere fills the vertical field of view. An empty or zero-size scene
    // is framed as a sphere of radius 1 around its centre.
    static OrbitCamera framing(const SceneBounds& bounds, double yaw, double pitch, double fov_y = 0.8);

    glm::dvec3 eye() const;
    glm::dmat4 view() const;
};

struct ClipRange {
    double near_plane = 0.1, far_plane = 100.0;
};

// Near and far planes that hold the whole bounding sphere as seen from
// `eye`. Inside the sphere (a camera within the geometry) near becomes
// far / 10000, so depth precision stays usable and nothing behind the eye
// is drawn.
ClipRange fit_clip_range(const SceneBounds& bounds, const glm::dvec3& eye);

glm::dmat4 perspective(double fov_y, double aspect, const ClipRange& range);

// The file's camera: its view (inverse of the node's world transform) and
// its projection; `viewport_aspect` is used when the camera gives none.
// A camera without zfar gets an infinite far plane.
glm::dmat4 camera_view(const SceneCamera& camera);
glm::dmat4 camera_projection(const SceneCamera& camera, double viewport_aspect);

}  // namespace lucid::scene

// The lighting the scene renderer's fragment shader computes, in float on
// the CPU, so tests can hold GL pixels against it: one directional light plus
// ambient on baseColorFactor * texture, in linear light, encoded to sRGB.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace lucid::scene {

struct SceneLight {
    glm::vec3 direction{-0.4f, -1.0f, -0.3f};  // world space, the way the light travels
    glm::vec3 color{0.85f};
    glm::vec3 ambient{0.15f};
};

inline float srgb_decode(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
inline float srgb_encode(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

// Linear-light colour of a surface with world normal `normal` and linear
// base colour `base` (baseColorFactor * decoded texel).
inline glm::vec3 shade_linear(const glm::vec3& base, const glm::vec3& normal, const SceneLight& light) {
    const glm::vec3 to_light = -glm::normalize(light.direction);
    const float diffuse = std::max(glm::dot(glm::normalize(normal), to_light), 0.0f);
    return base * (light.ambient + light.color * diffuse);
}

// The 8-bit value the renderer writes for a linear channel value.
inline int encoded_level(float linear) { return static_cast<int>(std::lround(srgb_encode(linear) * 255.0f)); }

}  // namespace lucid::scene

// The plain CPU description of one glTF scene: what the loader produces and
// the renderer uploads. No tinygltf and no GL types, so programs and tests
// can read, build or edit it directly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lucid::scene {

// Decoded pixels of one image the scene reaches, straight RGBA8, top row first.
struct SceneImage {
    std::string name;
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
};

// glTF sampler values are GL enums; 0 means "not given" (the renderer picks
// linear + mipmapped linear, repeat, as the glTF spec suggests).
struct SceneSampler {
    int mag_filter = 0, min_filter = 0;
    int wrap_s = 0x2901, wrap_t = 0x2901;  // GL_REPEAT
};

struct SceneTexture {
    int image = -1;  // index into SceneDescription::images
    SceneSampler sampler;
};

struct SceneMaterial {
    std::string name;
    glm::vec4 base_color_factor{1.0f};
    int base_color_texture = -1;  // index into SceneDescription::textures, -1: none
    bool double_sided = false;
};

// One triangle list, indexed, with one normal and one texcoord per vertex
// (zero texcoords when the file has none).
struct ScenePrimitive {
    std::string label;  // "meshes[2].primitives[0]", for messages
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> texcoords;
    std::vector<std::uint32_t> indices;
    int material = -1;  // index into SceneDescription::materials, -1: the default material
    glm::vec3 local_min{0.0f}, local_max{0.0f};
};

// One primitive placed by one node.
struct DrawItem {
    std::string node_name;
    int node = -1;       // index of the node in the file
    int primitive = -1;  // index into SceneDescription::primitives
    glm::dmat4 world{1.0};
};

// A node of the active scene with its world transform (labels, HUD anchors).
struct SceneNode {
    std::string name;
    int node = -1;
    glm::dmat4 world{1.0};
};

struct SceneCamera {
    std::string name;
    enum class Kind { perspective, orthographic } kind = Kind::perspective;
    double yfov = 0.8;      // perspective, radians
    double aspect = 0.0;    // perspective, 0: use the viewport's
    double xmag = 1.0, ymag = 1.0;  // orthographic
    double znear = 0.1;
    double zfar = 0.0;      // 0: infinite (perspective only)
    glm::dmat4 world{1.0};  // the camera node's world transform
};

// World-space box of every vertex drawn; empty when nothing is drawn.
struct SceneBounds {
    bool empty = true;
    glm::dvec3 min{0.0}, max{0.0};
    glm::dvec3 center() const { return (min + max) * 0.5; }
    double radius() const { return empty ? 0.0 : glm::length(max - min) * 0.5; }
};

// What the active scene reached against what the file holds.
struct SceneStats {
    int nodes_reached = 0, nodes_in_file = 0;
    int meshes_loaded = 0, meshes_in_file = 0;
    int primitives_loaded = 0, primitives_skipped = 0;
    int materials_loaded = 0, materials_in_file = 0;
    int textures_loaded = 0, textures_in_file = 0;
    int images_loaded = 0, images_in_file = 0;
    std::size_t vertex_bytes = 0;  // positions + normals + texcoords as stored here
    std::size_t index_bytes = 0;
};

struct SceneDescription {
    std::string scene_name;
    std::vector<ScenePrimitive> primitives;
    std::vector<SceneMaterial> materials;
    std::vector<SceneTexture> textures;
    std::vector<SceneImage> images;
    std::vector<DrawItem> draw_items;
    std::vector<SceneNode> nodes;
    std::vector<SceneCamera> cameras;
    SceneBounds bounds;
    SceneStats stats;
    // One line naming what the scene uses that the host does not model and
    // so skipped; empty when nothing was skipped.
    std::string warning;
};

}  // namespace lucid::scene

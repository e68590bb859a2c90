// A small writer-side helper over tinygltf::Model: appends meshes (with the
// accessors and buffer views they need, POSITION min/max included), PNG
// images stored in the binary buffer, materials and nodes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "examples/scene_host/scene.hpp"

namespace lucid::harbour {

struct MeshData {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> texcoords;
    std::vector<std::uint32_t> indices;
};

class GltfBuilder {
public:
    GltfBuilder();

    int add_mesh(const std::string& name, const MeshData& data, int material);
    int add_texture(const std::string& name, const scene::SceneImage& image);  // returns the texture index
    int add_material(const std::string& name, glm::vec4 base_color, int texture = -1);
    // translation, rotation about +Y (radians), uniform scale
    int add_node(const std::string& name, int mesh, glm::vec3 translation, float yaw = 0.0f,
                 std::vector<int> children = {});
    int add_camera_node(const std::string& name, glm::vec3 position, glm::vec3 target, double yfov);
    void set_scene(const std::string& name, std::vector<int> roots);

    const tinygltf::Model& model() const { return model_; }

private:
    int add_view(const void* data, std::size_t bytes, int target);
    int add_accessor(int view, int component, int type, std::size_t count);

    tinygltf::Model model_;
};

// Geometry helpers: an axis-aligned box centred on the origin, and a
// capped cylinder standing on y = 0.
MeshData box(glm::vec3 size, float uv_scale = 1.0f);
MeshData cylinder(float radius, float height, int segments);
MeshData plane(float width, float depth, float uv_scale);

}  // namespace lucid::harbour

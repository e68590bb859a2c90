// The open glTF file, apart from any UI or GL: its tinygltf model (what
// Save As writes), the scene host's description of it (what the viewport
// draws), each node's parent and world transform, and the edits made since
// it was opened as an undo stack of commands that hold old and new values.
// An edit changes the model and only what depends on it: a transform edit
// the world transforms of the node's subtree (and says which draw items
// moved), a colour edit one material's factor.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "examples/scene_host/scene.hpp"
#include <lucid/text/error.hpp>

namespace tinygltf {
class Model;
}

namespace lucid::inspector {

enum class NodeKind : std::uint8_t { empty, mesh, camera };

// A node's TRS as the file means it (a matrix node decomposed).
struct NodeTransform {
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 scale{1.0};
};

enum class Property : std::uint8_t { name, translation, rotation, scale, base_color, material_name };

// What an edit, undo or redo changed, so the viewport and panels refresh
// only that.
struct Change {
    Property property = Property::name;
    int index = -1;                  // node, or the file's material for base_color and material_name
    int scene_material = -1;         // base_color, material_name: the description's (and renderer's) material, -1: not drawn
    std::vector<std::size_t> moved;  // draw items whose world transform changed
    std::string description;         // "translation of nodes[3] ('Piston')", for the log
};

class GltfDocument {
public:
    static Result<std::unique_ptr<GltfDocument>> open(const std::string& path);
    // An already parsed model (tests, benchmarks); `path` is only its name.
    static Result<std::unique_ptr<GltfDocument>> from_model(tinygltf::Model model, std::string path);
    ~GltfDocument();

    // Writes the model (.gltf or .glb, scene_host/gltf_writer.hpp); on
    // success the document takes the new path and is unmodified.
    Status save_as(const std::string& path);

    const std::string& path() const { return path_; }
    bool modified() const { return undo_.size() != saved_depth_; }
    const tinygltf::Model& model() const { return *model_; }
    const scene::SceneDescription& scene() const { return scene_; }
    // The loader's warnings (tinygltf's, then what the host skipped).
    const std::vector<std::string>& warnings() const { return warnings_; }

    std::size_t node_count() const { return parent_.size(); }
    const std::vector<int>& roots() const { return roots_; }
    int parent_of(int node) const { return parent_[static_cast<std::size_t>(node)]; }
    const std::vector<int>& children_of(int node) const;
    NodeKind kind_of(int node) const;
    std::string display_name(int node) const;  // its name, or "Node 12"
    NodeTransform transform_of(int node) const;
    const glm::dmat4& world_of(int node) const { return world_[static_cast<std::size_t>(node)]; }
    bool in_scene(int node) const { return reached_[static_cast<std::size_t>(node)] != 0; }
    // World-space box of the node's own primitives and its subtree's; empty when none draws.
    scene::SceneBounds bounds_of(int node) const;
    // The file's material index of each primitive of the node's mesh (-1: default material).
    std::vector<int> materials_of(int node) const;

    // Edits: one undo step each, except that consecutive edits of the same
    // property of the same node or material (a slider dragged, digits
    // typed) merge into one step until seal() is called.
    Result<Change> set_name(int node, const std::string& name);
    Result<Change> set_translation(int node, const glm::dvec3& t);
    Result<Change> set_rotation(int node, const glm::dquat& q);
    Result<Change> set_scale(int node, const glm::dvec3& s);
    Result<Change> set_base_color(int material, const glm::dvec4& rgba);
    Result<Change> set_material_name(int material, const std::string& name);
    void seal() { sealed_ = true; }

    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }
    Result<Change> undo();
    Result<Change> redo();

private:
    struct NodeFields {
        std::string name;
        std::vector<double> translation, rotation, scale, matrix;
    };
    struct Edit {
        Property property;
        int index;
        NodeFields node_before, node_after;
        std::vector<double> color_before, color_after;
        std::string material_name_before, material_name_after;
    };
    GltfDocument() = default;
    Status index_model();
    Status check_node(int node) const;
    NodeFields fields_of(int node) const;
    Result<Change> record(Edit edit);
    Result<Change> apply(const Edit& edit, bool forward);
    std::vector<std::size_t> refresh_worlds(int node);

    std::unique_ptr<tinygltf::Model> model_;
    std::string path_;
    scene::SceneDescription scene_;
    std::vector<std::string> warnings_;
    std::vector<int> parent_, roots_;
    std::vector<glm::dmat4> world_;
    std::vector<char> reached_;
    std::vector<std::vector<std::size_t>> draw_items_;  // per node: indices into scene_.draw_items
    std::vector<int> scene_node_;                       // per node: index into scene_.nodes, -1
    std::vector<int> scene_material_;                   // per file material: index into scene_.materials, -1
    std::vector<Edit> undo_, redo_;
    std::size_t saved_depth_ = 0;  // undo_.size() when last saved or opened; npos: unreachable
    bool sealed_ = true;
};

}  // namespace lucid::inspector

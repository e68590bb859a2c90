// The node hierarchy of one scene, walked from its roots into world
// transforms. Cycles, nodes with two parents, missing nodes and non-finite
// or malformed transforms are errors naming the node.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <lucid/text/error.hpp>

namespace tinygltf {
class Model;
struct Node;
}

namespace lucid::scene {

struct WalkedNode {
    int node = -1;
    int parent = -1;  // -1 for a root
    glm::dmat4 world{1.0};
};

// "nodes[3] ('Boat A')", the way every message names a node.
std::string node_label(const tinygltf::Model& model, int node);

// The node's own transform: its matrix, or T * R * S.
Result<glm::dmat4> local_transform(const tinygltf::Model& model, int node);

// Every node under `roots`, parents before children, in file order.
// `roots_label` names where the roots came from ("scenes[0]").
Result<std::vector<WalkedNode>> walk_nodes(const tinygltf::Model& model, const std::vector<int>& roots,
                                           const std::string& roots_label);

}  // namespace lucid::scene

#include "examples/scene_host/node_walk.hpp"

#include <tiny_gltf.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace lucid::scene {
namespace {

Error broken(std::string message) { return make_error(ErrorCode::invalid_argument, std::move(message)); }

bool all_finite(const std::vector<double>& values) {
    for (double v : values)
        if (!std::isfinite(v)) return false;
    return true;
}

}  // namespace

std::string node_label(const tinygltf::Model& model, int node) {
    std::string label = "nodes[" + std::to_string(node) + "]";
    if (node >= 0 && static_cast<std::size_t>(node) < model.nodes.size() &&
        !model.nodes[static_cast<std::size_t>(node)].name.empty())
        label += " ('" + model.nodes[static_cast<std::size_t>(node)].name + "')";
    return label;
}

Result<glm::dmat4> local_transform(const tinygltf::Model& model, int index) {
    const auto& node = model.nodes[static_cast<std::size_t>(index)];
    const std::string label = node_label(model, index);
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16)
            return broken(label + ": matrix has " + std::to_string(node.matrix.size()) + " numbers, not 16");
        if (!all_finite(node.matrix)) return broken(label + ": matrix holds NaN or infinity");
        return glm::make_mat4(node.matrix.data());  // both column-major
    }
    auto sized = [&](const std::vector<double>& v, std::size_t n, const char* what) -> Status {
        if (!v.empty() && v.size() != n)
            return broken(label + ": " + what + " has " + std::to_string(v.size()) + " numbers, not " +
                          std::to_string(n));
        if (!all_finite(v)) return broken(label + ": " + what + " holds NaN or infinity");
        return Ok{};
    };
    if (auto s = sized(node.translation, 3, "translation"); !s) return s.error();
    if (auto s = sized(node.rotation, 4, "rotation"); !s) return s.error();
    if (auto s = sized(node.scale, 3, "scale"); !s) return s.error();
    glm::dmat4 m(1.0);
    if (!node.translation.empty())
        m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    if (!node.rotation.empty()) {
        // glTF stores x, y, z, w; glm's constructor takes w first.
        glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        const double len = glm::length(q);
        if (!(len > 1e-12)) return broken(label + ": rotation is a zero quaternion");
        m *= glm::mat4_cast(q / len);
    }
    if (!node.scale.empty()) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
}

Result<std::vector<WalkedNode>> walk_nodes(const tinygltf::Model& model, const std::vector<int>& roots,
                                           const std::string& roots_label) {
    const std::size_t count = model.nodes.size();
    enum : char { unseen, open, done };
    std::vector<char> state(count, unseen);
    std::vector<int> parent_of(count, -1);
    std::vector<WalkedNode> out;

    // Iterative depth-first walk: a deep chain of nodes cannot overflow the stack.
    struct Frame { int node; std::size_t walked; std::size_t next_child; };
    std::vector<Frame> stack;
    auto enter = [&](int node, int parent, const glm::dmat4& parent_world, const std::string& from) -> Status {
        if (node < 0 || static_cast<std::size_t>(node) >= count)
            return broken(from + " refers to nodes[" + std::to_string(node) + "], but the file has " +
                          std::to_string(count) + " nodes");
        const auto i = static_cast<std::size_t>(node);
        if (state[i] == open)
            return broken(node_label(model, node) + " is its own ancestor (reached again from " + from +
                          "): the node hierarchy has a cycle");
        if (state[i] == done) {
            const std::string first = parent_of[i] < 0 ? roots_label : node_label(model, parent_of[i]);
            return broken(node_label(model, node) + " has two parents (" + first + " and " + from + ")");
        }
        auto local = local_transform(model, node);
        if (!local) return local.error();
        state[i] = open;
        parent_of[i] = parent;
        out.push_back({node, parent, parent_world * *local});
        stack.push_back({node, out.size() - 1, 0});
        return Ok{};
    };

    for (int root : roots) {
        if (auto s = enter(root, -1, glm::dmat4(1.0), roots_label); !s) return s.error();
        while (!stack.empty()) {
            Frame& top = stack.back();
            const auto& node = model.nodes[static_cast<std::size_t>(top.node)];
            if (top.next_child == node.children.size()) {
                state[static_cast<std::size_t>(top.node)] = done;
                stack.pop_back();
                continue;
            }
            const int child = node.children[top.next_child++];
            const int parent = top.node;
            const glm::dmat4 parent_world = out[top.walked].world;  // copied: enter() grows `out`
            if (auto s = enter(child, parent, parent_world, node_label(model, parent)); !s) return s.error();
        }
    }
    return out;
}

}  // namespace lucid::scene

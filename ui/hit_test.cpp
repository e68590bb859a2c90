// A pre-order walk keeps the last hit of the highest layer: pre-order is
// paint order within a layer (lucid/ui/paint.hpp), so the last hit is the top one.
#include <lucid/ui/hit_test.hpp>

#include <cmath>

namespace lucid::ui {
namespace {

constexpr std::uint32_t none = Node::no_node;

struct Best {
    std::uint32_t index = none;
    int layer = -1;
};

void walk(const NodeTree& tree, std::uint32_t i, double x, double y, Best& best) {
    const Node& n = tree.nodes()[i];
    if (!n.layout.visible) return;
    const bool inside = x >= n.abs_x && x < n.abs_x + n.rect.width && y >= n.abs_y && y < n.abs_y + n.rect.height;
    const bool unclipped = x >= n.clip_x0 && x < n.clip_x1 && y >= n.clip_y0 && y < n.clip_y1;
    const int layer = static_cast<int>(n.effective_layer);
    if (inside && unclipped && n.hit_testable && layer >= best.layer) best = {i, layer};
    for (std::uint32_t c = n.first_child; c != none; c = tree.nodes()[c].next) walk(tree, c, x, y, best);
}

}  // namespace

NodeId hit_test(const NodeTree& tree, double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return {};
    Best best;
    // The root fills the viewport and is never a target of its own.
    for (std::uint32_t c = tree.nodes()[0].first_child; c != none; c = tree.nodes()[c].next) walk(tree, c, x, y, best);
    if (best.index == none) return {};
    return {best.index, tree.nodes()[best.index].generation};
}

bool is_in_subtree(const NodeTree& tree, NodeId node, NodeId ancestor) {
    if (!tree.valid(node) || !tree.valid(ancestor)) return false;
    for (std::uint32_t i = node.index; i != none; i = tree.nodes()[i].parent) {
        if (i == ancestor.index) return true;
    }
    return false;
}

}  // namespace lucid::ui

// Hit testing: which node is under a point, as drawn in the last frame
// (paint records every node's absolute box and the clip over it).
#pragma once

#include <lucid/export.hpp>

#include <lucid/ui/node_tree.hpp>

namespace lucid::ui {

// The topmost visible, hit-testable node whose box contains (x, y) inside
// the clip it is drawn under: higher layers first, then the one drawn last
// (children over parents, later siblings over earlier ones). Boxes are
// half-open: [x, x + width) x [y, y + height). NodeId{} when none, or before
// the first frame.
LUCID_API NodeId hit_test(const NodeTree& tree, double x, double y);

// Whether `node` is `ancestor` or lies in its subtree.
LUCID_API bool is_in_subtree(const NodeTree& tree, NodeId node, NodeId ancestor);

}  // namespace lucid::ui

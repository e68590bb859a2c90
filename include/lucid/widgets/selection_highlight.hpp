// SelectionHighlight: the rect nodes that show a text selection behind its
// text, one per line the selection touches. Label, TextField and TextArea
// share it. The nodes are the first children of `parent`, so they draw
// before (under) the text node that follows them; each is anchored at its
// rect's top-left, so moving one is a layout of that node and a repaint of
// that node alone. Nodes are made when first needed and hidden, not
// destroyed, when fewer are needed; they are destroyed with `parent`.
//
// cluster_under() is the other half of pointer selection: what a double
// click selects a word around.
#pragma once

#include <lucid/export.hpp>

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <lucid/gfx/color.hpp>
#include <lucid/text/text_hit_test.hpp>
#include <lucid/ui/node_tree.hpp>

namespace lucid::widgets {

// The start of the cluster under (x, y), in the layout's coordinates.
// hit_test() answers the nearer caret stop, which is after the cluster when
// the point is on its right half; this steps back to the cluster itself
// (never across a line start). nullopt for a non-finite point.
LUCID_API std::optional<std::size_t> cluster_under(const TextLayout& layout, double x, double y);

class LUCID_API SelectionHighlight {
public:
    SelectionHighlight(ui::NodeTree& tree, ui::NodeId parent) : tree_(tree), parent_(parent) {}

    // Shows `rects` (text layout coordinates) offset by (dx, dy) in the
    // parent's box. Rects entirely outside [visible_top, visible_bottom)
    // (layout y) get no node, so a selection of a long text costs only the
    // lines that can be seen.
    void show(std::span<const TextRect> rects, float dx, float dy, Rgba8 color,
              double visible_top = -ui::unbounded, double visible_bottom = ui::unbounded);
    void hide() { show({}, 0, 0, color_); }

    std::size_t shown() const { return shown_; }          // nodes visible now
    std::span<const ui::NodeId> nodes() const { return nodes_; }

private:
    ui::NodeTree& tree_;
    ui::NodeId parent_;
    std::vector<ui::NodeId> nodes_;
    std::size_t shown_ = 0;
    Rgba8 color_{0, 0, 0, 0};
};

}  // namespace lucid::widgets

// Paint: each node emits its box and text into its own cached instances
// (Node::instances); a pass repaints only paint-dirty nodes, then brings the
// DrawList up to date the cheapest correct way:
//  - nothing repainted, same list, same scale: the list is not touched;
//  - every repainted node kept its instance count and the tree's shape did not
//    change: their instances are replaced in place (DrawList::set_instance),
//    so the renderer uploads those bytes only;
//  - otherwise the content layer is rebuilt from the caches, in tree order
//    (parents under children, siblings in order).
// Absolute positions are the root's double origin plus float offsets summed
// in double, converted to the DrawList's double API at the end.
#pragma once

#include <cstdint>
#include <vector>

#include "gfx/draw_list.hpp"
#include "text/font_fallback.hpp"
#include "text/glyph_cache.hpp"
#include "ui/node_tree.hpp"

namespace lucid::ui {

struct PaintStats {
    std::uint32_t paint_calls = 0;       // nodes repainted this pass
    std::uint32_t instances_updated = 0; // set in place (no rebuild)
    bool rebuilt = false;                // the content layer was rebuilt
};

class PaintPass {
public:
    // true when `list` changed. The UI owns `list` (a rebuild clears every
    // layer) and paints into its content layer at the list's own scale
    // (DrawList::set_scale), without pixel snapping.
    Result<bool> run(NodeTree& tree, FontFallback* fonts, DrawList& list, GlyphCache& cache);

    PaintStats stats;  // of the last run

private:
    Status paint_tree(NodeTree& tree, std::uint32_t i, double parent_x, double parent_y, FontFallback* fonts,
                      GlyphCache& cache);
    Status paint_node(Node& n, double x, double y, FontFallback* fonts, GlyphCache& cache);
    void emit(NodeTree& tree, std::uint32_t i, DrawList& list);

    DrawList scratch_;                   // one node's paint, copied into its cache
    std::vector<std::uint32_t> repainted_;
    bool counts_changed_ = false;
    std::uint64_t list_id_ = 0;          // the list the caches were last emitted into
    float list_scale_ = 0;
    std::size_t list_size_ = 0;          // how many instances that list should hold
};

}  // namespace lucid::ui

// Paint: each node emits its box and text into its own cached instances
// (Node::instances); a pass repaints only paint-dirty nodes, then brings the
// DrawList up to date the cheapest correct way:
//  - nothing repainted, same list, same scale: the list is not touched;
//  - every repainted node still fits the range of slots it was given and the
//    tree's shape did not change: their slots are rewritten in place
//    (DrawList::set_instance), so the renderer uploads those bytes only.
//    Text nodes get 1/8 + 2 spare slots (empty instances), so that typing
//    or a counter growing by a digit does not rebuild the list;
//  - otherwise the list is rebuilt from the caches, in tree order (parents
//    under children, siblings in order). Subtrees with their own layer
//    (popups, menus, tooltips) go to that layer after everything else, with
//    no clip from their ancestors; clip_children nodes push a clip (their
//    box and radii) around their children.
// Hidden subtrees are skipped. Scroll offsets move children, not the node.
//
// Translation: a node whose absolute place changed while it needs no repaint
// (its own or an ancestor's NodeTree::set_translation) is translated, not
// repainted: its box instances are rebuilt from the box style at the new
// place (the same code as painting, so snapped edges match), and each glyph
// instance is placed again from its exact double pen (whole pixel and
// subpixel shift split as DrawList does), from the layout and the bitmap
// offsets recorded when it was painted. No layout, no text shaping, no glyph
// lookup; the result is bit-identical to a fresh paint at that place. A
// glyph whose pen would choose another shift variant, or a node that had
// glyphs culled far off the pixel grid, repaints instead. Opacity (the
// product of NodeTree::set_opacity down the tree) is applied to the alpha of
// every instance as it is written into the list, so a fade rewrites slots
// and repaints nothing; the occlusion word (NodeTree::set_occlusion, the
// nearest ancestor's that is set) is written the same way.
// Absolute positions are the root's double origin plus float offsets summed
// in double, converted to the DrawList's double API at the end.
#pragma once

#include <lucid/export.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/text/font_fallback.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/ui/node_tree.hpp>

namespace lucid::ui {

struct PaintStats {
    std::uint32_t paint_calls = 0;       // nodes repainted this pass
    std::uint32_t translated = 0;        // nodes moved without a repaint
    std::uint32_t recoloured = 0;        // nodes whose opacity or occlusion alone changed
    std::uint32_t instances_updated = 0; // set in place (no rebuild)
    bool rebuilt = false;                // the content layer was rebuilt
    std::uint32_t glyphs_missing = 0;    // left out of their text: the glyph atlas was full
};

class LUCID_API PaintPass {
public:
    // true when `list` changed. The UI owns `list` (a rebuild clears every
    // layer and clip) and paints at the list's own scale and pixel snapping
    // (DrawList::set_scale; widgets::Context snaps rect edges). `fonts`: one fallback
    // chain per font role.
    Result<bool> run(NodeTree& tree, std::span<FontFallback* const> fonts, DrawList& list, GlyphCache& cache);

    PaintStats stats;  // of the last run

private:
    // What a parent passes down: where its children's origin is (scroll
    // applied), the clip in force, and the layer.
    struct Frame {
        double x = 0, y = 0;
        double x0, y0, x1, y1;
        Layer layer = Layer::content;
        bool revisit = false;  // an ancestor's clip, place, opacity or occlusion changed: visit every node below
        float opacity = 1;
        std::uint32_t occlusion = 0;
    };
    Status paint_tree(NodeTree& tree, std::uint32_t i, const Frame& parent, std::span<FontFallback* const> fonts,
                      GlyphCache& cache);
    Status paint_node(Node& n, double x, double y, std::span<FontFallback* const> fonts, GlyphCache& cache);
    Status paint_box(const Node& n, double x, double y);  // shadow, fill/border, image into scratch_
    Status translate_node(Node& n, double x, double y, std::span<FontFallback* const> fonts, GlyphCache& cache);
    Status emit(NodeTree& tree, std::uint32_t i, DrawList& list, bool layer_root);
    Status rebuild(NodeTree& tree, DrawList& list);
    // Moves the clips of the repainted clipping nodes in the list's clip
    // table; false when that cannot stand in for a rebuild.
    bool move_clips(NodeTree& tree, DrawList& list);
    static std::uint32_t reserved_slots(const Node& n);
    // The node's instances as the list draws them (copied, then patched:
    // clip, occlusion and opacity applied).
    static void fill_slots(const Node& n, std::span<Instance> slots);
    static void patch_slots(const Node& n, std::span<Instance> slots);

    DrawList scratch_;                   // one node's paint, copied into its cache
    static constexpr std::size_t text_passes = 3;  // shadow, outline, glyph (GlyphSource::pass)
    std::array<std::vector<Instance>, text_passes> pass_instances_;    // one node's text, by pass
    std::array<std::vector<GlyphSource>, text_passes> pass_sources_;
    std::vector<DrawList::PlacedRunInstance> placed_;  // one node's text, as the DrawList placed it
    std::vector<std::uint32_t> repainted_;
    std::vector<std::uint32_t> deferred_;      // layer roots met while emitting
    std::vector<std::uint16_t> clip_stack_;    // clip indices while emitting
    bool counts_changed_ = false;
    bool clip_moved_ = false;
    std::uint64_t list_id_ = 0;          // the list the caches were last emitted into
    float list_scale_ = 0;
    bool list_snap_ = false;
    TextTarget list_target_{};
    std::size_t list_size_ = 0;          // how many instances that list should hold (all layers)
};

}  // namespace lucid::ui

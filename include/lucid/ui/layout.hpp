// Layout: constraints go down, sizes come up, parents place children.
//
// The rules, flexbox-like:
//  - A node's width/height is fixed px, a percent of its parent's content box
//    (fit where that box is not known yet), or fit: its content plus padding.
//    Then it is clamped to its own min/max, then to the parent's constraints.
//  - Content: text (wrapped at the content width) and the in-flow children,
//    the larger of the two per axis. Children are laid along `direction` with
//    `gap` between them and their margins around them.
//  - Flex: each child is first laid out loose (natural size, unbounded along
//    the main axis unless wrapping); leftover main space goes to children by
//    grow; overflow is taken back by shrink x natural size (as CSS), never
//    below a child's min. One pass: a clamped child does not pass its share on.
//  - wrap: children break greedily into lines no longer than the content
//    width; lines stack along the cross axis, `gap` apart, each as tall as its
//    tallest child. Without wrap there is one line as tall as the content box.
//  - Main alignment places each line's children (space_between: extra space
//    evenly between them; one child sits at the start). Cross alignment places
//    each child in its line; stretch sizes fit-cross children to the line.
//  - Hidden children (visible = false) take no space and are not laid out.
//  - Anchored children leave the flow: laid out loose within the parent's
//    box, placed at a corner (or the centre) of it, offset inward by (dx, dy).
//    Their margins are ignored. Anchored children on their own layer
//    (popups, menus) are not bounded by the parent's box.
//  - Positions are floats relative to the parent; absolute positions are
//    summed in double only by whoever needs them (paint, hit testing).
//  - Only dirty subtrees run, shallowest boundary first; a clean child asked
//    with the constraints it had keeps its size without running
//    (Node::layout_count counts the runs).
#pragma once

#include <lucid/export.hpp>

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include <lucid/text/font_fallback.hpp>
#include <lucid/ui/node_tree.hpp>

namespace lucid::ui {

struct LayoutStats {
    std::uint32_t layout_calls = 0;  // performLayout runs this pass
    std::uint32_t text_layouts = 0;  // texts laid out anew (a text asked the same as last time is not)
};

// One line of flex children while its parent lays out (internal).
struct LayoutLine {
    std::uint32_t first = Node::no_node, last = Node::no_node;  // in-flow children, sibling order
    std::uint32_t count = 0;
    float used = 0;   // natural main size, margins and gaps included
    float cross = 0;
};

// The boxes one pass changed, each with its rect when the pass first
// touched it (LayoutPass decides their repaint from that at the end).
struct LUCID_API LayoutTouches {
    struct Touch {
        std::uint32_t node;
        NodeRect before;
    };
    std::vector<Touch> list;
    std::vector<std::uint32_t> stamp;  // by node: the pass that last touched it
    std::uint32_t pass = 0;

    void begin(std::size_t nodes) {
        list.clear();
        if (stamp.size() < nodes) stamp.resize(nodes, 0);
        if (++pass == 0) {  // wrapped: forget every stamp
            std::fill(stamp.begin(), stamp.end(), 0);
            pass = 1;
        }
    }
    void remember(std::uint32_t node, NodeRect before) {
        if (stamp[node] == pass) return;
        stamp[node] = pass;
        list.push_back({node, before});
    }
};

class LUCID_API LayoutPass {
public:
    // Lays out what is dirty; the root is sized exactly to the viewport.
    // `fonts` holds one fallback chain per font role (TextOptions::font); it
    // may be empty when no node has text. invalid_argument for a NaN,
    // infinite or negative viewport, or text in a role without fonts.
    Status run(NodeTree& tree, std::span<FontFallback* const> fonts, float viewport_width, float viewport_height);
    // One chain for role 0 (null: no fonts).
    Status run(NodeTree& tree, FontFallback* fonts, float viewport_width, float viewport_height) {
        FontFallback* const roles[1] = {fonts};
        return run(tree, std::span<FontFallback* const>(roles, fonts ? 1 : 0), viewport_width, viewport_height);
    }

    LayoutStats stats;  // of the last run

private:
    std::vector<LayoutLine> lines_;  // reused: no allocation in the steady state
    LayoutTouches touches_;          // likewise
};

}  // namespace lucid::ui

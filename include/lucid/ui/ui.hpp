// Ui: one frame of the retained core, layout then paint (lucid/ui/node_tree.hpp
// has the module overview).
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <functional>
#include <span>
#include <utility>
#include <vector>

#include <lucid/ui/layout.hpp>
#include <lucid/ui/node_tree.hpp>
#include <lucid/ui/paint.hpp>

namespace lucid::ui {

struct FrameStats {
    std::uint32_t layout_calls = 0;
    std::uint32_t text_layouts = 0;       // texts laid out anew (LayoutStats::text_layouts)
    std::uint32_t paint_calls = 0;
    std::uint32_t translated = 0;         // nodes moved without repaint (NodeTree::set_translation, or layout)
    std::uint32_t recoloured = 0;         // nodes whose opacity alone changed
    std::uint32_t instances_updated = 0;  // replaced in place
    bool rebuilt = false;                 // the content layer was rebuilt
    std::uint32_t glyphs_deferred = 0;    // left to the next frame by the glyph cache's raster budget
    // Glyph occurrences left out because the glyph atlas was full at its
    // largest size with glyphs all used in this frame: the frame is drawn
    // without them. They come back when their node is painted again with
    // room in the atlas (the cache evicts what a frame did not use; an
    // eviction repaints everything). Not retried every frame by itself: a
    // UI too large for its atlas would never be idle.
    std::uint32_t glyphs_missing = 0;
};

class LUCID_API Ui {
public:
    NodeTree& tree() { return tree_; }
    const NodeTree& tree() const { return tree_; }

    // The fonts text nodes use: one fallback chain per font role
    // (TextOptions::font indexes them; role 0 is the default). They must
    // outlive the Ui. Changing them relayouts everything on the next frame.
    void set_font_roles(std::vector<FontFallback*> roles);
    void set_fonts(FontFallback* fonts) { set_font_roles({fonts}); }  // one role for every node
    std::span<FontFallback* const> font_roles() const { return fonts_; }
    Status set_viewport(float width, float height);
    float viewport_width() const { return width_; }
    float viewport_height() const { return height_; }

    // Called by frame() after a layout that did work, before paint: widgets
    // that derive nodes from layout results (scroll ranges, how many rows
    // fit) update them here, and what they change is laid out again in the
    // same frame (up to max_after_layout_rounds times; stats add up).
    void set_after_layout(std::function<void()> hook) { after_layout_ = std::move(hook); }
    static constexpr int max_after_layout_rounds = 4;

    // Called by frame() in every frame, after layout (and its after-layout
    // rounds), before paint, in the order added: world anchors place their
    // widgets from this frame's sizes. What a hook changes in layout is laid
    // out in the same frame and the hooks run once more on the new sizes. An
    // error ends the frame with it. remove_before_paint takes add's token.
    using BeforePaint = std::function<Status()>;
    std::uint64_t add_before_paint(BeforePaint hook);
    void remove_before_paint(std::uint64_t token);

    // Layout alone (tests stop the pipeline here).
    Status layout();
    // Layout, then paint into `list`. false: nothing changed and `list` was
    // not touched (the application may sleep until the next event, unless
    // glyphs_pending()).
    Result<bool> frame(DrawList& list, GlyphCache& cache);
    // The last frame drew some glyphs empty because the glyph cache's raster
    // budget was spent (lucid/text/glyph_cache.hpp): the next frame repaints
    // and draws them, so the application should run one soon even without
    // input.
    bool glyphs_pending() const { return stats_.glyphs_deferred > 0; }

    const FrameStats& stats() const { return stats_; }

private:
    NodeTree tree_;
    LayoutPass layout_;
    PaintPass paint_;
    std::vector<FontFallback*> fonts_;
    std::function<void()> after_layout_;
    std::vector<std::pair<std::uint64_t, BeforePaint>> before_paint_;
    std::uint64_t next_hook_ = 1;
    Status run_layout_rounds(std::uint32_t& layout_calls, std::uint32_t& text_layouts);
    Status run_before_paint();
    std::uint64_t evictions_seen_ = 0;  // GlyphCache::stats().evictions after the last frame
    float width_ = 0, height_ = 0;
    FrameStats stats_;
};

}  // namespace lucid::ui

#include <lucid/ui/ui.hpp>

#include <cmath>
#include <utility>

namespace lucid::ui {

void Ui::set_font_roles(std::vector<FontFallback*> roles) {
    if (roles == fonts_) return;
    fonts_ = std::move(roles);
    // Every text measurement is stale; a full pass is the simple answer.
    for (Node& n : tree_.nodes()) {
        if (n.alive) n.needs_layout = true;
    }
    tree_.layout_roots().push_back(0);
    tree_.mark_paint_subtree(0);
}

Status Ui::set_viewport(float width, float height) {
    if (!std::isfinite(width) || !std::isfinite(height) || width < 0 || height < 0) {
        return make_error(ErrorCode::invalid_argument, "the viewport size must be finite and not negative");
    }
    width_ = width;
    height_ = height;
    return Ok{};
}

Status Ui::layout() {
    stats_ = {};
    auto ok = layout_.run(tree_, fonts_, width_, height_);
    stats_.layout_calls = layout_.stats.layout_calls;
    return ok;
}

Result<bool> Ui::frame(DrawList& list, GlyphCache& cache) {
    if (auto ok = layout(); !ok) return ok.error();
    std::uint32_t layout_calls = stats_.layout_calls;
    for (int round = 0; after_layout_ && stats_.layout_calls > 0 && round < max_after_layout_rounds; ++round) {
        after_layout_();
        if (!tree_.needs_layout()) break;
        if (auto ok = layout(); !ok) return ok.error();
        layout_calls += stats_.layout_calls;
    }
    stats_.layout_calls = layout_calls;
    // Clean nodes keep instances that point into the glyph atlas. Once the
    // cache has evicted glyphs (between frames, or while this paint made
    // room), their rects may hold other glyphs: everything repaints and looks
    // its glyphs up again. Glyphs looked up in this frame are never evicted
    // under it, so one repaint is enough.
    if (cache.stats().evictions != evictions_seen_) tree_.mark_paint_subtree(0);
    evictions_seen_ = cache.stats().evictions;
    auto changed = paint_.run(tree_, fonts_, list, cache);
    std::uint32_t paint_calls = paint_.stats.paint_calls;
    if (changed && cache.stats().evictions != evictions_seen_) {
        tree_.mark_paint_subtree(0);
        changed = paint_.run(tree_, fonts_, list, cache);
        paint_calls += paint_.stats.paint_calls;
        if (changed) *changed = true;
    }
    evictions_seen_ = cache.stats().evictions;
    stats_.paint_calls = paint_calls;
    stats_.instances_updated = paint_.stats.instances_updated;
    stats_.rebuilt = paint_.stats.rebuilt;
    return changed;
}

}  // namespace lucid::ui

#include <lucid/ui/ui.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace lucid::ui {

void Ui::set_font_roles(std::vector<FontFallback*> roles) {
    if (roles == fonts_) return;
    fonts_ = std::move(roles);
    // Every text measurement is stale; a full pass is the simple answer.
    for (Node& n : tree_.nodes()) {
        if (n.alive) {
            n.needs_layout = true;
            n.text_layout_inputs = {};
        }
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
    stats_.text_layouts = layout_.stats.text_layouts;
    return ok;
}

std::uint64_t Ui::add_before_paint(BeforePaint hook) {
    before_paint_.emplace_back(next_hook_, std::move(hook));
    return next_hook_++;
}

void Ui::remove_before_paint(std::uint64_t token) {
    std::erase_if(before_paint_, [&](const auto& h) { return h.first == token; });
}

Status Ui::run_layout_rounds(std::uint32_t& layout_calls, std::uint32_t& text_layouts) {
    if (auto ok = layout(); !ok) return ok;
    layout_calls += stats_.layout_calls;
    text_layouts += stats_.text_layouts;
    for (int round = 0; after_layout_ && stats_.layout_calls > 0 && round < max_after_layout_rounds; ++round) {
        after_layout_();
        if (!tree_.needs_layout()) break;
        if (auto ok = layout(); !ok) return ok;
        layout_calls += stats_.layout_calls;
        text_layouts += stats_.text_layouts;
    }
    return Ok{};
}

Status Ui::run_before_paint() {
    // By index: a hook may add another.
    for (std::size_t k = 0; k < before_paint_.size(); ++k) {
        if (auto ok = before_paint_[k].second(); !ok) return ok;
    }
    return Ok{};
}

Result<bool> Ui::frame(DrawList& list, GlyphCache& cache) {
    const bool last_frame_deferred = glyphs_pending();
    std::uint32_t layout_calls = 0, text_layouts = 0;
    if (auto ok = run_layout_rounds(layout_calls, text_layouts); !ok) return ok.error();
    if (!before_paint_.empty()) {
        if (auto ok = run_before_paint(); !ok) return ok.error();
        // A hook that showed a widget or rescaled it: lay that out, then let
        // the hooks place it from its new size.
        if (tree_.needs_layout()) {
            if (auto ok = run_layout_rounds(layout_calls, text_layouts); !ok) return ok.error();
            if (auto ok = run_before_paint(); !ok) return ok.error();
            if (tree_.needs_layout()) {
                if (auto ok = run_layout_rounds(layout_calls, text_layouts); !ok) return ok.error();
            }
        }
    }
    stats_ = {};
    stats_.layout_calls = layout_calls;
    stats_.text_layouts = text_layouts;
    // Clean nodes keep instances that point into the glyph atlas. Once the
    // cache has evicted glyphs (between frames, or while this paint made
    // room), their rects may hold other glyphs: everything repaints and looks
    // its glyphs up again. Glyphs looked up in this frame are never evicted
    // under it, so one repaint is enough.
    // Glyphs the raster budget deferred were drawn empty: everything repaints
    // with this frame's budget (only while a backlog lasts).
    if (cache.stats().evictions != evictions_seen_ || last_frame_deferred) {
        tree_.mark_paint_subtree(0);
    }
    evictions_seen_ = cache.stats().evictions;
    const std::uint64_t deferred_before = cache.stats().deferred;
    auto changed = paint_.run(tree_, fonts_, list, cache);
    std::uint32_t paint_calls = paint_.stats.paint_calls;
    std::uint32_t missing = paint_.stats.glyphs_missing;
    std::uint32_t translated = paint_.stats.translated, recoloured = paint_.stats.recoloured;
    if (changed && cache.stats().evictions != evictions_seen_) {
        tree_.mark_paint_subtree(0);
        changed = paint_.run(tree_, fonts_, list, cache);
        paint_calls += paint_.stats.paint_calls;
        missing = paint_.stats.glyphs_missing;  // the repaint's: it painted everything again
        translated += paint_.stats.translated;
        recoloured += paint_.stats.recoloured;
        if (changed) *changed = true;
    }
    evictions_seen_ = cache.stats().evictions;
    stats_.glyphs_deferred =
        static_cast<std::uint32_t>(std::min<std::uint64_t>(cache.stats().deferred - deferred_before, UINT32_MAX));
    stats_.paint_calls = paint_calls;
    stats_.glyphs_missing = missing;
    stats_.translated = translated;
    stats_.recoloured = recoloured;
    stats_.instances_updated = paint_.stats.instances_updated;
    stats_.rebuilt = paint_.stats.rebuilt;
    return changed;
}

}  // namespace lucid::ui

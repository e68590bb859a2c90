#include <lucid/widgets/selection_highlight.hpp>

namespace lucid::widgets {

std::optional<std::size_t> cluster_under(const TextLayout& layout, double x, double y) {
    const auto hit = hit_test(layout, x, y);
    if (!hit) return std::nullopt;
    if (layout.lines.empty()) return hit->index;
    const CaretRect at = caret_rect(layout, *hit);
    if (at.x > x && hit->index > layout.lines[at.line].begin) return caret_left(layout, *hit).index;
    return hit->index;
}

void SelectionHighlight::show(std::span<const TextRect> rects, float dx, float dy, Rgba8 color, double visible_top,
                              double visible_bottom) {
    color_ = color;
    std::size_t used = 0;
    for (const TextRect& r : rects) {
        if (r.y + r.height <= visible_top || r.y >= visible_bottom) continue;
        if (used == nodes_.size()) {
            auto node = tree_.create();
            if (!node) break;  // only billions of live nodes make this fail: show fewer rects
            (void)tree_.set_hit_testable(*node, false);  // the text's owner takes the pointer
            (void)tree_.insert_child(parent_, nodes_.size(), *node);
            nodes_.push_back(*node);
        }
        const ui::NodeId n = nodes_[used++];
        (void)tree_.set_anchor(n, ui::Anchor::top_left, dx + static_cast<float>(r.x), dy + static_cast<float>(r.y));
        (void)tree_.set_width(n, ui::Size::px(static_cast<float>(r.width)));
        (void)tree_.set_height(n, ui::Size::px(static_cast<float>(r.height)));
        (void)tree_.set_fill(n, color);
        (void)tree_.set_visible(n, true);
    }
    for (std::size_t k = used; k < nodes_.size(); ++k) (void)tree_.set_visible(nodes_[k], false);
    shown_ = used;
}

}  // namespace lucid::widgets

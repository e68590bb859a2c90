// Nodes paint through a scratch DrawList so that the DrawList's own rules
// (scaling, validation, glyph placement) apply unchanged, then keep a copy.
#include "ui/paint.hpp"

namespace lucid::ui {
namespace {
constexpr std::uint32_t none = Node::no_node;
}

Status PaintPass::paint_node(Node& n, double x, double y, FontFallback* fonts, GlyphCache& cache) {
    scratch_.clear();
    const BoxStyle& b = n.box;
    if (b.fill.a > 0 || (b.border_width > 0 && b.border.a > 0)) {
        const RectStyle style{b.fill, b.radii, b.border_width, b.border};
        if (auto ok = scratch_.add_rect(x, y, n.rect.width, n.rect.height, style); !ok) return ok;
    }
    if (!n.text.empty()) {
        if (!fonts) return make_error(ErrorCode::invalid_argument, "paint: a node has text but no fonts were given");
        TextStyle style;
        style.color = b.text_color;
        const double tx = x + n.layout.padding.left, ty = y + n.layout.padding.top;
        if (auto ok = scratch_.add_text_layout(cache, *fonts, n.layout.font_size, n.text_layout, tx, ty, style); !ok) {
            return ok;
        }
    }
    const auto emitted = scratch_.layer_instances(Layer::content);
    if (emitted.size() != n.instances.size()) counts_changed_ = true;
    n.instances.assign(emitted.begin(), emitted.end());  // keeps capacity
    ++n.paint_count;
    ++stats.paint_calls;
    return Ok{};
}

Status PaintPass::paint_tree(NodeTree& tree, std::uint32_t i, double px, double py, FontFallback* fonts,
                             GlyphCache& cache) {
    Node& n = tree.nodes()[i];
    const double x = px + n.rect.x, y = py + n.rect.y;  // composed in double
    if (n.needs_paint) {
        if (auto ok = paint_node(n, x, y, fonts, cache); !ok) return ok;
        n.needs_paint = false;
        repainted_.push_back(i);
    }
    for (std::uint32_t c = tree.nodes()[i].first_child; c != none; c = tree.nodes()[c].next) {
        if (auto ok = paint_tree(tree, c, x, y, fonts, cache); !ok) return ok;
    }
    return Ok{};
}

void PaintPass::emit(NodeTree& tree, std::uint32_t i, DrawList& list) {
    Node& n = tree.nodes()[i];
    n.first_instance = list.layer_instances(Layer::content).size();
    // DrawList appends only through its add_* calls: reserve slots with empty
    // rects, then overwrite them with the cached instances.
    for (std::size_t k = 0; k < n.instances.size(); ++k) {
        (void)list.add_rect(0, 0, 0, 0, Rgba8{0, 0, 0, 0});
        list.set_instance(Layer::content, n.first_instance + k, n.instances[k]);
    }
    for (std::uint32_t c = n.first_child; c != none; c = tree.nodes()[c].next) emit(tree, c, list);
}

Result<bool> PaintPass::run(NodeTree& tree, FontFallback* fonts, DrawList& list, GlyphCache& cache) {
    stats = {};
    const bool same_list = list.id() == list_id_ && list.scale() == list_scale_ &&
                           list.layer_instances(Layer::content).size() == list_size_;
    if (same_list && !tree.needs_paint()) return false;
    if (list.scale() != list_scale_) tree.mark_paint_subtree(0);  // glyphs depend on the scale
    scratch_.set_scale(list.scale(), false);
    repainted_.clear();
    counts_changed_ = false;
    const bool structure_changed = tree.structure_changed();
    if (auto ok = paint_tree(tree, 0, tree.origin_x(), tree.origin_y(), fonts, cache); !ok) return ok.error();
    tree.clear_paint_flags();

    if (same_list && !structure_changed && !counts_changed_) {
        for (std::uint32_t i : repainted_) {
            const Node& n = tree.nodes()[i];
            for (std::size_t k = 0; k < n.instances.size(); ++k) {
                list.set_instance(Layer::content, n.first_instance + k, n.instances[k]);
            }
            stats.instances_updated += static_cast<std::uint32_t>(n.instances.size());
        }
        return !repainted_.empty();
    }
    const Layer previous = list.layer();
    list.clear();  // the UI owns the list's content
    list.set_layer(Layer::content);
    emit(tree, 0, list);
    list.set_layer(previous);
    list_id_ = list.id();
    list_scale_ = list.scale();
    list_size_ = list.layer_instances(Layer::content).size();
    stats.rebuilt = true;
    return true;
}

}  // namespace lucid::ui

// Nodes paint through a scratch DrawList so that the DrawList's own rules
// (scaling, validation, glyph placement) apply unchanged, then keep a copy.
#include <lucid/ui/paint.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include <lucid/text/glyph_placement.hpp>
#include <lucid/text/glyph_raster.hpp>

namespace lucid::ui {
namespace {
constexpr std::uint32_t none = Node::no_node;

// DrawList culls glyphs whose place is past 2^24 px (its float grid). A glyph
// that made no instance this close to that limit may have been culled rather
// than blank, and could reappear once moved: such a node repaints on a move.
constexpr double grid_limit = 1 << 24;
constexpr double cull_margin = 1 << 20;  // far larger than any glyph bitmap's offset
bool on_grid(double v) { return std::fabs(v) < grid_limit; }
bool near_cull(double v) { return !(std::fabs(v) < grid_limit - cull_margin); }

TextStyle text_style(const Node& n) {
    TextStyle style;
    style.color = n.box.text_color;
    style.coverage_adjust = n.box.coverage_adjust;
    style.quality = n.box.text_quality;
    style.outline = n.box.text_outline;
    style.shadow = n.box.text_shadow;
    return style;
}

// Where a pass draws relative to the glyph's pen and baseline, as
// DrawList::glyph_passes offsets it (target px; rows stay whole).
std::pair<double, double> pass_offset(const TextStyle& style, std::uint8_t pass, float scale) {
    if (pass == 2) return {0.0, 0.0};
    const TextHalo& halo = pass == 0 ? style.shadow : style.outline;
    return {static_cast<double>(halo.offset_x) * scale, std::round(static_cast<double>(halo.offset_y) * scale)};
}

std::uint32_t with_opacity(std::uint32_t rgba, float opacity) {
    const auto alpha = static_cast<std::uint32_t>(std::lround(static_cast<float>(rgba >> 24) * opacity));
    return (rgba & 0x00ffffffu) | (std::min(alpha, 255u) << 24);
}
}  // namespace

Status PaintPass::paint_box(const Node& n, double x, double y) {
    const BoxStyle& b = n.box;
    if (b.has_shadow) {
        ShadowStyle shadow = b.shadow;
        shadow.radii = b.radii;
        if (auto ok = scratch_.add_shadow(x, y, n.rect.width, n.rect.height, shadow); !ok) return ok;
    }
    if (b.fill.a > 0 || (b.border_width > 0 && b.border.a > 0)) {
        const RectStyle style{b.fill, b.radii, b.border_width, b.border};
        if (auto ok = scratch_.add_rect(x, y, n.rect.width, n.rect.height, style); !ok) return ok;
    }
    const Edges pad = n.layout.padding;
    if (b.has_image) {
        const double w = std::max(0.0f, n.rect.width - pad.left - pad.right);
        const double h = std::max(0.0f, n.rect.height - pad.top - pad.bottom);
        if (auto ok = scratch_.add_image(x + pad.left, y + pad.top, w, h, b.image, b.image_tint); !ok) return ok;
    }
    return Ok{};
}

Status PaintPass::paint_node(Node& n, double x, double y, std::span<FontFallback* const> fonts, GlyphCache& cache) {
    scratch_.clear();
    if (auto ok = paint_box(n, x, y); !ok) return ok;
    n.first_glyph_instance = static_cast<std::uint32_t>(scratch_.layer_instances(Layer::content).size());
    n.glyph_sources.clear();
    n.translatable = true;
    bool regroup = false;
    for (std::size_t p = 0; p < text_passes; ++p) {
        pass_instances_[p].clear();
        pass_sources_[p].clear();
    }
    if (!n.text.empty()) {
        const std::uint8_t role = n.layout.text.font;
        FontFallback* chain = role < fonts.size() ? fonts[role] : nullptr;
        if (!chain) return make_error(ErrorCode::invalid_argument, "paint: a node has text in a font role without fonts");
        const TextStyle style = text_style(n);
        const Edges pad = n.layout.padding;
        const double ox = x + pad.left, oy = y + pad.top;
        const float scale = scratch_.scale();
        // Through the DrawList's own placement, which says which layout
        // glyph each instance comes from (blank glyphs make none). A glyph
        // with halos makes up to three instances; they are regrouped by pass
        // below, all shadows, then outlines, then glyphs, as DrawList orders
        // a whole text. The style is checked once.
        auto run = scratch_.begin_text(n.layout.font_size, style);
        if (!run) return run.error();
        // On stacked stripes a glyph's x phase and row come from its
        // baseline and pen in ways translate_node does not redo: repainted.
        if (scratch_.stacks_text(style)) n.translatable = false;
        // One pass (no halos): the instances come in their final order.
        const bool one_pass = scratch_.pass_count(*run) == 1;
        regroup = !one_pass;
        placed_.clear();
        std::size_t left_out = 0;
        if (auto ok = scratch_.add_text_glyphs(cache, *chain, *run, n.text_layout.glyphs, ox, oy, placed_, left_out);
            !ok) {
            // A full atlas leaves those glyphs out; the rest of the text
            // and of the UI is still drawn (the frame is not lost).
            if (ok.error().code != ErrorCode::atlas_full) return ok;
        }
        stats.glyphs_missing += static_cast<std::uint32_t>(left_out);
        const auto emitted = scratch_.layer_instances(Layer::content).subspan(n.first_glyph_instance);
        std::size_t k = 0;  // placed_[k] is emitted[k]
        for (std::size_t j = 0; j < n.text_layout.glyphs.size(); ++j) {
            const std::size_t begin = k;
            while (k < placed_.size() && placed_[k].glyph == j) ++k;
            if (k == begin) {
                // As DrawList places it: a glyph culled near the float
                // grid's limit could reappear once moved.
                const TextGlyph& g = n.text_layout.glyphs[j];
                const double baseline = std::floor((oy + g.y) * scale + 0.5);
                const GlyphPlacement at = place_glyph((ox + g.x) * scale, 0, style.subpixel_positioning);
                if (near_cull(at.pixel_x) || near_cull(baseline)) n.translatable = false;
                continue;
            }
            for (std::size_t e = begin; e < k; ++e) {
                const DrawList::PlacedInstance& p = placed_[e].at;
                const GlyphSource source{static_cast<std::uint32_t>(j), p.left, p.top, p.variant, p.pass};
                if (one_pass) {
                    n.glyph_sources.push_back(source);
                } else {
                    pass_instances_[p.pass].push_back(emitted[e]);
                    pass_sources_[p.pass].push_back(source);
                }
            }
            // A halo's instance can be culled where its glyph is not.
            if (k - begin != scratch_.pass_count(*run)) n.translatable = false;
        }
    }
    const auto emitted = scratch_.layer_instances(Layer::content);
    if (emitted.size() > n.slots) counts_changed_ = true;  // outgrew its reserved range
    if (!regroup) {
        n.instances.assign(emitted.begin(), emitted.end());  // in order already; keeps capacity
    } else {  // regrouped: all shadows, then outlines, then glyphs
        n.instances.assign(emitted.begin(), emitted.begin() + n.first_glyph_instance);
        for (std::size_t p = 0; p < text_passes; ++p) {
            n.instances.insert(n.instances.end(), pass_instances_[p].begin(), pass_instances_[p].end());
            n.glyph_sources.insert(n.glyph_sources.end(), pass_sources_[p].begin(), pass_sources_[p].end());
        }
    }
    ++n.paint_count;
    ++stats.paint_calls;
    return Ok{};
}

Status PaintPass::translate_node(Node& n, double x, double y, std::span<FontFallback* const> fonts,
                                 GlyphCache& cache) {
    const bool consistent = n.first_glyph_instance + n.glyph_sources.size() == n.instances.size();
    if (!n.translatable || !consistent) return paint_node(n, x, y, fonts, cache);
    scratch_.clear();
    // A box that cannot be drawn at the new place fails as painting it would.
    if (auto ok = paint_box(n, x, y); !ok) return ok;
    const auto box = scratch_.layer_instances(Layer::content);
    if (box.size() != n.first_glyph_instance) return paint_node(n, x, y, fonts, cache);
    std::copy(box.begin(), box.end(), n.instances.begin());
    if (!n.glyph_sources.empty()) {
        const TextStyle style = text_style(n);
        const Edges pad = n.layout.padding;
        const double ox = x + pad.left, oy = y + pad.top;
        const float scale = scratch_.scale();
        for (std::size_t k = 0; k < n.glyph_sources.size(); ++k) {
            const GlyphSource& src = n.glyph_sources[k];
            const TextGlyph& g = n.text_layout.glyphs[src.glyph];
            const auto [dx, dy] = pass_offset(style, src.pass, scale);
            const double baseline = std::floor((oy + g.y) * scale + 0.5) + dy;
            const GlyphPlacement at = place_glyph((ox + g.x) * scale + dx, 0, style.subpixel_positioning);
            const PenRaster pen = pen_raster(at, style, src.pass == 2);
            const SplitShift& split = pen.split;
            const double pixel_x = pen.pixel_x + src.left, top = baseline + src.top;
            // Another raster, or culled where a fresh paint would cull it: paint.
            if (split.variant.index != src.variant || !on_grid(at.pixel_x) || !on_grid(pixel_x) || !on_grid(top)) {
                return paint_node(n, x, y, fonts, cache);
            }
            Instance& inst = n.instances[n.first_glyph_instance + k];
            inst.x = static_cast<float>(pixel_x);
            inst.y = static_cast<float>(top);
            inst.param0 = split.remainder;
        }
    }
    ++n.translate_count;
    ++stats.translated;
    return Ok{};
}

Status PaintPass::paint_tree(NodeTree& tree, std::uint32_t i, const Frame& parent, std::span<FontFallback* const> fonts,
                             GlyphCache& cache) {
    Node& n = tree.nodes()[i];
    if (!n.layout.visible) return Ok{};
    // Nothing here or below repaints: positions and clips recorded last
    // time still hold (anything that moves a node marks its subtree).
    if (!n.subtree_needs_paint && !parent.revisit) return Ok{};
    Frame f = parent;
    if (n.needs_reposition) f.revisit = true;  // everything below moved or faded with it
    if (n.box.own_layer && i != 0) {  // above its ancestors, not clipped by them
        f.layer = n.box.layer;
        f.x0 = f.y0 = -unbounded;
        f.x1 = f.y1 = unbounded;
    }
    // Composed in double.
    const double x = parent.x + n.rect.x + n.translate_x, y = parent.y + n.rect.y + n.translate_y;
    const float opacity = parent.opacity * n.opacity;
    const std::uint32_t occlusion = n.occlusion != 0 ? n.occlusion : parent.occlusion;
    const bool moved = x != n.abs_x || y != n.abs_y;
    const bool faded = opacity != n.effective_opacity || occlusion != n.effective_occlusion;
    n.abs_x = x;
    n.abs_y = y;
    n.clip_x0 = f.x0; n.clip_y0 = f.y0; n.clip_x1 = f.x1; n.clip_y1 = f.y1;
    n.effective_layer = f.layer;
    n.effective_opacity = opacity;
    n.effective_occlusion = occlusion;
    f.opacity = opacity;
    f.occlusion = occlusion;
    if (n.needs_paint || moved) {
        auto ok = n.needs_paint ? paint_node(n, x, y, fonts, cache) : translate_node(n, x, y, fonts, cache);
        if (!ok) return ok;
        n.needs_paint = false;
        repainted_.push_back(i);
        if (n.box.clip_children) {
            clip_moved_ = true;  // its clip rect may have moved or resized
            f.revisit = true;    // and with it the clip its descendants are hit under
        }
    } else if (faded) {
        repainted_.push_back(i);  // the same instances, written with another alpha
        ++stats.recoloured;
    }
    if (n.box.clip_children) {
        f.x0 = std::max(f.x0, x);
        f.y0 = std::max(f.y0, y);
        f.x1 = std::min(f.x1, x + n.rect.width);
        f.y1 = std::min(f.y1, y + n.rect.height);
    }
    f.x = x - n.box.scroll_x;
    f.y = y - n.box.scroll_y;
    for (std::uint32_t c = tree.nodes()[i].first_child; c != none; c = tree.nodes()[c].next) {
        if (auto ok = paint_tree(tree, c, f, fonts, cache); !ok) return ok;
    }
    tree.nodes()[i].subtree_needs_paint = false;  // only once all of it painted: a failure is tried again
    tree.nodes()[i].needs_reposition = false;
    return Ok{};
}

std::uint32_t PaintPass::reserved_slots(const Node& n) {
    const auto count = static_cast<std::uint32_t>(n.instances.size());
    // Text changes length as people edit it; a little room lets most edits
    // update in place instead of rebuilding the list (empty slots are
    // zero-sized rects, which rasterize nothing).
    return n.text.empty() ? count : count + count / 8 + 2;
}

void PaintPass::fill_slots(const Node& n, std::span<Instance> slots) {
    const std::size_t painted = std::min<std::size_t>(n.instances.size(), slots.size());
    std::copy_n(n.instances.begin(), painted, slots.begin());
    std::fill(slots.begin() + static_cast<std::ptrdiff_t>(painted), slots.end(), Instance{});  // room to grow
    patch_slots(n, slots);
}

void PaintPass::patch_slots(const Node& n, std::span<Instance> slots) {
    const float opacity = n.effective_opacity;
    for (Instance& instance : slots) {
        instance.clip = n.clip_index;
        instance.occlusion = n.effective_occlusion;
        if (opacity != 1) {
            instance.color = with_opacity(instance.color, opacity);
            instance.color2 = with_opacity(instance.color2, opacity);
        }
    }
}

Status PaintPass::emit(NodeTree& tree, std::uint32_t i, DrawList& list, bool layer_root) {
    Node& n = tree.nodes()[i];
    if (!n.layout.visible) return Ok{};
    if (n.box.own_layer && !layer_root && i != 0) {
        deferred_.push_back(i);  // drawn after everything beneath it, with no clip
        return Ok{};
    }
    const std::uint16_t clip = clip_stack_.empty() ? 0 : clip_stack_.back();
    n.clip_index = clip;
    const Layer layer = n.effective_layer;
    list.set_layer(layer);
    n.first_instance = list.layer_instances(layer).size();
    n.slots = reserved_slots(n);
    patch_slots(n, list.append_slots(n.instances, n.slots));
    n.own_clip_index = 0;
    if (n.box.clip_children) {
        if (auto ok = list.push_clip(n.abs_x, n.abs_y, n.rect.width, n.rect.height, n.box.radii); !ok) return ok;
        n.own_clip_index = static_cast<std::uint16_t>(list.clips().size() - 1);
        clip_stack_.push_back(n.own_clip_index);
    }
    for (std::uint32_t c = n.first_child; c != none; c = tree.nodes()[c].next) {
        if (auto ok = emit(tree, c, list, false); !ok) return ok;
    }
    if (n.box.clip_children) {
        list.pop_clip();
        clip_stack_.pop_back();
    }
    return Ok{};
}

bool PaintPass::move_clips(NodeTree& tree, DrawList& list) {
    for (std::uint32_t i : repainted_) {
        const Node& n = tree.nodes()[i];
        if (!n.box.clip_children) continue;
        if (n.own_clip_index == 0) return false;  // not clipping at the last emit: rebuild
        // A box that cannot clip fails in the rebuild, as it would have there.
        if (!list.set_clip(n.own_clip_index, n.abs_x, n.abs_y, n.rect.width, n.rect.height, n.box.radii)) return false;
    }
    return true;
}

Status PaintPass::rebuild(NodeTree& tree, DrawList& list) {
    const Layer previous = list.layer();
    list.clear();  // the UI owns the list's content
    clip_stack_.clear();
    deferred_.clear();
    Status result = emit(tree, 0, list, true);
    // Layer roots in tree order; a popup inside a popup is deferred again.
    for (std::size_t k = 0; result && k < deferred_.size(); ++k) {
        clip_stack_.clear();
        result = emit(tree, deferred_[k], list, true);
    }
    list.set_layer(previous);
    list_size_ = list.size();
    return result;
}

Result<bool> PaintPass::run(NodeTree& tree, std::span<FontFallback* const> fonts, DrawList& list, GlyphCache& cache) {
    stats = {};
    const bool same_scale = list.scale() == list_scale_ && list.snaps_rects() == list_snap_ &&
                            list.text_target() == list_target_;
    const bool same_list = list.id() == list_id_ && same_scale && list.size() == list_size_;
    if (same_list && !tree.needs_paint()) return false;
    // Glyphs and snapped edges depend on the scale, glyphs on the text target.
    if (!same_scale) tree.mark_paint_subtree(0);
    scratch_.set_scale(list.scale(), list.snaps_rects());
    scratch_.set_text_target(list.text_target());
    repainted_.clear();
    counts_changed_ = false;
    clip_moved_ = false;
    const bool structure_changed = tree.structure_changed();
    const Frame root{tree.origin_x(), tree.origin_y(), -unbounded, -unbounded, unbounded, unbounded, Layer::content};
    if (auto ok = paint_tree(tree, 0, root, fonts, cache); !ok) return ok.error();
    tree.clear_paint_flags();

    // The same nodes in the same slots: rewrite what was repainted in place,
    // and move the clips of clipping boxes that moved or resized.
    if (same_list && !structure_changed && !counts_changed_ && (!clip_moved_ || move_clips(tree, list))) {
        for (std::uint32_t i : repainted_) {
            const Node& n = tree.nodes()[i];
            fill_slots(n, list.rewrite_slots(n.effective_layer, n.first_instance, n.slots));
            stats.instances_updated += n.slots;
        }
        return !repainted_.empty();
    }
    list_id_ = list.id();
    list_scale_ = list.scale();
    list_snap_ = list.snaps_rects();
    list_target_ = list.text_target();
    if (auto ok = rebuild(tree, list); !ok) {
        list_id_ = 0;  // half-built: rebuild on the next run
        return ok.error();
    }
    stats.rebuilt = true;
    return true;
}

}  // namespace lucid::ui

// The whole algorithm is perform(): measure children loose, decide the main
// size, flex each line, decide the cross size, stretch, place, then anchors.
// Axes are written as main/cross so rows and columns share one path.
#include <lucid/ui/layout.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace lucid::ui {
namespace {

constexpr std::uint32_t none = Node::no_node;
constexpr float nan = std::numeric_limits<float>::quiet_NaN();

using Line = LayoutLine;

float clampf(float v, float lo, float hi) { return std::max(lo, std::min(v, hi)); }

// Laid out along the main axis with its siblings (not anchored, not hidden).
bool in_flow(const Node& n) { return n.layout.anchor == Anchor::none && n.layout.visible; }

// Fixed or percent: known before the children; NaN for fit.
float definite(Size s, float percent_base) {
    if (s.mode == SizeMode::fixed) return s.value;
    if (s.mode == SizeMode::percent && std::isfinite(percent_base)) return percent_base * s.value / 100.0f;
    return nan;
}

// The constraints as a node reads them: a percent base matters only to a
// node sized in percent, so a parent whose content box became known (a
// grow child laid out loose, then at its share) does not relayout children
// that never look at it.
Constraints read_by(const LayoutStyle& s, Constraints c) {
    if (s.width.mode != SizeMode::percent) c.percent_width = unbounded;
    if (s.height.mode != SizeMode::percent) c.percent_height = unbounded;
    return c;
}

class Layouter {
public:
    Layouter(NodeTree& tree, std::span<FontFallback* const> fonts, LayoutStats& stats, std::vector<Line>& lines,
             LayoutTouches& touches)
        : tree_(tree), fonts_(fonts), stats_(stats), lines_(lines), touches_(touches) {
        touches_.begin(tree.nodes().size());
    }

    // A parent measures some children loose and then at their final size,
    // so a box may change during the pass and end where it was: what needs
    // paint is decided once the pass is over, from where each box began.
    void mark_what_changed() {
        for (const LayoutTouches::Touch& t : touches_.list) {
            const NodeRect now = node(t.node).rect;
            // A move alone is a reposition: paint translates the instances
            // of the node and of all below it (PaintPass::translate_node)
            // and repaints only what cannot be moved as it is.
            if (now.x != t.before.x || now.y != t.before.y) tree_.mark_reposition(t.node);
            if (now.width != t.before.width || now.height != t.before.height) tree_.mark_paint(t.node);
        }
    }

    // Runs perform() unless the node is clean and asked the same as last time.
    Status layout_node(std::uint32_t i, const Constraints& asked) {
        Node& n = node(i);
        const Constraints c = read_by(n.layout, asked);
        if (!n.needs_layout && n.has_constraints && n.constraints == c) return Ok{};
        n.constraints = c;
        n.has_constraints = true;
        touches_.remember(i, n.rect);
        if (auto ok = perform(i, c); !ok) return ok;
        Node& m = node(i);
        m.needs_layout = false;
        if (!m.text.empty()) tree_.mark_paint(i);  // its lines may differ at the same size
        return Ok{};
    }

private:
    Node& node(std::uint32_t i) { return tree_.nodes()[i]; }  // re-fetched: never held across calls

    void place(std::uint32_t i, float x, float y) {
        Node& n = node(i);
        if (n.rect.x == x && n.rect.y == y) return;
        touches_.remember(i, n.rect);
        n.rect.x = x;
        n.rect.y = y;
    }

    Status perform(std::uint32_t i, const Constraints& c) {
        ++node(i).layout_count;
        ++stats_.layout_calls;
        const LayoutStyle s = node(i).layout;  // a copy: no reference into the node vector is held
        const bool row = s.direction == Direction::row;
        auto clamp_w = [&](float v) { return clampf(clampf(v, s.min_width, s.max_width), c.min_width, c.max_width); };
        auto clamp_h = [&](float v) {
            return clampf(clampf(v, s.min_height, s.max_height), c.min_height, c.max_height);
        };

        // 1. Own sizes that do not depend on the content.
        float w = c.min_width == c.max_width ? c.min_width : definite(s.width, c.percent_width);
        float h = c.min_height == c.max_height ? c.min_height : definite(s.height, c.percent_height);
        if (!std::isnan(w)) w = clamp_w(w);
        if (!std::isnan(h)) h = clamp_h(h);
        const float pad_w = s.padding.left + s.padding.right, pad_h = s.padding.top + s.padding.bottom;
        const float avail_w = std::max(0.0f, (std::isnan(w) ? std::min(c.max_width, s.max_width) : w) - pad_w);
        const float avail_h = std::max(0.0f, (std::isnan(h) ? std::min(c.max_height, s.max_height) : h) - pad_h);

        // 2. Text.
        float text_w = 0, text_h = 0;
        if (!node(i).text.empty()) {
            FontFallback* fonts = s.text.font < fonts_.size() ? fonts_[s.text.font] : nullptr;
            if (!fonts) {
                return make_error(ErrorCode::invalid_argument, "layout: a node has text in font role " +
                                                                   std::to_string(s.text.font) +
                                                                   ", for which no fonts were given");
            }
            TextLayoutOptions options;
            if (std::isfinite(avail_w)) options.max_width = avail_w;
            options.wrap = s.text.wrap;
            options.align = s.text.align;
            options.max_lines = s.text.max_lines;
            options.ellipsis = s.text.ellipsis;
            Node& n = node(i);
            const Node::TextLayoutInputs inputs{fonts, s.font_size, options};
            if (n.text_layout_inputs != inputs) {
                n.text_layout_inputs = {};  // until it succeeds
                if (auto ok = layout_text(n.text_layout, *fonts, n.text, s.font_size, options); !ok) return ok;
                n.text_layout_inputs = inputs;
                ++stats_.text_layouts;
            }
            text_w = static_cast<float>(n.text_layout.width);
            text_h = static_cast<float>(n.text_layout.height);
        }

        // 3. Measure in-flow children loose and break them into lines.
        const float avail_main = row ? avail_w : avail_h, avail_cross = row ? avail_h : avail_w;
        Constraints loose;
        loose.percent_width = std::isnan(w) ? unbounded : std::max(0.0f, w - pad_w);
        loose.percent_height = std::isnan(h) ? unbounded : std::max(0.0f, h - pad_h);
        const std::size_t lines_begin = lines_.size();
        for (std::uint32_t k = node(i).first_child; k != none; k = node(k).next) {
            if (!in_flow(node(k))) continue;
            const Edges m = node(k).layout.margin;
            const float m_main = row ? m.left + m.right : m.top + m.bottom;
            const float m_cross = row ? m.top + m.bottom : m.left + m.right;
            Constraints cc = loose;
            const float main_max = s.wrap ? std::max(0.0f, avail_main - m_main) : unbounded;
            const float cross_max = std::max(0.0f, avail_cross - m_cross);
            (row ? cc.max_width : cc.max_height) = main_max;
            (row ? cc.max_height : cc.max_width) = cross_max;
            if (auto ok = layout_node(k, cc); !ok) return ok;
            const float basis = (row ? node(k).rect.width : node(k).rect.height) + m_main;
            const bool new_line = lines_.size() == lines_begin ||
                                  (s.wrap && lines_.back().count > 0 && lines_.back().used + s.gap + basis > avail_main);
            if (new_line) lines_.push_back(Line{k, k, 0, 0, 0});  // storage kept across passes
            Line& line = lines_.back();
            line.used += (line.count > 0 ? s.gap : 0) + basis;
            line.last = k;
            ++line.count;
        }
        const std::size_t lines_end = lines_.size();

        // 4. Main size.
        float max_used = 0;
        for (std::size_t l = lines_begin; l < lines_end; ++l) max_used = std::max(max_used, lines_[l].used);
        if (row) {
            if (std::isnan(w)) w = clamp_w(std::max(text_w, max_used) + pad_w);
        } else if (std::isnan(h)) {
            h = clamp_h(std::max(text_h, max_used) + pad_h);
        }
        const float inner_main = std::max(0.0f, row ? w - pad_w : h - pad_h);

        // 5. Flex each line: grow into leftover space, shrink out of overflow.
        for (std::size_t l = lines_begin; l < lines_end; ++l) {
            const float free = inner_main - lines_[l].used;
            float grow_sum = 0, shrink_sum = 0;
            for (std::uint32_t k = lines_[l].first;; k = node(k).next) {
                const Node& ch = node(k);
                if (in_flow(ch)) {
                    grow_sum += ch.layout.grow;
                    shrink_sum += ch.layout.shrink * (row ? ch.rect.width : ch.rect.height);
                }
                if (k == lines_[l].last) break;
            }
            float cross = 0;
            for (std::uint32_t k = lines_[l].first;; k = node(k).next) {
                if (in_flow(node(k))) {
                    const LayoutStyle cs = node(k).layout;
                    const float size = row ? node(k).rect.width : node(k).rect.height;
                    float target = size;
                    if (free > 0 && grow_sum > 0) target = size + free * cs.grow / grow_sum;
                    if (free < 0 && shrink_sum > 0) target = size + free * cs.shrink * size / shrink_sum;
                    target = row ? clampf(target, cs.min_width, cs.max_width)
                                 : clampf(target, cs.min_height, cs.max_height);
                    if (target != size) {
                        Constraints cc = node(k).constraints;
                        (row ? cc.min_width : cc.min_height) = target;
                        (row ? cc.max_width : cc.max_height) = target;
                        if (auto ok = layout_node(k, cc); !ok) return ok;
                    }
                    const Edges m = cs.margin;
                    cross = std::max(cross, (row ? node(k).rect.height + m.top + m.bottom
                                                 : node(k).rect.width + m.left + m.right));
                }
                if (k == lines_[l].last) break;
            }
            lines_[l].cross = cross;
        }

        // 6. Cross size.
        float content_cross = 0;
        for (std::size_t l = lines_begin; l < lines_end; ++l) {
            content_cross += (l > lines_begin ? s.gap : 0) + lines_[l].cross;
        }
        if (row) {
            if (std::isnan(h)) h = clamp_h(std::max(text_h, content_cross) + pad_h);
        } else if (std::isnan(w)) {
            w = clamp_w(std::max(text_w, content_cross) + pad_w);
        }
        const float inner_cross = std::max(0.0f, row ? h - pad_h : w - pad_w);
        if (lines_end - lines_begin == 1 && !s.wrap) lines_[lines_begin].cross = inner_cross;

        // 7. Stretch, then 8. place line by line.
        float line_top = row ? s.padding.top : s.padding.left;
        for (std::size_t l = lines_begin; l < lines_end; ++l) {
            const Line line = lines_[l];
            // Main-axis sizes are final now; the extra space sets the alignment.
            float used = s.gap * static_cast<float>(line.count - 1);
            for (std::uint32_t k = line.first;; k = node(k).next) {
                const Node& ch = node(k);
                if (in_flow(ch)) {
                    const Edges m = ch.layout.margin;
                    used += row ? ch.rect.width + m.left + m.right : ch.rect.height + m.top + m.bottom;
                }
                if (k == line.last) break;
            }
            const float extra = inner_main - used;
            float pen = row ? s.padding.left : s.padding.top;
            float between = s.gap;
            switch (s.main_align) {
                case MainAlign::start: break;
                case MainAlign::center: pen += extra / 2; break;
                case MainAlign::end: pen += extra; break;
                case MainAlign::space_between:
                    if (line.count > 1 && extra > 0) between += extra / static_cast<float>(line.count - 1);
                    break;
            }
            for (std::uint32_t k = line.first;; k = node(k).next) {
                if (in_flow(node(k))) {
                    const LayoutStyle cs = node(k).layout;
                    const Edges m = cs.margin;
                    const float m_cross = row ? m.top + m.bottom : m.left + m.right;
                    const Size cross_size = row ? cs.height : cs.width;
                    if (s.cross_align == CrossAlign::stretch && cross_size.mode == SizeMode::fit) {
                        const float target = row ? clampf(line.cross - m_cross, cs.min_height, cs.max_height)
                                                 : clampf(line.cross - m_cross, cs.min_width, cs.max_width);
                        if (target != (row ? node(k).rect.height : node(k).rect.width)) {
                            Constraints cc = node(k).constraints;
                            const float main_now = row ? node(k).rect.width : node(k).rect.height;
                            (row ? cc.min_width : cc.min_height) = main_now;
                            (row ? cc.max_width : cc.max_height) = main_now;
                            (row ? cc.min_height : cc.min_width) = target;
                            (row ? cc.max_height : cc.max_width) = target;
                            if (auto ok = layout_node(k, cc); !ok) return ok;
                        }
                    }
                    const float child_main = row ? node(k).rect.width : node(k).rect.height;
                    const float child_cross = row ? node(k).rect.height : node(k).rect.width;
                    const float slack = line.cross - m_cross - child_cross;
                    float off = 0;
                    if (s.cross_align == CrossAlign::center) off = slack / 2;
                    if (s.cross_align == CrossAlign::end) off = slack;
                    const float main_pos = pen + (row ? m.left : m.top);
                    const float cross_pos = line_top + off + (row ? m.top : m.left);
                    if (row) place(k, main_pos, cross_pos);
                    else place(k, cross_pos, main_pos);
                    pen = main_pos + child_main + (row ? m.right : m.bottom) + between;
                }
                if (k == line.last) break;
            }
            line_top += line.cross + s.gap;
        }
        lines_.resize(lines_begin);

        // 9. Anchored children, within this node's final box.
        Constraints anchored;
        anchored.max_width = w;
        anchored.max_height = h;
        anchored.percent_width = std::max(0.0f, w - pad_w);
        anchored.percent_height = std::max(0.0f, h - pad_h);
        for (std::uint32_t k = node(i).first_child; k != none; k = node(k).next) {
            const LayoutStyle cs = node(k).layout;
            if (cs.anchor == Anchor::none || !cs.visible) continue;
            // A popup (own layer) is not bounded by the box it hangs from.
            Constraints cc = anchored;
            if (node(k).box.own_layer) cc.max_width = cc.max_height = unbounded;
            if (auto ok = layout_node(k, cc); !ok) return ok;
            const float cw = node(k).rect.width, ch = node(k).rect.height;
            float x = cs.anchor_dx, y = cs.anchor_dy;
            switch (cs.anchor) {
                case Anchor::none:
                case Anchor::top_left: break;
                case Anchor::top_right: x = w - cw - cs.anchor_dx; break;
                case Anchor::bottom_left: y = h - ch - cs.anchor_dy; break;
                case Anchor::bottom_right: x = w - cw - cs.anchor_dx; y = h - ch - cs.anchor_dy; break;
                case Anchor::center: x = (w - cw) / 2 + cs.anchor_dx; y = (h - ch) / 2 + cs.anchor_dy; break;
            }
            place(k, x, y);
        }

        Node& n = node(i);
        n.rect.width = w;
        n.rect.height = h;
        const float content_main = max_used, content_cross_extent = content_cross;
        n.content_width = std::max(text_w, row ? content_main : content_cross_extent) + pad_w;
        n.content_height = std::max(text_h, row ? content_cross_extent : content_main) + pad_h;
        return Ok{};
    }

    NodeTree& tree_;
    std::span<FontFallback* const> fonts_;
    LayoutStats& stats_;
    std::vector<Line>& lines_;  // a stack: each perform() pops what it pushed
    LayoutTouches& touches_;
};

std::uint32_t depth(std::span<const Node> nodes, std::uint32_t i) {
    std::uint32_t d = 0;
    for (; nodes[i].parent != none; i = nodes[i].parent) ++d;
    return d;
}

bool attached(std::span<const Node> nodes, std::uint32_t i) {
    for (; nodes[i].parent != none; i = nodes[i].parent) {}
    return i == 0;
}

}  // namespace

Status LayoutPass::run(NodeTree& tree, std::span<FontFallback* const> fonts, float vw, float vh) {
    if (!std::isfinite(vw) || !std::isfinite(vh) || vw < 0 || vh < 0) {
        return make_error(ErrorCode::invalid_argument, "layout: the viewport size must be finite and not negative");
    }
    stats = {};
    const Constraints root_c{vw, vw, vh, vh, vw, vh};
    std::span<Node> nodes = tree.nodes();
    std::vector<std::uint32_t>& roots = tree.layout_roots();
    if (!nodes[0].has_constraints || nodes[0].constraints != read_by(nodes[0].layout, root_c)) {
        nodes[0].needs_layout = true;
        roots.push_back(0);
    }
    if (roots.empty()) return Ok{};
    // Shallowest first: a deeper boundary inside a relaid one is then clean.
    std::sort(roots.begin(), roots.end(),
              [&](std::uint32_t a, std::uint32_t b) { return depth(nodes, a) < depth(nodes, b); });
    Layouter layouter(tree, fonts, stats, lines_, touches_);
    Status result = Ok{};
    for (std::uint32_t i : roots) {
        Node& n = tree.nodes()[i];
        if (!n.alive || !n.needs_layout || !attached(tree.nodes(), i)) continue;
        if (i == 0) result = layouter.layout_node(0, root_c);
        else if (n.has_constraints) result = layouter.layout_node(i, n.constraints);
        if (!result) break;
    }
    layouter.mark_what_changed();
    roots.clear();
    return result;
}

}  // namespace lucid::ui

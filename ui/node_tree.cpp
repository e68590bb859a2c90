// Slots are reused through a free list; bumping the generation on destroy is
// what makes an old handle detectably stale.
#include <lucid/ui/node_tree.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace lucid::ui {
namespace {

constexpr std::uint32_t none = Node::no_node;

bool finite_non_negative(float v) { return std::isfinite(v) && v >= 0; }

Status bad(const char* sentence) { return make_error(ErrorCode::invalid_argument, sentence); }

bool same(const CornerRadii& a, const CornerRadii& b) {
    return a.top_left == b.top_left && a.top_right == b.top_right && a.bottom_right == b.bottom_right &&
           a.bottom_left == b.bottom_left;
}

}  // namespace

NodeTree::NodeTree() {
    nodes_.emplace_back();
    nodes_[0].alive = true;
    layout_roots_.push_back(0);
}

bool NodeTree::is_relayout_boundary(const Node& n) {
    return n.parent == none || (n.layout.width.mode == SizeMode::fixed && n.layout.height.mode == SizeMode::fixed);
}

Node* NodeTree::find(NodeId id) {
    if (id.index >= nodes_.size()) return nullptr;
    Node& n = nodes_[id.index];
    return n.alive && n.generation == id.generation ? &n : nullptr;
}

const Node* NodeTree::find(NodeId id) const { return const_cast<NodeTree*>(this)->find(id); }

const Node* NodeTree::get(NodeId id) const { return find(id); }

bool NodeTree::valid(NodeId id) const { return find(id) != nullptr; }

Status NodeTree::stale(const char* what) const {
    return make_error(ErrorCode::invalid_argument, std::string(what) + ": the node handle is stale or invalid");
}

Result<NodeId> NodeTree::create() {
    std::uint32_t index;
    if (free_head_ != none) {
        index = free_head_;
        free_head_ = nodes_[index].next_free;
        // Reset the slot but keep its vectors' storage for the next occupant.
        Node& n = nodes_[index];
        const std::uint32_t generation = n.generation;
        std::string text = std::move(n.text);
        TextLayout text_layout = std::move(n.text_layout);
        std::vector<Instance> instances = std::move(n.instances);
        std::vector<GlyphSource> sources = std::move(n.glyph_sources);
        n = Node{};
        n.glyph_sources = std::move(sources);
        n.glyph_sources.clear();
        n.generation = generation;
        n.text = std::move(text);
        n.text.clear();
        n.text_layout = std::move(text_layout);
        n.instances = std::move(instances);
        n.instances.clear();
    } else {
        if (nodes_.size() >= none) return Error{ErrorCode::invalid_argument, "too many nodes"};
        index = static_cast<std::uint32_t>(nodes_.size());
        nodes_.emplace_back();
    }
    nodes_[index].alive = true;
    return id_of(index);
}

Status NodeTree::destroy(NodeId id) {
    if (!find(id)) return stale("destroy");
    if (id.index == 0) return bad("destroy: the root cannot be destroyed");
    detach(id.index);
    // Free the subtree without recursion.
    scratch_.clear();
    scratch_.push_back(id.index);
    while (!scratch_.empty()) {
        const std::uint32_t i = scratch_.back();
        scratch_.pop_back();
        for (std::uint32_t c = nodes_[i].first_child; c != none; c = nodes_[c].next) scratch_.push_back(c);
        Node& n = nodes_[i];
        n.alive = false;
        ++n.generation;
        n.first_child = n.last_child = n.prev = n.next = n.parent = none;
        n.next_free = free_head_;
        free_head_ = i;
    }
    return Ok{};
}

void NodeTree::detach(std::uint32_t i) {
    Node& n = nodes_[i];
    if (n.parent == none) return;
    Node& p = nodes_[n.parent];
    if (n.prev != none) nodes_[n.prev].next = n.next; else p.first_child = n.next;
    if (n.next != none) nodes_[n.next].prev = n.prev; else p.last_child = n.prev;
    mark_layout(n.parent);
    n.parent = n.prev = n.next = none;
    mark_structure_changed();
}

void NodeTree::link_before(std::uint32_t parent, std::uint32_t child, std::uint32_t before) {
    Node& p = nodes_[parent];
    Node& c = nodes_[child];
    c.parent = parent;
    c.next = before;
    c.prev = before == none ? p.last_child : nodes_[before].prev;
    if (c.prev != none) nodes_[c.prev].next = child; else p.first_child = child;
    if (before != none) nodes_[before].prev = child; else p.last_child = child;
    // The child's old constraints and paint were for another place.
    c.needs_layout = true;
    c.has_constraints = false;
    mark_layout(parent);
    mark_paint_subtree(child);
    mark_structure_changed();
}

// Levels below node i in its subtree (0 for a leaf), without recursion:
// a preorder walk over the sibling links that keeps the current depth.
std::uint32_t NodeTree::subtree_height(std::uint32_t i) const {
    std::uint32_t depth = 0, height = 0;
    std::uint32_t n = nodes_[i].first_child;
    if (n == none) return 0;
    depth = 1;
    while (n != none) {
        height = std::max(height, depth);
        if (nodes_[n].first_child != none) {
            n = nodes_[n].first_child;
            ++depth;
            continue;
        }
        while (n != i && nodes_[n].next == none) {
            n = nodes_[n].parent;
            --depth;
        }
        if (n == i) break;
        n = nodes_[n].next;
    }
    return height;
}

Status NodeTree::append_child(NodeId parent, NodeId child) {
    return insert_child(parent, std::numeric_limits<std::size_t>::max(), child);
}

Status NodeTree::insert_child(NodeId parent, std::size_t index, NodeId child) {
    if (!find(parent) || !find(child)) return stale("insert_child");
    if (child.index == 0) return bad("insert_child: the root cannot be a child");
    if (nodes_[child.index].parent != none) return bad("insert_child: the child already has a parent");
    std::uint32_t parent_depth = 0;  // levels below the root
    for (std::uint32_t a = parent.index; a != none; a = nodes_[a].parent) {
        if (a == child.index) return bad("insert_child: a node cannot become its own descendant");
        if (nodes_[a].parent != none) ++parent_depth;
    }
    if (parent_depth + 1 + subtree_height(child.index) > max_depth) {
        return make_error(ErrorCode::invalid_argument,
                          "insert_child: the tree would be deeper than NodeTree::max_depth (" +
                              std::to_string(max_depth) + " levels below the root; the parent is at level " +
                              std::to_string(parent_depth) + ")");
    }
    std::uint32_t before = nodes_[parent.index].first_child;
    for (std::size_t k = 0; k < index && before != none; ++k) before = nodes_[before].next;
    link_before(parent.index, child.index, before);
    return Ok{};
}

Status NodeTree::remove_child(NodeId parent, NodeId child) {
    if (!find(parent) || !find(child)) return stale("remove_child");
    if (nodes_[child.index].parent != parent.index) return bad("remove_child: not a child of that parent");
    detach(child.index);
    return Ok{};
}

Result<NodeId> NodeTree::parent(NodeId id) const {
    const Node* n = find(id);
    if (!n) return stale("parent").error();
    return n->parent == none ? NodeId{} : id_of(n->parent);
}

Status NodeTree::children(NodeId id, std::vector<NodeId>& out) const {
    out.clear();
    const Node* n = find(id);
    if (!n) return stale("children");
    for (std::uint32_t c = n->first_child; c != none; c = nodes_[c].next) out.push_back(id_of(c));
    return Ok{};
}

Result<NodeRect> NodeTree::rect(NodeId id) const {
    const Node* n = find(id);
    if (!n) return stale("rect").error();
    return n->rect;
}

Result<std::pair<double, double>> NodeTree::absolute_position(NodeId id) const {
    const Node* n = find(id);
    if (!n) return stale("absolute_position").error();
    double x = 0, y = 0;
    std::uint32_t i = id.index;
    for (; nodes_[i].parent != none; i = nodes_[i].parent) {
        x += nodes_[i].rect.x + nodes_[i].translate_x;
        y += nodes_[i].rect.y + nodes_[i].translate_y;
    }
    if (i != 0) return bad("absolute_position: the node is not attached to the root").error();
    return std::pair{origin_x_ + x, origin_y_ + y};
}

void NodeTree::set_origin(double x, double y) {
    if (x == origin_x_ && y == origin_y_) return;
    origin_x_ = x;
    origin_y_ = y;
    mark_paint_subtree(0);
}

// ---- dirty marking ----------------------------------------------------------

void NodeTree::mark_layout(std::uint32_t i) {
    // Invariant: a dirty node's ancestors up to its boundary are dirty too, so
    // meeting a dirty node ends the climb.
    while (!nodes_[i].needs_layout) {
        nodes_[i].needs_layout = true;
        if (is_relayout_boundary(nodes_[i])) {
            layout_roots_.push_back(i);
            return;
        }
        i = nodes_[i].parent;
    }
}

void NodeTree::mark_layout_and_parent(std::uint32_t i) {
    // The node's own size or place changed: its parent must lay out again,
    // even when the node itself is a boundary.
    Node& n = nodes_[i];
    if (n.parent != none) mark_layout(n.parent);
    if (!n.needs_layout) {
        n.needs_layout = true;
        if (is_relayout_boundary(n)) layout_roots_.push_back(i);
    }
}

void NodeTree::mark_paint(std::uint32_t i) {
    nodes_[i].needs_paint = true;
    nodes_[i].subtree_needs_paint = true;
    paint_pending_ = true;
    // Ancestors learn that something below them repaints; the climb ends at
    // the first that knows already (its ancestors know too).
    for (std::uint32_t a = nodes_[i].parent; a != none && !nodes_[a].subtree_needs_paint; a = nodes_[a].parent) {
        nodes_[a].subtree_needs_paint = true;
    }
}

void NodeTree::mark_paint_subtree(std::uint32_t i) {
    // Absolute positions of the whole subtree moved.
    mark_paint(i);
    for (std::uint32_t c = nodes_[i].first_child; c != none; c = nodes_[c].next) mark_paint_subtree(c);
}

void NodeTree::mark_reposition(std::uint32_t i) {
    // Paint visits the node and everything below it (their absolute places
    // or opacity change), but nothing is flagged for repaint.
    nodes_[i].needs_reposition = true;
    paint_pending_ = true;
    for (std::uint32_t a = i; a != none && !nodes_[a].subtree_needs_paint; a = nodes_[a].parent) {
        nodes_[a].subtree_needs_paint = true;
    }
}

// ---- setters ----------------------------------------------------------------

template <typename T>
Status NodeTree::set_layout(NodeId id, T LayoutStyle::*field, T value, bool affects_own_size) {
    Node* n = find(id);
    if (!n) return stale("set property");
    if (n->layout.*field == value) return Ok{};
    n->layout.*field = value;
    if (affects_own_size) mark_layout_and_parent(id.index);
    else mark_layout(id.index);
    return Ok{};
}

static Status check_size(Size s) {
    if (!finite_non_negative(s.value)) return bad("size values must be finite and not negative");
    return Ok{};
}

static Status check_edges(Edges e) {
    for (float v : {e.left, e.top, e.right, e.bottom}) {
        if (!finite_non_negative(v)) return bad("padding and margin must be finite and not negative");
    }
    return Ok{};
}

Status NodeTree::set_width(NodeId n, Size s) {
    if (auto ok = check_size(s); !ok) return ok;
    return set_layout(n, &LayoutStyle::width, s, true);
}
Status NodeTree::set_height(NodeId n, Size s) {
    if (auto ok = check_size(s); !ok) return ok;
    return set_layout(n, &LayoutStyle::height, s, true);
}
Status NodeTree::set_min_size(NodeId n, float w, float h) {
    if (!finite_non_negative(w) || !finite_non_negative(h)) return bad("min sizes must be finite and not negative");
    if (auto ok = set_layout(n, &LayoutStyle::min_width, w, true); !ok) return ok;
    return set_layout(n, &LayoutStyle::min_height, h, true);
}
Status NodeTree::set_max_size(NodeId n, float w, float h) {
    if (std::isnan(w) || std::isnan(h) || w < 0 || h < 0) return bad("max sizes must not be NaN or negative");
    if (auto ok = set_layout(n, &LayoutStyle::max_width, w, true); !ok) return ok;
    return set_layout(n, &LayoutStyle::max_height, h, true);
}
Status NodeTree::set_padding(NodeId n, Edges e) {
    if (auto ok = check_edges(e); !ok) return ok;
    if (const Node* node = find(n); node && node->layout.padding == e) return Ok{};
    if (auto ok = set_layout(n, &LayoutStyle::padding, e, false); !ok) return ok;
    mark_paint(n.index);  // the text moves inside the box
    return Ok{};
}
Status NodeTree::set_margin(NodeId n, Edges e) {
    if (auto ok = check_edges(e); !ok) return ok;
    return set_layout(n, &LayoutStyle::margin, e, true);
}
Status NodeTree::set_gap(NodeId n, float gap) {
    if (!finite_non_negative(gap)) return bad("gap must be finite and not negative");
    return set_layout(n, &LayoutStyle::gap, gap, false);
}
Status NodeTree::set_direction(NodeId n, Direction d) { return set_layout(n, &LayoutStyle::direction, d, false); }
Status NodeTree::set_main_align(NodeId n, MainAlign a) { return set_layout(n, &LayoutStyle::main_align, a, false); }
Status NodeTree::set_cross_align(NodeId n, CrossAlign a) {
    return set_layout(n, &LayoutStyle::cross_align, a, false);
}
Status NodeTree::set_wrap(NodeId n, bool w) { return set_layout(n, &LayoutStyle::wrap, w, false); }
Status NodeTree::set_grow(NodeId n, float g) {
    if (!finite_non_negative(g)) return bad("grow must be finite and not negative");
    return set_layout(n, &LayoutStyle::grow, g, true);
}
Status NodeTree::set_shrink(NodeId n, float s) {
    if (!finite_non_negative(s)) return bad("shrink must be finite and not negative");
    return set_layout(n, &LayoutStyle::shrink, s, true);
}
Status NodeTree::set_anchor(NodeId n, Anchor a, float dx, float dy) {
    if (!std::isfinite(dx) || !std::isfinite(dy)) return bad("anchor offsets must be finite");
    if (auto ok = set_layout(n, &LayoutStyle::anchor, a, true); !ok) return ok;
    if (auto ok = set_layout(n, &LayoutStyle::anchor_dx, dx, true); !ok) return ok;
    return set_layout(n, &LayoutStyle::anchor_dy, dy, true);
}
Status NodeTree::set_font_size(NodeId n, float px) {
    if (!std::isfinite(px) || px <= 0) return bad("font size must be finite and positive");
    if (const Node* node = find(n); node && node->layout.font_size == px) return Ok{};
    if (auto ok = set_layout(n, &LayoutStyle::font_size, px, false); !ok) return ok;
    mark_paint(n.index);
    return Ok{};
}

Status NodeTree::set_text(NodeId id, std::string_view utf8) {
    Node* n = find(id);
    if (!n) return stale("set_text");
    if (n->text == utf8) return Ok{};
    n->text.assign(utf8);  // reuses the string's storage
    n->text_layout_inputs = {};
    mark_layout(id.index);
    mark_paint(id.index);  // same size, new glyphs: layout alone would not repaint it
    return Ok{};
}

Status NodeTree::set_fill(NodeId id, Rgba8 c) {
    Node* n = find(id);
    if (!n) return stale("set_fill");
    if (n->box.fill == c) return Ok{};
    n->box.fill = c;
    mark_paint(id.index);
    return Ok{};
}

Status NodeTree::set_radii(NodeId id, CornerRadii r) {
    Node* n = find(id);
    if (!n) return stale("set_radii");
    for (float v : {r.top_left, r.top_right, r.bottom_right, r.bottom_left}) {
        if (!std::isfinite(v) || v < 0 || v > max_corner_radius_px) return bad("corner radii must be within [0, 4095] px");
    }
    if (same(n->box.radii, r)) return Ok{};
    n->box.radii = r;
    mark_paint(id.index);
    return Ok{};
}

Status NodeTree::set_border(NodeId id, float width, Rgba8 c) {
    Node* n = find(id);
    if (!n) return stale("set_border");
    if (!finite_non_negative(width)) return bad("border width must be finite and not negative");
    if (n->box.border_width == width && n->box.border == c) return Ok{};
    n->box.border_width = width;
    n->box.border = c;
    mark_paint(id.index);
    return Ok{};
}

Status NodeTree::set_text_color(NodeId id, Rgba8 c) {
    Node* n = find(id);
    if (!n) return stale("set_text_color");
    if (n->box.text_color == c) return Ok{};
    n->box.text_color = c;
    mark_paint(id.index);
    return Ok{};
}

Status NodeTree::set_text_options(NodeId id, TextOptions options) {
    Node* n = find(id);
    if (!n) return stale("set_text_options");
    if (n->layout.text == options) return Ok{};
    n->layout.text = options;
    mark_layout(id.index);
    mark_paint(id.index);  // glyphs may change at the same size (another font, ellipsis)
    return Ok{};
}

Status NodeTree::set_visible(NodeId id, bool visible) {
    Node* n = find(id);
    if (!n) return stale("set_visible");
    if (n->layout.visible == visible) return Ok{};
    n->layout.visible = visible;
    mark_layout_and_parent(id.index);
    if (visible) {
        // Laid out while hidden or never: its constraints are unknown.
        n->has_constraints = false;
        mark_paint_subtree(id.index);
    }
    mark_structure_changed();  // its instances leave or rejoin the list
    return Ok{};
}

Status NodeTree::set_coverage_adjust(NodeId id, float adjust) {
    Node* n = find(id);
    if (!n) return stale("set_coverage_adjust");
    if (!std::isfinite(adjust) || std::fabs(adjust) > max_linear_coverage_adjust) {
        return bad("coverage adjustment must be within [-10, 10]");
    }
    if (n->box.coverage_adjust == adjust) return Ok{};
    n->box.coverage_adjust = adjust;
    mark_paint(id.index);
    return Ok{};
}

Status NodeTree::set_text_quality(NodeId id, TextQuality quality) {
    Node* n = find(id);
    if (!n) return stale("set_text_quality");
    TextStyle check;
    check.quality = quality;
    if (auto ok = check_text_style(check); !ok) return ok;
    if (n->box.text_quality == quality) return Ok{};
    n->box.text_quality = quality;
    mark_paint(id.index);
    return Ok{};
}

Status NodeTree::set_text_halo(NodeId id, const TextHalo& outline, const TextHalo& shadow) {
    Node* n = find(id);
    if (!n) return stale("set_text_halo");
    TextStyle check;
    check.outline = outline;
    check.shadow = shadow;
    if (auto ok = check_text_style(check); !ok) return ok;
    if (n->box.text_outline == outline && n->box.text_shadow == shadow) return Ok{};
    n->box.text_outline = outline;
    n->box.text_shadow = shadow;
    mark_paint(id.index);
    return Ok{};
}

Status NodeTree::set_shadow(NodeId id, const ShadowStyle* shadow) {
    Node* n = find(id);
    if (!n) return stale("set_shadow");
    if (shadow) {
        const ShadowStyle& s = *shadow;
        for (float v : {s.blur, s.spread, s.offset_x, s.offset_y}) {
            if (!std::isfinite(v)) return bad("shadow values must be finite");
        }
        if (s.blur < 0 || s.blur > max_shadow_blur_px) return bad("shadow blur must be within [0, 256] px");
    }
    if (shadow ? n->box.has_shadow && n->box.shadow == *shadow : !n->box.has_shadow) return Ok{};  // unchanged
    n->box.has_shadow = shadow != nullptr;
    if (shadow) n->box.shadow = *shadow;
    mark_paint(id.index);
    return Ok{};
}

Status NodeTree::set_image(NodeId id, const ImageEntry* image, Rgba8 tint) {
    Node* n = find(id);
    if (!n) return stale("set_image");
    const AtlasRect& had = n->box.image.rect;
    const bool same_image = image ? n->box.has_image && had.x == image->rect.x && had.y == image->rect.y &&
                                        had.width == image->rect.width && had.height == image->rect.height
                                  : !n->box.has_image;
    if (same_image && n->box.image_tint == tint) return Ok{};  // the same image marks nothing
    n->box.has_image = image != nullptr;
    if (image) n->box.image = *image;
    n->box.image_tint = tint;
    mark_paint(id.index);
    return Ok{};
}

Status NodeTree::set_clip_children(NodeId id, bool clip) {
    Node* n = find(id);
    if (!n) return stale("set_clip_children");
    if (n->box.clip_children == clip) return Ok{};
    n->box.clip_children = clip;
    mark_paint_subtree(id.index);
    mark_structure_changed();  // the clip table changes
    return Ok{};
}

Status NodeTree::set_scroll(NodeId id, float x, float y) {
    Node* n = find(id);
    if (!n) return stale("set_scroll");
    if (!std::isfinite(x) || !std::isfinite(y)) return bad("scroll offsets must be finite");
    if (n->box.scroll_x == x && n->box.scroll_y == y) return Ok{};
    n->box.scroll_x = x;
    n->box.scroll_y = y;
    for (std::uint32_t c = n->first_child; c != none; c = nodes_[c].next) mark_paint_subtree(c);
    return Ok{};
}

Status NodeTree::set_layer(NodeId id, Layer layer) {
    Node* n = find(id);
    if (!n) return stale("set_layer");
    const bool own = layer != Layer::content;
    if (n->box.own_layer == own && n->box.layer == layer) return Ok{};
    n->box.own_layer = own;
    n->box.layer = layer;
    mark_layout_and_parent(id.index);  // an anchored popup is laid out unbounded
    mark_paint_subtree(id.index);      // clips above it no longer apply
    mark_structure_changed();
    return Ok{};
}

Status NodeTree::set_hit_testable(NodeId id, bool hit_testable) {
    Node* n = find(id);
    if (!n) return stale("set_hit_testable");
    n->hit_testable = hit_testable;
    return Ok{};
}

Status NodeTree::set_translation(NodeId id, double x, double y) {
    Node* n = find(id);
    if (!n) return stale("set_translation");
    // Past 2^24 px a float instance cannot hold whole pixels (DrawList's own limit).
    constexpr double limit = 1 << 24;
    if (!std::isfinite(x) || !std::isfinite(y) || std::fabs(x) > limit || std::fabs(y) > limit) {
        return bad("set_translation: the translation must be finite and within +-2^24 px");
    }
    if (n->translate_x == x && n->translate_y == y) return Ok{};
    n->translate_x = x;
    n->translate_y = y;
    mark_reposition(id.index);
    return Ok{};
}

Status NodeTree::set_opacity(NodeId id, float opacity) {
    Node* n = find(id);
    if (!n) return stale("set_opacity");
    if (!(opacity >= 0 && opacity <= 1)) return bad("set_opacity: the opacity must be within [0, 1]");
    if (n->opacity == opacity) return Ok{};
    n->opacity = opacity;
    mark_reposition(id.index);
    return Ok{};
}

Status NodeTree::set_occlusion(NodeId id, std::uint32_t occlusion) {
    Node* n = find(id);
    if (!n) return stale("set_occlusion");
    if (n->occlusion == occlusion) return Ok{};
    n->occlusion = occlusion;
    mark_reposition(id.index);
    return Ok{};
}

}  // namespace lucid::ui

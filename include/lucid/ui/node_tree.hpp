// ui/: Lucid's retained core. A NodeTree of styled boxes (this file), a
// flexbox-like layout over it (lucid/ui/layout.hpp), painting of each node into its
// own cached instances (lucid/ui/paint.hpp), and Ui, which runs one frame of both
// into a DrawList (lucid/ui/ui.hpp), hit testing (lucid/ui/hit_test.hpp) and input
// routing (lucid/ui/input_router.hpp). No GL; widgets live in widgets/.
//
// NodeTree: nodes live in one vector; a NodeId is (slot, generation), so a
// handle to a destroyed node is detected (every call taking one answers
// invalid_argument) and never dereferenced. Property setters mark the node
// dirty for layout or for paint only, as the property requires; setting a
// value it already has marks nothing. Layout dirtiness climbs parents to the
// nearest relayout boundary (a node with fixed width and height: its size
// cannot depend on its children), as Flutter's markNeedsLayout does.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <lucid/gfx/color.hpp>
#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/image_atlas.hpp>
#include <lucid/gfx/instance.hpp>
#include <lucid/text/error.hpp>
#include <lucid/text/text_layout.hpp>

namespace lucid::ui {

struct LUCID_API NodeId {
    std::uint32_t index = std::numeric_limits<std::uint32_t>::max();
    std::uint32_t generation = 0;
    friend bool operator==(NodeId, NodeId) = default;
};

enum class Direction : std::uint8_t { row, column };
enum class MainAlign : std::uint8_t { start, center, end, space_between };
enum class CrossAlign : std::uint8_t { start, center, end, stretch };
// Absolute placement inside the parent's box; none: the node is in the flow.
enum class Anchor : std::uint8_t { none, top_left, top_right, bottom_left, bottom_right, center };

enum class SizeMode : std::uint8_t {
    fit,      // content plus padding (the default)
    fixed,    // value px
    percent,  // value % of the parent's content box; fit where that is not yet known
};

struct Size {
    SizeMode mode = SizeMode::fit;
    float value = 0;
    static Size fit() { return {}; }
    static Size px(float v) { return {SizeMode::fixed, v}; }
    static Size percent(float v) { return {SizeMode::percent, v}; }
    friend bool operator==(Size, Size) = default;
};

struct Edges {
    float left = 0, top = 0, right = 0, bottom = 0;
    static Edges all(float v) { return {v, v, v, v}; }
    friend bool operator==(Edges, Edges) = default;
};

inline constexpr float unbounded = std::numeric_limits<float>::infinity();

// How a node's text is laid out (lucid/text/text_layout.hpp has the rules).
struct TextOptions {
    std::uint8_t font = 0;          // index into Ui::set_font_roles' fallback chains
    bool wrap = true;               // at the content width
    TextAlign align = TextAlign::left;
    std::uint32_t max_lines = 0;    // 0: no limit
    bool ellipsis = false;
    friend bool operator==(const TextOptions&, const TextOptions&) = default;
};

// Everything layout reads. Defaults: a fit-content row, no spacing.
struct LayoutStyle {
    Size width{}, height{};
    float min_width = 0, min_height = 0;
    float max_width = unbounded, max_height = unbounded;
    Edges padding{}, margin{};
    float gap = 0;                          // between children, and between wrapped lines
    Direction direction = Direction::row;
    MainAlign main_align = MainAlign::start;
    CrossAlign cross_align = CrossAlign::start;
    bool wrap = false;                      // break children into lines at the main size
    float grow = 0, shrink = 1;             // this node's share as a flex child
    Anchor anchor = Anchor::none;
    float anchor_dx = 0, anchor_dy = 0;     // inward from the anchored corner (center: right/down)
    float font_size = 16;                   // of the text, px
    TextOptions text{};
    bool visible = true;                    // hidden: no space, no paint, no hits (the subtree too)
};

// Everything paint reads.
struct BoxStyle {
    Rgba8 fill{0, 0, 0, 0};
    CornerRadii radii{};
    float border_width = 0;                 // drawn inside the box
    Rgba8 border{0, 0, 0, 0};
    Rgba8 text_color{0, 0, 0, 255};
    float coverage_adjust = 0;              // TextStyle::coverage_adjust (linear curve)
    TextQuality text_quality = TextQuality::standard;  // TextStyle::quality
    TextHalo text_outline{};                // TextStyle::outline and ::shadow (HUD text)
    TextHalo text_shadow{};
    bool has_shadow = false;
    ShadowStyle shadow{};                   // under the box
    bool has_image = false;
    ImageEntry image{};                     // drawn over the fill, stretched to the content box
    Rgba8 image_tint{255, 255, 255, 255};
    bool clip_children = false;             // children are clipped to this node's box
    float scroll_x = 0, scroll_y = 0;       // children are drawn (and hit) this far up/left
    bool own_layer = false;                 // this subtree draws on `layer`, above and unclipped by
    Layer layer = Layer::content;           // its ancestors (popups, menus, tooltips)
};

// The outcome of layout, relative to the parent's top-left.
struct NodeRect {
    float x = 0, y = 0, width = 0, height = 0;
    friend bool operator==(NodeRect, NodeRect) = default;
};

// What a parent gives a child: size bounds, and its content box for percents.
struct Constraints {
    float min_width = 0, max_width = unbounded;
    float min_height = 0, max_height = unbounded;
    float percent_width = unbounded, percent_height = unbounded;  // unbounded: not known
    friend bool operator==(const Constraints&, const Constraints&) = default;
};

// Where one glyph instance of a node came from, so that a translated node
// can place the glyph again from its exact pen without a glyph lookup.
struct GlyphSource {
    std::uint32_t glyph = 0;   // index into Node::text_layout.glyphs
    std::int32_t left = 0;     // the bitmap's box relative to the whole pen pixel and the baseline
    std::int32_t top = 0;
    std::int32_t variant = 0;  // the shift variant the pen chose (a new one needs a new raster)
    std::uint8_t pass = 2;     // 0: the text's shadow, 1: its outline, 2: the glyph itself
};

struct LUCID_API Node {                               // internal to ui/: read through NodeTree
    std::uint32_t generation = 0;
    bool alive = false;
    bool needs_layout = true;
    bool needs_paint = true;
    bool subtree_needs_paint = true;        // this node or one below it needs paint (paint skips the rest)
    bool has_constraints = false;           // `constraints` holds the last ones laid out with
    std::uint32_t parent = no_node;
    std::uint32_t first_child = no_node, last_child = no_node;
    std::uint32_t prev = no_node, next = no_node;
    std::uint32_t next_free = no_node;
    LayoutStyle layout{};
    BoxStyle box{};
    std::string text;
    TextLayout text_layout;                 // valid after layout when text is not empty
    // What text_layout was made from, beside the text itself: a parent
    // measures a child loose and again at its final size, and a resize
    // re-lays out every box, mostly with the same width for its text.
    struct TextLayoutInputs {
        const FontFallback* fonts = nullptr;  // nullptr: nothing laid out since the text or fonts changed
        float font_size = 0;
        TextLayoutOptions options{};
        bool operator==(const TextLayoutInputs&) const = default;
    };
    TextLayoutInputs text_layout_inputs{};
    Constraints constraints{};
    NodeRect rect{};
    float content_width = 0, content_height = 0;  // children's extent plus padding (scroll ranges)
    bool hit_testable = true;               // false: pointer events pass through to what is under it
    // Written by paint for every node it visits (valid after a frame): the
    // absolute top-left in logical units and the clip its paint was under.
    double abs_x = 0, abs_y = 0;
    double clip_x0 = -unbounded, clip_y0 = -unbounded, clip_x1 = unbounded, clip_y1 = unbounded;
    Layer effective_layer = Layer::content;
    std::uint16_t clip_index = 0;           // into the DrawList's clip table, at the last emit
    std::uint16_t own_clip_index = 0;       // the clip it pushed for its children there (0: none)
    std::vector<Instance> instances;        // this node's paint, reused frame to frame
    std::size_t first_instance = 0;         // where they sit in their layer of the DrawList
    std::uint32_t slots = 0;                // instances reserved there (>= instances.size())
    std::uint64_t layout_count = 0;         // performLayout calls, for tests
    std::uint64_t paint_count = 0;
    // Paint-only placement (world anchors): the subtree is drawn this far
    // from its laid-out place, and its alpha multiplied by `opacity`. Changing
    // either moves or recolours the cached instances; nothing is laid out or
    // painted again (lucid/ui/paint.hpp, "Translation").
    double translate_x = 0, translate_y = 0;
    float opacity = 1;
    float effective_opacity = 1;            // the product from the root, at the last paint
    // Scene-depth test of the subtree's instances (lucid::pack_occlusion);
    // 0 inherits the parent's. Written into every instance like opacity.
    std::uint32_t occlusion = 0;
    std::uint32_t effective_occlusion = 0;  // at the last paint
    bool needs_reposition = false;          // translation, opacity or occlusion changed: revisit the subtree
    bool translatable = true;               // false: some glyph was culled far off the grid; moves repaint
    std::uint32_t first_glyph_instance = 0; // instances before it are the box (shadow, rect, image)
    std::vector<GlyphSource> glyph_sources; // one per text instance (halos first), in order
    std::uint64_t translate_count = 0;      // moves without a repaint, for tests

    static constexpr std::uint32_t no_node = std::numeric_limits<std::uint32_t>::max();
};

class LUCID_API NodeTree {
public:
    NodeTree();  // with one root node, laid out at the viewport's size

    NodeId root() const { return id_of(0); }
    Result<NodeId> create();                     // detached, until appended
    Status destroy(NodeId node);                 // the node and its subtree; not the root
    bool valid(NodeId node) const;

    // Layout, paint and hit testing walk the tree recursively, so its depth
    // is bounded: a child (with its subtree) whose deepest node would lie
    // more than max_depth levels below the root is refused with
    // invalid_argument. 1024 levels take about 0.4 MB of stack in a release
    // build (a few times that under the sanitizers); real UIs nest tens.
    static constexpr std::uint32_t max_depth = 1024;

    Status append_child(NodeId parent, NodeId child);  // child must be detached
    Status insert_child(NodeId parent, std::size_t index, NodeId child);
    Status remove_child(NodeId parent, NodeId child);  // detaches it; it stays alive
    Result<NodeId> parent(NodeId node) const;          // NodeId{} for a detached node or the root
    Status children(NodeId node, std::vector<NodeId>& out) const;  // cleared, then filled in order

    // Layout properties (mark layout dirty).
    Status set_width(NodeId node, Size size);
    Status set_height(NodeId node, Size size);
    Status set_min_size(NodeId node, float width, float height);
    Status set_max_size(NodeId node, float width, float height);  // unbounded allowed
    Status set_padding(NodeId node, Edges padding);
    Status set_margin(NodeId node, Edges margin);
    Status set_gap(NodeId node, float gap);
    Status set_direction(NodeId node, Direction direction);
    Status set_main_align(NodeId node, MainAlign align);
    Status set_cross_align(NodeId node, CrossAlign align);
    Status set_wrap(NodeId node, bool wrap);
    Status set_grow(NodeId node, float grow);
    Status set_shrink(NodeId node, float shrink);
    Status set_anchor(NodeId node, Anchor anchor, float dx = 0, float dy = 0);
    Status set_text(NodeId node, std::string_view utf8);
    Status set_font_size(NodeId node, float px);
    Status set_text_options(NodeId node, TextOptions options);
    Status set_visible(NodeId node, bool visible);
    // Paint properties (mark paint dirty only).
    Status set_fill(NodeId node, Rgba8 fill);
    Status set_radii(NodeId node, CornerRadii radii);
    Status set_border(NodeId node, float width, Rgba8 color);
    Status set_text_color(NodeId node, Rgba8 color);
    Status set_coverage_adjust(NodeId node, float adjust);   // within +-max_linear_coverage_adjust
    Status set_text_quality(NodeId node, TextQuality quality);
    // An outline and a soft shadow under the node's text (TextHalo); a
    // transparent colour turns one off. Checked as TextStyle's are.
    Status set_text_halo(NodeId node, const TextHalo& outline, const TextHalo& shadow);
    Status set_shadow(NodeId node, const ShadowStyle* shadow);  // null: none
    Status set_image(NodeId node, const ImageEntry* image, Rgba8 tint = {255, 255, 255, 255});  // null: none
    Status set_clip_children(NodeId node, bool clip);
    Status set_scroll(NodeId node, float x, float y);        // finite; children move up/left by it
    Status set_layer(NodeId node, Layer layer);              // content: back into the parent's layer
    Status set_hit_testable(NodeId node, bool hit_testable); // no repaint: read by hit testing only
    // Paint-only placement: no layout, no repaint. The translation (finite,
    // within +-2^24 px) moves the subtree from its laid-out place; hit
    // testing and absolute positions follow it. Opacity in [0, 1] multiplies
    // the alpha of everything the subtree draws.
    Status set_translation(NodeId node, double x, double y);
    Status set_opacity(NodeId node, float opacity);
    // Occlusion by the scene's depth (FrameDesc::scene_depth) for everything
    // the subtree draws: a lucid::pack_occlusion word, 0 for the parent's.
    // Like opacity, a change rewrites the instances and repaints nothing.
    Status set_occlusion(NodeId node, std::uint32_t occlusion);

    // Reading back; null for a stale handle.
    const Node* get(NodeId node) const;
    Result<NodeRect> rect(NodeId node) const;             // relative to the parent
    // Top-left in root coordinates: the root's origin plus each ancestor's
    // float offset and translation, summed in double (so it stays exact far from 0).
    Result<std::pair<double, double>> absolute_position(NodeId node) const;
    void set_origin(double x, double y);                  // the root's place (a document offset)
    double origin_x() const { return origin_x_; }
    double origin_y() const { return origin_y_; }

    bool needs_layout() const { return !layout_roots_.empty(); }
    bool needs_paint() const { return paint_pending_; }
    bool structure_changed() const { return structure_changed_; }

    // For ui/layout.cpp and ui/paint.cpp.
    std::span<Node> nodes() { return nodes_; }
    std::span<const Node> nodes() const { return nodes_; }
    std::vector<std::uint32_t>& layout_roots() { return layout_roots_; }
    void mark_paint(std::uint32_t index);
    void mark_paint_subtree(std::uint32_t index);
    void mark_reposition(std::uint32_t index);
    void clear_paint_flags() { paint_pending_ = false; structure_changed_ = false; }
    void mark_structure_changed() { structure_changed_ = true; paint_pending_ = true; }
    static bool is_relayout_boundary(const Node& n);

private:
    NodeId id_of(std::uint32_t index) const { return {index, nodes_[index].generation}; }
    Node* find(NodeId node);
    const Node* find(NodeId node) const;
    Status stale(const char* what) const;
    void mark_layout(std::uint32_t index);
    void mark_layout_and_parent(std::uint32_t index);
    void detach(std::uint32_t index);
    std::uint32_t subtree_height(std::uint32_t index) const;
    void link_before(std::uint32_t parent, std::uint32_t child, std::uint32_t before);
    template <typename T>
    Status set_layout(NodeId node, T LayoutStyle::*field, T value, bool affects_own_size);

    std::vector<Node> nodes_;
    std::uint32_t free_head_ = Node::no_node;
    std::vector<std::uint32_t> layout_roots_;  // dirty relayout boundaries (may hold stale entries)
    std::vector<std::uint32_t> scratch_;
    double origin_x_ = 0, origin_y_ = 0;
    bool paint_pending_ = true;
    bool structure_changed_ = true;
};

}  // namespace lucid::ui

// DrawList: the CPU-side builder of one frame's instances. It is all the
// renderer ever sees of the UI. No GL here.
//
// Instances live in layers (content, overlay, popup, tooltip) drawn in that
// order, all in the same single draw call. The list remembers which
// instance ranges changed since the renderer last uploaded it, so a frame
// where one label changed uploads that label's bytes only.
#pragma once

#include <lucid/export.hpp>

#include <array>
#include <cmath>
#include <span>
#include <vector>

#include <lucid/gfx/color.hpp>
#include <lucid/gfx/instance.hpp>
#include <lucid/gfx/subpixel_order.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/glyph_placement.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/text_layout.hpp>
#include <lucid/text/text_quality.hpp>

namespace lucid {

enum class TextRender : std::uint8_t {
    subpixel,      // per-subpixel coverage and blend weights (opaque targets); grayscale where the
                   // DrawList's TextTarget cannot show it (lucid/gfx/subpixel_order.hpp)
    grayscale,     // one coverage per pixel, the exact area the outline covers at the pen's
                   // fraction: rasterized unfiltered at 3x, the shader shifts and averages
    single_alpha,  // per-subpixel colour, one weight per pixel: the pre-dual-source look
};

enum class CoverageCurve : std::uint8_t {
    linear,  // coverage_adjust is a slope delta: > 0 bolder, < 0 thinner, 0 neutral
    pow,     // coverage_adjust is an exponent: < 1 bolder, > 1 thinner, 1 neutral
};

// Accepted ranges; values outside are rejected with invalid_argument.
inline constexpr float max_linear_coverage_adjust = 10.0f;  // |adjust| <= 10
inline constexpr float min_pow_coverage_exponent = 0.1f;
inline constexpr float max_pow_coverage_exponent = 10.0f;
inline constexpr float max_corner_radius_px = 4095.0f;
inline constexpr float max_shadow_blur_px = 256.0f;
inline constexpr float max_text_halo_px = 8.0f;         // outline radius or shadow sigma
inline constexpr float max_text_halo_offset_px = 64.0f;


// An outline or a soft shadow under text, for HUD text that must stay
// legible over a bright sky and a dark sea alike. Drawn in the same draw
// call as the text, from the same atlas entries (no extra raster): the
// glyph's grey coverage dilated by `radius` (outline) or blurred with a
// Gaussian of sigma `radius` (shadow), composited "over" before the sharp
// subpixel glyphs, which stay on top.
struct TextHalo {
    Rgba8 color{0, 0, 0, 0};   // straight-alpha sRGB; alpha 0: no halo
    float radius = 0;          // px, (0, max_text_halo_px]
    float offset_x = 0, offset_y = 0;  // px, |offset| <= max_text_halo_offset_px (shadows)
    bool enabled() const { return color.a > 0; }
    friend bool operator==(const TextHalo&, const TextHalo&) = default;
};

struct TextStyle {
    Rgba8 color{0, 0, 0, 255};
    TextQuality quality = TextQuality::standard;
    TextRender render = TextRender::subpixel;
    CoverageCurve curve = CoverageCurve::linear;
    float coverage_adjust = 0.0f;
    bool subpixel_positioning = true;
    // Cached shift variants per glyph (1..max_shift_variants, see
    // lucid/text/glyph_raster.hpp): the pen's fraction picks a raster offset and
    // the shader shifts the rest. Here, not in RasterSettings, because it
    // decides which raster a glyph at a given pen uses; RasterSettings say
    // how one bitmap is made. Up to n atlas entries per glyph and size
    // (docs/ACCURACY.md, "Subpixel positioning").
    int shift_variants = 1;
    ShiftSpacing shift_spacing = ShiftSpacing::subpixel;
    // How the shader resamples the shift (lucid/gfx/instance.hpp).
    ShiftKernel shift_kernel = ShiftKernel::cubic;
    // On stacked stripes (DrawList::stacks_text) the shader's shift runs
    // down the columns, so a glyph's horizontal fraction is served by the
    // nearest of this many rasters, k/n px apart: 1, 2, 3, 4, 6, 9 or 12
    // (max_pixel_shift_variants); each is an atlas entry. There it takes the
    // place of shift_variants and shift_spacing. Measured in
    // docs/ACCURACY.md, "Grayscale text and subpixel orders".
    int stacked_x_phases = 12;
    RasterSettings raster{};
    TextHalo outline{};  // drawn under the glyphs...
    TextHalo shadow{};   // ...and this under the outline
};

LUCID_API Status check_text_style(const TextStyle& style);

// Where a glyph's pass draws from, off stacked stripes: its pen's whole
// pixel, and the raster and shader shift its fraction asks for under the
// style (exact phases for the glyph itself at TextQuality::exact, whose
// rounding can carry the pen to the next pixel; else split_shift). DrawList
// places glyphs with it and retained UIs move them with it.
struct PenRaster {
    double pixel_x;
    SplitShift split;
};
// Whether a pass takes exact phases: the glyph itself (not its halos) of
// exact text at a fractional pen.
inline bool uses_exact_phases(const TextStyle& style, bool glyph_pass) {
    return style.quality == TextQuality::exact && glyph_pass && style.subpixel_positioning;
}
inline PenRaster pen_raster(const GlyphPlacement& at, const TextStyle& style, bool glyph_pass) {
    if (uses_exact_phases(style, glyph_pass)) {
        const ExactPhase exact = exact_phase(at.shift);
        return {at.pixel_x + exact.carry, {exact.variant, 0.0f}};
    }
    return {at.pixel_x, split_shift(at.shift, style.shift_variants, style.shift_spacing)};
}

struct CornerRadii {
    float top_left = 0, top_right = 0, bottom_right = 0, bottom_left = 0;
    static CornerRadii all(float r) { return {r, r, r, r}; }
    bool operator==(const CornerRadii&) const = default;
};

struct RectStyle {
    Rgba8 fill{0, 0, 0, 0};
    CornerRadii radii{};
    float border_width = 0;      // drawn inside the rect
    Rgba8 border{0, 0, 0, 0};
};

struct ShadowStyle {
    Rgba8 color{0, 0, 0, 96};
    float blur = 8;              // Gaussian sigma, pixels
    float spread = 0;            // grows (or, negative, shrinks) the caster
    float offset_x = 0, offset_y = 4;
    CornerRadii radii{};         // of the caster
    bool operator==(const ShadowStyle&) const = default;
};

enum class Layer : std::uint8_t { content = 0, overlay = 1, popup = 2, tooltip = 3 };
inline constexpr std::size_t layer_count = 4;

// A range of instances of one layer, [first, first + count).
struct InstanceRange {
    std::size_t first = 0, count = 0;
};

struct ImageEntry;  // lucid/gfx/image_atlas.hpp

class LUCID_API DrawList {
    // What one pass over a text emits: its shadow, its outline, its glyphs.
    struct GlyphPass {
        InstanceKind kind = InstanceKind::glyph;
        std::uint8_t flags = 0;
        float param1 = 0;          // coverage adjustment (halos: 0, their entry holds their shape)
        Rgba8 color{};
        double dx = 0, dy = 0;     // target px
        GlyphHalo halo{};          // the halo's entry to draw (radius in target px), or none
    };
    using GlyphPasses = std::array<GlyphPass, 3>;

public:
    DrawList();

    // Removes every instance and clip; everything is dirty afterwards.
    void clear();

    // Logical-to-target scale (the window's content scale). With pixel
    // snapping, rect edges land on whole target pixels, so UIs stay crisp at
    // 1.25x and 1.5x; text is always rasterized at size * scale. A scale
    // that is not a positive finite number is taken as 1.
    void set_scale(float scale, bool snap_rects);
    float scale() const { return scale_; }
    bool snaps_rects() const { return snap_rects_; }

    // Where the text goes (lucid/gfx/subpixel_order.hpp): the stripe order
    // it is rasterized and blended for, and whether subpixel text can be
    // right there at all. Applies to text added afterwards; the default is
    // an opaque, untransformed RGB display. A retained UI repaints its text
    // when it changes (ui::Ui does).
    void set_text_target(const TextTarget& target) { target_ = target; }
    const TextTarget& text_target() const { return target_; }
    // `style` as this list draws it on its target: grayscale where subpixel
    // text cannot be right; a grayscale raster unfiltered (its mean is then
    // the pixel's exact coverage; pixel mode stays as it is); the raster's
    // axis that of the stripes.
    TextStyle style_on_target(const TextStyle& style) const;
    // Whether glyphs of `style` land on stacked stripes: then a glyph's x is
    // served by one of stacked_x_phases rasters and the shader shifts its
    // baseline's fraction down, so text keeps fractional baselines.
    bool stacks_text(const TextStyle& style) const;

    void set_layer(Layer layer) { layer_ = layer; }
    Layer layer() const { return layer_; }

    // Clips: push a rounded rectangle (logical units); it nests inside the
    // current clip. Instances added afterwards carry its index.
    Status push_clip(double x, double y, double width, double height, CornerRadii radii = {});
    void pop_clip();
    // Moves or resizes clip `index` (of clips(), not 0) in place, as if it
    // had been pushed so, and the clips nested in it with it: a retained UI
    // whose clipping box moved rewrites its table entry instead of the list.
    Status set_clip(std::size_t index, double x, double y, double width, double height, CornerRadii radii = {});
    std::span<const ClipRect> clips() const { return clips_; }

    Status add_rect(double x, double y, double width, double height, Rgba8 color);
    Status add_rect(double x, double y, double width, double height, const RectStyle& style);
    Status add_shadow(double x, double y, double width, double height, const ShadowStyle& style);
    Status add_image(double x, double y, double width, double height, const ImageEntry& image,
                     Rgba8 tint = {255, 255, 255, 255});

    // For both text calls: a glyph the cache cannot place (atlas_full) is
    // left out, the rest of the text is still added, and the first such
    // error is returned after it; any other error stops at once.
    // One line of laid-out text with its origin at (origin_x, baseline_y);
    // the baseline is rounded to a whole target pixel, except on stacked
    // stripes (stacks_text), where the shader shifts its fraction.
    Status add_text(GlyphCache& cache, const Font& font, double size_px, const LineLayout& line,
                    double origin_x, double baseline_y, const TextStyle& style);

    // Multi-line text (lucid/text/text_layout.hpp) with its layout origin at
    // (origin_x, origin_y): the top-left of the first line box. Each glyph
    // comes from the fallback chain's font it was laid out with.
    Status add_text_layout(GlyphCache& cache, const FontFallback& fonts, double size_px, const TextLayout& layout,
                           double origin_x, double origin_y, const TextStyle& style);

    // Text added so that each instance is known to come from its layout
    // glyph (ui/paint does): begin_text checks the style and size once, for
    // this list's scale; add_text_glyphs adds the glyphs with all their
    // passes (shadow, outline, glyph), with add_text_layout's errors.
    class TextRun {
        friend class DrawList;
        TextStyle style_;
        double target_size_ = 0;
        GlyphPasses passes_{};
        std::size_t pass_count_ = 0;
    };
    Result<TextRun> begin_text(double size_px, const TextStyle& style) const;
    // Where add_text_glyphs put an instance: its corner from its pass's pen
    // pixel and baseline row, and the shift variant the pen chose (what a
    // retained UI needs to move the instance without placing the glyph again).
    struct PlacedInstance {
        std::int32_t left = 0, top = 0;
        std::int32_t variant = 0;
        std::uint8_t pass = 2;  // 0: the text's shadow, 1: its outline, 2: the glyph
    };
    std::size_t pass_count(const TextRun& run) const { return run.pass_count_; }
    // A run of layout glyphs, glyph by glyph with all their passes, placed
    // as add_text_layout places them; `placed` gains, per instance added,
    // its glyph's index in `glyphs` and where it went. A full atlas leaves glyphs out (`left_out` counts the glyphs it
    // left a pass of) and returns the first such error after the rest; any
    // other error stops at once.
    struct PlacedRunInstance {
        std::uint32_t glyph = 0;
        PlacedInstance at{};
    };
    Status add_text_glyphs(GlyphCache& cache, const FontFallback& fonts, const TextRun& run,
                           std::span<const TextGlyph> glyphs, double origin_x, double origin_y,
                           std::vector<PlacedRunInstance>& placed, std::size_t& left_out);

    // Replaces one instance of a layer in place (retained UIs re-emit a node).
    void set_instance(Layer layer, std::size_t index, const Instance& instance);
    // The bulk forms, for retained UIs that copy instances a DrawList made:
    // append_slots adds `painted` as they are (their clips included), then
    // empty instances (zero-sized: they draw nothing) under the current
    // clip, `count` in all (at least painted.size()), to the current layer;
    // rewrite_slots names `count` instances of a layer from `first` (clamped
    // to the layer's size). Both mark their range dirty once and return it
    // to be overwritten in place; the span is valid until the next call
    // that adds instances.
    std::span<Instance> append_slots(std::span<const Instance> painted, std::size_t count);
    std::span<Instance> rewrite_slots(Layer layer, std::size_t first, std::size_t count);

    std::span<const Instance> layer_instances(Layer layer) const { return layers_[index(layer)].instances; }
    std::size_t size() const;  // all layers
    // All layers in draw order, copied (for tests and CPU rendering).
    std::vector<Instance> flattened() const;

    // Unique per DrawList object, so a renderer knows whose ranges it holds.
    std::uint64_t id() const { return id_; }

    // Dirty tracking for the renderer.
    std::span<const InstanceRange> dirty_ranges(Layer layer) const { return layers_[index(layer)].dirty; }
    bool clips_dirty() const { return clips_dirty_; }
    void mark_uploaded();

private:
    struct LayerData {
        std::vector<Instance> instances;
        std::vector<InstanceRange> dirty;
    };
    static std::size_t index(Layer l) { return static_cast<std::size_t>(l); }
    void push(const Instance& instance);
    // The passes of `style`, back to front; returns how many.
    std::size_t glyph_passes(const TextStyle& style, GlyphPasses& passes) const;
    // One glyph at a pen position and baseline already in target pixels.
    struct PlacedGlyph {  // what one glyph's passes added
        std::array<PlacedInstance, 3> instances{};
        std::size_t count = 0;
    };
    // `placed`, when given, learns what it added.
    Status push_glyph(GlyphCache& cache, const Font& font, double target_size, GlyphId glyph, double pen_x,
                      double baseline, const TextStyle& style, const GlyphPass& pass, PlacedGlyph* placed = nullptr);
    // One pass of a layout glyph of `run`, at its place from the layout origin.
    Status push_layout_glyph(GlyphCache& cache, const FontFallback& fonts, const TextRun& run, const TextGlyph& g,
                             double origin_x, double origin_y, std::size_t pass, PlacedGlyph* placed = nullptr);
    std::uint8_t glyph_flags(const TextStyle& style) const;  // of a style on target
    // A baseline in target px as glyphs are placed on it.
    double placed_baseline(double baseline, bool stacked) const {
        return stacked ? baseline : std::floor(baseline + 0.5);
    }
    static void mark_dirty(LayerData& layer, std::size_t first, std::size_t count);

    std::uint64_t id_;
    std::array<LayerData, layer_count> layers_;
    // The clip's box in target px before nesting, its rect and parent.
    Result<ClipRect> clip_rect(double x, double y, double w, double h, const CornerRadii& radii) const;
    void nest_clip(std::size_t index);  // clips_[index]: its asked box shrunk to its parent's
    std::vector<ClipRect> clips_;          // [0] is "no clip"
    std::vector<ClipRect> clips_asked_;    // the same before nesting (set_clip re-nests from them)
    std::vector<std::uint16_t> clip_stack_;
    Layer layer_ = Layer::content;
    float scale_ = 1.0f;
    bool snap_rects_ = false;
    TextTarget target_{};
    bool clips_dirty_ = true;
};

}  // namespace lucid

#include <lucid/gfx/draw_list.hpp>

#include <algorithm>
#include <atomic>
#include <string>
#include <utility>
#include <cmath>

#include <lucid/gfx/image_atlas.hpp>
#include <lucid/text/glyph_placement.hpp>

namespace lucid {

namespace {

// Farther than this from the origin a float can no longer address whole
// pixels exactly; nothing that far is on any framebuffer (16384 px max).
constexpr double max_target_coordinate = 1 << 24;
// Past this many separate dirty ranges per layer, the closest ones merge:
// a few wasted bytes cost less than many small uploads.
constexpr std::size_t max_dirty_ranges = 16;

bool on_float_grid(double v) { return std::fabs(v) < max_target_coordinate; }

bool finite(std::initializer_list<double> values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

Status check_box(double x, double y, double w, double h, const char* what) {
    if (!finite({x, y, w, h})) {
        return make_error(ErrorCode::invalid_argument, std::string(what) + " coordinates must be finite");
    }
    if (w < 0 || h < 0) return make_error(ErrorCode::invalid_argument, std::string(what) + " size must not be negative");
    if (!on_float_grid(x) || !on_float_grid(y) || !on_float_grid(x + w) || !on_float_grid(y + h)) {
        return make_error(ErrorCode::invalid_argument, std::string(what) + " lies beyond +-2^24 px");
    }
    return Ok{};
}

Status check_radii(const CornerRadii& r) {
    for (float v : {r.top_left, r.top_right, r.bottom_right, r.bottom_left}) {
        if (!std::isfinite(v) || v < 0 || v > max_corner_radius_px) {
            return make_error(ErrorCode::invalid_argument, "corner radii must be within [0, 4095] px");
        }
    }
    return Ok{};
}

std::uint16_t radius_units(float px) {
    return static_cast<std::uint16_t>(std::lround(std::clamp(px, 0.0f, max_corner_radius_px) * radius_units_per_px));
}

void store_radii(Instance& inst, const CornerRadii& r, float scale) {
    inst.atlas_x = radius_units(r.top_left * scale);
    inst.atlas_y = radius_units(r.top_right * scale);
    inst.atlas_w = radius_units(r.bottom_right * scale);
    inst.atlas_h = radius_units(r.bottom_left * scale);
}

// Stacked stripes: the nearest of `phases` x rasters (the pen's pixel moves
// on where the fraction rounds up), and the shader shifts the baseline's
// fraction down from its row. Out of line and by value, so the common path
// of push_glyph keeps its placement in registers.
struct StackedPlacement {
    SplitShift split;
    double pixel_x, row;
};
[[gnu::noinline]] StackedPlacement place_stacked(GlyphPlacement at, double baseline, int phases) {
    int phase = static_cast<int>(std::lround(at.shift * phases));
    if (phase == phases) {
        at.pixel_x += 1;
        phase = 0;
    }
    const double row = std::floor(baseline);
    float fraction = static_cast<float>(baseline - row);
    if (fraction >= 1.0f) fraction = std::nextafter(1.0f, 0.0f);  // a fraction rounded up to 1 in float
    return {{ShiftVariant{phase, phases, ShiftSpacing::pixel}, fraction}, at.pixel_x, row};
}

}  // namespace

Status check_text_style(const TextStyle& style) {
    const float k = style.coverage_adjust;
    if (!std::isfinite(k)) {
        return make_error(ErrorCode::invalid_argument, "coverage adjustment must be finite");
    }
    if (style.shift_variants < 1 || style.shift_variants > max_shift_variants) {
        return make_error(ErrorCode::invalid_argument, "shift variants must be 1 to " +
                                                           std::to_string(max_shift_variants) + ", not " +
                                                           std::to_string(style.shift_variants));
    }
    if (!valid_pixel_variant_count(style.stacked_x_phases)) {
        return make_error(ErrorCode::invalid_argument, "stacked x phases must be 1, 2, 3, 4, 6, 9 or 12, not " +
                                                           std::to_string(style.stacked_x_phases));
    }
    if (style.shift_spacing != ShiftSpacing::subpixel && style.shift_spacing != ShiftSpacing::pixel) {
        return make_error(ErrorCode::invalid_argument, "shift spacing must be subpixel or pixel");
    }
    if (style.shift_kernel != ShiftKernel::cubic && style.shift_kernel != ShiftKernel::linear) {
        return make_error(ErrorCode::invalid_argument, "shift kernel must be cubic or linear");
    }
    if (style.quality != TextQuality::standard && style.quality != TextQuality::exact) {
        return make_error(ErrorCode::invalid_argument, "text quality must be standard or exact");
    }
    if (style.curve == CoverageCurve::linear && std::fabs(k) > max_linear_coverage_adjust) {
        return make_error(ErrorCode::invalid_argument,
                          "linear coverage adjustment must be within [-10, 10]");
    }
    if (style.curve == CoverageCurve::pow &&
        (k < min_pow_coverage_exponent || k > max_pow_coverage_exponent)) {
        return make_error(ErrorCode::invalid_argument,
                          "pow coverage exponent must be within [0.1, 10] (1 is neutral)");
    }
    for (const auto& [halo, name] : {std::pair{&style.outline, "outline"}, std::pair{&style.shadow, "shadow"}}) {
        if (!halo->enabled()) continue;
        if (!(halo->radius > 0.0f && halo->radius <= max_text_halo_px)) {  // NaN fails too
            return make_error(ErrorCode::invalid_argument,
                              std::string("text ") + name + " radius must be within (0, 8] px, not " +
                                  std::to_string(halo->radius));
        }
        if (!(std::fabs(halo->offset_x) <= max_text_halo_offset_px) ||
            !(std::fabs(halo->offset_y) <= max_text_halo_offset_px)) {
            return make_error(ErrorCode::invalid_argument,
                              std::string("text ") + name + " offset must be finite and within 64 px");
        }
    }
    return Ok{};
}

namespace {
std::atomic<std::uint64_t> next_draw_list_id{1};
}

DrawList::DrawList() : id_(next_draw_list_id.fetch_add(1)) { clear(); }

void DrawList::clear() {
    for (LayerData& l : layers_) {
        l.instances.clear();
        l.dirty.clear();
    }
    clips_.assign(1, ClipRect{});
    clips_asked_.assign(1, ClipRect{});
    clip_stack_.clear();
    clips_dirty_ = true;
    layer_ = Layer::content;
}

void DrawList::set_scale(float scale, bool snap_rects) {
    scale_ = std::isfinite(scale) && scale > 0 ? scale : 1.0f;
    snap_rects_ = snap_rects;
}

std::size_t DrawList::size() const {
    std::size_t n = 0;
    for (const LayerData& l : layers_) n += l.instances.size();
    return n;
}

std::vector<Instance> DrawList::flattened() const {
    std::vector<Instance> all;
    all.reserve(size());
    for (const LayerData& l : layers_) all.insert(all.end(), l.instances.begin(), l.instances.end());
    return all;
}

void DrawList::mark_dirty(LayerData& layer, std::size_t first, std::size_t count) {
    auto& d = layer.dirty;
    // Extend the last range when contiguous (the common append case).
    if (!d.empty() && d.back().first + d.back().count >= first && d.back().first <= first) {
        const std::size_t end = std::max(d.back().first + d.back().count, first + count);
        d.back().count = end - d.back().first;
        return;
    }
    d.push_back({first, count});
    if (d.size() <= max_dirty_ranges) return;
    std::sort(d.begin(), d.end(), [](auto& a, auto& b) { return a.first < b.first; });
    std::size_t best = 0, best_gap = SIZE_MAX;
    for (std::size_t i = 0; i + 1 < d.size(); ++i) {
        const std::size_t end = d[i].first + d[i].count;
        const std::size_t gap = d[i + 1].first > end ? d[i + 1].first - end : 0;
        if (gap < best_gap) { best_gap = gap; best = i; }
    }
    const std::size_t end = std::max(d[best].first + d[best].count, d[best + 1].first + d[best + 1].count);
    d[best].count = end - d[best].first;
    d.erase(d.begin() + static_cast<std::ptrdiff_t>(best) + 1);
}

void DrawList::push(const Instance& instance) {
    LayerData& l = layers_[index(layer_)];
    l.instances.push_back(instance);
    l.instances.back().clip = clip_stack_.empty() ? 0 : clip_stack_.back();
    mark_dirty(l, l.instances.size() - 1, 1);
}

void DrawList::set_instance(Layer layer, std::size_t i, const Instance& instance) {
    LayerData& l = layers_[index(layer)];
    if (i >= l.instances.size()) return;
    l.instances[i] = instance;
    mark_dirty(l, i, 1);
}

std::span<Instance> DrawList::append_slots(std::span<const Instance> painted, std::size_t count) {
    LayerData& l = layers_[index(layer_)];
    const std::size_t first = l.instances.size();
    count = std::max(count, painted.size());
    Instance empty{};
    empty.clip = clip_stack_.empty() ? 0 : clip_stack_.back();
    l.instances.insert(l.instances.end(), painted.begin(), painted.end());
    l.instances.resize(first + count, empty);
    if (count > 0) mark_dirty(l, first, count);
    return std::span<Instance>(l.instances).subspan(first);
}

std::span<Instance> DrawList::rewrite_slots(Layer layer, std::size_t first, std::size_t count) {
    LayerData& l = layers_[index(layer)];
    first = std::min(first, l.instances.size());
    count = std::min(count, l.instances.size() - first);
    if (count > 0) mark_dirty(l, first, count);
    return std::span<Instance>(l.instances).subspan(first, count);
}

void DrawList::mark_uploaded() {
    for (LayerData& l : layers_) l.dirty.clear();
    clips_dirty_ = false;
}

Result<ClipRect> DrawList::clip_rect(double x, double y, double w, double h, const CornerRadii& radii) const {
    if (auto ok = check_box(x, y, w, h, "clip"); !ok) return ok.error();
    if (auto ok = check_radii(radii); !ok) return ok.error();
    ClipRect c{};
    c.x0 = static_cast<float>(x * scale_);
    c.y0 = static_cast<float>(y * scale_);
    c.x1 = static_cast<float>((x + w) * scale_);
    c.y1 = static_cast<float>((y + h) * scale_);
    c.radii[0] = radius_units(radii.top_left * scale_);
    c.radii[1] = radius_units(radii.top_right * scale_);
    c.radii[2] = radius_units(radii.bottom_right * scale_);
    c.radii[3] = radius_units(radii.bottom_left * scale_);
    return c;
}

void DrawList::nest_clip(std::size_t i) {
    ClipRect& c = clips_[i];
    const ClipRect& asked = clips_asked_[i];
    c.x0 = asked.x0; c.y0 = asked.y0; c.x1 = asked.x1; c.y1 = asked.y1;
    if (c.parent) {
        // The box shrinks to the parent's (the vertex shader culls by it);
        // the rounded shapes of both are applied by the fragment shader.
        const ClipRect& p = clips_[c.parent];
        c.x0 = std::max(c.x0, p.x0); c.y0 = std::max(c.y0, p.y0);
        c.x1 = std::max(c.x0, std::min(c.x1, p.x1)); c.y1 = std::max(c.y0, std::min(c.y1, p.y1));
    }
}

Status DrawList::push_clip(double x, double y, double w, double h, CornerRadii radii) {
    auto c = clip_rect(x, y, w, h, radii);
    if (!c) return c.error();
    if (clips_.size() >= 65535) return make_error(ErrorCode::invalid_argument, "more than 65535 clips in one frame");
    if (clip_stack_.size() >= static_cast<std::size_t>(max_clip_depth)) {
        return make_error(ErrorCode::invalid_argument, "clips nest deeper than 16");
    }
    c->parent = clip_stack_.empty() ? 0 : clip_stack_.back();
    clips_.push_back(*c);
    clips_asked_.push_back(*c);
    nest_clip(clips_.size() - 1);
    clip_stack_.push_back(static_cast<std::uint16_t>(clips_.size() - 1));
    clips_dirty_ = true;
    return Ok{};
}

Status DrawList::set_clip(std::size_t index, double x, double y, double w, double h, CornerRadii radii) {
    if (index == 0 || index >= clips_.size()) {
        return make_error(ErrorCode::invalid_argument, "no clip " + std::to_string(index) + " to move");
    }
    auto c = clip_rect(x, y, w, h, radii);
    if (!c) return c.error();
    c->parent = clips_[index].parent;
    clips_[index] = *c;
    clips_asked_[index] = *c;
    // A clip's parent comes before it: one pass in order re-nests every
    // clip inside this one (the others come out as they were).
    for (std::size_t i = index; i < clips_.size(); ++i) nest_clip(i);
    clips_dirty_ = true;
    return Ok{};
}

void DrawList::pop_clip() {
    if (!clip_stack_.empty()) clip_stack_.pop_back();
}

Status DrawList::add_rect(double x, double y, double width, double height, Rgba8 color) {
    return add_rect(x, y, width, height, RectStyle{color});
}

Status DrawList::add_rect(double x, double y, double w, double h, const RectStyle& style) {
    if (auto ok = check_box(x * scale_, y * scale_, w * scale_, h * scale_, "rectangle"); !ok) return ok;
    if (auto ok = check_radii(style.radii); !ok) return ok;
    if (!std::isfinite(style.border_width) || style.border_width < 0) {
        return make_error(ErrorCode::invalid_argument, "border width must be finite and not negative");
    }
    double x0 = x * scale_, y0 = y * scale_, x1 = (x + w) * scale_, y1 = (y + h) * scale_;
    if (snap_rects_) {
        x0 = std::round(x0); y0 = std::round(y0); x1 = std::round(x1); y1 = std::round(y1);
    }
    Instance inst{};
    inst.x = static_cast<float>(x0);
    inst.y = static_cast<float>(y0);
    inst.width = static_cast<float>(x1 - x0);
    inst.height = static_cast<float>(y1 - y0);
    store_radii(inst, style.radii, scale_);
    inst.color = pack_rgba8(style.fill);
    inst.color2 = pack_rgba8(style.border);
    inst.param0 = snap_rects_ && style.border_width > 0 ? std::max(1.0f, std::round(style.border_width * scale_))
                                                        : style.border_width * scale_;
    inst.kind = static_cast<std::uint8_t>(InstanceKind::rect);
    push(inst);
    return Ok{};
}

Status DrawList::add_shadow(double x, double y, double w, double h, const ShadowStyle& s) {
    if (auto ok = check_box(x * scale_, y * scale_, w * scale_, h * scale_, "shadow"); !ok) return ok;
    if (auto ok = check_radii(s.radii); !ok) return ok;
    if (!finite({s.spread, s.offset_x, s.offset_y})) {
        return make_error(ErrorCode::invalid_argument, "shadow spread and offsets must be finite");
    }
    if (!std::isfinite(s.blur) || s.blur < 0 || s.blur > max_shadow_blur_px) {
        return make_error(ErrorCode::invalid_argument, "shadow blur must be within [0, 256] px");
    }
    const double x0 = (x + s.offset_x - s.spread) * scale_, y0 = (y + s.offset_y - s.spread) * scale_;
    const double sw = std::max(0.0, (w + 2 * s.spread) * scale_), sh = std::max(0.0, (h + 2 * s.spread) * scale_);
    if (!on_float_grid(x0) || !on_float_grid(y0) || !on_float_grid(x0 + sw) || !on_float_grid(y0 + sh)) {
        return make_error(ErrorCode::invalid_argument, "shadow lies beyond +-2^24 px");
    }
    Instance inst{};
    inst.x = static_cast<float>(x0);
    inst.y = static_cast<float>(y0);
    inst.width = static_cast<float>(sw);
    inst.height = static_cast<float>(sh);
    const auto grow = [&](float r) { return r > 0 ? std::max(0.0f, r + s.spread) : 0.0f; };
    store_radii(inst, {grow(s.radii.top_left), grow(s.radii.top_right), grow(s.radii.bottom_right), grow(s.radii.bottom_left)}, scale_);
    inst.color = pack_rgba8(s.color);
    inst.param0 = s.blur * scale_;
    inst.kind = static_cast<std::uint8_t>(InstanceKind::shadow);
    push(inst);
    return Ok{};
}

Status DrawList::add_image(double x, double y, double w, double h, const ImageEntry& image, Rgba8 tint) {
    if (auto ok = check_box(x * scale_, y * scale_, w * scale_, h * scale_, "image"); !ok) return ok;
    if (image.rect.width == 0 || image.rect.height == 0) {
        return make_error(ErrorCode::invalid_argument, "image entry is empty");
    }
    Instance inst{};
    double x0 = x * scale_, y0 = y * scale_, x1 = (x + w) * scale_, y1 = (y + h) * scale_;
    if (snap_rects_) {
        x0 = std::round(x0); y0 = std::round(y0); x1 = std::round(x1); y1 = std::round(y1);
    }
    inst.x = static_cast<float>(x0);
    inst.y = static_cast<float>(y0);
    inst.width = static_cast<float>(x1 - x0);
    inst.height = static_cast<float>(y1 - y0);
    inst.atlas_x = image.rect.x;
    inst.atlas_y = image.rect.y;
    inst.atlas_w = image.rect.width;
    inst.atlas_h = image.rect.height;
    inst.color = pack_rgba8(tint);
    inst.kind = static_cast<std::uint8_t>(InstanceKind::image);
    push(inst);
    return Ok{};
}

TextStyle DrawList::style_on_target(const TextStyle& style) const {
    TextStyle drawn = style;
    if (drawn.render != TextRender::grayscale && !subpixel_text_possible(target_)) drawn.render = TextRender::grayscale;
    if (drawn.render == TextRender::grayscale) {
        // The filter spreads edges to hide colour fringes grey text does not
        // have: unfiltered, the mean of a pixel's three samples, shifted, is
        // the area of the pixel the outline covers.
        if (drawn.raster.mode != RasterMode::pixel) drawn.raster.mode = RasterMode::lcd_unfiltered;
        drawn.raster.axis = RasterAxis::horizontal;
    } else {
        drawn.raster.axis = stacked_stripes(target_.order) ? RasterAxis::vertical : RasterAxis::horizontal;
    }
    if (drawn.quality == TextQuality::exact) {
        drawn.raster.curve_flatness_px = std::min(drawn.raster.curve_flatness_px, exact_flatness_px);
        drawn.raster.exact_size = true;
    }
    return drawn;
}

bool DrawList::stacks_text(const TextStyle& style) const {
    // As style_on_target decides it, without the copy (paint asks per node).
    return style.render != TextRender::grayscale && subpixel_text_possible(target_) &&
           stacked_stripes(target_.order) && style.raster.mode != RasterMode::pixel;
}

std::uint8_t DrawList::glyph_flags(const TextStyle& style) const {
    std::uint8_t flags = 0;
    if (style.render == TextRender::grayscale) flags |= flag_grayscale;
    if (style.render == TextRender::single_alpha) flags |= flag_single_alpha;
    if (style.curve == CoverageCurve::pow) flags |= flag_coverage_pow;
    if (style.render != TextRender::grayscale && blue_first(target_.order)) flags |= flag_blue_first;
    if (style.shift_kernel == ShiftKernel::linear) flags |= flag_linear_shift;
    return flags;
}

std::size_t DrawList::glyph_passes(const TextStyle& style, GlyphPasses& passes) const {
    std::size_t n = 0;
    const std::uint8_t stacked = style.raster.axis == RasterAxis::vertical && style.raster.mode != RasterMode::pixel
                                     ? std::uint8_t{flag_stacked}
                                     : std::uint8_t{0};
    // Halo entries are smooth grey samples at subpixel centres: shifted
    // linearly and averaged they are closer to the halo across the pixel
    // than through the cubic (tests/test_glyph_halo.cpp: 8.3/255 at most
    // against 9.2), so halos keep the linear shift whatever the text's kernel.
    const std::uint8_t halo_kernel = flag_linear_shift;
    // Halos first, so that no glyph's halo covers its neighbour's glyph.
    for (const auto& [halo, flags] : {std::pair{&style.shadow, std::uint8_t{flag_halo_soft}},
                                      std::pair{&style.outline, std::uint8_t{0}}}) {
        if (!halo->enabled()) continue;
        // The radius in target px, capped where a content scale past 8 would take it.
        const GlyphHalo entry{flags & flag_halo_soft ? HaloShape::soft : HaloShape::outline,
                              std::min(halo->radius * scale_, max_glyph_halo_px)};
        passes[n++] = {InstanceKind::glyph_halo, static_cast<std::uint8_t>(flags | stacked | halo_kernel), 0.0f,
                       halo->color,
                       static_cast<double>(halo->offset_x) * scale_, static_cast<double>(halo->offset_y) * scale_, entry};
    }
    passes[n++] = {InstanceKind::glyph, static_cast<std::uint8_t>(glyph_flags(style) | stacked), style.coverage_adjust,
                   style.color, 0, 0};
    return n;
}

// Inlined into each text call, so that a text's loop keeps its invariants in
// registers and no Status passes through a call per glyph.
[[gnu::always_inline]] inline Status DrawList::push_glyph(GlyphCache& cache, const Font& font, double target_size,
                                                          GlyphId glyph, double pen_x, double baseline,
                                                          const TextStyle& style, const GlyphPass& pass,
                                                          PlacedGlyph* placed) {
    pen_x += pass.dx;
    if (pass.dy != 0) baseline += std::round(pass.dy);  // halos keep the glyphs' rows (round is a call)
    // The pen's whole pixel and fraction first: the fraction picks the variant,
    // whose own box then places the bitmap.
    const GlyphPlacement at = place_glyph(pen_x, 0, style.subpixel_positioning);
    if (!on_float_grid(at.pixel_x)) return Ok{};  // far off any target (or infinite after scaling)
    SplitShift split{};
    double pen_pixel = at.pixel_x;
    const bool glyph_pass = pass.kind == InstanceKind::glyph;
    if ((pass.flags & flag_stacked) == 0) [[likely]] {
        const PenRaster pen = pen_raster(at, style, glyph_pass);
        split = pen.split;
        pen_pixel = pen.pixel_x;
    } else {
        const StackedPlacement stacked = place_stacked(
            at, baseline, uses_exact_phases(style, glyph_pass) ? exact_phases_per_px : style.stacked_x_phases);
        split = stacked.split;
        pen_pixel = stacked.pixel_x;
        baseline = stacked.row;
    }
    auto cached = cache.get_or_insert(font, glyph, target_size, style.raster, split.variant, pass.halo);
    if (!cached) return cached.error();
    if (cached->empty()) return Ok{};
    const double pixel_x = pen_pixel + cached->left;
    const double top = baseline + cached->top;
    if (!on_float_grid(pixel_x) || !on_float_grid(top)) return Ok{};  // far off any target
    Instance inst{};
    inst.x = static_cast<float>(pixel_x);
    inst.y = static_cast<float>(top);
    inst.width = cached->rect.width;
    inst.height = cached->rect.height;
    inst.atlas_x = cached->rect.x;
    inst.atlas_y = cached->rect.y;
    inst.atlas_w = cached->rect.width;
    inst.atlas_h = cached->rect.height;
    inst.color = pack_rgba8(pass.color);
    inst.param0 = split.remainder;
    inst.param1 = pass.param1;
    inst.kind = static_cast<std::uint8_t>(pass.kind);
    inst.flags = pass.flags;
    push(inst);
    if (placed) {
        const std::uint8_t pass_index = pass.kind != InstanceKind::glyph_halo ? 2 : (pass.flags & flag_halo_soft) ? 0 : 1;
        placed->instances[placed->count++] = {static_cast<std::int32_t>(inst.x - pen_pixel),
                                              static_cast<std::int32_t>(inst.y - baseline), split.variant.index,
                                              pass_index};
    }
    return Ok{};
}

Status DrawList::add_text(GlyphCache& cache, const Font& font, double size_px, const LineLayout& line,
                          double origin_x, double baseline_y, const TextStyle& style) {
    if (!std::isfinite(origin_x) || !std::isfinite(baseline_y)) {
        return make_error(ErrorCode::invalid_argument, "text origin must be finite");
    }
    auto run = begin_text(size_px, style);
    if (!run) return run.error();
    const double baseline = placed_baseline(baseline_y * scale_, stacks_text(style));
    const double origin = origin_x * scale_;
    Status full = Ok{};  // the first atlas_full: the glyphs that fit are still drawn
    for (std::size_t p = 0; p < run->pass_count_; ++p) {
        for (const PositionedGlyph& g : line.glyphs) {
            const double pen = origin + g.x * scale_;
            if (auto ok = push_glyph(cache, font, run->target_size_, g.glyph, pen, baseline, run->style_, run->passes_[p]);
                !ok) {
                if (ok.error().code != ErrorCode::atlas_full) return ok;
                if (full) full = ok;
            }
        }
    }
    return full;
}

Result<DrawList::TextRun> DrawList::begin_text(double size_px, const TextStyle& style) const {
    if (auto ok = check_text_style(style); !ok) return ok.error();
    TextRun run;
    run.target_size_ = size_px * scale_;
    if (auto ok = check_font_size(run.target_size_); !ok) return ok.error();
    run.style_ = style_on_target(style);
    run.pass_count_ = glyph_passes(run.style_, run.passes_);
    return run;
}

// Glyph positions (alignment included) are relative to the layout origin;
// baselines snap to whole target pixels (but on stacked stripes), pens keep
// their fractions.
[[gnu::always_inline]] inline Status DrawList::push_layout_glyph(GlyphCache& cache, const FontFallback& fonts,
                                                                 const TextRun& run, const TextGlyph& g,
                                                                 double origin_x, double origin_y, std::size_t pass,
                                                                 PlacedGlyph* placed) {
    if (g.font >= fonts.size()) return make_error(ErrorCode::invalid_argument, "layout uses a font the chain lacks");
    const bool stacked = (run.passes_[pass].flags & flag_stacked) != 0;
    const double baseline = placed_baseline((origin_y + g.y) * scale_, stacked);
    const double pen = (origin_x + g.x) * scale_;
    return push_glyph(cache, fonts.font(g.font), run.target_size_, g.glyph, pen, baseline, run.style_, run.passes_[pass],
                      placed);
}

Status DrawList::add_text_glyphs(GlyphCache& cache, const FontFallback& fonts, const TextRun& run,
                                 std::span<const TextGlyph> glyphs, double origin_x, double origin_y,
                                 std::vector<PlacedRunInstance>& placed, std::size_t& left_out) {
    left_out = 0;
    if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
        return make_error(ErrorCode::invalid_argument, "text origin must be finite");
    }
    Status full = Ok{};  // the first atlas_full: the glyphs that fit are still drawn
    PlacedGlyph one;
    for (std::size_t j = 0; j < glyphs.size(); ++j) {
        one.count = 0;
        bool missing = false;
        for (std::size_t p = 0; p < run.pass_count_; ++p) {
            if (auto ok = push_layout_glyph(cache, fonts, run, glyphs[j], origin_x, origin_y, p, &one); !ok) {
                if (ok.error().code != ErrorCode::atlas_full) return ok;
                if (full) full = ok;
                missing = true;
            }
        }
        left_out += missing ? 1 : 0;
        for (std::size_t e = 0; e < one.count; ++e) placed.push_back({static_cast<std::uint32_t>(j), one.instances[e]});
    }
    return full;
}

Status DrawList::add_text_layout(GlyphCache& cache, const FontFallback& fonts, double size_px,
                                 const TextLayout& layout, double origin_x, double origin_y, const TextStyle& style) {
    if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
        return make_error(ErrorCode::invalid_argument, "text origin must be finite");
    }
    auto run = begin_text(size_px, style);
    if (!run) return run.error();
    Status full = Ok{};  // the first atlas_full: the glyphs that fit are still drawn
    for (std::size_t p = 0; p < run->pass_count_; ++p) {  // all shadows, then outlines, then glyphs
        for (const TextGlyph& g : layout.glyphs) {
            if (auto ok = push_layout_glyph(cache, fonts, *run, g, origin_x, origin_y, p); !ok) {
                if (ok.error().code != ErrorCode::atlas_full) return ok;
                if (full) full = ok;
            }
        }
    }
    return full;
}

}  // namespace lucid

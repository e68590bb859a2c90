#include "tools/lucid_report/line_error.hpp"

#include <cmath>
#include <utility>

#include "text/stb_truetype.hpp"

namespace lucid::report {

namespace ref = lucid::reference;

CorpusFont::CorpusFont(std::string name, Font font, std::shared_ptr<const std::vector<std::uint8_t>> bytes,
                       std::shared_ptr<const ref::ReferenceFont> reference)
    : name_(std::move(name)), font_(std::move(font)), bytes_(std::move(bytes)), reference_(std::move(reference)) {}

Result<CorpusFont> CorpusFont::open(const std::string& path, std::string name) {
    auto font = Font::load_file(path);
    if (!font) return font.error();
    auto bytes = std::make_shared<const std::vector<std::uint8_t>>(font->bytes().begin(), font->bytes().end());
    std::string error;
    auto reference = ref::ReferenceFont::open(*bytes, 0, &error);
    if (!reference)
        return make_error(ErrorCode::corrupt_font, "the exact reference cannot open " + path + ": " + error);
    return CorpusFont(std::move(name), std::move(font).value(), std::move(bytes),
                      std::make_shared<const ref::ReferenceFont>(std::move(*reference)));
}

Result<CorpusFont> open_corpus_font(const CorpusFontSpec& spec, const std::string& dejavu_dir,
                                    const std::string& liberation_dir) {
    return CorpusFont::open((spec.liberation ? liberation_dir : dejavu_dir) + "/" + spec.file, spec.name);
}

Result<std::vector<CorpusFont>> open_corpus_fonts(const LineCorpus& corpus, const std::string& dejavu_dir,
                                                  const std::string& liberation_dir) {
    std::vector<CorpusFont> fonts;
    for (const CorpusFontSpec* spec : corpus.fonts) {
        auto font = open_corpus_font(*spec, dejavu_dir, liberation_dir);
        if (!font) return font.error();
        fonts.push_back(std::move(font).value());
    }
    return fonts;
}

Status for_each_line(const std::vector<CorpusFont>& fonts, const LineCorpus& corpus, const std::u32string& text,
                     const std::function<Status(const LineCase&, double pen)>& visit) {
    for (const CorpusFont& font : fonts) {
        for (double size : corpus.sizes) {
            for (double pen : corpus.pens) {
                LineCase c;
                c.font = &font;
                c.size_px = size;
                c.pen_x = line_margin_px + pen;
                c.text = text;
                if (auto ok = visit(c, pen); !ok) return ok;
            }
        }
    }
    return Ok{};
}

ref::ReferenceColor to_reference_color(Rgba8 c) { return {c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0}; }

ref::ReferenceBlend to_reference_blend(BlendSpace space) {
    switch (space) {
        case BlendSpace::linear_light: return ref::ReferenceBlend::linear_light;
        case BlendSpace::gamma22: return ref::ReferenceBlend::gamma22;
        case BlendSpace::perceptual: break;
    }
    return ref::ReferenceBlend::perceptual;
}

ref::ReferenceSubpixelOrder to_reference_order(SubpixelOrder order) {
    switch (order) {
        case SubpixelOrder::bgr: return ref::ReferenceSubpixelOrder::bgr;
        case SubpixelOrder::vrgb: return ref::ReferenceSubpixelOrder::vrgb;
        case SubpixelOrder::vbgr: return ref::ReferenceSubpixelOrder::vbgr;
        default: return ref::ReferenceSubpixelOrder::rgb;
    }
}

Result<LineReference> prepare_line_reference(const LineCase& c) {
    if (!c.font) return make_error(ErrorCode::invalid_argument, "a line case needs a font");
    if (c.text.empty()) return make_error(ErrorCode::invalid_argument, "a line case needs a non-empty text");
    if (!std::isfinite(c.pen_x) || c.pen_x < 0)
        return make_error(ErrorCode::invalid_argument, "a line case's pen must be finite and inside the frame");
    if (!(c.baseline_fraction >= 0 && c.baseline_fraction < 1))
        return make_error(ErrorCode::invalid_argument, "a line case's baseline fraction must be in [0, 1)");
    auto layout = layout_line(c.font->font(), c.size_px, c.text, c.layout);
    if (!layout) return layout.error();

    LineReference out;
    out.layout = std::move(layout).value();
    // add_text rounds the baseline to a whole pixel (but on stacked
    // stripes): keep it whole, plus the case's fraction, so both renderers
    // put it in the same place.
    out.baseline = line_margin_px + std::ceil(out.layout.ascent) + c.baseline_fraction;
    double advance = out.layout.advance;
    const double scale = c.font->font().scale_for_size(c.size_px);
    for (const ref::PlacedGlyph& g : c.placed) {
        const auto glyph = static_cast<GlyphId>(std::max(g.glyph, 0));
        advance = std::max(advance, g.origin_x + c.font->font().advance_units(glyph) * scale);
    }
    const double right = std::ceil(c.pen_x + advance) + 2 * line_margin_px;
    const double bottom = std::ceil(out.baseline + out.layout.descent) + line_margin_px;
    if (!(right <= ref::max_reference_side && bottom <= ref::max_reference_side))
        return make_error(ErrorCode::invalid_argument, "the line of \"" + c.font->name() +
                                                           "\" is too large for the reference frame");
    out.width = static_cast<int>(right);
    out.height = static_cast<int>(bottom);

    out.options = c.reference;
    out.options.size_px = c.size_px;
    out.options.pen_x = c.pen_x;
    out.options.baseline_y = out.baseline;
    out.options.kerning = c.layout.kerning;
    out.options.foreground = to_reference_color(c.foreground);
    out.options.background = to_reference_color(c.background);
    out.options.blend = to_reference_blend(c.blend);
    out.options.order = to_reference_order(c.target.order);
    if (!subpixel_text_possible(c.target)) {  // Lucid draws it grayscale: the exact grayscale image
        out.options.subpixel = false;
        out.options.filter = ref::ReferenceFilter::none;
    }
    std::string error;
    if (c.placed.empty()) {
        out.exact = ref::render_reference_text(c.font->reference(), c.text, out.options, out.width, out.height, &error);
    } else {
        std::vector<ref::PlacedGlyph> placed = c.placed;
        for (ref::PlacedGlyph& g : placed) g.origin_x += c.pen_x;
        out.exact = ref::render_reference_glyphs(c.font->reference(), placed, out.options, out.width, out.height, &error);
    }
    if (!error.empty()) return make_error(ErrorCode::invalid_argument, "the exact reference rejected the line: " + error);
    return out;
}

Result<LineMeasurement> measure_line(HeadlessSession& gl, const LineCase& c, const LineReference& prepared,
                                     const TextStyle& style, const LineLayout* layout,
                                     const std::function<void(DrawList&)>& alter) {
    if (!c.font) return make_error(ErrorCode::invalid_argument, "a line case needs a font");
    TextStyle coloured = style;
    coloured.color = c.foreground;
    gl.cache.begin_frame();
    DrawList list;
    list.set_text_target(c.target);
    if (auto ok = list.add_text(gl.cache, c.font->font(), c.size_px, layout ? *layout : prepared.layout, c.pen_x,
                                prepared.baseline, coloured);
        !ok)
        return ok.error();
    if (alter) alter(list);
    auto image = render_offscreen(gl.renderer, list, gl.glyphs, prepared.width, prepared.height, c.background, c.blend);
    if (!image) return image.error();
    auto stats = ref::compare_with_reference(prepared.exact, image->pixels, prepared.options);
    if (!stats) return make_error(ErrorCode::invalid_argument, "the GL image and the reference differ in size");
    return LineMeasurement{*stats, std::move(image).value()};
}

Result<LineMeasurement> measure_line(HeadlessSession& gl, const LineCase& c, const TextStyle& style) {
    auto prepared = prepare_line_reference(c);
    if (!prepared) return prepared.error();
    return measure_line(gl, c, *prepared, style);
}

LineLayout with_demo_placement(const Font& font, double size_px, LineLayout line) {
    const double scale = font.scale_for_size(size_px);
    for (PositionedGlyph& g : line.glyphs) {
        int advance = 0, lsb = 0;
        stbtt_GetGlyphHMetrics(&font.stb_info(), static_cast<int>(g.glyph), &advance, &lsb);
        g.x += lsb * scale - std::floor(lsb * scale * 3) / 3;
    }
    return line;
}

ref::ErrorStats quantization_floor(const LineReference& prepared) {
    // Same size by construction, so the comparison cannot fail.
    return ref::compare_with_reference(prepared.exact, ref::quantize_rgba8(prepared.exact), prepared.options)
        .value_or(ref::ErrorStats{});
}

}  // namespace lucid::report

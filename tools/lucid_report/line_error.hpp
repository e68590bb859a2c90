// The accuracy instrument: one line of text rendered through Lucid's real GL
// path (layout_line, DrawList::add_text, render_offscreen on the session's
// renderer, atlas and cache) and by the exact reference renderer
// (tests/reference) with matching options, and the error between the two.
//
// Used by lucid-report's sections and by tests/test_accuracy.cpp, so the
// figures in docs/ACCURACY.md and the bounds the test holds come from the
// same measurement.
//
// Two steps, because the reference is the expensive half and does not depend
// on Lucid's TextStyle: prepare_line_reference() once per case, then
// measure_line() for every style (flatness, coverage, render mode) under test.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/offscreen_render.hpp>
#include "reference/exact_text_reference.hpp"
#include <lucid/text/line_layout.hpp>

namespace lucid::report {

// One font of a corpus: Lucid's Font and the reference's own view of a
// separate copy of the same file (the reference shares nothing with Lucid).
class CorpusFont {
public:
    // `name` labels tables and messages ("DejaVu Sans"). Errors: those of
    // Font::load_file, and corrupt_font when the reference cannot open it.
    static Result<CorpusFont> open(const std::string& path, std::string name);

    const std::string& name() const { return name_; }
    const Font& font() const { return font_; }
    const reference::ReferenceFont& reference() const { return *reference_; }

private:
    CorpusFont(std::string name, Font font, std::shared_ptr<const std::vector<std::uint8_t>> bytes,
               std::shared_ptr<const reference::ReferenceFont> reference);
    std::string name_;
    Font font_;
    std::shared_ptr<const std::vector<std::uint8_t>> bytes_;  // what reference_ views; never moves
    std::shared_ptr<const reference::ReferenceFont> reference_;
};

// The fonts of the accuracy corpus (issue #6): sans, serif, mono, bold, condensed.
struct CorpusFontSpec {
    const char* name;  // "DejaVu Sans"
    const char* file;  // in the DejaVu or the Liberation font directory
    bool liberation;
};
inline constexpr CorpusFontSpec corpus_fonts[] = {
    {"DejaVu Sans", "DejaVuSans.ttf", false},
    {"DejaVu Serif", "DejaVuSerif.ttf", false},
    {"DejaVu Sans Mono", "DejaVuSansMono.ttf", false},
    {"DejaVu Sans Bold", "DejaVuSans-Bold.ttf", false},
    {"Liberation Sans Narrow", "LiberationSansNarrow-Regular.ttf", true},
};
Result<CorpusFont> open_corpus_font(const CorpusFontSpec& spec, const std::string& dejavu_dir,
                                    const std::string& liberation_dir);

// Frame margin: callers put it into pen_x (plus the pen's fraction); the
// right side gets twice as much, for glyphs that overhang their advance.
inline constexpr int line_margin_px = 4;

// The text every line corpus sets: round, straight, diagonal, kerned, digits.
inline constexpr const char* corpus_sample_text = "Hamburgefonstiv AVA 0.1";

struct LineCase;

// A corpus of lines: every font at every size and pen fraction.
struct LineCorpus {
    std::vector<const CorpusFontSpec*> fonts;
    std::vector<double> sizes, pens;
};
Result<std::vector<CorpusFont>> open_corpus_fonts(const LineCorpus& corpus, const std::string& dejavu_dir,
                                                  const std::string& liberation_dir);
// Calls `visit` with one case per font (of `fonts`, opened from the corpus),
// size and pen, in that order: `text` at the frame margin plus the pen's
// fraction (also passed as it is in the corpus), the case's other fields at
// their defaults. Stops at the first error.
Status for_each_line(const std::vector<CorpusFont>& fonts, const LineCorpus& corpus, const std::u32string& text,
                     const std::function<Status(const LineCase&, double pen)>& visit);

struct LineCase {
    const CorpusFont* font = nullptr;
    double size_px = 16;
    double pen_x = line_margin_px;  // line origin, px from the frame's left edge (fraction = subpixel offset)
    std::u32string text;
    Rgba8 foreground{0, 0, 0, 255}, background{255, 255, 255, 255};
    BlendSpace blend = BlendSpace::perceptual;  // the GL target; the reference blends the same way
    LineLayoutOptions layout{};
    // What the DrawList draws for (lucid/gfx/subpixel_order.hpp). The
    // reference follows it: its stripe order, or exact grayscale (one
    // unfiltered coverage per pixel) where subpixel text cannot be right.
    TextTarget target{};
    // Added to the whole-pixel baseline, in [0, 1): only text on stacked
    // stripes keeps it (elsewhere add_text rounds the baseline).
    double baseline_fraction = 0;
    // The reference's own switches (filter, subpixel, and any later one)
    // pass through; size, pen, baseline, colours, blend, kerning and (from
    // the target) the order are filled in from the fields above. For
    // grayscale text set subpixel false and filter none: the exact image.
    reference::ReferenceTextOptions reference{};
    // When not empty, the reference draws these glyphs (origin_x from the
    // pen, on the baseline) instead of laying `text` out: shaped text,
    // placed by HarfBuzz. `text` still sizes the frame (with these).
    std::vector<reference::PlacedGlyph> placed;
};

// The frame of one case and its exact image: independent of TextStyle.
struct LineReference {
    LineLayout layout;                         // Lucid's layout of case.text
    int width = 0, height = 0;
    double baseline = 0;                       // px from the top: whole, plus the case's baseline_fraction
    reference::ReferenceTextOptions options;   // exactly what the reference rendered
    reference::ReferenceImage exact;
};

// Errors: invalid_argument for a case without font or with an empty text,
// those of layout_line, and the reference's rejection as invalid_argument.
Result<LineReference> prepare_line_reference(const LineCase& line_case);

struct LineMeasurement {
    reference::ErrorStats stats;  // 8-bit levels over the touched pixels
    ImageRgba8 image;             // Lucid's pixels
};

// Renders the case with `style` (its colour replaced by case.foreground),
// glyphs placed from `layout` when given (to measure a deliberately altered
// placement), else from prepared.layout, and measures it against the
// reference. `alter`, when given, edits the list before it is drawn (to
// measure a deliberately altered instance, such as an earlier shader
// path). Starts a cache frame first, so a long corpus can evict.
// Errors: those of add_text and render_offscreen.
Result<LineMeasurement> measure_line(HeadlessSession& gl, const LineCase& line_case, const LineReference& prepared,
                                     const TextStyle& style, const LineLayout* layout = nullptr,
                                     const std::function<void(DrawList&)>& alter = {});

// prepare_line_reference and measure_line in one call, for a single style.
Result<LineMeasurement> measure_line(HeadlessSession& gl, const LineCase& line_case, const TextStyle& style = {});

// The best any 8-bit renderer could do: the reference rounded to 8 bits,
// measured the same way.
reference::ErrorStats quantization_floor(const LineReference& prepared);

// The article demo's placement flaw, for measuring it: each bitmap put at
// pen + lsb * scale, although its 3x raster starts at floor(lsb * 3 * scale) / 3,
// so glyphs land up to 1/3 px off. Returns the altered copy of `line`.
LineLayout with_demo_placement(const Font& font, double size_px, LineLayout line);

// The colour cases of the accuracy corpus (issue #6).
struct ColourCase {
    const char* name;
    Rgba8 foreground, background;
};
inline constexpr ColourCase dark_on_light{"dark on light", {0, 0, 0, 255}, {255, 255, 255, 255}};
inline constexpr ColourCase light_on_dark{"light on dark", {240, 240, 232, 255}, {24, 26, 32, 255}};
inline constexpr ColourCase colour_on_colour{"colour on colour", {30, 140, 255, 255}, {120, 40, 30, 255}};
inline constexpr ColourCase translucent{"translucent (alpha 128)", {200, 30, 60, 128}, {230, 240, 200, 255}};
inline constexpr ColourCase colour_cases[] = {dark_on_light, light_on_dark, colour_on_colour, translucent};

// Bounds that tests/test_accuracy.cpp holds on llvmpipe, in 8-bit levels
// over the touched pixels, and that docs/ACCURACY.md states.
inline constexpr double max_line_mean_error = 4.5;    // every line's mean
inline constexpr double max_corpus_mean_error = 3.0;  // a corpus's mean of line means
inline constexpr double min_corpus_psnr_db = 33.0;    // a corpus's mean PSNR
// Grayscale text against exact pixel coverage, and text on stacked stripes
// against its exact image, at most this many times the error of RGB
// subpixel text against its own on the same lines (issue #19); each line
// within this many times max_line_mean_error.
inline constexpr double max_mode_error_ratio = 1.5;
// How much worse than Lucid's default the demo's flaws must measure at least.
inline constexpr double min_stb_flatness_error_ratio = 2.0;
inline constexpr double min_demo_placement_error_ratio = 4.0;

reference::ReferenceColor to_reference_color(Rgba8 c);
reference::ReferenceBlend to_reference_blend(BlendSpace space);
// The reference's stripe order for a striped SubpixelOrder (rgb otherwise).
reference::ReferenceSubpixelOrder to_reference_order(SubpixelOrder order);

}  // namespace lucid::report

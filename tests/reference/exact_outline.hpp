// Exact glyph outlines for the reference renderer, and their flattening to
// polygons within a stated tolerance.
//
// stb_truetype supplies the font's tables, cmap, hmtx advances and kerning.
// TrueType ('glyf') outlines are read here rather than through
// stbtt_GetGlyphShape, because that function rounds: it computes each implied
// on-curve point as (a + b) >> 1, dropping half a font unit whenever a + b is
// odd (8148 of the 14201 implied points of DejaVu Sans), and it truncates
// scaled composite components to whole units. The reader below keeps every
// coordinate in double, so TrueType outlines are exact. CFF outlines still
// come from stbtt_GetGlyphShape, which truncates them to whole font units
// (error below 1 unit): they are the one inexact input.
//
// Hinting is not applied (unhinted outlines, like Lucid's), and the
// ROUND_XY_TO_GRID flag of composites is ignored for the same reason.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "reference/exact_coverage.hpp"

namespace lucid::reference {

struct OutlineSegment {
    enum class Kind { line, quadratic, cubic };
    Kind kind = Kind::line;
    Point p0;  // start
    Point c0;  // control (quadratic, cubic)
    Point c1;  // second control (cubic)
    Point p1;  // end
};

// Closed: each segment starts where the previous one ended, the last ends at
// the first one's start.
using OutlineContour = std::vector<OutlineSegment>;

// Font units (y up) to pixels (y down).
struct Placement {
    double scale = 1.0;  // pixels per font unit
    double origin_x = 0.0;
    double baseline_y = 0.0;

    Point apply(Point font_units) const {
        return {origin_x + font_units.x * scale, baseline_y - font_units.y * scale};
    }
};

// Default flattening tolerance: the polyline stays within 1e-4 of a subpixel
// width (1/3 px) of the true curve. The area between a curve and its chords
// inside a cell is at most tolerance * (outline length in the cell), 2/3 of
// that for quadratic arcs; for a 1/3 x 1 px cell crossed once (length <= 1.06
// px) the coverage error is below 1.1e-4 (7e-5 for TrueType), 1/36 of an
// 8-bit level.
inline constexpr double flatten_tolerance_px = 1e-4 / 3.0;

// Appends the polyline points of `segment` after its start point (p1 is
// included, p0 is not). Each curve is cut into n equal parameter steps, with n
// the smallest count whose chord-error bound (|B''|max / 8n^2) is within
// `tolerance`; the vertices lie exactly on the curve. A tolerance that is not
// finite and positive is replaced by flatten_tolerance_px.
void flatten_segment(const OutlineSegment& segment, double tolerance, Contour& out);

// Places the outline and flattens it: one polygon per contour.
std::vector<Contour> flatten_outline(std::span<const OutlineContour> outline, const Placement& placement,
                                     double tolerance = flatten_tolerance_px);

// Exact area of an outline (quadratic and cubic segments integrated in
// closed form by Green's theorem), signed like signed_area(): in font units
// with y up, counter-clockwise contours are positive.
double outline_signed_area(std::span<const OutlineContour> outline);

// One face of a font file. The file's bytes must outlive the object. The
// table directory and every glyf/loca read are bounds-checked; stb_truetype's
// own cmap/hmtx/kern parsing trusts the font, so only use trusted fonts.
class ReferenceFont {
public:
    // Returns nullopt (and a message in *error, when given) for files that
    // are not a font, a missing face, or missing required tables.
    static std::optional<ReferenceFont> open(std::span<const std::uint8_t> file, int face_index,
                                             std::string* error = nullptr);

    ReferenceFont(ReferenceFont&&) noexcept;
    ReferenceFont& operator=(ReferenceFont&&) noexcept;
    ~ReferenceFont();

    int units_per_em() const;
    int glyph_count() const;
    bool is_cff() const;
    int glyph_index(char32_t code_point) const;    // 0 (.notdef) when the font lacks it
    int advance_units(int glyph) const;            // 0 for glyph indices out of range
    int kerning_units(int left, int right) const;  // 0 for glyph indices out of range

    // The glyph's outline in font units, y up. Empty for glyphs without one
    // (space); nullopt when the glyph index is out of range or its data is
    // malformed.
    std::optional<std::vector<OutlineContour>> outline(int glyph) const;

private:
    struct Impl;
    explicit ReferenceFont(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace lucid::reference

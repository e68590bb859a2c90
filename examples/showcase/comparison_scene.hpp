// The showcase's scene: the article's comparison made live. Each row adds
// one step of the pipeline (pixel raster, 3x raster, LCD filter, subpixel
// positioning, dual-source blending), then the coverage adjustments, dark
// on light and light on dark. Built into a DrawList; no GL here.
#pragma once

#include <vector>

#include <lucid/gfx/draw_list.hpp>

namespace lucid::showcase {

struct SceneFonts {
    const Font* sans;
    const Font* sans_bold;
    const Font* serif;
};

inline constexpr int scene_width = 1180;
inline constexpr int scene_height = 624;

// A region of the rendered scene to show magnified beside its row.
struct MagnifierSpot {
    int src_x, src_y, src_w, src_h;  // pixels of the first rendering
    double dst_x, dst_y;             // top-left of the magnified copy
};
inline constexpr int magnification = 5;

// Fills `list` (cleared first) with the whole scene and lists the spots to
// magnify; add_magnifiers() then adds them from a first rendering.
Status build_comparison_scene(DrawList& list, GlyphCache& cache, const SceneFonts& fonts,
                              std::vector<MagnifierSpot>& spots);

// One rect per source pixel: the pixels exactly as the GPU produced them.
Status add_magnifiers(DrawList& list, const std::vector<MagnifierSpot>& spots,
                      const std::vector<std::uint8_t>& rgba, int width, int height);

}  // namespace lucid::showcase

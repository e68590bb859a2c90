// gfx/: the instance format and DrawList (no GL), the GL 4.5 renderer, the
// headless context and PNG I/O.
//
// Instance: the one POD record for every primitive. The whole UI is an array
// of these, drawn by one glDrawArraysInstanced. shaders/ui.vert mirrors this
// layout attribute by attribute; the static_asserts below pin it.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lucid {

enum class InstanceKind : std::uint8_t {
    rect = 0,    // rounded, bordered rectangle; anti-aliased by its signed distance
    glyph = 1,   // RGB atlas entry, subpixel shift, per-subpixel blending
    image = 2,   // RGBA8 image-atlas entry, tinted, premultiplied in the shader
    shadow = 3,  // analytic Gaussian shadow of a rounded rectangle
    glyph_halo = 4,  // a glyph's halo entry (lucid/text/glyph_halo.hpp: its grey coverage
                     // dilated or blurred), drawn as a grayscale glyph before the glyphs it rings
};

// Bits of Instance::flags.
enum InstanceFlag : std::uint8_t {
    flag_grayscale = 1u << 0,       // glyph: one coverage per pixel, plain premultiplied "over"
    flag_coverage_pow = 1u << 1,    // glyph: coverage_adjust is a pow exponent, else a linear slope
    flag_single_alpha = 1u << 2,    // glyph: per-subpixel colour but one blend weight per
                                    // pixel, as before dual-source blending (comparisons only)
    flag_halo_soft = 1u << 3,       // glyph_halo: the entry is a soft shadow, else an outline
                                    // (which pass of a text it is; the entry holds the shape)
    flag_blue_first = 1u << 4,      // glyph: the first subpixel is blue (BGR and VBGR displays)
    flag_stacked = 1u << 5,         // glyph, halo: a vertical raster (texel r, g, b top to bottom);
                                    // param0 shifts down instead of right
    flag_linear_shift = 1u << 6,    // glyph, halo: the shift interpolates linearly, not by Catmull-Rom (halos always)
                                    // (TextStyle::shift_kernel)
};

// How the shader moves a glyph's coverage by its subpixel shift, between
// the filtered subpixels of its entry (TextStyle::shift_kernel; measured in
// docs/ACCURACY.md, "Subpixel positioning").
enum class ShiftKernel : std::uint8_t {
    cubic,   // Catmull-Rom over four neighbouring subpixels (the default)
    linear,  // between the two nearest, the article's (the default before): 1.6x the error, the same shader time on llvmpipe
};

// Corner radii of rects and shadows, stored in the atlas fields, are in
// 1/16 px: up to 4095.9 px, exact for the radii a UI uses.
inline constexpr float radius_units_per_px = 16.0f;

struct Instance {                        // 48 bytes
    float x, y;                          //  8  top-left on the target, pixels (glyphs: whole pixels)
    float width, height;                 //  8  size in pixels (glyphs: the bitmap's texels)
    std::uint16_t atlas_x, atlas_y;      //  4  glyph/image: atlas texel of the top-left;
    std::uint16_t atlas_w, atlas_h;      //  4    rect/shadow: radii tl, tr, br, bl (1/16 px)
    std::uint32_t color;                 //  4  straight-alpha sRGB RGBA8, R in the low byte
    std::uint32_t color2;                //  4  rect: border colour (straight RGBA8)
    float param0;                        //  4  glyph, halo: shift [0,1) px (right, or down if stacked); rect: border width; shadow: blur sigma
    float param1;                        //  4  glyph: coverage adjustment; halo: 0
    std::uint16_t clip;                  //  2  index into the clip table; 0 = unclipped
    std::uint8_t kind;                   //  1  InstanceKind
    std::uint8_t flags;                  //  1  InstanceFlag bits
    std::uint32_t occlusion;             //  4  scene-depth test (pack_occlusion); 0 = none
};

static_assert(sizeof(Instance) == 48, "Instance must stay 48 bytes (shaders/ui.vert mirrors it)");
static_assert(offsetof(Instance, x) == 0);
static_assert(offsetof(Instance, atlas_x) == 16);
static_assert(offsetof(Instance, color) == 24);
static_assert(offsetof(Instance, color2) == 28);
static_assert(offsetof(Instance, param0) == 32);
static_assert(offsetof(Instance, param1) == 36);
static_assert(offsetof(Instance, clip) == 40);
static_assert(offsetof(Instance, kind) == 42);
static_assert(offsetof(Instance, flags) == 43);
static_assert(offsetof(Instance, occlusion) == 44);

// Occlusion by the application's 3D scene (world-anchored widgets): where
// the scene's depth texture (FrameDesc::scene_depth) holds a nearer depth
// than the instance's, the instance's coverage is multiplied by its occluded
// opacity, pixel by pixel, inside the one draw. The word packs the window
// depth in [0, 1] as 24-bit unorm (the precision of a D24 buffer) in the low
// bits and the occluded opacity as 8-bit unorm in the high byte. Depth 0 is
// the near plane, where nothing can be in front: the zero word never occludes.
inline constexpr std::uint32_t occlusion_depth_max = 0xFFFFFFu;

constexpr std::uint32_t pack_occlusion(double window_depth, float occluded_opacity) {
    // Not finite or out of range: clamped; NaN tests nothing (depth 0).
    const double d = window_depth > 0 ? (window_depth < 1 ? window_depth : 1.0) : 0.0;
    const float o = occluded_opacity > 0 ? (occluded_opacity < 1 ? occluded_opacity : 1.0f) : 0.0f;
    // Rounded down: never tested as farther than it is, so a surface at the
    // very same depth (stored rounded to nearest) does not hide it.
    const auto depth = static_cast<std::uint32_t>(d * occlusion_depth_max);
    const auto opacity = static_cast<std::uint32_t>(o * 255.0f + 0.5f);
    return depth == 0 ? 0u : depth | opacity << 24;
}
constexpr float occlusion_depth(std::uint32_t word) {
    return static_cast<float>(word & occlusion_depth_max) / static_cast<float>(occlusion_depth_max);
}
constexpr float occluded_opacity(std::uint32_t word) { return static_cast<float>(word >> 24) / 255.0f; }

// One entry of the clip table (an SSBO, std430): a rounded rectangle and the
// index of the clip it nests in, so nested clips stay exact without
// splitting the batch.
struct ClipRect {                        // 32 bytes
    float x0, y0, x1, y1;                // 16  target pixels
    std::uint16_t radii[4];              //  8  tl, tr, br, bl in 1/16 px
    std::uint32_t parent;                //  4  enclosing clip, 0 = none
    std::uint32_t padding;               //  4
};
static_assert(sizeof(ClipRect) == 32, "ClipRect mirrors the std430 struct in shaders/ui.frag");

// Deepest chain of nested clips the shader follows.
inline constexpr int max_clip_depth = 16;

}  // namespace lucid

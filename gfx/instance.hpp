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
    rect = 0,   // solid axis-aligned rectangle, exact area anti-aliasing
    glyph = 1,  // RGB atlas entry, subpixel shift, per-subpixel blending
};

// Bits of Instance::flags.
enum InstanceFlag : std::uint8_t {
    flag_grayscale = 1u << 0,       // glyph: one coverage per pixel, plain premultiplied "over"
    flag_coverage_pow = 1u << 1,    // glyph: coverage_adjust is a pow exponent, else a linear slope
    flag_single_alpha = 1u << 2,    // glyph: per-subpixel colour but one blend weight per
                                    // pixel, as before dual-source blending (comparisons only)
};

struct Instance {                        // 40 bytes
    float x, y;                          //  8  top-left on the target, pixels (glyphs: whole pixels)
    float width, height;                 //  8  size in pixels (glyphs: the bitmap's texels)
    std::uint16_t atlas_x, atlas_y;      //  4  glyph: atlas texel of the bitmap's top-left
    std::uint16_t atlas_w, atlas_h;      //  4  glyph: bitmap size in texels
    std::uint32_t color;                 //  4  straight-alpha sRGB RGBA8, R in the low byte
    float shift;                         //  4  glyph: subpixel shift to the right, [0, 1) px
    float coverage_adjust;               //  4  glyph: linear slope delta, or pow exponent
    std::uint8_t kind;                   //  1  InstanceKind
    std::uint8_t flags;                  //  1  InstanceFlag bits
    std::uint16_t padding;               //  2  zero
};

static_assert(sizeof(Instance) == 40, "Instance must stay 40 bytes (shaders/ui.vert mirrors it)");
static_assert(offsetof(Instance, x) == 0);
static_assert(offsetof(Instance, atlas_x) == 16);
static_assert(offsetof(Instance, color) == 24);
static_assert(offsetof(Instance, shift) == 28);
static_assert(offsetof(Instance, coverage_adjust) == 32);
static_assert(offsetof(Instance, kind) == 36);
static_assert(offsetof(Instance, flags) == 37);

}  // namespace lucid

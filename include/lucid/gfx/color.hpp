// Colours in Lucid's API are 8-bit straight-alpha sRGB. Premultiplication
// happens in float on the GPU (vertex shader), never in 8 bits on the CPU.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <string_view>

#include <lucid/text/error.hpp>

namespace lucid {

struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    bool operator==(const Rgba8&) const = default;
};

// Packs R into the low byte: the GPU reads the bytes in memory order.
constexpr std::uint32_t pack_rgba8(Rgba8 c) {
    return std::uint32_t{c.r} | std::uint32_t{c.g} << 8 | std::uint32_t{c.b} << 16 |
           std::uint32_t{c.a} << 24;
}

// Where blending happens. perceptual: on the sRGB-encoded values (the
// default; balanced weights for dark-on-light and light-on-dark text).
// linear_light: GL_FRAMEBUFFER_SRGB on an sRGB target, exact transfer curves.
// gamma22: the same target, but colours decoded with pow(c, 2.2), the common
// shortcut; the framebuffer still encodes with the exact curve, so dark
// shades come out darker than asked (kept to measure that: docs/ACCURACY.md,
// "Colour transfer").
enum class BlendSpace : std::uint8_t { perceptual, linear_light, gamma22 };

// Whether the space blends in linear light, i.e. needs an sRGB target with
// GL_FRAMEBUFFER_SRGB.
constexpr bool blends_in_linear_light(BlendSpace space) { return space != BlendSpace::perceptual; }

// Parses "RRGGBB" or "RRGGBBAA" (an optional leading '#').
LUCID_API Result<Rgba8> parse_hex_color(std::string_view text);

// The exact IEC 61966-2-1 transfer functions (never pow 2.2), on [0, 1].
LUCID_API double srgb_to_linear(double encoded);
LUCID_API double linear_to_srgb(double linear);

// How the shaders turn an encoded colour channel in [0, 1] into the value
// they blend: unchanged (perceptual), srgb_to_linear, or pow(c, 2.2).
LUCID_API double decode_for_blend(double encoded, BlendSpace space);

}  // namespace lucid

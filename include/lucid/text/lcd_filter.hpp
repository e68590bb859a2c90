// FreeType's LCD filters: a 5-tap horizontal FIR over subpixels that trades
// a little of the 3x resolution for the absence of colour fringes.
#pragma once

#include <lucid/export.hpp>

#include <array>
#include <cstdint>
#include <span>

namespace lucid {

using LcdFilterWeights = std::array<std::uint8_t, 5>;  // in 1/256, summing to 256

// FT_LCD_FILTER_DEFAULT.
inline constexpr LcdFilterWeights lcd_filter_default{0x08, 0x4D, 0x56, 0x4D, 0x08};
// FT_LCD_FILTER_LIGHT: sharper, more fringing.
inline constexpr LcdFilterWeights lcd_filter_light{0x00, 0x55, 0x56, 0x55, 0x00};

// Filters `height` rows of `width` subpixels from `src` into `dst` (never in
// place: each output reads only unfiltered input). Subpixels outside a row
// count as zero. Rounds to nearest, so a fully covered run stays 255.
LUCID_API void apply_lcd_filter(std::span<const std::uint8_t> src, std::span<std::uint8_t> dst,
                      int width, int height, const LcdFilterWeights& weights = lcd_filter_default);

}  // namespace lucid

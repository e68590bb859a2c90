#include <lucid/text/lcd_filter.hpp>

#include <algorithm>
#include <cassert>

namespace lucid {

namespace {

// One subpixel with the row's ends counted as zero.
std::uint8_t filtered_at_edge(const std::uint8_t* in, int x, int width, const LcdFilterWeights& w) {
    unsigned sum = 128;  // rounding
    for (int k = 0; k < 5; ++k) {
        const int sx = x + k - 2;
        if (sx >= 0 && sx < width) sum += static_cast<unsigned>(w[k]) * in[sx];
    }
    return static_cast<std::uint8_t>(std::min(sum >> 8, 255u));
}

}  // namespace

// The interior has no bounds to check, so the compiler vectorizes it: with
// weights summing to 256 the sum is at most 128 + 255 * 256 = 65408, which
// fits 16 bits and never needs the clamp. Profiled on a glyph 8 em across at
// 48 px (issue #17), the filter was 60% of the raster time with the checks
// in every tap.
void apply_lcd_filter(std::span<const std::uint8_t> src, std::span<std::uint8_t> dst,
                      int width, int height, const LcdFilterWeights& weights) {
    assert(src.size() >= static_cast<std::size_t>(width) * height && dst.size() >= src.size());
    assert(src.empty() || src.data() != dst.data());  // two empty spans may share a null pointer
    const unsigned weight_sum = weights[0] + weights[1] + weights[2] + weights[3] + weights[4];
    const bool fits_16_bits = weight_sum <= 256;
    const std::uint16_t w0 = weights[0], w1 = weights[1], w2 = weights[2], w3 = weights[3], w4 = weights[4];
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* in = src.data() + static_cast<std::size_t>(y) * width;
        std::uint8_t* out = dst.data() + static_cast<std::size_t>(y) * width;
        const int interior_end = fits_16_bits ? width - 2 : 0;  // [2, width - 2) reads only inside the row
        int x = 0;
        for (; x < std::min(2, width); ++x) out[x] = filtered_at_edge(in, x, width, weights);
        for (; x < interior_end; ++x) {
            const std::uint16_t sum = static_cast<std::uint16_t>(
                128 + w0 * in[x - 2] + w1 * in[x - 1] + w2 * in[x] + w3 * in[x + 1] + w4 * in[x + 2]);
            out[x] = static_cast<std::uint8_t>(sum >> 8);
        }
        for (; x < width; ++x) out[x] = filtered_at_edge(in, x, width, weights);
    }
}

}  // namespace lucid

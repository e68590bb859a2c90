#include <lucid/text/lcd_filter.hpp>

#include <cassert>

namespace lucid {

void apply_lcd_filter(std::span<const std::uint8_t> src, std::span<std::uint8_t> dst,
                      int width, int height, const LcdFilterWeights& weights) {
    assert(src.size() >= static_cast<std::size_t>(width) * height && dst.size() >= src.size());
    assert(src.data() != dst.data());
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* in = src.data() + static_cast<std::size_t>(y) * width;
        std::uint8_t* out = dst.data() + static_cast<std::size_t>(y) * width;
        for (int x = 0; x < width; ++x) {
            unsigned sum = 128;  // rounding
            for (int k = 0; k < 5; ++k) {
                const int sx = x + k - 2;
                if (sx >= 0 && sx < width) sum += static_cast<unsigned>(weights[k]) * in[sx];
            }
            const unsigned value = sum >> 8;
            out[x] = static_cast<std::uint8_t>(value > 255 ? 255 : value);
        }
    }
}

}  // namespace lucid

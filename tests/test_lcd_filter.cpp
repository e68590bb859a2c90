#include <lucid/text/lcd_filter.hpp>

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

using namespace lucid;

TEST(LcdFilter, DefaultWeightsAreFreeTypesAndSumTo256) {
    EXPECT_EQ(lcd_filter_default, (LcdFilterWeights{0x08, 0x4D, 0x56, 0x4D, 0x08}));
    EXPECT_EQ(std::accumulate(lcd_filter_default.begin(), lcd_filter_default.end(), 0), 256);
    EXPECT_EQ(std::accumulate(lcd_filter_light.begin(), lcd_filter_light.end(), 0), 256);
}

TEST(LcdFilter, ImpulseSpreadsByTheWeights) {
    std::vector<std::uint8_t> src(9, 0), dst(9, 0xEE);
    src[4] = 255;
    apply_lcd_filter(src, dst, 9, 1);
    // round(255 * w / 256)
    EXPECT_EQ(dst, (std::vector<std::uint8_t>{0, 0, 8, 77, 86, 77, 8, 0, 0}));
}

TEST(LcdFilter, FilledAreaStaysFullyCovered) {
    std::vector<std::uint8_t> src(30, 0), dst(30);
    for (int i = 6; i < 24; ++i) src[i] = 255;
    apply_lcd_filter(src, dst, 30, 1);
    for (int i = 8; i < 22; ++i) EXPECT_EQ(dst[i], 255) << "subpixel " << i;
}

TEST(LcdFilter, PaddingReceivesTheSpillAndNoMore) {
    // Content starts at subpixel 6 (after 2 px of padding): the spill reaches
    // exactly two subpixels into the padding on each side.
    std::vector<std::uint8_t> src(24, 0), dst(24);
    for (int i = 6; i < 18; ++i) src[i] = 255;
    apply_lcd_filter(src, dst, 24, 1);
    EXPECT_EQ(dst[3], 0);
    EXPECT_EQ(dst[4], 8);   // 255*8/256 rounded
    EXPECT_EQ(dst[5], 85);  // 255*(8+77)/256 rounded
    EXPECT_EQ(dst[18], 85);
    EXPECT_EQ(dst[19], 8);
    EXPECT_EQ(dst[20], 0);
}

TEST(LcdFilter, ReadsOnlyUnfilteredInput) {
    // Filtering in place would feed outputs back in and break symmetry.
    std::vector<std::uint8_t> src{0, 0, 0, 200, 100, 0, 0, 0}, dst(8);
    apply_lcd_filter(src, dst, 8, 1);
    EXPECT_EQ(dst[1], (8 * 200 + 128) >> 8);
    EXPECT_EQ(dst[2], (77 * 200 + 8 * 100 + 128) >> 8);
    EXPECT_EQ(dst[3], (86 * 200 + 77 * 100 + 128) >> 8);
    EXPECT_EQ(dst[4], (77 * 200 + 86 * 100 + 128) >> 8);
    EXPECT_EQ(dst[5], (8 * 200 + 77 * 100 + 128) >> 8);
    EXPECT_EQ(dst[6], (8 * 100 + 128) >> 8);
}

TEST(LcdFilter, RowsAreIndependent) {
    std::vector<std::uint8_t> src{255, 0, 0, 0, 0, 255}, dst(6);
    apply_lcd_filter(src, dst, 3, 2);
    EXPECT_EQ(dst[2], 8);  // row 0's impulse at 0 reaches 2 but not row 1
    EXPECT_EQ(dst[3], 8);  // row 1's impulse at 5 reaches 3 but not row 0
}

// The interior is computed in 16 bits without bounds checks: every width
// from 0 to 40, random coverage, and weights summing to 256 or more (which
// take the checked path), against the definition computed tap by tap.
TEST(LcdFilter, EqualsTheDefinitionAtEveryWidthAndForAnyWeights) {
    std::uint32_t state = 12345;
    auto next = [&] { return state = state * 1664525u + 1013904223u; };
    const LcdFilterWeights heavy{0x40, 0x80, 0x80, 0x80, 0x40};  // sums to 640: clamps
    for (const LcdFilterWeights& w : {lcd_filter_default, lcd_filter_light, heavy}) {
        for (int width = 0; width <= 40; ++width) {
            const int height = 3;
            std::vector<std::uint8_t> src(static_cast<std::size_t>(width) * height), dst(src.size());
            for (auto& v : src) v = (next() >> 24) % 3 == 0 ? 255 : static_cast<std::uint8_t>(next() >> 24);
            apply_lcd_filter(src, dst, width, height, w);
            for (int y = 0; y < height; ++y) {
                for (int x = 0; x < width; ++x) {
                    unsigned sum = 128;
                    for (int k = 0; k < 5; ++k) {
                        const int sx = x + k - 2;
                        if (sx >= 0 && sx < width) sum += w[k] * src[static_cast<std::size_t>(y) * width + sx];
                    }
                    ASSERT_EQ(dst[static_cast<std::size_t>(y) * width + x], std::min(sum >> 8, 255u))
                        << "width " << width << " row " << y << " subpixel " << x;
                }
            }
        }
    }
}

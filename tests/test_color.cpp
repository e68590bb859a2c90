#include <lucid/gfx/color.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace lucid;

TEST(Color, ParsesSixAndEightDigitHex) {
    EXPECT_EQ(*parse_hex_color("ff8000"), (Rgba8{255, 128, 0, 255}));
    EXPECT_EQ(*parse_hex_color("#10203040"), (Rgba8{16, 32, 48, 64}));
    EXPECT_EQ(*parse_hex_color("aBcDeF"), (Rgba8{0xAB, 0xCD, 0xEF, 255}));
}

TEST(Color, RejectsMalformedHexWithTheReason) {
    for (const char* bad : {"", "fff", "12345", "1234567", "gg0000", "ff00zz", "#"}) {
        auto c = parse_hex_color(bad);
        ASSERT_FALSE(c) << bad;
        EXPECT_EQ(c.error().code, ErrorCode::invalid_argument);
        EXPECT_NE(c.error().message.find("colour"), std::string::npos);
    }
}

TEST(Color, PacksRedIntoTheLowByte) {
    EXPECT_EQ(pack_rgba8({0x11, 0x22, 0x33, 0x44}), 0x44332211u);
}

TEST(Color, SrgbTransferIsTheExactPiecewiseFunction) {
    EXPECT_DOUBLE_EQ(srgb_to_linear(0.0), 0.0);
    EXPECT_DOUBLE_EQ(srgb_to_linear(1.0), 1.0);
    EXPECT_DOUBLE_EQ(srgb_to_linear(0.04045), 0.04045 / 12.92);
    EXPECT_DOUBLE_EQ(srgb_to_linear(0.5), std::pow(0.555 / 1.055, 2.4));
    EXPECT_DOUBLE_EQ(linear_to_srgb(0.0031308), 0.0031308 * 12.92);
    // Not gamma 2.2: the two differ by more than 1% in the darks.
    EXPECT_GT(std::fabs(srgb_to_linear(0.1) - std::pow(0.1, 2.2)) / srgb_to_linear(0.1), 0.01);
}

TEST(Color, SrgbRoundTripsAll256Codes) {
    for (int i = 0; i < 256; ++i) {
        const double e = i / 255.0;
        EXPECT_NEAR(linear_to_srgb(srgb_to_linear(e)), e, 1e-12) << i;
    }
}

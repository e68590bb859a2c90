// lucid-render given issue #17's hostile fonts (tests/broken_fonts.hpp), run
// as a user would: it draws the whole text, the part of a glyph within the
// raster bound included, says once per font what it clipped, exits 0 and
// writes its image. Before, a glyph needing more than 4096 px stopped it
// with "glyph bitmap exceeds 4096 px" and no image.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <lucid/gfx/png_io.hpp>
#include "support/run_process.hpp"
#include "tests/broken_fonts.hpp"

namespace fs = std::filesystem;

namespace {

using lucid::test::ProcessResult;

std::size_t count(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

class LucidRenderHostileFonts : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lucid-render-hostile-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const char* name) const { return (dir_ / name).string(); }
    std::string write(const char* name, const lucid::test_fonts::Bytes& bytes) const {
        std::ofstream(path(name), std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                           static_cast<std::streamsize>(bytes.size()));
        return path(name);
    }
    // Black text on white: the red channel of a pixel of the image.
    static int red(const lucid::ImageRgba8& image, int x, int y) {
        return image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4];
    }
    fs::path dir_;
};

}  // namespace

// 'C' is 125 em long: 6000 px at 48 px. Pens at 8, 38 and 68 px (160 units
// at 0.1875 px per unit), baseline 60: A's square covers x 14..37, y 36..59;
// B's bar x 44..55, y 24..59; C's bar, clipped to 8 em, x 68..451, y 48..59.
TEST_F(LucidRenderHostileFonts, AGlyphPastEveryBitmapIsDrawnClippedAndTheRestOfTheTextToo) {
    const std::string font = write("oversized.ttf", lucid::test_fonts::oversized_glyph_font());
    const std::string png = path("oversized.png");
    const ProcessResult r = lucid::test::run_process(
        LUCID_RENDER_EXE, {"--font", font, "--size", "48", "--text", "ABCCC", "--y", "60", "--width", "200",
                           "--height", "80", "--out", png});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("glyph bitmap exceeds"), std::string::npos) << r.output;
    EXPECT_EQ(count(r.output, "lucid-render: warning: "), 1u) << r.output;
    EXPECT_NE(r.output.find("lucid-render: warning: '" + font + "': glyph 3 reaches 125.0 em from its origin"),
              std::string::npos)
        << r.output;
    auto image = lucid::read_png(png);
    ASSERT_TRUE(image) << image.error().message;
    ASSERT_EQ(image->width, 200);
    EXPECT_LT(red(*image, 26, 48), 10);   // A
    EXPECT_LT(red(*image, 50, 30), 10);   // B
    EXPECT_LT(red(*image, 150, 54), 10);  // C, within reach
    EXPECT_GT(red(*image, 40, 40), 245);  // between A and B
    EXPECT_GT(red(*image, 150, 40), 245); // above C
}

// Every '?' falls back to glyph 0, whose outline spans +-32 em: drawn as
// the square within reach, rasterized once, one warning for all of them.
// Pens 28.8 px apart from 8; the square covers 4.8..28.8 px of each.
TEST_F(LucidRenderHostileFonts, AFarReachingNotdefDrawsItsSquareForEveryMissingCharacter) {
    const std::string font = write("far-reaching.ttf", lucid::test_fonts::far_reaching_notdef_font());
    const std::string png = path("far.png");
    const ProcessResult r = lucid::test::run_process(
        LUCID_RENDER_EXE, {"--font", font, "--size", "48", "--text", "A??B", "--y", "60", "--width", "140",
                           "--height", "80", "--out", png, "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(count(r.output, "lucid-render: warning: "), 1u) << r.output;
    EXPECT_NE(r.output.find("glyph 0 reaches 32.0 em from its origin"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("instances: 4\n"), std::string::npos) << r.output;
    auto image = lucid::read_png(png);
    ASSERT_TRUE(image) << image.error().message;
    for (int pen : {8, 37, 66}) EXPECT_LT(red(*image, pen + 17, 48), 10) << pen;  // A and both '?'
    EXPECT_LT(red(*image, 94 + 10, 30), 10);                                     // B
    EXPECT_GT(red(*image, 40, 20), 245);
}

TEST_F(LucidRenderHostileFonts, ASceneWithTheHostileFontIsDrawnWithTheWarning) {
    write("oversized.ttf", lucid::test_fonts::oversized_glyph_font());
    const std::string scene = path("scene.json");
    std::ofstream(scene) << R"({"width": 200, "height": 80, "fonts": {"bad": "oversized.ttf"},
        "items": [{"type": "text", "font": "bad", "size": 48, "x": 8, "y": 60, "text": "ABC"}]})";
    const std::string png = path("scene.png");
    const ProcessResult r = lucid::test::run_process(LUCID_RENDER_EXE, {"--scene", scene, "--out", png});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(count(r.output, "lucid-render: warning: "), 1u) << r.output;
    auto image = lucid::read_png(png);
    ASSERT_TRUE(image) << image.error().message;
    EXPECT_LT(red(*image, 26, 48), 10);
    EXPECT_LT(red(*image, 150, 54), 10);
}

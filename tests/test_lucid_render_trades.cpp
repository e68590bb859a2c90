// lucid-render's settings for the trades of issue #6: --shift-variants,
// --shift-spacing and --blend gamma22 on the command line, and the same in
// scene files (docs/SCENE_FORMAT.md).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/gl_fixture.hpp"
#include "tools/lucid_render/command_line.hpp"
#include "tools/lucid_render/scene_file.hpp"

namespace lucid {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> with(std::vector<std::string> extra) {
    std::vector<std::string> a{"--font", "f.ttf", "--size", "16", "--text", "Hi", "--out", "o.png"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

std::string error_of(const std::vector<std::string>& args) {
    auto r = parse_render_command(args);
    return r ? std::string() : r.error().message;
}

TEST(LucidRenderTrades, CommandLineSetsVariantsSpacingAndGamma22) {
    auto defaults = parse_render_command(with({}));
    ASSERT_TRUE(defaults);
    EXPECT_EQ(defaults->job.style.shift_variants, 1);
    EXPECT_EQ(defaults->job.style.shift_spacing, ShiftSpacing::subpixel);
    auto r = parse_render_command(with({"--shift-variants", "3", "--shift-spacing", "pixel", "--blend", "gamma22"}));
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->job.style.shift_variants, 3);
    EXPECT_EQ(r->job.style.shift_spacing, ShiftSpacing::pixel);
    EXPECT_EQ(r->job.blend, BlendSpace::gamma22);
}

TEST(LucidRenderTrades, BadValuesNameTheOption) {
    for (const char* n : {"0", "5", "2.5", "two", ""}) {
        EXPECT_NE(error_of(with({"--shift-variants", n})).find("--shift-variants"), std::string::npos) << n;
    }
    EXPECT_NE(error_of(with({"--shift-variants", "9"})).find("1..4"), std::string::npos);
    EXPECT_NE(error_of(with({"--shift-spacing", "quarter"})).find("--shift-spacing"), std::string::npos);
    EXPECT_NE(error_of(with({"--blend", "pow"})).find("'gamma22'"), std::string::npos);
}

class SceneTrades : public test::GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        dir_ = fs::temp_directory_path() / ("lucid-trades-test-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override {
        fs::remove_all(dir_);
        GlTest::TearDown();
    }
    // A one-line scene; `text_fields` and `top_fields` are spliced in.
    Result<TextRenderOutput> scene(const std::string& text_fields, const std::string& top_fields = "") {
        const fs::path path = dir_ / "scene.json";
        std::ofstream(path) << R"({"width": 240, "height": 28, )" << top_fields << R"( "fonts": {"sans": ")"
                            << LUCID_DEJAVU_DIR << R"(/DejaVuSans.ttf"}, "items": [{"type": "text", "font": "sans",
                            "size": 15, "x": 4.6, "y": 19, "text": "Hamburgefonstiv oooooooo", "color": "1e2030" )"
                            << text_fields << "}]}";
        return render_scene_file(path.string());
    }
    fs::path dir_;
};

TEST_F(SceneTrades, ShiftVariantsAndGamma22AreSceneFields) {
    auto plain = scene("");
    ASSERT_TRUE(plain) << plain.error().message;
    auto thirds = scene(R"(, "shift_variants": 3, "shift_spacing": "pixel")");
    ASSERT_TRUE(thirds) << thirds.error().message;
    // A 1/3 px grid rasterizes exactly what the shader shifts exactly: the same pixels.
    EXPECT_LE(test::max_channel_difference(plain->image.pixels, thirds->image.pixels), 1);
    auto four = scene(R"(, "shift_variants": 4)");
    ASSERT_TRUE(four) << four.error().message;
    EXPECT_GT(four->glyphs_cached, plain->glyphs_cached);  // the o's pen fractions reach several variants
    auto pow22 = scene("", R"("blend": "gamma22",)");
    auto linear = scene("", R"("blend": "linear",)");
    ASSERT_TRUE(pow22 && linear);
    EXPECT_GE(test::max_channel_difference(pow22->image.pixels, linear->image.pixels), 2);
}

TEST_F(SceneTrades, BadFieldsNameTheirPath) {
    auto count = scene(R"(, "shift_variants": 0)");
    ASSERT_FALSE(count);
    EXPECT_NE(count.error().message.find("items[0].shift_variants"), std::string::npos) << count.error().message;
    auto spacing = scene(R"(, "shift_spacing": "half")");
    ASSERT_FALSE(spacing);
    EXPECT_NE(spacing.error().message.find("items[0].shift_spacing"), std::string::npos) << spacing.error().message;
    auto blend = scene("", R"("blend": "pow",)");
    ASSERT_FALSE(blend);
    EXPECT_NE(blend.error().message.find("gamma22"), std::string::npos) << blend.error().message;
}

}  // namespace
}  // namespace lucid

// Runs the real lucid-render executable, as a user would.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <lucid/gfx/png_io.hpp>
#include "support/run_process.hpp"
#include "support/test_fonts.hpp"

namespace fs = std::filesystem;

namespace {

using lucid::test::ProcessResult;

ProcessResult run(const std::vector<std::string>& args) { return lucid::test::run_process(LUCID_RENDER_EXE, args); }

class LucidRenderExe : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lucid-render-test-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string out(const char* name) const { return (dir_ / name).string(); }

    // Fails with one clear line containing `expected`, and leaves no file behind.
    void expect_refused(std::vector<std::string> args, const std::string& expected) {
        const std::string png = out("refused.png");
        args.push_back("--out");
        args.push_back(png);
        const ProcessResult r = run(args);
        EXPECT_NE(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("lucid-render: "), 0u) << r.output;
        EXPECT_FALSE(fs::exists(png));
    }
    fs::path dir_;
};

}  // namespace

TEST_F(LucidRenderExe, RendersAPngOfTheFramebufferWithStats) {
    const std::string png = out("ok.png");
    const ProcessResult r = run({"--font", lucid::test::dejavu_sans(), "--size", "16", "--text", "Lucid", "--x", "8.5",
                       "--out", png, "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("draw calls: 1\n"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("instances: 5\n"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("bytes uploaded: "), std::string::npos);
    EXPECT_NE(r.output.find("atlas occupancy: "), std::string::npos);
    auto image = lucid::read_png(png);
    ASSERT_TRUE(image) << image.error().message;
    EXPECT_GT(image->width, 40);
    EXPECT_EQ(image->pixels[3], 255);
    EXPECT_EQ(image->pixels[0], 255);  // white margin, top-left
}

TEST_F(LucidRenderExe, ExplicitSizeAndColoursAreHonoured) {
    const std::string png = out("size.png");
    const ProcessResult r = run({"--font", lucid::test::dejavu_sans(), "--size", "12", "--text", "x", "--width", "33",
                       "--height", "21", "--bg", "336699", "--fg", "ffffff", "--out", png});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto image = lucid::read_png(png);
    ASSERT_TRUE(image);
    EXPECT_EQ(image->width, 33);
    EXPECT_EQ(image->height, 21);
    EXPECT_EQ(image->pixels[0], 0x33);
    EXPECT_EQ(image->pixels[1], 0x66);
    EXPECT_EQ(image->pixels[2], 0x99);
}

TEST_F(LucidRenderExe, WrapsAlignsAndFallsBack) {
    const std::string png = out("wrap.png");
    const ProcessResult r = run({"--font", lucid::test::liberation("LiberationMono-Regular.ttf"), "--font",
                                 lucid::test::dejavu_sans(), "--size", "14", "--text", "one two three four five six\nsnow \u2603",
                                 "--wrap", "90", "--align", "right", "--out", png, "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto image = lucid::read_png(png);
    ASSERT_TRUE(image);
    EXPECT_GT(image->height, 4 * 14);  // at least four lines
    EXPECT_NE(r.output.find("draw calls: 1\n"), std::string::npos);
    const ProcessResult bad = run({"--font", lucid::test::dejavu_sans(), "--size", "14", "--text", "x", "--align", "justify",
                                   "--out", out("no.png")});
    EXPECT_NE(bad.exit_code, 0);
    EXPECT_NE(bad.output.find("--align"), std::string::npos);
}

TEST_F(LucidRenderExe, SubpixelOrderPicksTheStripesOrGrey) {
    const auto render = [&](const char* order, const char* extra = nullptr) {
        const std::string png = out((std::string(order) + ".png").c_str());
        std::vector<std::string> args{"--font", lucid::test::dejavu_sans(), "--size", "15", "--text", "Ravg",
                                      "--fg", "202020", "--bg", "e0e0e0", "--subpixel-order", order, "--out", png};
        if (extra) args.insert(args.end(), {"--mode", extra});
        const ProcessResult r = run(args);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        auto image = lucid::read_png(png);
        EXPECT_TRUE(image) << order;
        return image ? image->pixels : std::vector<std::uint8_t>{};
    };
    const auto rgb = render("rgb"), bgr = render("bgr"), none = render("none"), grey = render("rgb", "grayscale");
    ASSERT_FALSE(rgb.empty());
    ASSERT_EQ(bgr.size(), rgb.size());
    int coloured = 0;
    for (std::size_t i = 0; i < rgb.size(); i += 4) {
        EXPECT_EQ(bgr[i], rgb[i + 2]);
        EXPECT_EQ(bgr[i + 2], rgb[i]);
        coloured += rgb[i] != rgb[i + 2];
    }
    EXPECT_GT(coloured, 10);
    EXPECT_EQ(none, grey);  // no stripes: drawn grayscale
    // A background that is not opaque: nothing opaque to weigh stripes against, grey too.
    const auto over = [&](const char* bg, const char* mode) {
        const std::string png = out((std::string("over-") + bg + mode + ".png").c_str());
        const ProcessResult r = run({"--font", lucid::test::dejavu_sans(), "--size", "15", "--text", "Ravg", "--fg",
                                     "202020", "--bg", bg, "--mode", mode, "--out", png});
        EXPECT_EQ(r.exit_code, 0) << r.output;
        auto image = lucid::read_png(png);
        return image ? image->pixels : std::vector<std::uint8_t>{};
    };
    const auto translucent = over("e0e0e000", "subpixel");
    ASSERT_FALSE(translucent.empty());
    EXPECT_EQ(translucent, over("e0e0e000", "grayscale"));
    EXPECT_NE(over("e0e0e0ff", "subpixel"), over("e0e0e0ff", "grayscale"));
    // The scene path takes the order too: its text is drawn otherwise.
    const auto scene = [&](const char* order) {
        const std::string png = out((std::string("scene-") + order + ".png").c_str());
        const ProcessResult r = run({"--scene", std::string(LUCID_TEST_DATA_DIR) + "/scenes/panels.json",
                                     "--subpixel-order", order, "--out", png});
        EXPECT_EQ(r.exit_code, 0) << r.output;
        auto image = lucid::read_png(png);
        return image ? image->pixels : std::vector<std::uint8_t>{};
    };
    const auto scene_rgb = scene("rgb"), scene_none = scene("none");
    ASSERT_FALSE(scene_rgb.empty());
    EXPECT_EQ(scene_rgb.size(), scene_none.size());
    EXPECT_NE(scene_rgb, scene_none);
    expect_refused({"--font", lucid::test::dejavu_sans(), "--size", "15", "--text", "a", "--subpixel-order", "diagonal"},
                   "--subpixel-order");
}

TEST_F(LucidRenderExe, MissingFontIsRefused) {
    expect_refused({"--font", out("nope.ttf"), "--size", "16", "--text", "a"}, "does not exist");
}

TEST_F(LucidRenderExe, CorruptFontIsRefused) {
    const std::string bad = out("bad.ttf");
    std::ofstream(bad, std::ios::binary) << "this is not a font, just some bytes pretending";
    expect_refused({"--font", bad, "--size", "16", "--text", "a"}, "bad.ttf");
}

TEST_F(LucidRenderExe, DirectoryAsFontIsRefused) {
    expect_refused({"--font", dir_.string(), "--size", "16", "--text", "a"}, "directory");
}

TEST_F(LucidRenderExe, BadSizesAreRefused) {
    for (const char* size : {"0", "-2", "nan", "1e7"}) {
        expect_refused({"--font", lucid::test::dejavu_sans(), "--size", size, "--text", "a"}, "--size");
    }
}

TEST_F(LucidRenderExe, BadColourModeAndUtf8AreRefused) {
    const auto font = lucid::test::dejavu_sans();
    expect_refused({"--font", font, "--size", "16", "--text", "a", "--fg", "zz0000"}, "--fg");
    expect_refused({"--font", font, "--size", "16", "--text", "a", "--mode", "cleartype"}, "--mode");
    expect_refused({"--font", font, "--size", "16", "--text", "ab\xC3"}, "UTF-8");
    expect_refused({"--font", font, "--size", "16", "--text", "\xED\xA0\x80"}, "UTF-8");
}

TEST_F(LucidRenderExe, UnwritableOutputIsRefused) {
    const std::string png = out("no-such-dir") + "/x.png";
    const ProcessResult r = run({"--font", lucid::test::dejavu_sans(), "--size", "16", "--text", "a", "--out", png});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("cannot create"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(png));
}

TEST_F(LucidRenderExe, RendersASceneFile) {
    const std::string png = out("scene.png");
    const ProcessResult r = run({"--scene", std::string(LUCID_TEST_DATA_DIR) + "/scenes/panels.json", "--out", png, "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("draw calls: 1\n"), std::string::npos) << r.output;
    auto image = lucid::read_png(png);
    ASSERT_TRUE(image);
    EXPECT_EQ(image->width, 420);
}

TEST_F(LucidRenderExe, BadScenesNameTheOffendingValue) {
    auto scene = [&](const std::string& json) {
        const std::string path = out("bad.json");
        std::ofstream(path) << json;
        return path;
    };
    expect_refused({"--scene", out("missing.json")}, "cannot be opened");
    expect_refused({"--scene", scene("{ not json")}, "not a JSON object");
    expect_refused({"--scene", scene(R"({"height": 10})")}, "scene.width");
    expect_refused({"--scene", scene(R"({"width": 10, "height": 10, "items": [{"type": "blob"}]})")}, "items[0].type");
    expect_refused({"--scene", scene(R"({"width": 10, "height": 10, "items": [{"type": "rect", "x": 0, "y": 0, "w": 1, "h": 1, "radius": "big"}]})")},
                   "items[0].radius");
    expect_refused({"--scene", scene(R"({"width": 10, "height": 10, "items": [{"type": "text", "font": "nope", "size": 3, "x": 0, "y": 0, "text": "a"}]})")},
                   "no font named 'nope'");
    expect_refused({"--scene", scene(R"({"width": 10, "height": 10, "items": [{"type": "clip", "x": 0, "y": 0, "w": 5, "h": 5, "items": [{"type": "rect", "x": 0, "y": 0, "w": -1, "h": 1}]}]})")},
                   "items[0].items[0]");
}

TEST_F(LucidRenderExe, HelpPrintsUsage) {
    const ProcessResult r = run({"--help"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.output.find("usage: lucid-render"), std::string::npos);
}

// Golden images of lucid-render output, checked in under tests/data/golden.
// Tolerance: every channel within 2 levels of the golden (GPUs may round
// differently from llvmpipe by a level; two leaves room for one rounding
// in the shader and one in the blender). Regenerate deliberately with
// LUCID_UPDATE_GOLDEN=1 ctest -R Golden, then look at the images.
#include <gtest/gtest.h>

#include <cstdlib>

#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include "tools/lucid_render/scene_file.hpp"
#include "tools/lucid_render/text_render_job.hpp"

using namespace lucid;

namespace {

constexpr int golden_tolerance = 2;

struct Golden {
    const char* file;
    TextRenderJob job;
    const char* scene = nullptr;  // a scene file under tests/data/scenes instead of the job
};

std::vector<Golden> goldens() {
    std::vector<Golden> g;
    TextRenderJob a;
    a.font_paths = {test::dejavu_sans()};
    a.size_px = 15;
    a.x = 8.3;
    a.text = "The quick brown fox jumps over the lazy dog. AVA Wavy 0123456789";
    g.push_back({"dejavu-sans-15-dark-on-light.png", a});

    TextRenderJob b = a;
    b.font_paths = {test::dejavu("DejaVuSerif.ttf")};
    b.size_px = 13.5;
    b.x = 5.71;
    b.foreground = {235, 235, 220, 255};
    b.background = {30, 32, 40, 255};
    b.style.coverage_adjust = 0.2f;
    g.push_back({"dejavu-serif-13.5-light-on-dark-bolder.png", b});

    TextRenderJob c = a;
    c.font_paths = {test::liberation("LiberationSans-Regular.ttf")};
    c.size_px = 18;
    c.x = 6.6;
    c.foreground = {30, 140, 255, 200};
    c.background = {120, 40, 30, 255};
    c.blend = BlendSpace::linear_light;
    c.text = "Colour on colour, linear light: fringes stay away";
    g.push_back({"liberation-sans-18-colour-linear.png", c});
    TextRenderJob d = a;
    d.font_paths = {test::liberation("LiberationMono-Regular.ttf"), test::dejavu_sans()};
    d.size_px = 14;
    d.x = 10.4;
    d.wrap = 300;
    d.align = TextAlign::center;
    d.text = "Wrapped, centred, multi-line text.\nFallback: Liberation Mono lacks \u01FA and \u2603, "
             "DejaVu Sans has them. Greek \u03B1\u03B2\u03B3, Cyrillic \u0436\u0448.";
    g.push_back({"liberation-mono-14-wrapped-centred-fallback.png", d});
    g.push_back({"scene-panels.png", {}, "panels.json"});
    return g;
}

}  // namespace

TEST(Golden, LucidRenderMatchesTheCheckedInImages) {
    const bool update = std::getenv("LUCID_UPDATE_GOLDEN") != nullptr;
    for (const Golden& g : goldens()) {
        SCOPED_TRACE(g.file);
        const std::string path = std::string(LUCID_TEST_DATA_DIR) + "/golden/" + g.file;
        auto out = g.scene ? render_scene_file(std::string(LUCID_TEST_DATA_DIR) + "/scenes/" + g.scene)
                           : render_text_job(g.job);
        ASSERT_TRUE(out) << out.error().message;
        if (update) {
            ASSERT_TRUE(write_png(path, out->image));
            continue;
        }
        auto golden = read_png(path);
        ASSERT_TRUE(golden) << golden.error().message << " (regenerate with LUCID_UPDATE_GOLDEN=1)";
        ASSERT_EQ(golden->width, out->image.width);
        ASSERT_EQ(golden->height, out->image.height);
        EXPECT_LE(test::max_channel_difference(golden->pixels, out->image.pixels), golden_tolerance);
    }
}

// GL pixels read back from a real OpenGL 4.5 context, held against the CPU
// mirror of the shader math (gfx/shading_model) within one 8-bit level.
#include <lucid/gfx/renderer.hpp>

#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <cmath>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/shading_model.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/utf8.hpp>

using namespace lucid;

namespace {

// Counts every draw entry point the renderer could use, by swapping epoxy's
// dispatch pointers. A wrapper re-installs itself after the first call,
// because epoxy's lazy resolver overwrites the pointer when it resolves.
int draw_calls = 0;
#define LUCID_COUNTING_WRAPPER(name, params, args)                  \
    decltype(epoxy_##name) original_##name = nullptr;               \
    void GLAPIENTRY counting_##name params {                        \
        ++draw_calls;                                               \
        auto* fn = original_##name;                                 \
        fn args;                                                    \
        if (epoxy_##name != counting_##name) {                      \
            original_##name = epoxy_##name;                         \
            epoxy_##name = counting_##name;                         \
        }                                                           \
    }
LUCID_COUNTING_WRAPPER(glDrawArrays, (GLenum m, GLint f, GLsizei c), (m, f, c))
LUCID_COUNTING_WRAPPER(glDrawArraysInstanced, (GLenum m, GLint f, GLsizei c, GLsizei n), (m, f, c, n))
LUCID_COUNTING_WRAPPER(glDrawElements, (GLenum m, GLsizei c, GLenum t, const void* i), (m, c, t, i))
LUCID_COUNTING_WRAPPER(glDrawElementsInstanced, (GLenum m, GLsizei c, GLenum t, const void* i, GLsizei n), (m, c, t, i, n))
LUCID_COUNTING_WRAPPER(glDrawArraysInstancedBaseInstance, (GLenum m, GLint f, GLsizei c, GLsizei n, GLuint b), (m, f, c, n, b))
LUCID_COUNTING_WRAPPER(glMultiDrawArrays, (GLenum m, const GLint* f, const GLsizei* c, GLsizei n), (m, f, c, n))
#undef LUCID_COUNTING_WRAPPER

void install_draw_counters() {
#define LUCID_INSTALL(name) original_##name = epoxy_##name; epoxy_##name = counting_##name;
    LUCID_INSTALL(glDrawArrays) LUCID_INSTALL(glDrawArraysInstanced) LUCID_INSTALL(glDrawElements)
    LUCID_INSTALL(glDrawElementsInstanced) LUCID_INSTALL(glDrawArraysInstancedBaseInstance)
    LUCID_INSTALL(glMultiDrawArrays)
#undef LUCID_INSTALL
}
void remove_draw_counters() {
#define LUCID_REMOVE(name) epoxy_##name = original_##name;
    LUCID_REMOVE(glDrawArrays) LUCID_REMOVE(glDrawArraysInstanced) LUCID_REMOVE(glDrawElements)
    LUCID_REMOVE(glDrawElementsInstanced) LUCID_REMOVE(glDrawArraysInstancedBaseInstance)
    LUCID_REMOVE(glMultiDrawArrays)
#undef LUCID_REMOVE
}

struct Case {
    const char* name;
    Rgba8 fg, bg;
    TextRender render = TextRender::subpixel;
    CoverageCurve curve = CoverageCurve::linear;
    float adjust = 0;
    BlendSpace space = BlendSpace::perceptual;
};

class RendererTest : public test::GlTest {
protected:
    // Text at several fractional pens, over a rect, into `list`.
    void build_scene(DrawList& list, GlyphCache& cache, const Font& font, const Case& c, bool with_rect = true) {
        TextStyle style;
        style.color = c.fg;
        style.render = c.render;
        style.curve = c.curve;
        style.coverage_adjust = c.adjust;
        if (with_rect) {
            ASSERT_TRUE(list.add_rect(40.25, 3.5, 30.5, 12.75, Rgba8{c.fg.r, c.fg.g, c.fg.b, 96}));
        }
        double pen = -3.3;  // starts partly off the left edge
        for (const char* text : {"Wavy lines", "Hxy, 0.37", "AV{}@"}) {
            auto line = layout_line(font, 14.5, decode_utf8(text));
            ASSERT_TRUE(line);
            ASSERT_TRUE(list.add_text(cache, font, 14.5, *line, pen, 18 + pen * 2.9, style));
            pen += 11.1137;
        }
    }

    // One level per pixel: each pixel is one glyph blended over the
    // background, or a glyph over a translucent rect (two blends) on RGBA8.
    void expect_matches_cpu_model(const Case& c, bool with_rect = true, int tolerance = 1) {
        SCOPED_TRACE(c.name);
        const Font font = test::load_font(test::dejavu_sans());
        GlyphAtlas atlas;
        GlyphCache cache(atlas);
        DrawList list;
        build_scene(list, cache, font, c, with_rect);
        const int w = 120, h = 80;
        const auto gl = render(list, atlas, w, h, c.bg, c.space);
        shading::CpuFramebuffer cpu(w, h, c.bg, c.space);
        cpu.draw(list.flattened(), atlas, list.clips());
        EXPECT_LE(test::max_channel_difference(gl, cpu.rgba()), tolerance);
        // The scene really drew something.
        int changed = 0;
        for (std::size_t i = 0; i < gl.size(); i += 4) changed += gl[i] != c.bg.r || gl[i + 1] != c.bg.g;
        EXPECT_GT(changed, 200);
    }
};

}  // namespace

TEST_F(RendererTest, DarkOnLightMatchesTheCpuModel) {
    expect_matches_cpu_model({"dark on light", {20, 20, 30, 255}, {250, 250, 245, 255}});
}
TEST_F(RendererTest, LightOnDarkMatchesTheCpuModel) {
    expect_matches_cpu_model({"light on dark", {235, 235, 225, 255}, {25, 28, 34, 255}});
}
TEST_F(RendererTest, ColourOnColourMatchesTheCpuModel) {
    expect_matches_cpu_model({"colour on colour", {40, 170, 255, 255}, {110, 40, 20, 255}});
}
TEST_F(RendererTest, TranslucentTextMatchesTheCpuModel) {
    expect_matches_cpu_model({"translucent", {200, 30, 60, 128}, {230, 240, 200, 255}});
}
TEST_F(RendererTest, GrayscaleModeMatchesTheCpuModel) {
    expect_matches_cpu_model({"grayscale", {20, 20, 30, 255}, {250, 250, 245, 255}, TextRender::grayscale});
}
TEST_F(RendererTest, SingleAlphaModeMatchesTheCpuModel) {
    expect_matches_cpu_model({"single alpha", {20, 20, 30, 255}, {250, 250, 245, 255}, TextRender::single_alpha});
}
TEST_F(RendererTest, LinearCoverageAdjustmentsMatchTheCpuModel) {
    expect_matches_cpu_model({"linear +0.4", {20, 20, 30, 255}, {250, 250, 245, 255}, TextRender::subpixel, CoverageCurve::linear, 0.4f});
    expect_matches_cpu_model({"linear -0.3", {235, 235, 225, 255}, {25, 28, 34, 255}, TextRender::subpixel, CoverageCurve::linear, -0.3f});
}
TEST_F(RendererTest, PowCoverageAdjustmentsMatchTheCpuModel) {
    expect_matches_cpu_model({"pow 1.43", {20, 20, 30, 255}, {250, 250, 245, 255}, TextRender::subpixel, CoverageCurve::pow, 1.43f});
    expect_matches_cpu_model({"pow 0.7", {235, 235, 225, 255}, {25, 28, 34, 255}, TextRender::subpixel, CoverageCurve::pow, 0.7f});
}
TEST_F(RendererTest, LinearLightBlendingMatchesTheCpuModel) {
    expect_matches_cpu_model({"linear light", {20, 20, 30, 255}, {250, 250, 245, 255}, TextRender::subpixel,
                              CoverageCurve::linear, 0.0f, BlendSpace::linear_light}, false);
    expect_matches_cpu_model({"linear light colours", {40, 170, 255, 200}, {110, 40, 20, 255}, TextRender::subpixel,
                              CoverageCurve::linear, 0.0f, BlendSpace::linear_light}, false);
}

TEST_F(RendererTest, LinearLightStackedLayersStayWithinTwoLevels) {
    // On sRGB targets every layer is encoded to 8 bits by the GPU's own sRGB
    // encoder (llvmpipe approximates it within a level), so two stacked
    // translucent layers may differ from the exact model by two.
    expect_matches_cpu_model({"linear light stacked", {40, 170, 255, 200}, {110, 40, 20, 255}, TextRender::subpixel,
                              CoverageCurve::linear, 0.0f, BlendSpace::linear_light}, true, 2);
}
TEST_F(RendererTest, TransparentTargetMatchesTheCpuModel) {
    expect_matches_cpu_model({"grayscale into transparent", {240, 200, 40, 255}, {0, 0, 0, 0}, TextRender::grayscale});
}

TEST_F(RendererTest, DestinationAlphaStaysOpaqueUnderText) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    build_scene(list, cache, font, {"alpha", {200, 30, 60, 128}, {230, 240, 200, 255}});
    const auto gl = render(list, atlas, 120, 80, {230, 240, 200, 255});
    for (std::size_t i = 3; i < gl.size(); i += 4) ASSERT_EQ(gl[i], 255) << "pixel " << i / 4;
}

TEST_F(RendererTest, TheWholeFrameIsExactlyOneDrawCall) {
    const Font font = test::load_font(test::dejavu_sans());
    const Font serif = test::load_font(test::dejavu("DejaVuSerif.ttf"));
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    build_scene(list, cache, font, {"mix", {20, 20, 30, 255}, {250, 250, 245, 255}});
    build_scene(list, cache, serif, {"mix", {20, 20, 30, 255}, {250, 250, 245, 255}, TextRender::grayscale,
                                     CoverageCurve::pow, 1.2f});
    ASSERT_GT(list.size(), 40u);
    (void)render(list, atlas, 120, 80, {255, 255, 255, 255});  // resolves GL entry points
    draw_calls = 0;
    install_draw_counters();
    (void)render(list, atlas, 120, 80, {255, 255, 255, 255});
    remove_draw_counters();
    EXPECT_EQ(draw_calls, 1);
    EXPECT_EQ(renderer_->last_frame().draw_calls, 1u);
    EXPECT_EQ(renderer_->last_frame().instances, list.size());
}

TEST_F(RendererTest, OnlyChangedAtlasRegionsAreUploaded) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas(256, 64, 1024);
    GlyphCache cache(atlas);
    DrawList list;
    auto line = layout_line(font, 16, U"abc");
    ASSERT_TRUE(list.add_text(cache, font, 16, *line, 2, 20, {}));
    (void)render(list, atlas, 64, 32, {255, 255, 255, 255});
    EXPECT_EQ(renderer_->last_frame().atlas_bytes_uploaded, 256u * 64 * 3);  // first: whole texture
    (void)render(list, atlas, 64, 32, {255, 255, 255, 255});
    EXPECT_EQ(renderer_->last_frame().atlas_bytes_uploaded, 0u);  // nothing new
    auto more = layout_line(font, 16, U"d");
    ASSERT_TRUE(list.add_text(cache, font, 16, *more, 30, 20, {}));
    const auto d = list.layer_instances(Layer::content).back();
    (void)render(list, atlas, 64, 32, {255, 255, 255, 255});
    EXPECT_EQ(renderer_->last_frame().atlas_bytes_uploaded, std::size_t{d.atlas_w} * d.atlas_h * 3);
}

TEST_F(RendererTest, RestoresTheGlStateItTouches) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    build_scene(list, cache, font, {"state", {20, 20, 30, 255}, {250, 250, 245, 255}});
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_BLEND);
    glViewport(1, 2, 3, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    (void)render(list, atlas, 120, 80, {255, 255, 255, 255});
    EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_TRUE(glIsEnabled(GL_SCISSOR_TEST));
    EXPECT_FALSE(glIsEnabled(GL_BLEND));
    GLint v[4] = {};
    glGetIntegerv(GL_VIEWPORT, v);
    EXPECT_EQ(v[0], 1); EXPECT_EQ(v[1], 2); EXPECT_EQ(v[2], 3); EXPECT_EQ(v[3], 4);
    GLint src = 0, align = 0;
    glGetIntegerv(GL_BLEND_SRC_RGB, &src);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
    EXPECT_EQ(src, GL_SRC_ALPHA);
    EXPECT_EQ(align, 8);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
}

TEST_F(RendererTest, RejectsAnEmptyFrame) {
    GlyphAtlas atlas;
    auto ok = renderer_->render({}, atlas, {0, 10});
    ASSERT_FALSE(ok);
    EXPECT_EQ(ok.error().code, ErrorCode::invalid_argument);
}

TEST_F(RendererTest, GpuAndCpuSrgbConversionsAgreeForAll256Codes) {
    // Linear light: ui.vert decodes each code with its GLSL transfer
    // function, the GPU's sRGB target encodes the blend. An opaque rect
    // must come back as the same code; at alpha 128 over black the GPU
    // result must match the CPU's exact curves within one level.
    for (const std::uint8_t alpha : {std::uint8_t{255}, std::uint8_t{128}}) {
        SCOPED_TRACE(static_cast<int>(alpha));
        GlyphAtlas atlas;
        DrawList list;
        for (int code = 0; code < 256; ++code) {
            const auto c = static_cast<std::uint8_t>(code);
            ASSERT_TRUE(list.add_rect(code % 16, code / 16, 1, 1, Rgba8{c, c, c, alpha}));
        }
        const auto gl = render(list, atlas, 16, 16, {0, 0, 0, 255}, BlendSpace::linear_light);
        for (int code = 0; code < 256; ++code) {
            const double expected = 255.0 * linear_to_srgb(srgb_to_linear(code / 255.0) * (alpha / 255.0));
            const int got = gl[static_cast<std::size_t>(code) * 4];
            EXPECT_LE(std::fabs(got - expected), alpha == 255 ? 0.5 : 1.0) << "code " << code;
        }
    }
}

// Occlusion by the application's scene depth inside Lucid's one draw call
// (Instance::occlusion, FrameDesc::scene_depth): a real depth texture, GL's
// pixels against the CPU model, exact where the test is all-or-nothing, and
// every way a depth texture can be unusable refused with a reason.
#include <lucid/gfx/renderer.hpp>

#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/shading_model.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/utf8.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"

using namespace lucid;

namespace {

constexpr int W = 80, H = 48;
constexpr Rgba8 sea{18, 40, 62, 255};
constexpr Rgba8 amber{250, 190, 60, 255};

// A depth texture; `depth` is top row first, GL's rows bottom first.
GLuint make_depth_texture(int width, int height, const std::vector<float>& depth, GLenum format = GL_DEPTH_COMPONENT32F) {
    GLuint texture = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, 1, format, width, height);
    std::vector<float> rows(depth.size());
    for (int y = 0; y < height; ++y) {
        std::copy_n(depth.begin() + static_cast<std::ptrdiff_t>(y) * width, width,
                    rows.begin() + static_cast<std::ptrdiff_t>(height - 1 - y) * width);
    }
    if (format == GL_DEPTH24_STENCIL8) {
        // Depth-stencil uploads take packed 24.8 words.
        std::vector<std::uint32_t> packed(rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) packed[i] = static_cast<std::uint32_t>(std::lround(rows[i] * 16777215.0)) << 8;
        glTextureSubImage2D(texture, 0, 0, 0, width, height, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, packed.data());
    } else {
        glTextureSubImage2D(texture, 0, 0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, rows.data());
    }
    return texture;
}

// The scene: a near wall (depth 0.3) on the left half, far water (0.9) on the right.
std::vector<float> wall_and_water(int width, int height) {
    std::vector<float> d(static_cast<std::size_t>(width) * height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) d[static_cast<std::size_t>(y) * width + x] = x < width / 2 ? 0.3f : 0.9f;
    }
    return d;
}

class Occlusion : public test::GlTest {
protected:
    void TearDown() override {
        if (depth_) glDeleteTextures(1, &depth_);
        test::GlTest::TearDown();
    }

    // GPU and CPU model of `instances` over `background` with the scene depth.
    int compare(const std::vector<Instance>& instances, const std::vector<float>& depth, int dw, int dh, int dx,
                int dy, Rgba8 background = sea) {
        if (!depth_) depth_ = make_depth_texture(dw, dh, depth);
        auto target = RenderTarget::create(W, H, BlendSpace::perceptual);
        EXPECT_TRUE(target) << target.error().message;
        target->bind();
        target->clear(background);
        FrameDesc frame{W, H, BlendSpace::perceptual, {depth_, dx, dy}};
        auto ok = renderer_->render(instances, glyphs_, frame);
        EXPECT_TRUE(ok) << ok.error().message;
        gpu_ = target->read_rgba();
        shading::CpuFramebuffer cpu(W, H, background, BlendSpace::perceptual);
        EXPECT_TRUE(cpu.set_scene_depth(depth, dw, dh, dx, dy));
        cpu.draw(instances, glyphs_);
        return test::max_channel_difference(gpu_, cpu.rgba());
    }
    const std::uint8_t* pixel(int x, int y) const { return &gpu_[(static_cast<std::size_t>(y) * W + x) * 4]; }

    static std::vector<Instance> with_occlusion(const DrawList& list, std::uint32_t word) {
        std::vector<Instance> out = list.flattened();
        for (Instance& in : out) in.occlusion = word;
        return out;
    }

    GlyphAtlas glyphs_;
    GLuint depth_ = 0;
    std::vector<std::uint8_t> gpu_;
};

}  // namespace

TEST(OcclusionWord, PacksDepthAndOpacityExactly) {
    EXPECT_EQ(pack_occlusion(0.5, 0.25f), 8388607u | 64u << 24);  // floor(0.5 * (2^24 - 1)), round(0.25 * 255)
    EXPECT_EQ(pack_occlusion(1.0, 1.0f), 0xFFFFFFFFu);
    EXPECT_EQ(pack_occlusion(7.0, 3.0f), 0xFFFFFFFFu);                // clamped
    EXPECT_EQ(pack_occlusion(0.0, 1.0f), 0u);                         // the near plane: nothing in front
    EXPECT_EQ(pack_occlusion(-1.0, 1.0f), 0u);
    EXPECT_EQ(pack_occlusion(std::numeric_limits<double>::quiet_NaN(), 1.0f), 0u);
    EXPECT_EQ(pack_occlusion(0.75, std::numeric_limits<float>::quiet_NaN()), 12582911u);  // opacity 0: hidden
    EXPECT_FLOAT_EQ(occlusion_depth(pack_occlusion(0.75, 0)), 12582911.0f / 16777215.0f);
    EXPECT_FLOAT_EQ(occluded_opacity(pack_occlusion(0.75, 0.5f)), 128.0f / 255.0f);
    // Rounded down, never farther than asked: a surface at the same depth does not hide it.
    EXPECT_LE(occlusion_depth(pack_occlusion(0.123456789, 0)), 0.123456789f);
}

TEST_F(Occlusion, HiddenExactlyWhereTheSceneIsNearer) {
    DrawList list;
    ASSERT_TRUE(list.add_rect(4, 8, 72, 30, amber));
    EXPECT_LE(compare(with_occlusion(list, pack_occlusion(0.5, 0)), wall_and_water(W, H), W, H, 0, 0), 1);
    for (int x = 4; x < 76; ++x) {
        const std::uint8_t* p = pixel(x, 20);
        const Rgba8 expected = x < W / 2 ? sea : amber;  // behind the wall: the scene untouched
        ASSERT_EQ(p[0], expected.r) << x;
        ASSERT_EQ(p[1], expected.g) << x;
        ASSERT_EQ(p[2], expected.b) << x;
    }
}

TEST_F(Occlusion, NearerThanTheSceneIsNeverOccluded) {
    DrawList list;
    ASSERT_TRUE(list.add_rect(4, 8, 72, 30, amber));
    compare(with_occlusion(list, pack_occlusion(0.2, 0)), wall_and_water(W, H), W, H, 0, 0);
    EXPECT_EQ(pixel(10, 20)[0], amber.r);
    EXPECT_EQ(pixel(60, 20)[0], amber.r);
}

TEST_F(Occlusion, WithoutAWordTheDepthIsIgnored) {
    DrawList list;
    ASSERT_TRUE(list.add_rect(4, 8, 72, 30, amber));
    compare(list.flattened(), wall_and_water(W, H), W, H, 0, 0);
    EXPECT_EQ(pixel(10, 20)[0], amber.r);
}

TEST_F(Occlusion, FadedTextRectsAndShadowsMatchTheModel) {
    Font font = test::load_font(test::dejavu_sans());
    GlyphCache cache(glyphs_);
    DrawList list;
    ASSERT_TRUE(list.add_shadow(6, 6, 60, 24, ShadowStyle{{0, 0, 0, 160}, 4, 0, 2, 2, CornerRadii::all(4)}));
    ASSERT_TRUE(list.add_rect(6, 6, 60, 24, RectStyle{{30, 40, 50, 200}, CornerRadii::all(4), 1, {250, 250, 250, 255}}));
    auto line = layout_line(font, 15.0, decode_utf8("Lighthouse"));
    ASSERT_TRUE(line);
    TextStyle text;
    text.color = {255, 255, 255, 255};
    text.outline = {{0, 0, 0, 255}, 1.0f};
    ASSERT_TRUE(list.add_text(cache, font, 15.0, *line, 10.3, 24, text));
    EXPECT_LE(compare(with_occlusion(list, pack_occlusion(0.5, 0.25f)), wall_and_water(W, H), W, H, 0, 0), 1);
    // Behind the wall the panel shows at a quarter of its strength.
    const std::uint8_t* faded = pixel(20, 28);
    const std::uint8_t* full = pixel(50, 28);
    EXPECT_NE(faded[0], full[0]);
}

TEST_F(Occlusion, ADepthTextureSmallerThanTheTargetCoversOnlyItsPlace) {
    // A 30x20 wall (depth 0.3) whose top-left is at (10, 12): outside it nothing is occluded.
    const int dw = 30, dh = 20, dx = 10, dy = 12;
    std::vector<float> wall(static_cast<std::size_t>(dw) * dh, 0.3f);
    DrawList list;
    ASSERT_TRUE(list.add_rect(0, 0, W, H, amber));
    EXPECT_LE(compare(with_occlusion(list, pack_occlusion(0.5, 0)), wall, dw, dh, dx, dy), 1);
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const bool behind = x >= dx && x < dx + dw && y >= dy && y < dy + dh;
            ASSERT_EQ(pixel(x, y)[0], behind ? sea.r : amber.r) << x << "," << y;
        }
    }
}

TEST_F(Occlusion, ADepthStencilTextureWithACompareModeWorksAndKeepsItsState) {
    depth_ = make_depth_texture(W, H, wall_and_water(W, H), GL_DEPTH24_STENCIL8);
    // The application samples it as a shadow map: Lucid's own sampler reads raw depth.
    glTextureParameteri(depth_, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(depth_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    DrawList list;
    ASSERT_TRUE(list.add_rect(4, 8, 72, 30, amber));
    EXPECT_LE(compare(with_occlusion(list, pack_occlusion(0.5, 0)), wall_and_water(W, H), W, H, 0, 0), 1);
    EXPECT_EQ(pixel(10, 20)[0], sea.r);
    EXPECT_EQ(pixel(60, 20)[0], amber.r);
    GLint mode = 0, filter = 0;
    glGetTextureParameteriv(depth_, GL_TEXTURE_COMPARE_MODE, &mode);
    glGetTextureParameteriv(depth_, GL_TEXTURE_MIN_FILTER, &filter);
    EXPECT_EQ(mode, GL_COMPARE_REF_TO_TEXTURE);
    EXPECT_EQ(filter, GL_LINEAR);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

namespace {

// Renders one rect with the given scene depth; expects a refusal naming `why`
// and the target untouched.
void expect_refused(Renderer& renderer, GLuint texture, const std::string& why) {
    GlyphAtlas glyphs;
    DrawList list;
    ASSERT_TRUE(list.add_rect(0, 0, W, H, amber));
    auto ok = renderer.render(list, glyphs, FrameDesc{W, H, BlendSpace::perceptual, {texture, 0, 0}});
    ASSERT_FALSE(ok);
    EXPECT_EQ(ok.error().code, ErrorCode::invalid_argument);
    EXPECT_NE(ok.error().message.find(why), std::string::npos) << ok.error().message;
}

}  // namespace

TEST_F(Occlusion, UnusableDepthTexturesAreRefusedWithTheReason) {
    auto target = RenderTarget::create(W, H, BlendSpace::perceptual);
    ASSERT_TRUE(target);
    target->bind();
    target->clear(sea);
    expect_refused(*renderer_, 987654, "is not a texture");

    GLuint colour = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &colour);
    glTextureStorage2D(colour, 1, GL_RGBA8, W, H);
    expect_refused(*renderer_, colour, "does not have a depth format");

    GLuint array = 0;
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &array);
    glTextureStorage3D(array, 1, GL_DEPTH_COMPONENT32F, W, H, 2);
    expect_refused(*renderer_, array, "is not a GL_TEXTURE_2D");

    GLuint stencil = make_depth_texture(W, H, wall_and_water(W, H), GL_DEPTH24_STENCIL8);
    glTextureParameteri(stencil, GL_DEPTH_STENCIL_TEXTURE_MODE, GL_STENCIL_INDEX);
    expect_refused(*renderer_, stencil, "reads stencil");

    GLuint empty = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &empty);
    expect_refused(*renderer_, empty, "has no level 0");

    const auto untouched = target->read_rgba();
    for (std::size_t i = 0; i < untouched.size(); i += 4) ASSERT_EQ(untouched[i], sea.r) << "drawn despite the refusal";

    // Attached to the framebuffer being drawn: a feedback loop GL leaves undefined.
    GLuint attached = make_depth_texture(W, H, wall_and_water(W, H));
    GLint fbo = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
    ASSERT_NE(fbo, 0);
    glNamedFramebufferTexture(static_cast<GLuint>(fbo), GL_DEPTH_ATTACHMENT, attached, 0);
    expect_refused(*renderer_, attached, "is attached to the bound draw framebuffer");
    glNamedFramebufferTexture(static_cast<GLuint>(fbo), GL_DEPTH_ATTACHMENT, 0, 0);

    const GLuint textures[] = {colour, array, stencil, empty, attached};
    glDeleteTextures(5, textures);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(OcclusionModel, MismatchedDepthIsRefused) {
    shading::CpuFramebuffer cpu(4, 4, sea, BlendSpace::perceptual);
    EXPECT_FALSE(cpu.set_scene_depth(std::vector<float>(15), 4, 4));
    EXPECT_FALSE(cpu.set_scene_depth({}, 0, 0));
    EXPECT_TRUE(cpu.set_scene_depth(std::vector<float>(16), 4, 4));
}

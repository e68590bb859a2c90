// Every primitive against the CPU model of the shader math, read back from
// a real GL 4.5 context: rounded and bordered rects, shadows, images, clips
// (nested and rounded), layers, DPI scale, dirty uploads, timers, debug log.
#include <lucid/gfx/renderer.hpp>

#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <cmath>
#include <string>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/shading_model.hpp>
#include "support/gl_fixture.hpp"

using namespace lucid;

namespace {

constexpr int W = 96, H = 72;
constexpr Rgba8 paper{246, 244, 238, 255};
constexpr Rgba8 transparent{0, 0, 0, 0};

class PrimitiveTest : public test::GlTest {
protected:
    // Renders the list on the GPU and on the CPU model; returns the worst
    // channel difference and checks that something was drawn.
    int compare(DrawList& list, Rgba8 background, ImageAtlas* images = nullptr,
                BlendSpace space = BlendSpace::perceptual) {
        const auto instances = list.flattened();
        std::vector<ClipRect> clips(list.clips().begin(), list.clips().end());
        gpu_ = render(list, glyphs_, W, H, background, space, images);
        shading::CpuFramebuffer cpu(W, H, background, space);
        cpu.draw(instances, glyphs_, clips, images);
        cpu_ = cpu.rgba();
        int changed = 0;
        for (std::size_t i = 0; i < gpu_.size(); i += 4) {
            changed += gpu_[i] != background.r || gpu_[i + 1] != background.g || gpu_[i + 3] != background.a;
        }
        EXPECT_GT(changed, 20) << "nothing was drawn";
        return test::max_channel_difference(gpu_, cpu_);
    }
    const std::uint8_t* gpu_pixel(int x, int y) const { return &gpu_[(static_cast<std::size_t>(y) * W + x) * 4]; }

    GlyphAtlas glyphs_;
    std::vector<std::uint8_t> gpu_, cpu_;
};

}  // namespace

TEST_F(PrimitiveTest, SolidRectsAtFractionalEdgesMatchTheModel) {
    DrawList list;
    ASSERT_TRUE(list.add_rect(3.25, 4.5, 30.4, 20.7, Rgba8{200, 40, 30, 255}));
    ASSERT_TRUE(list.add_rect(20.6, 10.1, 40.2, 30.3, Rgba8{30, 90, 220, 140}));
    EXPECT_LE(compare(list, paper), 1);
    EXPECT_LE(compare(list, transparent), 1);
}

TEST_F(PrimitiveTest, RectsAtWholePixelsAreCrisp) {
    DrawList list;
    ASSERT_TRUE(list.add_rect(10, 12, 30, 20, Rgba8{10, 20, 30, 255}));
    compare(list, paper);
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const bool inside = x >= 10 && x < 40 && y >= 12 && y < 32;
            const std::uint8_t* p = gpu_pixel(x, y);
            ASSERT_EQ(p[0], inside ? 10 : paper.r) << x << "," << y;
        }
    }
}

TEST_F(PrimitiveTest, RoundedBorderedRectsMatchTheModel) {
    DrawList list;
    RectStyle a{{240, 240, 250, 255}, {2, 8, 14, 0}, 2.5f, {40, 60, 200, 255}};
    RectStyle b{{20, 160, 90, 120}, CornerRadii::all(10), 1, {0, 0, 0, 200}};
    ASSERT_TRUE(list.add_rect(4.5, 5, 50, 40, a));
    ASSERT_TRUE(list.add_rect(40.25, 20.75, 45, 35.5, b));
    EXPECT_LE(compare(list, paper), 1);
    EXPECT_LE(compare(list, transparent), 1);
    // The corner really is round: its outermost pixel is untouched background.
    EXPECT_EQ(gpu_pixel(86 - 1, 56 - 1)[3], 0);
}

TEST_F(PrimitiveTest, ShadowsMatchTheModel) {
    DrawList list;
    ShadowStyle s;
    s.color = {0, 0, 0, 120};
    s.blur = 5;
    s.spread = 1.5f;
    s.offset_x = 2;
    s.offset_y = 3;
    s.radii = CornerRadii::all(6);
    ASSERT_TRUE(list.add_shadow(20, 15, 50, 35, s));
    ASSERT_TRUE(list.add_rect(20, 15, 50, 35, RectStyle{{255, 255, 255, 255}, CornerRadii::all(6)}));
    EXPECT_LE(compare(list, paper), 1);
    EXPECT_LE(compare(list, transparent), 1);
}

TEST_F(PrimitiveTest, ShadowIntegratesToTheCastersAreaFarFromEdges) {
    // In the middle of a big caster the blurred coverage is 1; far outside, 0.
    const float inside = shading::shadow_coverage({50, 50}, {0, 0}, {100, 100}, {0, 0, 0, 0}, 4.0f);
    const float outside = shading::shadow_coverage({130, 50}, {0, 0}, {100, 100}, {0, 0, 0, 0}, 4.0f);
    const float edge = shading::shadow_coverage({100, 50}, {0, 0}, {100, 100}, {0, 0, 0, 0}, 4.0f);
    EXPECT_NEAR(inside, 1.0f, 1e-3f);
    EXPECT_NEAR(outside, 0.0f, 1e-6f);
    EXPECT_NEAR(edge, 0.5f, 1e-3f);  // half the Gaussian lies inside at a straight edge
}

TEST_F(PrimitiveTest, ImagesAreTintedAndPremultipliedInTheShader) {
    ImageAtlas images;
    std::vector<std::uint8_t> icon(12 * 10 * 4);
    for (int y = 0; y < 10; ++y) {
        for (int x = 0; x < 12; ++x) {
            std::uint8_t* p = &icon[(y * 12 + x) * 4];
            p[0] = static_cast<std::uint8_t>(x * 20); p[1] = static_cast<std::uint8_t>(y * 25); p[2] = 200;
            p[3] = static_cast<std::uint8_t>((x + y) * 12);  // straight alpha, varying
        }
    }
    auto entry = images.insert(12, 10, icon);
    ASSERT_TRUE(entry) << entry.error().message;
    DrawList list;
    ASSERT_TRUE(list.add_image(5, 6, 12, 10, *entry));
    ASSERT_TRUE(list.add_image(30, 20, 12, 10, *entry, {255, 128, 64, 200}));
    EXPECT_LE(compare(list, paper, &images), 1);
    EXPECT_LE(compare(list, transparent, &images), 1);
}

TEST_F(PrimitiveTest, RoundedClipsCutEveryKind) {
    ImageAtlas images;
    std::vector<std::uint8_t> white(8 * 8 * 4, 255);
    auto entry = images.insert(8, 8, white);
    ASSERT_TRUE(entry);
    DrawList list;
    ASSERT_TRUE(list.push_clip(10.5, 8, 60, 45, CornerRadii::all(12)));
    ASSERT_TRUE(list.add_rect(0, 0, W, H, Rgba8{200, 30, 60, 255}));
    ASSERT_TRUE(list.add_image(5, 5, 16, 16, *entry, {20, 200, 90, 255}));
    list.pop_clip();
    ASSERT_TRUE(list.add_rect(80, 60, 10, 10, Rgba8{0, 0, 0, 255}));  // after pop: unclipped
    EXPECT_LE(compare(list, paper, &images), 1);
    EXPECT_EQ(gpu_pixel(2, 2)[0], paper.r);        // outside the clip
    EXPECT_EQ(gpu_pixel(11, 9)[0], paper.r);       // cut by the rounded corner
    EXPECT_EQ(gpu_pixel(40, 30)[0], 200);          // inside
    EXPECT_EQ(gpu_pixel(85, 65)[0], 0);            // unclipped rect
}

TEST_F(PrimitiveTest, NestedClipsIntersect) {
    DrawList list;
    ASSERT_TRUE(list.push_clip(5, 5, 50, 50, CornerRadii::all(20)));
    ASSERT_TRUE(list.push_clip(30, 30, 60, 40, CornerRadii::all(6)));
    ASSERT_TRUE(list.add_rect(0, 0, W, H, Rgba8{30, 60, 220, 255}));
    list.pop_clip();
    list.pop_clip();
    EXPECT_LE(compare(list, paper), 1);
    EXPECT_EQ(gpu_pixel(40, 40)[2], 220);         // in both
    EXPECT_EQ(gpu_pixel(60, 40)[2], paper.b);     // in the inner only
    EXPECT_EQ(gpu_pixel(20, 20)[2], paper.b);     // in the outer only
    EXPECT_EQ(gpu_pixel(53, 53)[2], paper.b);     // inside both boxes, outside the outer's round corner
}

TEST_F(PrimitiveTest, LayersDrawInOrderInOneCall) {
    DrawList list;
    list.set_layer(Layer::popup);
    ASSERT_TRUE(list.add_rect(10, 10, 20, 20, Rgba8{0, 200, 0, 255}));
    list.set_layer(Layer::content);
    ASSERT_TRUE(list.add_rect(0, 0, 40, 40, Rgba8{200, 0, 0, 255}));  // added later, drawn below
    list.set_layer(Layer::tooltip);
    ASSERT_TRUE(list.add_shadow(60, 45, 10, 10, ShadowStyle{}));
    EXPECT_LE(compare(list, paper), 1);
    EXPECT_EQ(gpu_pixel(20, 12)[1], 200);
    EXPECT_EQ(renderer_->last_frame().draw_calls, 1u);
    EXPECT_EQ(renderer_->last_frame().instances, 3u);
}

TEST_F(PrimitiveTest, ScaledUisStayCrisp) {
    for (float scale : {1.0f, 1.25f, 1.5f, 2.0f}) {
        SCOPED_TRACE(scale);
        DrawList list;
        list.set_scale(scale, true);
        ASSERT_TRUE(list.add_rect(3.3, 5.1, 20.2, 10.7, RectStyle{{20, 20, 20, 255}, {}, 1, {200, 0, 0, 255}}));
        compare(list, paper);
        for (std::size_t i = 0; i < gpu_.size(); i += 4) {
            const bool background = gpu_[i] == paper.r && gpu_[i + 1] == paper.g;
            const bool fill = gpu_[i] == 20;
            const bool border = gpu_[i] == 200 && gpu_[i + 1] == 0;
            ASSERT_TRUE(background || fill || border) << "blurred pixel " << i / 4 << " at scale " << scale;
        }
    }
}

TEST_F(PrimitiveTest, OnlyDirtyInstancesAreUploaded) {
    DrawList list;
    for (int i = 0; i < 1000; ++i) ASSERT_TRUE(list.add_rect(i % 90, i / 90, 1, 1, Rgba8{10, 10, 10, 255}));
    (void)render(list, glyphs_, W, H, paper);
    EXPECT_EQ(renderer_->last_frame().instance_bytes_uploaded, 1000 * sizeof(Instance));
    (void)render(list, glyphs_, W, H, paper);
    EXPECT_EQ(renderer_->last_frame().instance_bytes_uploaded, 0u);
    EXPECT_EQ(renderer_->last_frame().clip_bytes_uploaded, 0u);
    Instance changed = list.layer_instances(Layer::content)[500];
    changed.color = pack_rgba8({250, 0, 0, 255});
    list.set_instance(Layer::content, 500, changed);
    const auto pixels = render(list, glyphs_, W, H, paper);
    EXPECT_EQ(renderer_->last_frame().instance_bytes_uploaded, sizeof(Instance));
    EXPECT_EQ(pixels[(5 * W + 500 % 90) * 4], 250);
}

TEST_F(PrimitiveTest, PersistentMappingDrawsTheSamePixels) {
    auto persistent = Renderer::create({InstanceUpload::persistent_map});
    ASSERT_TRUE(persistent) << persistent.error().message;
    DrawList list;
    ASSERT_TRUE(list.add_rect(3.25, 4.5, 30.4, 20.7, RectStyle{{200, 40, 30, 255}, CornerRadii::all(5), 2, {0, 0, 0, 255}}));
    const auto reference = render(list, glyphs_, W, H, paper);
    for (int frame = 0; frame < 3; ++frame) {
        auto target = RenderTarget::create(W, H, BlendSpace::perceptual);
        target->bind();
        target->clear(paper);
        Instance moved = list.layer_instances(Layer::content)[0];
        list.set_instance(Layer::content, 0, moved);
        ASSERT_TRUE(persistent->render(list, glyphs_, {W, H}));
        EXPECT_EQ(target->read_rgba(), reference);
    }
}

TEST_F(PrimitiveTest, GpuTimerReportsTheFrame) {
    DrawList list;
    for (int i = 0; i < 200; ++i) ASSERT_TRUE(list.add_shadow(i % 60, i % 40, 30, 30, ShadowStyle{}));
    (void)render(list, glyphs_, W, H, paper);
    EXPECT_GT(renderer_->wait_for_gpu_time_ns(), 0u);
}

TEST_F(PrimitiveTest, DebugMessagesReachTheLog) {
    std::vector<std::string> messages;
    {
        auto logging = Renderer::create({InstanceUpload::sub_data, [&](std::string_view m) { messages.emplace_back(m); }});
        ASSERT_TRUE(logging);
        glEnable(0xFFFF);  // an invalid enum: GL reports it through KHR_debug
        (void)glGetError();
    }
    ASSERT_FALSE(messages.empty());
    EXPECT_NE(messages[0].find("GL_INVALID_ENUM"), std::string::npos) << messages[0];
}

TEST_F(PrimitiveTest, BadShapesAreRejected) {
    DrawList list;
    EXPECT_FALSE(list.add_rect(0, 0, 10, 10, RectStyle{{}, CornerRadii::all(-1)}));
    EXPECT_FALSE(list.add_rect(0, 0, 10, 10, RectStyle{{}, {}, std::nanf("")}));
    ShadowStyle s;
    s.blur = 1e6f;
    EXPECT_FALSE(list.add_shadow(0, 0, 10, 10, s));
    EXPECT_FALSE(list.push_clip(0, 0, -5, 10));
    for (int i = 0; i < max_clip_depth; ++i) ASSERT_TRUE(list.push_clip(0, 0, 10, 10));
    auto deep = list.push_clip(0, 0, 10, 10);
    ASSERT_FALSE(deep);
    EXPECT_NE(deep.error().message.find("deeper"), std::string::npos);
    EXPECT_EQ(list.size(), 0u);
}

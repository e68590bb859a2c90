// Lucid as a guest in a game's 3D frame: the harbour drawn by the scene
// host, read back, then Lucid's HUD drawn over it in one call. Every pixel
// of the result equals the CPU shading model applied to the frame read back
// before the HUD, within one 8-bit level: subpixel text, grayscale text, a
// translucent panel, text on that panel, and outlined and shadowed text.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

#include "examples/scene_host/orbit_camera.hpp"
#include "examples/scene_host/scene_loader.hpp"
#include "examples/scene_host/scene_renderer.hpp"
#include "examples/scene_host/scene_target.hpp"
#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/png_io.hpp>
#include <lucid/gfx/shading_model.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/utf8.hpp>
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"

namespace lucid {
namespace {

constexpr int width = 480, height = 270;

class HudOverScene : public test::GlTest {
protected:
    void SetUp() override {
        test::GlTest::SetUp();
        auto scene = scene::load_scene_file(LUCID_HARBOUR_GLB);
        ASSERT_TRUE(scene) << scene.error().message;
        scene_ = std::move(scene).value();
        auto renderer = scene::SceneRenderer::create(scene_);
        ASSERT_TRUE(renderer) << renderer.error().message;
        scene_renderer_.emplace(std::move(renderer).value());
        auto target = scene::SceneTarget::create(width, height);
        ASSERT_TRUE(target) << target.error().message;
        target_.emplace(std::move(target).value());
    }
    void TearDown() override {
        scene_renderer_.reset();
        target_.reset();
        test::GlTest::TearDown();
    }

    // The game's frame: the harbour from a camera over the water.
    std::vector<std::uint8_t> draw_scene() {
        target_->bind();
        glClearColor(0.52f, 0.66f, 0.82f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        auto camera = scene::OrbitCamera::framing(scene_.bounds, 0.6, 0.35);
        camera.distance *= 0.42;  // as lucid-hud flies: the harbour fills the frame
        scene::SceneFrame frame;
        frame.view = camera.view();
        frame.projection = glm::mat4(scene::perspective(camera.fov_y, double(width) / height,
                                                        scene::fit_clip_range(scene_.bounds, camera.eye())));
        frame.width = width;
        frame.height = height;
        EXPECT_TRUE(scene_renderer_->draw(frame));
        EXPECT_GT(scene_renderer_->last_draw_calls(), 5);
        return target_->read_rgba();
    }

    Font font_ = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas_;
    GlyphCache cache_{atlas_};
    scene::SceneDescription scene_;
    std::optional<scene::SceneRenderer> scene_renderer_;
    std::optional<scene::SceneTarget> target_;
};

TEST_F(HudOverScene, HudPixelsEqualTheCpuModelOverTheFrameReadBackBeforeIt) {
    const auto before = draw_scene();
    DrawList list;
    auto line = [&](const char* text, double size) {
        auto l = layout_line(font_, size, decode_utf8(text));
        EXPECT_TRUE(l);
        return std::move(l).value();
    };
    TextStyle subpixel;
    subpixel.color = {255, 250, 235, 255};
    ASSERT_TRUE(list.add_text(cache_, font_, 18, line("Subpixel over the sea", 18), 12.3, 30, subpixel));
    TextStyle grey = subpixel;
    grey.render = TextRender::grayscale;
    ASSERT_TRUE(list.add_text(cache_, font_, 18, line("Greyscale over the sky", 18), 12.7, 60, grey));
    // A translucent panel with text on it.
    ASSERT_TRUE(list.add_rect(240, 150, 220, 100, RectStyle{{20, 24, 32, 170}, CornerRadii::all(8), 1, {255, 255, 255, 60}}));
    TextStyle on_panel;
    on_panel.color = {230, 236, 245, 255};
    ASSERT_TRUE(list.add_text(cache_, font_, 15, line("Inventory: rope, oil", 15), 252.4, 180, on_panel));
    TextStyle outlined = on_panel;
    outlined.outline = {{0, 0, 0, 255}, 1.5f};
    outlined.shadow = {{0, 0, 0, 140}, 2.0f, 1.0f, 2.0f};
    ASSERT_TRUE(list.add_text(cache_, font_, 22, line("Lighthouse", 22), 20.2, 240, outlined));

    target_->bind();
    ASSERT_TRUE(renderer_->render(list, atlas_, {width, height}));
    EXPECT_EQ(renderer_->last_frame().draw_calls, 1u);
    const auto after = target_->read_rgba();
    auto cpu = shading::CpuFramebuffer::over(width, height, before, BlendSpace::perceptual);
    cpu.draw(list.flattened(), atlas_, list.clips());
    EXPECT_LE(test::max_channel_difference(after, cpu.rgba()), 1);
    // The HUD really is over a 3D frame: the scene is not one flat colour, and the HUD changed it.
    std::size_t scene_colours = 0, changed = 0;
    for (std::size_t i = 4; i < before.size(); i += 4) {
        scene_colours += before[i] != before[0] || before[i + 1] != before[1] || before[i + 2] != before[2];
        changed += before[i] != after[i] || before[i + 1] != after[i + 1];
    }
    EXPECT_GT(scene_colours, std::size_t{width * height / 4});
    EXPECT_GT(changed, 5000u);
    (void)write_png(::testing::TempDir() + "lucid_hud_over_scene.png", {width, height, after});
}

// Occlusion by the scene's own depth buffer, in the same single draw: a
// panel and text tested at the median depth of the harbour's geometry are
// faded where the geometry is nearer and untouched where it is farther.
TEST_F(HudOverScene, OccludedHudPixelsEqualTheCpuModelOverTheScenesDepth) {
    const auto before = draw_scene();
    const std::vector<float> depth = target_->read_depth();
    std::vector<float> geometry;
    for (float d : depth) {
        if (d < 1.0f) geometry.push_back(d);
    }
    ASSERT_GT(geometry.size(), depth.size() / 4) << "the harbour should fill much of the frame";
    std::nth_element(geometry.begin(), geometry.begin() + geometry.size() / 2, geometry.end());
    const double median = geometry[geometry.size() / 2];

    DrawList list;
    ASSERT_TRUE(list.add_rect(8, 8, width - 16, height - 16, RectStyle{{20, 24, 32, 200}, CornerRadii::all(8), 1, {255, 255, 255, 90}}));
    auto line = layout_line(font_, 20, decode_utf8("Nameplates behind the lighthouse"));
    ASSERT_TRUE(line);
    TextStyle text;
    text.color = {255, 250, 235, 255};
    text.outline = {{0, 0, 0, 255}, 1.0f};
    for (int row = 0; row < 8; ++row) ASSERT_TRUE(list.add_text(cache_, font_, 20, *line, 16.4, 40 + row * 28, text));

    for (const float occluded : {0.3f, 0.0f}) {
        std::vector<Instance> instances = list.flattened();
        for (Instance& in : instances) in.occlusion = pack_occlusion(median, occluded);
        (void)draw_scene();  // the same frame again: the last pass drew over its colour
        target_->bind_overlay();
        ASSERT_TRUE(renderer_->render(instances, atlas_, {width, height, BlendSpace::perceptual, {target_->depth_texture(), 0, 0}},
                                      list.clips()));
        EXPECT_EQ(renderer_->last_frame().draw_calls, 1u);
        const auto after = target_->read_rgba();
        auto cpu = shading::CpuFramebuffer::over(width, height, before, BlendSpace::perceptual);
        ASSERT_TRUE(cpu.set_scene_depth(depth, width, height));
        cpu.draw(instances, atlas_, list.clips());
        EXPECT_LE(test::max_channel_difference(after, cpu.rgba()), 1) << "occluded opacity " << occluded;

        // Inside the panel: where the scene is nearer, the panel is faded
        // (hidden at 0: the scene's own pixel); where farther, drawn whole.
        std::size_t nearer = 0, farther = 0, kept = 0;
        for (int y = 12; y < height - 12; ++y) {
            for (int x = 12; x < width - 12; ++x) {
                const std::size_t i = static_cast<std::size_t>(y) * width + x;
                const bool occludes = depth[i] < occlusion_depth(pack_occlusion(median, occluded));
                (occludes ? nearer : farther) += 1;
                if (occludes && occluded == 0.0f) {
                    kept += after[i * 4] == before[i * 4] && after[i * 4 + 1] == before[i * 4 + 1] &&
                            after[i * 4 + 2] == before[i * 4 + 2];
                }
            }
        }
        EXPECT_GT(nearer, 2000u);
        EXPECT_GT(farther, 2000u);
        if (occluded == 0.0f) {
            EXPECT_EQ(kept, nearer) << "hidden pixels must show the scene untouched";
        }
        (void)write_png(::testing::TempDir() + (occluded == 0.0f ? "lucid_hud_occluded_hidden.png" : "lucid_hud_occluded_faded.png"),
                        {width, height, after});
    }
}

}  // namespace
}  // namespace lucid

// A headless GL 4.5 context and renderer for GL tests, plus a helper that
// renders instances into an offscreen target and reads the pixels back.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/render_target.hpp>
#include <lucid/gfx/renderer.hpp>

namespace lucid::test {

class GlTest : public ::testing::Test {
protected:
    void SetUp() override {
        auto ctx = HeadlessGlContext::create();
        ASSERT_TRUE(ctx) << ctx.error().message;
        context_.emplace(std::move(ctx).value());
        auto r = Renderer::create();
        ASSERT_TRUE(r) << r.error().message;
        renderer_.emplace(std::move(r).value());
    }
    void TearDown() override {
        renderer_.reset();
        context_.reset();
    }

    // Clears a width x height target to `background`, draws, reads back (top row first).
    std::vector<std::uint8_t> render(DrawList& list, GlyphAtlas& atlas, int width, int height,
                                     Rgba8 background, BlendSpace space = BlendSpace::perceptual,
                                     ImageAtlas* images = nullptr) {
        auto target = RenderTarget::create(width, height, space);
        EXPECT_TRUE(target) << target.error().message;
        target->bind();
        target->clear(background);
        auto ok = renderer_->render(list, atlas, {width, height, space}, images);
        EXPECT_TRUE(ok) << ok.error().message;
        return target->read_rgba();
    }

    std::optional<HeadlessGlContext> context_;
    std::optional<Renderer> renderer_;
};

// Largest per-channel difference between two RGBA8 images of equal size.
inline int max_channel_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) worst = std::max(worst, std::abs(int{a[i]} - int{b[i]}));
    return a.size() == b.size() ? worst : 256;
}

}  // namespace lucid::test

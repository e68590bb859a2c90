// No per-frame heap allocation in the steady state: rebuilding the same
// frame (cache hits, reused DrawList storage) and rendering it allocates
// nothing on Lucid's side (the driver's own malloc is not counted).
#include <gtest/gtest.h>

#include <lucid/gfx/draw_list.hpp>
#include "support/allocation_counter.hpp"
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/utf8.hpp>

using namespace lucid;

namespace {

class SteadyState : public test::GlTest {};

}  // namespace

TEST_F(SteadyState, RebuildingAndRenderingAFrameAllocatesNothing) {
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    auto line = layout_line(font, 14, decode_utf8("Steady state: nothing new on the heap"));
    ASSERT_TRUE(line);
    auto target = RenderTarget::create(320, 80, BlendSpace::perceptual);
    ASSERT_TRUE(target);
    target->bind();
    DrawList list;
    auto build = [&] {
        list.clear();
        cache.begin_frame();
        EXPECT_TRUE(list.push_clip(2, 2, 300, 70, CornerRadii::all(6)));
        EXPECT_TRUE(list.add_shadow(10, 10, 200, 40, ShadowStyle{}));
        EXPECT_TRUE(list.add_rect(10, 10, 200, 40, RectStyle{{250, 250, 250, 255}, CornerRadii::all(4), 1, {0, 0, 0, 255}}));
        EXPECT_TRUE(list.add_text(cache, font, 14, *line, 16.3, 35, {}));
        list.pop_clip();
    };
    for (int warm = 0; warm < 2; ++warm) {  // fills caches and capacities
        build();
        ASSERT_TRUE(renderer_->render(list, atlas, {320, 80}));
    }
    const std::size_t before = test::heap_allocations();
    for (int frame = 0; frame < 5; ++frame) {
        build();
        ASSERT_TRUE(renderer_->render(list, atlas, {320, 80}));
    }
    EXPECT_EQ(test::heap_allocations() - before, 0u);
    EXPECT_EQ(renderer_->last_frame().draw_calls, 1u);
}

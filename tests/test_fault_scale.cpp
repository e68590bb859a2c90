// Issue #17's scale faults: a UI of 100,000 nodes builds, lays out, paints
// and draws in one call with a bounded instance buffer; a tree as deep as a
// 100,000-node chain is refused at NodeTree::max_depth with a clear error
// instead of overflowing the stack in the recursive passes. (Frame times
// are measured in bench/bench_faults.cpp, not here.)
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"
#include <lucid/text/font_fallback.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/ui/hit_test.hpp>
#include <lucid/ui/ui.hpp>

namespace lucid::ui {
namespace {

struct FaultScaleChain : ::testing::Test {
    Font font = test::load_font(test::dejavu_sans());
    FontFallback fonts = FontFallback::create({&font}).value();
    GlyphAtlas atlas;
    GlyphCache cache{atlas};
    DrawList list;
    Ui ui;

    void SetUp() override {
        ui.set_fonts(&fonts);
        ASSERT_TRUE(ui.set_viewport(800, 600).ok());
    }
    NodeId node() { return ui.tree().create().value(); }
};

TEST_F(FaultScaleChain, AHundredThousandDeepChainStopsAtMaxDepthWithAClearError) {
    NodeTree& t = ui.tree();
    NodeId parent = t.root();
    std::uint32_t depth = 0;
    Error refused{ErrorCode::invalid_argument, ""};
    for (int i = 0; i < 100000; ++i) {
        const NodeId c = node();
        auto ok = t.append_child(parent, c);
        if (!ok) {
            refused = ok.error();
            break;
        }
        parent = c;
        ++depth;
    }
    EXPECT_EQ(depth, NodeTree::max_depth);
    EXPECT_EQ(refused.code, ErrorCode::invalid_argument);
    EXPECT_NE(refused.message.find("max_depth (1024"), std::string::npos) << refused.message;
    // The tree as deep as allowed goes through every recursive pass.
    ASSERT_TRUE(t.set_text(parent, "deep").ok());
    ASSERT_TRUE(t.set_width(parent, Size::px(100)).ok());
    ASSERT_TRUE(t.set_height(parent, Size::px(20)).ok());
    ASSERT_TRUE(t.set_fill(parent, Rgba8{255, 0, 0, 255}).ok());
    cache.begin_frame();
    auto changed = ui.frame(list, cache);
    ASSERT_TRUE(changed) << changed.error().message;
    EXPECT_TRUE(*changed);
    EXPECT_GE(list.size(), 5u);  // the box and four glyphs
    EXPECT_EQ(hit_test(t, 5, 5), parent);
    // Destroying it is iterative too.
    std::vector<NodeId> kids;
    ASSERT_TRUE(t.children(t.root(), kids).ok());
    ASSERT_EQ(kids.size(), 1u);
    EXPECT_TRUE(t.destroy(kids[0]).ok());
    EXPECT_FALSE(t.valid(parent));
}

TEST_F(FaultScaleChain, ASubtreeIsMeasuredWhereItIsAttached) {
    NodeTree& t = ui.tree();
    // A detached chain of 10 under a node at level max_depth - 9: its leaf
    // would be one level too deep.
    NodeId top = node(), at = top;
    for (int i = 0; i < 9; ++i) {
        const NodeId c = node();
        ASSERT_TRUE(t.append_child(at, c).ok());
        at = c;
    }
    NodeId parent = t.root();
    for (std::uint32_t i = 0; i < NodeTree::max_depth - 9; ++i) {
        const NodeId c = node();
        ASSERT_TRUE(t.append_child(parent, c).ok());
        parent = c;
    }
    auto refused = t.append_child(parent, top);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(t.parent(top).value(), NodeId{});  // still detached
    // One level higher it fits exactly.
    const NodeId higher = t.parent(parent).value();
    EXPECT_TRUE(t.append_child(higher, top).ok());
}

// 100,000 coloured 2x2 px cells in 250 rows of 400, drawn by the renderer.
struct FaultScaleHundredThousand : test::GlTest {
    static constexpr int rows = 250, columns = 400, cell = 2;
    static constexpr int width = columns * cell, height = rows * cell;
    GlyphAtlas atlas;
    GlyphCache cache{atlas};
    DrawList list;
    Ui ui;
    std::vector<NodeId> cells;

    static Rgba8 color_of(int row, int column) {
        return {static_cast<std::uint8_t>(row), static_cast<std::uint8_t>(column % 256),
                static_cast<std::uint8_t>(column / 256 * 128), 255};
    }

    void SetUp() override {
        test::GlTest::SetUp();
        NodeTree& t = ui.tree();
        ASSERT_TRUE(ui.set_viewport(width, height).ok());
        ASSERT_TRUE(t.set_direction(t.root(), Direction::column).ok());
        cells.reserve(rows * columns);
        for (int r = 0; r < rows; ++r) {
            const NodeId row = t.create().value();
            ASSERT_TRUE(t.append_child(t.root(), row).ok());
            ASSERT_TRUE(t.set_direction(row, Direction::row).ok());
            for (int c = 0; c < columns; ++c) {
                const NodeId n = t.create().value();
                ASSERT_TRUE(t.append_child(row, n).ok());
                ASSERT_TRUE(t.set_width(n, Size::px(cell)).ok());
                ASSERT_TRUE(t.set_height(n, Size::px(cell)).ok());
                ASSERT_TRUE(t.set_fill(n, color_of(r, c)).ok());
                cells.push_back(n);
            }
        }
    }

    bool frame() {
        cache.begin_frame();
        auto changed = ui.frame(list, cache);
        EXPECT_TRUE(changed) << changed.error().message;
        return changed && *changed;
    }
    std::vector<std::uint8_t> draw() {
        auto target = RenderTarget::create(width, height, BlendSpace::perceptual);
        EXPECT_TRUE(target) << target.error().message;
        target->bind();
        target->clear({0, 0, 0, 255});
        auto ok = renderer_->render(list, atlas, {width, height});
        EXPECT_TRUE(ok) << ok.error().message;
        return target->read_rgba();
    }
    static Rgba8 pixel(const std::vector<std::uint8_t>& rgba, int x, int y) {
        const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
        return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
    }
};

TEST_F(FaultScaleHundredThousand, BuildsLaysOutPaintsAndDrawsInOneCall) {
    ASSERT_EQ(cells.size(), 100000u);
    ASSERT_TRUE(frame());
    EXPECT_EQ(ui.stats().paint_calls, 100000u + rows + 1);
    EXPECT_EQ(list.size(), 100000u);  // one rect each: nothing else is painted
    const auto pixels = draw();
    const lucid::FrameStats& stats = renderer_->last_frame();
    EXPECT_EQ(stats.draw_calls, 1u);
    EXPECT_EQ(stats.instances, 100000u);
    EXPECT_EQ(stats.instance_bytes_uploaded, 100000u * sizeof(Instance));
    for (int r : {0, 1, 124, 249}) {
        for (int c : {0, 1, 255, 256, 399}) {
            const Rgba8 want = color_of(r, c);
            const Rgba8 got = pixel(pixels, c * cell + 1, r * cell + 1);
            EXPECT_EQ(got.r, want.r) << r << "," << c;
            EXPECT_EQ(got.g, want.g) << r << "," << c;
            EXPECT_EQ(got.b, want.b) << r << "," << c;
        }
    }
}

TEST_F(FaultScaleHundredThousand, AnIdleFrameUploadsNothingAndOneChangeUploadsOneInstance) {
    ASSERT_TRUE(frame());
    (void)draw();
    EXPECT_FALSE(frame());  // nothing changed: the list is untouched
    (void)draw();
    EXPECT_EQ(renderer_->last_frame().instance_bytes_uploaded, 0u);
    EXPECT_EQ(renderer_->last_frame().instances, 100000u);
    ASSERT_TRUE(ui.tree().set_fill(cells[12345], Rgba8{255, 255, 255, 255}).ok());
    ASSERT_TRUE(frame());
    EXPECT_EQ(ui.stats().paint_calls, 1u);
    EXPECT_EQ(ui.stats().layout_calls, 0u);
    const auto pixels = draw();
    EXPECT_EQ(renderer_->last_frame().instance_bytes_uploaded, sizeof(Instance));
    const int r = 12345 / columns, c = 12345 % columns;
    EXPECT_EQ(pixel(pixels, c * cell, r * cell).g, 255);
    EXPECT_EQ(pixel(pixels, c * cell + cell, r * cell).g, color_of(r, c + 1).g);
}

}  // namespace
}  // namespace lucid::ui

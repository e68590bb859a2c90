// A widgets::Context over real fonts, a real DrawList and glyph cache, with
// the input a person gives: move, click, drag, scroll, keys and typed text.
// Events go through Context::handle, exactly as the GLFW adapter sends them;
// positions come from the last frame (call frame() after changes).
#pragma once

#include <gtest/gtest.h>

#include <string_view>

#include "support/test_fonts.hpp"
#include <lucid/text/utf8.hpp>
#include <lucid/widgets/context.hpp>

namespace lucid::test {

struct WidgetHarness {
    Font sans = load_font(dejavu_sans());
    Font mono = load_font(dejavu("DejaVuSansMono.ttf"));
    FontFallback ui_fonts = FontFallback::create({&sans}).value();
    FontFallback code_fonts = FontFallback::create({&mono, &sans}).value();
    GlyphAtlas atlas;
    GlyphCache cache{atlas};
    DrawList list;
    ui::MemoryPlatform platform;
    widgets::Context ctx{{ui::Theme::dark(), {&ui_fonts, &code_fonts}, &platform}};

    explicit WidgetHarness(float width = 800, float height = 600) { ctx.handle(ui::Resize{width, height}); }

    // One frame; true when something changed.
    bool frame() {
        cache.begin_frame();
        auto changed = ctx.frame(list, cache);
        EXPECT_TRUE(changed) << changed.error().message;
        return changed && *changed;
    }

    // Absolute box of a node in the last frame.
    ui::NodeRect box(ui::NodeId node) const {
        const ui::Node* n = ctx_tree().get(node);
        EXPECT_NE(n, nullptr);
        if (!n) return {};
        return {static_cast<float>(n->abs_x), static_cast<float>(n->abs_y), n->rect.width, n->rect.height};
    }
    std::pair<float, float> center(ui::NodeId node) const {
        const ui::NodeRect b = box(node);
        return {b.x + b.width / 2, b.y + b.height / 2};
    }

    void move(float x, float y) { ctx.handle(ui::PointerMove{x, y}); }
    void press(float x, float y, ui::Modifiers mods = ui::mod_none) {
        ctx.handle(ui::PointerMove{x, y});
        ctx.handle(ui::PointerButtonEvent{x, y, ui::PointerButton::left, true, mods});
    }
    void release(float x, float y) { ctx.handle(ui::PointerButtonEvent{x, y, ui::PointerButton::left, false}); }
    void click(float x, float y, ui::Modifiers mods = ui::mod_none) {
        press(x, y, mods);
        release(x, y);
    }
    void click(ui::NodeId node) {
        const auto [x, y] = center(node);
        click(x, y);
    }
    void drag(float x0, float y0, float x1, float y1, int steps = 4) {
        press(x0, y0);
        for (int i = 1; i <= steps; ++i) move(x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps);
        release(x1, y1);
    }
    void scroll(float x, float y, float dy) { ctx.handle(ui::Scroll{x, y, 0, dy}); }
    void key(ui::Key k, ui::Modifiers mods = ui::mod_none) {
        ctx.handle(ui::KeyEvent{k, true, false, mods});
        ctx.handle(ui::KeyEvent{k, false, false, mods});
    }
    void type(std::string_view utf8) {
        for (char32_t c : decode_utf8(utf8)) ctx.handle(ui::TextInput{c});
    }

private:
    const ui::NodeTree& ctx_tree() const { return const_cast<widgets::Context&>(ctx).tree(); }
};

}  // namespace lucid::test

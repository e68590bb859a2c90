// GL tests of widgets: a WidgetHarness rendered by the real renderer into an
// offscreen target, with pixel access. Set LUCID_WIDGET_PNG_DIR to also
// write each rendering as a PNG (to look at, as a user would).
#pragma once

#include <cstdlib>
#include <string>
#include <vector>

#include <lucid/gfx/png_io.hpp>
#include "support/gl_fixture.hpp"
#include "support/widget_harness.hpp"

namespace lucid::test {

struct WidgetImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // top row first
    Rgba8 at(int x, int y) const {
        const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
        return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
    }
};

// Largest channel difference between two colours.
inline int color_distance(Rgba8 a, Rgba8 b) {
    return std::max({std::abs(int{a.r} - int{b.r}), std::abs(int{a.g} - int{b.g}), std::abs(int{a.b} - int{b.b})});
}

class WidgetGlTest : public GlTest {
protected:
    // Frames the harness, renders its list at the viewport size over the
    // theme's window colour, and saves a PNG named `name` when asked to.
    WidgetImage render_widgets(WidgetHarness& h, int width, int height, const char* name) {
        h.frame();
        WidgetImage image{width, height, {}};
        image.rgba = render(h.list, h.atlas, width, height, h.ctx.theme().color(ui::ColorRole::window));
        if (const char* dir = std::getenv("LUCID_WIDGET_PNG_DIR")) {
            EXPECT_TRUE(write_png(std::string(dir) + "/" + name + ".png", {width, height, image.rgba}));
        }
        return image;
    }
};

}  // namespace lucid::test

// A program written as a user of an installed Lucid writes it: a label and
// a button in a widget Context, rendered headlessly into a PNG, then checked
// by its pixels. Built three ways by tests/consumer/check_consumers.sh:
// find_package(Lucid), add_subdirectory(lucid) and pkg-config.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <lucid/lucid.hpp>

using namespace lucid;

namespace {

int fail(const std::string& what) {
    std::fprintf(stderr, "consumer: %s\n", what.c_str());
    return 1;
}

bool near_color(const ImageRgba8& image, int x, int y, Rgba8 want, int tolerance) {
    const std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4];
    return std::abs(p[0] - want.r) <= tolerance && std::abs(p[1] - want.g) <= tolerance &&
           std::abs(p[2] - want.b) <= tolerance;
}

// Pixels within `tolerance` levels of `color`.
int count_pixels(const ImageRgba8& image, Rgba8 color, int tolerance) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) n += near_color(image, x, y, color, tolerance);
    return n;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) return fail("usage: consumer FONT.ttf OUT.png");
    if (LUCID_VERSION_MAJOR != version().major || LUCID_VERSION_MINOR != version().minor)
        return fail("the headers' version is not the library's");

    auto context = HeadlessGlContext::create();
    if (!context) return fail(context.error().message);
    auto font = Font::load_file(argv[1]);
    if (!font) return fail(font.error().message);
    auto chain = FontFallback::create({&*font});
    if (!chain) return fail(chain.error().message);
    auto renderer = Renderer::create();
    if (!renderer) return fail(renderer.error().message);
    GlyphAtlas atlas;
    GlyphCache cache(atlas);

    const ui::Theme theme = ui::Theme::dark();
    const Rgba8 window = theme.color(ui::ColorRole::window);
    widgets::Context ctx({theme, {&*chain}, nullptr});
    if (!ctx.set_viewport(240, 100)) return fail("set_viewport");
    ctx.make<widgets::Label>(ctx.root(), "Installed Lucid");
    ctx.make<widgets::Button>(ctx.root(), "Press me");

    DrawList list;
    cache.begin_frame();
    auto changed = ctx.frame(list, cache);
    if (!changed) return fail(changed.error().message);
    auto image = render_offscreen(*renderer, list, atlas, 240, 100, window);
    if (!image) return fail(image.error().message);
    if (auto ok = write_png(argv[2], *image); !ok) return fail(ok.error().message);

    // The button's face is the theme's control colour; the text of both is
    // the theme's text colour at full coverage in the stems; the corner far
    // from both stays the window colour.
    const int face = count_pixels(*image, theme.color(ui::ColorRole::control), 2);
    const int text = count_pixels(*image, theme.color(ui::ColorRole::text), 60);
    if (face < 300) return fail("the button's face covers " + std::to_string(face) + " pixels");
    if (text < 40) return fail("the text covers " + std::to_string(text) + " pixels");
    if (!near_color(*image, 235, 95, window, 1)) return fail("the window colour was drawn over");
    if (renderer->last_frame().draw_calls != 1) return fail("more than one draw call");
    std::printf("consumer: Lucid %s, button face %d px, text %d px, 1 draw call\n", version_string(), face, text);
    return 0;
}

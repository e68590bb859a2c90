// The README's example as a program: one panel and one line of text,
// rendered headlessly into hello_text.png. Keep the two in step.
#include <cstdio>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/gfx/renderer.hpp>
#include <lucid/text/utf8.hpp>

using namespace lucid;

int main(int argc, char** argv) {
    const char* out = argc > 1 ? argv[1] : "hello_text.png";
    auto context = HeadlessGlContext::create();  // or any current GL 4.5 context (GLFW, ...)
    if (!context) return std::fprintf(stderr, "%s\n", context.error().message.c_str()), 1;

    // Once: a font, an atlas with its glyph cache, and a renderer.
    auto font = Font::load_file(LUCID_FONT_DIR "/DejaVuSans.ttf");
    if (!font) return std::fprintf(stderr, "%s\n", font.error().message.c_str()), 1;
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    auto renderer = Renderer::create();
    if (!renderer) return std::fprintf(stderr, "%s\n", renderer.error().message.c_str()), 1;

    // Per frame: build instances, draw them in one call.
    cache.begin_frame();
    DrawList list;
    (void)list.add_rect(10, 10, 300, 40, Rgba8{40, 44, 52, 255});
    auto line = layout_line(*font, 15.0, decode_utf8("Sharp over anything"));
    TextStyle style;
    style.color = {235, 235, 225, 255};  // straight-alpha sRGB
    style.coverage_adjust = 0.2f;        // a little bolder (linear curve)
    if (auto ok = list.add_text(cache, *font, 15.0, *line, 20.37, 35, style); !ok) {
        return std::fprintf(stderr, "%s\n", ok.error().message.c_str()), 1;
    }
    auto image = render_offscreen(*renderer, list, atlas, 320, 60, {255, 255, 255, 255});
    if (!image) return std::fprintf(stderr, "%s\n", image.error().message.c_str()), 1;
    if (auto ok = write_png(out, *image); !ok) return std::fprintf(stderr, "%s\n", ok.error().message.c_str()), 1;
    std::printf("wrote %s (%u draw call)\n", out, renderer->last_frame().draw_calls);
    return 0;
}

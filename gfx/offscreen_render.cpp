#include "gfx/offscreen_render.hpp"

namespace lucid {

Result<ImageRgba8> render_offscreen(Renderer& renderer, DrawList& list, GlyphAtlas& glyphs, int width, int height,
                                    Rgba8 background, BlendSpace blend, ImageAtlas* images) {
    auto target = RenderTarget::create(width, height, blend);
    if (!target) return target.error();
    target->bind();
    target->clear(background);
    if (auto ok = renderer.render(list, glyphs, {width, height, blend}, images); !ok) return ok.error();
    return ImageRgba8{width, height, target->read_rgba()};
}

}  // namespace lucid

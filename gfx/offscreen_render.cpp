#include <lucid/gfx/offscreen_render.hpp>

namespace lucid {

Result<std::unique_ptr<HeadlessSession>> HeadlessSession::create() {
    auto context = HeadlessGlContext::create();
    if (!context) return context.error();
    auto renderer = Renderer::create();
    if (!renderer) return renderer.error();
    const int max_side = context->capabilities().max_texture_size;
    return std::unique_ptr<HeadlessSession>(new HeadlessSession{
        std::move(context).value(), std::move(renderer).value(), GlyphAtlas(1024, 256, max_side)});
}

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

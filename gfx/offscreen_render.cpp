#include <lucid/gfx/offscreen_render.hpp>

#include <algorithm>
#include <string>

namespace lucid {

Result<std::unique_ptr<HeadlessSession>> HeadlessSession::create(int atlas_max_side) {
    if (atlas_max_side < 0) {
        return make_error(ErrorCode::invalid_argument,
                          "a headless session's atlas_max_side is 0 or a side in texels, not " +
                              std::to_string(atlas_max_side));
    }
    auto context = HeadlessGlContext::create();
    if (!context) return context.error();
    auto renderer = Renderer::create();
    if (!renderer) return renderer.error();
    const int largest = context->capabilities().max_texture_size;
    const int max_side = atlas_max_side == 0 ? largest : std::min(atlas_max_side, largest);
    return std::unique_ptr<HeadlessSession>(new HeadlessSession{
        std::move(context).value(), std::move(renderer).value(), GlyphAtlas::bounded(max_side)});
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

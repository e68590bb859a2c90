// One frame into a fresh offscreen target, read back: what headless tools,
// the showcase and tests all need.
#pragma once

#include <lucid/export.hpp>

#include <lucid/gfx/png_io.hpp>
#include <lucid/gfx/render_target.hpp>
#include <lucid/gfx/renderer.hpp>

#include <memory>

#include <lucid/gfx/gl_context.hpp>
#include <lucid/text/glyph_cache.hpp>

namespace lucid {

// Everything a headless program draws with: a current GL 4.5 context, a
// renderer, and a glyph atlas with its cache.
struct LUCID_API HeadlessSession {
    HeadlessGlContext context;
    Renderer renderer;
    GlyphAtlas glyphs;
    GlyphCache cache{glyphs};

    // Heap-allocated: the cache refers to the atlas, which must not move.
    // The atlas grows up to atlas_max_side texels a side (GlyphAtlas::bounded),
    // or, for 0, up to the GL's largest texture (a tool that draws a glyph
    // of thousands of pixels); never past the GL's largest texture.
    static Result<std::unique_ptr<HeadlessSession>> create(int atlas_max_side = 0);
};

LUCID_API Result<ImageRgba8> render_offscreen(Renderer& renderer, DrawList& list, GlyphAtlas& glyphs, int width, int height,
                                    Rgba8 background, BlendSpace blend = BlendSpace::perceptual,
                                    ImageAtlas* images = nullptr);

}  // namespace lucid

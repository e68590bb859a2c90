// One frame into a fresh offscreen target, read back: what headless tools,
// the showcase and tests all need.
#pragma once

#include "gfx/png_io.hpp"
#include "gfx/render_target.hpp"
#include "gfx/renderer.hpp"

namespace lucid {

Result<ImageRgba8> render_offscreen(Renderer& renderer, DrawList& list, GlyphAtlas& glyphs, int width, int height,
                                    Rgba8 background, BlendSpace blend = BlendSpace::perceptual,
                                    ImageAtlas* images = nullptr);

}  // namespace lucid

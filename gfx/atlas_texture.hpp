// A texture mirroring a CPU atlas image (the RGB8 glyph atlas or the RGBA8
// image atlas): re-created when the image grows, otherwise only the dirty
// rectangle is uploaded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include <lucid/text/glyph_atlas.hpp>

namespace lucid {

class AtlasTexture {
public:
    AtlasTexture(int channels, bool linear_filter);  // 3: RGB8, 4: RGBA8
    AtlasTexture(const AtlasTexture&) = delete;
    AtlasTexture& operator=(const AtlasTexture&) = delete;
    ~AtlasTexture();

    // Returns the bytes uploaded. A new size whose storage the driver does
    // not give (beyond GL_MAX_TEXTURE_SIZE, out of memory) is gl_texture:
    // the texture of the old size stays, and the next call tries again.
    Result<std::size_t> update(const std::optional<GlyphAtlas::Dirty>& dirty, std::span<const std::uint8_t> pixels,
                               int width, int height);
    std::uint32_t id() const { return texture_; }

private:
    int channels_;
    bool linear_filter_;
    std::uint32_t texture_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace lucid

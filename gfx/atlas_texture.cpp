#include "gfx/atlas_texture.hpp"

#include <epoxy/gl.h>

namespace lucid {

AtlasTexture::AtlasTexture(int channels, bool linear_filter) : channels_(channels), linear_filter_(linear_filter) {}

AtlasTexture::~AtlasTexture() {
    if (texture_) glDeleteTextures(1, &texture_);
}

std::size_t AtlasTexture::update(const std::optional<GlyphAtlas::Dirty>& dirty, std::span<const std::uint8_t> pixels,
                                 int width, int height) {
    if (!dirty && texture_) return 0;
    AtlasRect rect = dirty ? dirty->rect : AtlasRect{};
    if (!texture_ || width != width_ || height != height_) {
        if (texture_) glDeleteTextures(1, &texture_);
        glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
        glTextureStorage2D(texture_, 1, channels_ == 3 ? GL_RGB8 : GL_RGBA8, width, height);
        const GLint filter = linear_filter_ ? GL_LINEAR : GL_NEAREST;
        glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, filter);
        glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, filter);
        glTextureParameteri(texture_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(texture_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        width_ = width;
        height_ = height;
        rect = {0, 0, static_cast<std::uint16_t>(width), static_cast<std::uint16_t>(height)};
    }
    // The atlas's list of changed rectangles, or the one rect (whole image,
    // or an atlas that keeps a single dirty box).
    const bool whole = rect.width == width && rect.height == height;
    const std::span<const AtlasRect> rects = whole || dirty->rects.empty() ? std::span(&rect, 1) : dirty->rects;
    // Sub-rectangles straight out of the CPU image: rows are atlas-wide.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, width);
    std::size_t bytes = 0;
    for (const AtlasRect& r : rects) {
        if (r.width == 0 || r.height == 0) continue;
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, r.x);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, r.y);
        glTextureSubImage2D(texture_, 0, r.x, r.y, r.width, r.height, channels_ == 3 ? GL_RGB : GL_RGBA,
                            GL_UNSIGNED_BYTE, pixels.data());
        bytes += static_cast<std::size_t>(r.width) * r.height * channels_;
    }
    return bytes;
}

}  // namespace lucid

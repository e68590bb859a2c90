#include "gfx/atlas_texture.hpp"

#include <string>

#include <epoxy/gl.h>

namespace lucid {

AtlasTexture::AtlasTexture(int channels, bool linear_filter) : channels_(channels), linear_filter_(linear_filter) {}

AtlasTexture::~AtlasTexture() {
    if (texture_) glDeleteTextures(1, &texture_);
}

Result<std::size_t> AtlasTexture::update(const std::optional<GlyphAtlas::Dirty>& dirty,
                                         std::span<const std::uint8_t> pixels, int width, int height) {
    if (!dirty && texture_ && width == width_ && height == height_) return std::size_t{0};
    AtlasRect rect = dirty ? dirty->rect : AtlasRect{};
    if (!texture_ || width != width_ || height != height_) {
        // The new texture first: if the driver refuses its storage, the old
        // one (and what it holds) is still there. Whether storage came is
        // read from the texture, not from glGetError, whose flags belong to
        // the application whose frame this is.
        GLuint grown = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &grown);
        glTextureStorage2D(grown, 1, channels_ == 3 ? GL_RGB8 : GL_RGBA8, width, height);
        GLint got_width = 0, got_height = 0;
        glGetTextureLevelParameteriv(grown, 0, GL_TEXTURE_WIDTH, &got_width);
        glGetTextureLevelParameteriv(grown, 0, GL_TEXTURE_HEIGHT, &got_height);
        if (got_width != width || got_height != height) {
            glDeleteTextures(1, &grown);
            return make_error(ErrorCode::gl_texture, "the driver gave no storage for a " + std::to_string(width) +
                                                         "x" + std::to_string(height) +
                                                         (channels_ == 3 ? " RGB8" : " RGBA8") + " atlas texture");
        }
        if (texture_) glDeleteTextures(1, &texture_);
        texture_ = grown;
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

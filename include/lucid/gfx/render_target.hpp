// An offscreen colour target (a texture behind a framebuffer object) for
// headless rendering and tests, with read-back of its exact pixels.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <vector>

#include <lucid/gfx/color.hpp>

namespace lucid {

class LUCID_API RenderTarget {
public:
    // RGBA8, or SRGB8_ALPHA8 for the linear-light spaces. Needs a current context.
    static Result<RenderTarget> create(int width, int height, BlendSpace space);

    RenderTarget(RenderTarget&& other) noexcept;
    RenderTarget& operator=(RenderTarget&&) = delete;
    ~RenderTarget();

    void bind() const;          // as the draw framebuffer
    void clear(Rgba8 color);    // stores exactly these bytes (no sRGB conversion)
    std::vector<std::uint8_t> read_rgba() const;  // top row first

    int width() const { return width_; }
    int height() const { return height_; }
    BlendSpace space() const { return space_; }
    std::uint32_t texture() const { return texture_; }

private:
    RenderTarget() = default;
    int width_ = 0, height_ = 0;
    BlendSpace space_ = BlendSpace::perceptual;
    std::uint32_t framebuffer_ = 0, texture_ = 0;
};

}  // namespace lucid

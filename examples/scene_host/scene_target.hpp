// The offscreen frame a game (lucid-hud, tests) draws its scene into: an
// RGBA8 colour texture and a depth texture. Lucid then draws the HUD over
// that colour through a second framebuffer that has the colour only, so that
// it can read the scene's depth for occlusion (GL leaves reading a texture
// attached to the framebuffer being drawn undefined); a window copies the
// colour to its own framebuffer and Lucid draws there.
#pragma once

#include <cstdint>
#include <vector>

#include <lucid/text/error.hpp>

namespace lucid::scene {

class SceneTarget {
public:
    static Result<SceneTarget> create(int width, int height);  // needs a current GL 4.5 context
    SceneTarget(SceneTarget&& other) noexcept;
    SceneTarget& operator=(SceneTarget&&) = delete;
    ~SceneTarget();

    void bind() const;          // the scene's: colour and depth, as draw and read framebuffer
    void bind_overlay() const;  // the HUD's: the same colour, no depth
    void blit_colour_to(std::uint32_t framebuffer, int width, int height) const;  // scaled to fit
    std::uint32_t depth_texture() const { return depth_; }  // GL_DEPTH24_STENCIL8
    std::vector<std::uint8_t> read_rgba() const;  // top row first
    std::vector<float> read_depth() const;        // window depths, top row first
    int width() const { return width_; }
    int height() const { return height_; }

private:
    SceneTarget() = default;
    int width_ = 0, height_ = 0;
    std::uint32_t framebuffer_ = 0, overlay_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace lucid::scene

// The offscreen framebuffer a headless game (lucid-hud, tests) draws into: RGBA8 colour
// and a depth buffer, because the scene needs depth and Lucid draws over
// the same colour afterwards (a window uses its default framebuffer).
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

    void bind() const;  // as the draw and read framebuffer
    std::vector<std::uint8_t> read_rgba() const;  // top row first
    int width() const { return width_; }
    int height() const { return height_; }

private:
    SceneTarget() = default;
    int width_ = 0, height_ = 0;
    std::uint32_t framebuffer_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace lucid::scene

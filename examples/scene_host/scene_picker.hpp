// Which node is under a pixel: the scene drawn once into an R32UI ID
// framebuffer (node index + 1 per pixel) and one pixel read back. Made for
// clicks: nothing is drawn or read until pick() is called.
#pragma once

#include <cstdint>

#include <lucid/text/error.hpp>

#include "examples/scene_host/scene_renderer.hpp"

namespace lucid::scene {

class ScenePicker {
public:
    ScenePicker() = default;
    ScenePicker(const ScenePicker&) = delete;
    ScenePicker& operator=(const ScenePicker&) = delete;
    ~ScenePicker();

    // The node drawn at (x, y) of `frame`'s viewport (pixels, top row 0), or
    // -1 over the background. `frame.x`/`y` are ignored: the ID framebuffer
    // is the viewport's size. Restores the draw framebuffer it found.
    Result<int> pick(SceneRenderer& renderer, SceneFrame frame, int x, int y);

private:
    Status resize(int width, int height);
    void release();
    int width_ = 0, height_ = 0;
    std::uint32_t framebuffer_ = 0, ids_ = 0, depth_ = 0;
};

}  // namespace lucid::scene

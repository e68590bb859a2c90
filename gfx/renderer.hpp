// The GL 4.5 renderer: uploads what changed (atlas rectangles, instances)
// and draws a whole frame with ONE glDrawArraysInstanced under one blend
// state, glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC1_COLOR). It saves and restores
// the GL state it touches, so it can run inside someone else's frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "gfx/color.hpp"
#include "gfx/gl_context.hpp"
#include "gfx/instance.hpp"
#include "text/glyph_atlas.hpp"

namespace lucid {

struct FrameDesc {
    int width = 0, height = 0;  // of the bound draw framebuffer, pixels
    BlendSpace blend = BlendSpace::perceptual;
};

struct FrameStats {
    std::uint32_t draw_calls = 0;
    std::size_t instances = 0;
    std::size_t instance_bytes_uploaded = 0;
    std::size_t atlas_bytes_uploaded = 0;
    double atlas_occupancy = 0;
    std::size_t bytes_uploaded() const { return instance_bytes_uploaded + atlas_bytes_uploaded; }
};

class Renderer {
public:
    // Needs a current context; fails with gl_missing_capability without GL 4.5
    // or dual-source blending, and with gl_shader if the shaders do not build.
    static Result<Renderer> create();

    Renderer(Renderer&& other) noexcept;
    Renderer& operator=(Renderer&&) = delete;
    ~Renderer();

    // Draws into the currently bound draw framebuffer. linear_light expects an
    // sRGB-capable framebuffer and enables GL_FRAMEBUFFER_SRGB for the draw.
    Status render(std::span<const Instance> instances, GlyphAtlas& atlas, const FrameDesc& frame);

    const FrameStats& last_frame() const { return stats_; }
    const GlCapabilities& capabilities() const { return caps_; }

private:
    Renderer() = default;
    void upload_atlas(GlyphAtlas& atlas);
    void upload_instances(std::span<const Instance> instances);

    GlCapabilities caps_;
    std::uint32_t program_ = 0, vao_ = 0, instance_buffer_ = 0, atlas_texture_ = 0;
    std::size_t instance_capacity_bytes_ = 0;
    int atlas_width_ = 0, atlas_height_ = 0;
    int u_target_size_ = -1, u_linear_light_ = -1;
    FrameStats stats_;
};

}  // namespace lucid

// The GL 4.5 renderer: uploads what changed (atlas rectangles, dirty
// instance ranges, the clip table) and draws a whole frame with ONE
// glDrawArraysInstanced under one blend state,
// glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC1_COLOR). It runs inside someone
// else's frame: it pins every state that could change its pixels, and
// leaves each GL state as the host set it (docs/ARCHITECTURE.md).
#pragma once

#include <lucid/export.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string_view>

#include <lucid/gfx/color.hpp>
#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/image_atlas.hpp>
#include <lucid/gfx/instance.hpp>
#include <lucid/text/glyph_atlas.hpp>

namespace lucid {

enum class InstanceUpload : std::uint8_t {
    sub_data,        // glNamedBufferSubData of the dirty ranges (the default; see docs/PERFORMANCE.md)
    persistent_map,  // one coherent persistently mapped buffer, a fence per frame
};

struct RendererDesc {
    InstanceUpload upload = InstanceUpload::sub_data;
    // Receives KHR_debug messages (installs a context-wide callback); empty: none.
    std::function<void(std::string_view message)> debug_log;
};

// The application's scene depth, for instances with an occlusion word
// (lucid/gfx/instance.hpp, pack_occlusion; widgets::WorldAnchors sets it).
// A GL_TEXTURE_2D of a depth format (DEPTH_COMPONENT16/24/32/32F, or
// DEPTH24_STENCIL8 / DEPTH32F_STENCIL8 in its default depth mode) holding
// window depths as GL's default depth range writes them. It must not be
// attached to the framebuffer Lucid draws into: GL leaves reading an
// attachment while drawing to its framebuffer undefined, even with depth
// writes off. Lucid binds it with a sampler of its own, so the texture's
// compare mode and filters are left as they are.
struct SceneDepth {
    std::uint32_t texture = 0;  // GL texture name; 0 = no occlusion this frame
    int x = 0, y = 0;           // where its top-left texel lies on the target, pixels, y down
};

struct FrameDesc {
    int width = 0, height = 0;  // of the bound draw framebuffer, pixels
    BlendSpace blend = BlendSpace::perceptual;
    SceneDepth scene_depth{};
};

struct LUCID_API FrameStats {
    std::uint32_t draw_calls = 0;
    std::size_t instances = 0;
    std::size_t instance_bytes_uploaded = 0;
    std::size_t atlas_bytes_uploaded = 0;   // glyph and image atlases
    std::size_t clip_bytes_uploaded = 0;
    double atlas_occupancy = 0;
    std::uint64_t gpu_time_ns = 0;          // of the previous frame, when its query was ready
    std::size_t bytes_uploaded() const { return instance_bytes_uploaded + atlas_bytes_uploaded + clip_bytes_uploaded; }
};

class LUCID_API Renderer {
public:
    // Needs a current context; fails with gl_missing_capability without GL 4.5
    // or dual-source blending, and with gl_shader if the shaders do not build.
    static Result<Renderer> create(RendererDesc desc = {});

    Renderer(Renderer&& other) noexcept;
    Renderer& operator=(Renderer&&) = delete;
    ~Renderer();

    // Draws the list into the currently bound draw framebuffer, uploading
    // only its dirty ranges, then marks it uploaded. linear_light and
    // gamma22 expect an sRGB framebuffer and enable GL_FRAMEBUFFER_SRGB for
    // the draw. A blend space outside the enum is invalid_argument. An atlas
    // larger than GL_MAX_TEXTURE_SIZE, or an atlas texture the driver gives
    // no storage, is gl_texture; a frame that fails draws nothing and leaves
    // the list's and atlases' pending uploads, last_frame() and the target
    // as they were (docs/RELIABILITY.md, "Faults").
    Status render(DrawList& list, GlyphAtlas& glyphs, const FrameDesc& frame, ImageAtlas* images = nullptr);

    // Draws raw instances (uploaded whole) with their clip table.
    Status render(std::span<const Instance> instances, GlyphAtlas& glyphs, const FrameDesc& frame,
                  std::span<const ClipRect> clips = {}, ImageAtlas* images = nullptr);

    const FrameStats& last_frame() const { return stats_; }
    const GlCapabilities& capabilities() const { return caps_; }
    // Blocks until the last frame's GPU time is known (benchmarks, tools).
    std::uint64_t wait_for_gpu_time_ns();

private:
    friend class FrameScope;  // renderer.cpp: the per-frame work shared by both render()s
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
    GlCapabilities caps_;
    FrameStats stats_;
};

}  // namespace lucid

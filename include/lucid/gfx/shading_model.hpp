// The CPU mirror of shaders/ui.vert, shaders/ui.frag and the fixed-function
// blend: the same math in the same order, in float. Tests hold GL's pixels
// against it (within one 8-bit level), and it documents what the GPU computes.
#pragma once

#include <lucid/export.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <lucid/gfx/color.hpp>
#include <lucid/gfx/instance.hpp>
#include <lucid/text/error.hpp>
#include <lucid/text/glyph_atlas.hpp>

namespace lucid {
class ImageAtlas;
}

namespace lucid::shading {

using Vec2 = std::array<float, 2>;
using Vec3 = std::array<float, 3>;
using Vec4 = std::array<float, 4>;

// ui.vert: straight sRGB bytes -> premultiplied colour in the blend space.
LUCID_API Vec4 premultiplied_color(std::uint32_t packed_rgba8, BlendSpace space);

// ui.frag, glyph path.
// The four texels along the stripes, `before` the furthest left (or up), `next`
// right of (below) `current`.
LUCID_API Vec3 shifted_coverage(const Vec3& before, const Vec3& previous, const Vec3& current, const Vec3& next,
                                float shift, ShiftKernel kernel = ShiftKernel::cubic);
LUCID_API Vec3 adjust_coverage(const Vec3& coverage, float adjust, bool use_pow);

// ui.frag, shapes: pixel centre p, box [lo, hi], radii (tl, tr, br, bl).
LUCID_API float box_coverage(Vec2 p, Vec2 lo, Vec2 hi, Vec4 radii);
LUCID_API float shadow_coverage(Vec2 p, Vec2 lo, Vec2 hi, Vec4 radii, float sigma);
LUCID_API float erf_approx(float x);
LUCID_API float clip_coverage(Vec2 p, std::uint16_t clip, std::span<const ClipRect> clips);

// ui.vert: how far an instance's quad reaches past its rect, px.
LUCID_API float instance_reach(const Instance& instance);

struct BlendSources {
    Vec4 color;   // src0
    Vec4 weight;  // src1
};
LUCID_API BlendSources glyph_sources(const Vec4& premultiplied, const Vec3& coverage, std::uint8_t flags);

// glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC1_COLOR) on one pixel in [0, 1].
LUCID_API Vec4 blend(const BlendSources& s, const Vec4& destination);

// A software framebuffer that stores 8-bit RGBA (sRGB-encoded for the
// linear-light spaces, like GL_SRGB8_ALPHA8 with GL_FRAMEBUFFER_SRGB; gamma22
// decodes colours with pow 2.2 but the target's curve stays exact) and draws
// instances exactly as the GL path does. Rows are top first. For RGBA8
// targets the blend sources are rounded to 8 bits before blending, as
// fixed-point blenders (llvmpipe's) do.
class LUCID_API CpuFramebuffer {
public:
    CpuFramebuffer(int width, int height, Rgba8 clear, BlendSpace space);
    // Over an existing frame (RGBA8, top row first, width * height * 4
    // bytes): the HUD over a game's 3D frame read back before the HUD.
    static CpuFramebuffer over(int width, int height, std::vector<std::uint8_t> rgba, BlendSpace space);
    // The scene's depth for occlusion (FrameDesc::scene_depth): window
    // depths in [0, 1], top row first, its top-left at (x, y) on this frame.
    // Mismatched sizes are invalid_argument.
    Status set_scene_depth(std::vector<float> depth, int width, int height, int x = 0, int y = 0);
    // Images are sampled at texel centres only (1:1 image instances).
    void draw(std::span<const Instance> instances, const GlyphAtlas& glyphs,
              std::span<const ClipRect> clips = {}, const ImageAtlas* images = nullptr);
    const std::vector<std::uint8_t>& rgba() const { return rgba_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    BlendSources shade(const Instance& in, Vec2 pixel, const GlyphAtlas& glyphs,
                       std::span<const ClipRect> clips, const ImageAtlas* images) const;
    void blend_pixel(int x, int y, const BlendSources& s);
    float occlusion_factor(std::uint32_t word, Vec2 pixel) const;
    int width_, height_;
    BlendSpace space_;
    std::vector<std::uint8_t> rgba_;
    std::vector<float> depth_;
    int depth_width_ = 0, depth_height_ = 0, depth_x_ = 0, depth_y_ = 0;
};

}  // namespace lucid::shading

#include "gfx/shading_model.hpp"

#include <algorithm>
#include <cmath>

namespace lucid::shading {

namespace {

float mix(float a, float b, float t) { return a * (1.0f - t) + b * t; }
float clamp01(float v) { return std::min(std::max(v, 0.0f), 1.0f); }
std::uint8_t to_unorm8(float v) { return static_cast<std::uint8_t>(std::lround(clamp01(v) * 255.0f)); }

}  // namespace

Vec4 premultiplied_color(std::uint32_t packed, BlendSpace space) {
    Vec4 straight{};
    for (int i = 0; i < 4; ++i) straight[i] = static_cast<float>((packed >> (8 * i)) & 0xFF) / 255.0f;
    Vec4 p{};
    for (int i = 0; i < 3; ++i) {
        const float c = space == BlendSpace::linear_light
                            ? static_cast<float>(srgb_to_linear(straight[i])) : straight[i];
        p[i] = c * straight[3];
    }
    p[3] = straight[3];
    return p;
}

Vec3 shifted_coverage(const Vec3& prev, const Vec3& cur, float shift) {
    float z = shift * 3.0f;
    if (z <= 1.0f) return {mix(cur[0], prev[2], z), mix(cur[1], cur[0], z), mix(cur[2], cur[1], z)};
    if (z <= 2.0f) {
        z -= 1.0f;
        return {mix(prev[2], prev[1], z), mix(cur[0], prev[2], z), mix(cur[1], cur[0], z)};
    }
    z -= 2.0f;
    return {mix(prev[1], prev[0], z), mix(prev[2], prev[1], z), mix(cur[0], prev[2], z)};
}

Vec3 adjust_coverage(const Vec3& c, float adjust, bool use_pow) {
    Vec3 out{};
    for (int i = 0; i < 3; ++i) {
        float v;
        if (use_pow) v = std::pow(c[i], adjust);
        else if (adjust >= 0.0f) v = std::min(c[i] * (1.0f + adjust), 1.0f);
        else v = std::max(1.0f - (1.0f - c[i]) * (1.0f - adjust), 0.0f);
        out[i] = clamp01(v);
    }
    return out;
}

BlendSources glyph_sources(const Vec4& P, const Vec3& c, std::uint8_t flags) {
    const float mean = (c[0] + c[1] + c[2]) / 3.0f;
    if (flags & flag_grayscale) {
        return {{P[0] * mean, P[1] * mean, P[2] * mean, P[3] * mean}, {P[3] * mean, P[3] * mean, P[3] * mean, P[3] * mean}};
    }
    const Vec4 color{P[0] * c[0], P[1] * c[1], P[2] * c[2], P[3] * mean};
    if (flags & flag_single_alpha) return {color, {P[3] * mean, P[3] * mean, P[3] * mean, P[3] * mean}};
    return {color, {P[3] * c[0], P[3] * c[1], P[3] * c[2], P[3] * mean}};
}

BlendSources rect_sources(const Vec4& P, float k) {
    return {{P[0] * k, P[1] * k, P[2] * k, P[3] * k}, {P[3] * k, P[3] * k, P[3] * k, P[3] * k}};
}

Vec4 blend(const BlendSources& s, const Vec4& dst) {
    Vec4 out{};
    for (int i = 0; i < 4; ++i) out[i] = s.color[i] + dst[i] * (1.0f - s.weight[i]);
    return out;
}

CpuFramebuffer::CpuFramebuffer(int width, int height, Rgba8 clear, BlendSpace space)
    : width_(width), height_(height), space_(space), rgba_(static_cast<std::size_t>(width) * height * 4) {
    for (std::size_t i = 0; i < rgba_.size(); i += 4) {
        rgba_[i] = clear.r; rgba_[i + 1] = clear.g; rgba_[i + 2] = clear.b; rgba_[i + 3] = clear.a;
    }
}

void CpuFramebuffer::blend_pixel(int x, int y, const BlendSources& s) {
    std::uint8_t* px = &rgba_[(static_cast<std::size_t>(y) * width_ + x) * 4];
    Vec4 dst{};
    for (int i = 0; i < 4; ++i) {
        dst[i] = px[i] / 255.0f;
        if (i < 3 && space_ == BlendSpace::linear_light) dst[i] = static_cast<float>(srgb_to_linear(dst[i]));
    }
    // Blenders for unorm8 targets work in 8-bit fixed point (llvmpipe's does;
    // many GPUs too): both sources are rounded to the target's precision
    // first. sRGB targets are blended in float after decoding.
    BlendSources q = s;
    if (space_ == BlendSpace::perceptual) {
        for (int i = 0; i < 4; ++i) {
            q.color[i] = to_unorm8(s.color[i]) / 255.0f;
            q.weight[i] = to_unorm8(s.weight[i]) / 255.0f;
        }
    }
    const Vec4 out = blend(q, dst);
    for (int i = 0; i < 4; ++i) {
        const float v = (i < 3 && space_ == BlendSpace::linear_light)
                            ? static_cast<float>(linear_to_srgb(clamp01(out[i]))) : out[i];
        px[i] = to_unorm8(v);
    }
}

void CpuFramebuffer::draw(std::span<const Instance> instances, const GlyphAtlas& atlas) {
    const auto pixels = atlas.pixels();
    for (const Instance& in : instances) {
        const Vec4 P = premultiplied_color(in.color, space_);
        if (in.kind == static_cast<std::uint8_t>(InstanceKind::glyph)) {
            auto texel = [&](int px, int py) -> Vec3 {
                if (px < 0 || py < 0 || px >= in.atlas_w || py >= in.atlas_h) return {0, 0, 0};
                const std::size_t at = (static_cast<std::size_t>(in.atlas_y + py) * atlas.width() + in.atlas_x + px) * 3;
                return {pixels[at] / 255.0f, pixels[at + 1] / 255.0f, pixels[at + 2] / 255.0f};
            };
            const int x0 = static_cast<int>(in.x), y0 = static_cast<int>(in.y);
            for (int py = 0; py < in.atlas_h; ++py) {
                for (int px = 0; px < in.atlas_w; ++px) {
                    const int tx = x0 + px, ty = y0 + py;
                    if (tx < 0 || ty < 0 || tx >= width_ || ty >= height_) continue;
                    Vec3 c = shifted_coverage(texel(px - 1, py), texel(px, py), in.shift);
                    c = adjust_coverage(c, in.coverage_adjust, (in.flags & flag_coverage_pow) != 0);
                    blend_pixel(tx, ty, glyph_sources(P, c, in.flags));
                }
            }
        } else {
            const int x0 = static_cast<int>(std::floor(in.x)), x1 = static_cast<int>(std::ceil(in.x + in.width));
            const int y0 = static_cast<int>(std::floor(in.y)), y1 = static_cast<int>(std::ceil(in.y + in.height));
            for (int ty = std::max(y0, 0); ty < std::min(y1, height_); ++ty) {
                for (int tx = std::max(x0, 0); tx < std::min(x1, width_); ++tx) {
                    const float lx = tx + 0.5f - in.x, ly = ty + 0.5f - in.y;
                    const float cx = clamp01(std::min(lx + 0.5f, in.width) - std::max(lx - 0.5f, 0.0f));
                    const float cy = clamp01(std::min(ly + 0.5f, in.height) - std::max(ly - 0.5f, 0.0f));
                    blend_pixel(tx, ty, rect_sources(P, cx * cy));
                }
            }
        }
    }
}

}  // namespace lucid::shading

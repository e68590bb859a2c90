#include <lucid/gfx/shading_model.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <lucid/gfx/image_atlas.hpp>

namespace lucid::shading {

namespace {

float clamp01(float v) { return std::min(std::max(v, 0.0f), 1.0f); }
std::uint8_t to_unorm8(float v) { return static_cast<std::uint8_t>(std::lround(clamp01(v) * 255.0f)); }
Vec4 scaled(const Vec4& v, float k) { return {v[0] * k, v[1] * k, v[2] * k, v[3] * k}; }
Vec4 splat(float v) { return {v, v, v, v}; }

Vec4 unpack_radii(std::uint16_t a, std::uint16_t b, std::uint16_t c, std::uint16_t d) {
    return {a / radius_units_per_px, b / radius_units_per_px, c / radius_units_per_px, d / radius_units_per_px};
}

float corner_radius(Vec2 q, Vec2 half_size, const Vec4& radii) {
    const float r = q[0] < 0 ? (q[1] < 0 ? radii[0] : radii[3]) : (q[1] < 0 ? radii[1] : radii[2]);
    return std::min(r, std::min(half_size[0], half_size[1]));
}

// A glyph instance's atlas entry; texels outside it read as zero, as in ui.frag.
struct GlyphEntryView {
    const Instance* in;
    const GlyphAtlas* atlas;
    Vec3 rgb(int tx, int ty) const {
        if (tx < 0 || ty < 0 || tx >= in->atlas_w || ty >= in->atlas_h) return {0, 0, 0};
        const auto pixels = atlas->pixels();
        const std::size_t at = (static_cast<std::size_t>(in->atlas_y + ty) * atlas->width() + in->atlas_x + tx) * 3;
        return {pixels[at] / 255.0f, pixels[at + 1] / 255.0f, pixels[at + 2] / 255.0f};
    }
};

}  // namespace

Vec4 premultiplied_color(std::uint32_t packed, BlendSpace space) {
    Vec4 straight{};
    for (int i = 0; i < 4; ++i) straight[i] = static_cast<float>((packed >> (8 * i)) & 0xFF) / 255.0f;
    Vec4 p{};
    for (int i = 0; i < 3; ++i) {
        p[i] = static_cast<float>(decode_for_blend(straight[i], space)) * straight[3];
    }
    p[3] = straight[3];
    return p;
}

Vec3 shifted_coverage(const Vec3& before, const Vec3& prev, const Vec3& cur, const Vec3& next, float shift,
                      ShiftKernel kernel) {
    const float z = shift * 3.0f;
    // The windows of ui.frag: w[m + 1] shows, in each subpixel, the one m to its left.
    const std::array<Vec3, 6> w{Vec3{cur[1], cur[2], next[0]}, cur,          Vec3{prev[2], cur[0], cur[1]},
                                Vec3{prev[1], prev[2], cur[0]}, prev,         Vec3{before[2], prev[0], prev[1]}};
    const int j = z <= 1.0f ? 0 : (z <= 2.0f ? 1 : 2);
    const float u = z - static_cast<float>(j);
    std::array<float, 4> k{0.0f, 1.0f - u, u, 0.0f};
    if (kernel == ShiftKernel::cubic) {
        const float u2 = u * u, u3 = u2 * u;
        k = {0.5f * (-u3 + 2.0f * u2 - u), 0.5f * (3.0f * u3 - 5.0f * u2 + 2.0f), 0.5f * (-3.0f * u3 + 4.0f * u2 + u),
             0.5f * (u3 - u2)};
    }
    Vec3 out{};
    for (int i = 0; i < 3; ++i) {
        out[i] = clamp01(w[j][i] * k[0] + w[j + 1][i] * k[1] + w[j + 2][i] * k[2] + w[j + 3][i] * k[3]);
    }
    return out;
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

float box_coverage(Vec2 p, Vec2 lo, Vec2 hi, Vec4 radii) {
    if (hi[0] <= lo[0] || hi[1] <= lo[1]) return 0.0f;
    const Vec2 half_size{(hi[0] - lo[0]) * 0.5f, (hi[1] - lo[1]) * 0.5f};
    const Vec2 q{p[0] - (lo[0] + hi[0]) * 0.5f, p[1] - (lo[1] + hi[1]) * 0.5f};
    const float r = corner_radius(q, half_size, radii);
    if (r <= 0.0f) {
        const float cx = clamp01(std::min(p[0] + 0.5f, hi[0]) - std::max(p[0] - 0.5f, lo[0]));
        const float cy = clamp01(std::min(p[1] + 0.5f, hi[1]) - std::max(p[1] - 0.5f, lo[1]));
        return cx * cy;
    }
    const float dx = std::fabs(q[0]) - half_size[0] + r, dy = std::fabs(q[1]) - half_size[1] + r;
    const float outside = std::hypot(std::max(dx, 0.0f), std::max(dy, 0.0f));
    const float distance = outside + std::min(std::max(dx, dy), 0.0f) - r;
    return clamp01(0.5f - distance);
}

float erf_approx(float x) {
    const float x2 = x * x;
    const float a = 0.147f;
    const float e = std::sqrt(1.0f - std::exp(-x2 * (1.2732395f + a * x2) / (1.0f + a * x2)));
    return x < 0.0f ? -e : e;
}

float shadow_coverage(Vec2 p, Vec2 lo, Vec2 hi, Vec4 radii, float sigma) {
    if (sigma < 0.01f) return box_coverage(p, lo, hi, radii);
    const Vec2 half_size{(hi[0] - lo[0]) * 0.5f, (hi[1] - lo[1]) * 0.5f};
    const Vec2 q{p[0] - (lo[0] + hi[0]) * 0.5f, p[1] - (lo[1] + hi[1]) * 0.5f};
    const float r = corner_radius(q, half_size, radii);
    constexpr int steps = 8;
    const float y0 = std::max(q[1] - 3.0f * sigma, -half_size[1]), y1 = std::min(q[1] + 3.0f * sigma, half_size[1]);
    if (y1 <= y0) return 0.0f;
    const float dy = (y1 - y0) / static_cast<float>(steps);
    const float k = 0.70710678f / sigma;
    float sum = 0.0f;
    for (int i = 0; i < steps; ++i) {
        const float y = y0 + (static_cast<float>(i) + 0.5f) * dy;
        const float inset = std::max(std::fabs(y) - (half_size[1] - r), 0.0f);
        const float x_extent = half_size[0] - r + std::sqrt(std::max(r * r - inset * inset, 0.0f));
        const float across = 0.5f * (erf_approx((q[0] + x_extent) * k) - erf_approx((q[0] - x_extent) * k));
        const float dist = (q[1] - y) / sigma;
        sum += across * std::exp(-0.5f * dist * dist);
    }
    return sum * dy / (sigma * 2.5066283f * 0.9973002f);
}

float clip_coverage(Vec2 p, std::uint16_t clip, std::span<const ClipRect> clips) {
    float coverage = 1.0f;
    std::uint32_t index = clip;
    for (int depth = 0; depth < max_clip_depth && index != 0 && index < clips.size(); ++depth) {
        const ClipRect& c = clips[index];
        coverage = std::min(coverage, box_coverage(p, {c.x0, c.y0}, {c.x1, c.y1},
                                                   unpack_radii(c.radii[0], c.radii[1], c.radii[2], c.radii[3])));
        index = c.parent;
    }
    return coverage;
}

BlendSources glyph_sources(const Vec4& P, const Vec3& c, std::uint8_t flags) {
    const float mean = (c[0] + c[1] + c[2]) / 3.0f;
    if (flags & flag_grayscale) return {scaled(P, mean), splat(P[3] * mean)};
    const Vec4 color{P[0] * c[0], P[1] * c[1], P[2] * c[2], P[3] * mean};
    if (flags & flag_single_alpha) return {color, splat(P[3] * mean)};
    return {color, {P[3] * c[0], P[3] * c[1], P[3] * c[2], P[3] * mean}};
}

Vec4 blend(const BlendSources& s, const Vec4& dst) {
    Vec4 out{};
    for (int i = 0; i < 4; ++i) out[i] = s.color[i] + dst[i] * (1.0f - s.weight[i]);
    return out;
}

float instance_reach(const Instance& in) {
    switch (static_cast<InstanceKind>(in.kind)) {
        case InstanceKind::shadow: return 3.0f * in.param0;
        default: return 0.0f;
    }
}

CpuFramebuffer::CpuFramebuffer(int width, int height, Rgba8 clear, BlendSpace space)
    : width_(width), height_(height), space_(space), rgba_(static_cast<std::size_t>(width) * height * 4) {
    for (std::size_t i = 0; i < rgba_.size(); i += 4) {
        rgba_[i] = clear.r; rgba_[i + 1] = clear.g; rgba_[i + 2] = clear.b; rgba_[i + 3] = clear.a;
    }
}

CpuFramebuffer CpuFramebuffer::over(int width, int height, std::vector<std::uint8_t> rgba, BlendSpace space) {
    CpuFramebuffer fb(width, height, Rgba8{0, 0, 0, 0}, space);
    rgba.resize(fb.rgba_.size());  // a short frame reads as transparent black
    fb.rgba_ = std::move(rgba);
    return fb;
}

void CpuFramebuffer::blend_pixel(int x, int y, const BlendSources& s) {
    std::uint8_t* px = &rgba_[(static_cast<std::size_t>(y) * width_ + x) * 4];
    Vec4 dst{};
    for (int i = 0; i < 4; ++i) {
        dst[i] = px[i] / 255.0f;
        // The sRGB target decodes exactly, whatever the colours were decoded with.
        if (i < 3 && blends_in_linear_light(space_)) dst[i] = static_cast<float>(srgb_to_linear(dst[i]));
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
        const float v = (i < 3 && blends_in_linear_light(space_))
                            ? static_cast<float>(linear_to_srgb(clamp01(out[i]))) : out[i];
        px[i] = to_unorm8(v);
    }
}

Status CpuFramebuffer::set_scene_depth(std::vector<float> depth, int width, int height, int x, int y) {
    if (width < 1 || height < 1 || depth.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
        return make_error(ErrorCode::invalid_argument, "scene depth: " + std::to_string(depth.size()) +
                                                           " values do not fill " + std::to_string(width) + "x" +
                                                           std::to_string(height));
    }
    depth_ = std::move(depth);
    depth_width_ = width;
    depth_height_ = height;
    depth_x_ = x;
    depth_y_ = y;
    return Ok{};
}

// ui.frag's occlusion_factor: rows here are top first, the texture's bottom first.
float CpuFramebuffer::occlusion_factor(std::uint32_t word, Vec2 p) const {
    const std::uint32_t depth = word & occlusion_depth_max;
    if (depth_.empty() || depth == 0) return 1.0f;
    const int tx = static_cast<int>(std::floor(p[0])) - depth_x_, ty = static_cast<int>(std::floor(p[1])) - depth_y_;
    if (tx < 0 || ty < 0 || tx >= depth_width_ || ty >= depth_height_) return 1.0f;
    const float scene = depth_[static_cast<std::size_t>(ty) * depth_width_ + tx];
    return scene < occlusion_depth(word) ? occluded_opacity(word) : 1.0f;
}

BlendSources CpuFramebuffer::shade(const Instance& in, Vec2 p, const GlyphAtlas& glyphs,
                                   std::span<const ClipRect> clips, const ImageAtlas* images) const {
    const Vec4 P = premultiplied_color(in.color, space_);
    const float clip = clip_coverage(p, in.clip, clips) * occlusion_factor(in.occlusion, p);
    const Vec2 lo{in.x, in.y}, hi{in.x + in.width, in.y + in.height};
    switch (static_cast<InstanceKind>(in.kind)) {
        // A halo's grey entry, drawn as a grayscale glyph (ui.frag).
        case InstanceKind::glyph_halo:
        case InstanceKind::glyph: {
            const GlyphEntryView entry{&in, &glyphs};
            auto texel = [&](int tx, int ty) { return entry.rgb(tx, ty); };
            const int lx = static_cast<int>(std::floor(p[0] - in.x)), ly = static_cast<int>(std::floor(p[1] - in.y));
            const bool stacked = (in.flags & flag_stacked) != 0;
            const int bx = stacked ? 0 : 1, by = stacked ? 1 : 0;  // the texel before, along the stripes
            Vec3 c = shifted_coverage(texel(lx - 2 * bx, ly - 2 * by), texel(lx - bx, ly - by), texel(lx, ly),
                                      texel(lx + bx, ly + by), in.param0,
                                      (in.flags & flag_linear_shift) ? ShiftKernel::linear : ShiftKernel::cubic);
            c = adjust_coverage(c, in.param1, (in.flags & flag_coverage_pow) != 0);
            for (float& v : c) v *= clip;
            if (in.flags & flag_blue_first) std::swap(c[0], c[2]);
            const bool halo = in.kind == static_cast<std::uint8_t>(InstanceKind::glyph_halo);
            return glyph_sources(P, c, halo ? static_cast<std::uint8_t>(in.flags | flag_grayscale) : in.flags);
        }
        case InstanceKind::image: {
            Vec4 texel{0, 0, 0, 0};
            if (images) {
                const int tx = std::clamp(static_cast<int>((p[0] - in.x) / in.width * in.atlas_w), 0, in.atlas_w - 1);
                const int ty = std::clamp(static_cast<int>((p[1] - in.y) / in.height * in.atlas_h), 0, in.atlas_h - 1);
                const auto px = images->pixels();
                const std::size_t at = (static_cast<std::size_t>(in.atlas_y + ty) * images->width() + in.atlas_x + tx) * 4;
                for (int i = 0; i < 4; ++i) texel[i] = px[at + i] / 255.0f;
            }
            for (int i = 0; i < 3; ++i) {
                texel[i] = static_cast<float>(decode_for_blend(texel[i], space_)) * texel[3];
            }
            const float k = box_coverage(p, lo, hi, {0, 0, 0, 0}) * clip;
            const Vec4 color{P[0] * texel[0] * k, P[1] * texel[1] * k, P[2] * texel[2] * k, P[3] * texel[3] * k};
            return {color, splat(color[3])};
        }
        case InstanceKind::shadow: {
            const float k = shadow_coverage(p, lo, hi, unpack_radii(in.atlas_x, in.atlas_y, in.atlas_w, in.atlas_h),
                                            in.param0) * clip;
            return {scaled(P, k), splat(P[3] * k)};
        }
        case InstanceKind::rect:
        default: {
            const Vec4 radii = unpack_radii(in.atlas_x, in.atlas_y, in.atlas_w, in.atlas_h);
            const float border = in.param0;
            const float outer = box_coverage(p, lo, hi, radii) * clip;
            float inner = outer;
            if (border > 0.0f) {
                const Vec4 inner_radii{std::max(radii[0] - border, 0.0f), std::max(radii[1] - border, 0.0f),
                                       std::max(radii[2] - border, 0.0f), std::max(radii[3] - border, 0.0f)};
                inner = box_coverage(p, {lo[0] + border, lo[1] + border}, {hi[0] - border, hi[1] - border},
                                     inner_radii) * clip;
            }
            const Vec4 B = premultiplied_color(in.color2, space_);
            Vec4 color{};
            for (int i = 0; i < 4; ++i) color[i] = B[i] * (outer - inner) + P[i] * inner;
            return {color, splat(color[3])};
        }
    }
}

void CpuFramebuffer::draw(std::span<const Instance> instances, const GlyphAtlas& glyphs,
                          std::span<const ClipRect> clips, const ImageAtlas* images) {
    for (const Instance& in : instances) {
        // The same quad as ui.vert: glyphs as placed, other kinds grown to
        // whole pixels (shadows by 3 sigma), then cut to the clip's box.
        float x0 = in.x, y0 = in.y, x1 = in.x + in.width, y1 = in.y + in.height;
        if (in.kind != static_cast<std::uint8_t>(InstanceKind::glyph)) {
            const float reach = instance_reach(in);
            x0 = std::floor(x0 - reach); y0 = std::floor(y0 - reach);
            x1 = std::ceil(x1 + reach); y1 = std::ceil(y1 + reach);
        }
        if (in.clip != 0 && in.clip < clips.size()) {
            const ClipRect& c = clips[in.clip];
            x0 = std::clamp(x0, std::floor(c.x0), std::ceil(c.x1)); x1 = std::clamp(x1, std::floor(c.x0), std::ceil(c.x1));
            y0 = std::clamp(y0, std::floor(c.y0), std::ceil(c.y1)); y1 = std::clamp(y1, std::floor(c.y0), std::ceil(c.y1));
        }
        const int px0 = std::max(static_cast<int>(x0), 0), px1 = std::min(static_cast<int>(x1), width_);
        const int py0 = std::max(static_cast<int>(y0), 0), py1 = std::min(static_cast<int>(y1), height_);
        for (int y = py0; y < py1; ++y) {
            for (int x = px0; x < px1; ++x) {
                blend_pixel(x, y, shade(in, {x + 0.5f, y + 0.5f}, glyphs, clips, images));
            }
        }
    }
}

}  // namespace lucid::shading

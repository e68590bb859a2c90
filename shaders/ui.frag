#version 450 core
// Every primitive, one blend state: glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC1_COLOR).
//   result = src0 + dst * (1 - src1)
// Glyphs give each subpixel its own weight (dual-source blending); rects,
// images and shadows are premultiplied "over". gfx/shading_model.cpp is the
// CPU mirror of this file: change both together.

noperspective in vec2 v_pixel;
flat in vec4 v_color;
flat in vec4 v_color2;
flat in vec4 v_rect;
flat in uvec4 v_atlas;
flat in vec2 v_params;
flat in uint v_clip;
flat in uvec2 v_kind_flags;
flat in int v_shadow_steps;  // 0 unless a shadow (ui.vert)
flat in uint v_occlusion; // lucid::pack_occlusion's word, 0 = not tested

struct Clip {
    vec4 box;
    uvec2 radii;
    uint parent;
    uint padding;
};
layout(std430, binding = 0) readonly buffer ClipTable { Clip clips[]; };

layout(binding = 0) uniform sampler2D u_glyph_atlas;
layout(binding = 1) uniform sampler2D u_image_atlas;
layout(binding = 2) uniform sampler2D u_scene_depth;  // FrameDesc::scene_depth, if any
uniform ivec2 u_scene_depth_origin;  // the depth texture's texel (0, 0) on the framebuffer (y up)
uniform ivec2 u_scene_depth_size;
// Whether a scene depth is bound: a constant of each program, so that a UI
// without one runs no occlusion test (12 % of bench_vs_imgui's GPU frame
// on llvmpipe, which runs every branch).
#ifndef LUCID_SCENE_DEPTH
#define LUCID_SCENE_DEPTH 1
#endif
// As ui.vert: 0 none, 1 exact sRGB, 2 pow 2.2; a constant of each program.
#ifndef LUCID_DECODE
#define LUCID_DECODE 0
#endif
const int u_decode = LUCID_DECODE;

layout(location = 0, index = 0) out vec4 o_color;   // src0
layout(location = 0, index = 1) out vec4 o_weight;  // src1

const uint KIND_RECT = 0u;
const uint KIND_GLYPH = 1u;
const uint KIND_IMAGE = 2u;
const uint KIND_SHADOW = 3u;
const uint KIND_GLYPH_HALO = 4u;
const uint FLAG_GRAYSCALE = 1u;
const uint FLAG_COVERAGE_POW = 2u;
const uint FLAG_SINGLE_ALPHA = 4u;
const uint FLAG_BLUE_FIRST = 16u;
const uint FLAG_STACKED = 32u;
const uint FLAG_LINEAR_SHIFT = 64u;
const int MAX_CLIP_DEPTH = 16;
const float RADIUS_UNITS_PER_PX = 16.0;

// ---- glyphs ---------------------------------------------------------------

// A texel of this glyph's entry; outside the entry everything is zero, so a
// neighbour in the atlas can never leak in.
vec3 glyph_texel(ivec2 p) {
    if (p.x < 0 || p.y < 0 || p.x >= int(v_atlas.z) || p.y >= int(v_atlas.w)) return vec3(0.0);
    return texelFetch(u_glyph_atlas, ivec2(v_atlas.xy) + p, 0).rgb;
}

// Catmull-Rom weights at u in [0, 1] for the samples at -1, 0, 1 and 2: the
// curve through 0 and 1 whose slopes come from their neighbours.
vec4 catmull_rom_weights(float u) {
    float u2 = u * u, u3 = u2 * u;
    return 0.5 * vec4(-u3 + 2.0 * u2 - u, 3.0 * u3 - 5.0 * u2 + 2.0, -3.0 * u3 + 4.0 * u2 + u, u3 - u2);
}

// Shifts the subpixel coverages right by `shift` pixels: each subpixel shows
// the coverage found 3*shift subpixels to its left, resampled between the
// filtered subpixels by Catmull-Rom (by default: 39 % less error than
// linear interpolation over the accuracy corpus, docs/ACCURACY.md) or, with
// `linear`, linearly (Rougier 2013, "Higher Quality 2D Text Rendering", 2.3).
// The twelve subpixels of four texels read as windows of three, each one
// subpixel further left; the result lies between two neighbouring windows,
// with one more on either side for the cubic. Clamped to [0, 1]: the cubic
// overshoots at sharp edges. Selects, not branches: llvmpipe would run every
// branch (see shadow_coverage).
vec3 shifted_coverage(vec3 before, vec3 previous, vec3 current, vec3 next, float shift, bool linear) {
    float z = shift * 3.0;
    vec3 w_1 = vec3(current.gb, next.r), w0 = current, w1 = vec3(previous.b, current.rg);
    vec3 w2 = vec3(previous.gb, current.r), w3 = previous, w4 = vec3(before.b, previous.rg);
    bool first = z <= 1.0, second = z <= 2.0;
    vec3 a = first ? w_1 : (second ? w0 : w1);
    vec3 b = first ? w0 : (second ? w1 : w2);
    vec3 c = first ? w1 : (second ? w2 : w3);
    vec3 d = first ? w2 : (second ? w3 : w4);
    float u = z - (first ? 0.0 : (second ? 1.0 : 2.0));
    vec4 k = linear ? vec4(0.0, 1.0 - u, u, 0.0) : catmull_rom_weights(u);
    return clamp(a * k.x + b * k.y + c * k.z + d * k.w, 0.0, 1.0);
}

// Thinner or bolder text by reshaping the edge gradient, not by gamma.
vec3 adjust_coverage(vec3 c, float adjust, bool use_pow) {
    if (use_pow) return pow(c, vec3(adjust));  // exponent > 0; 1 is neutral
    if (adjust >= 0.0) return min(c * (1.0 + adjust), 1.0);
    return max(1.0 - (1.0 - c) * (1.0 - adjust), 0.0);
}

// ---- rounded rectangles ---------------------------------------------------

vec4 unpack_radii(uvec4 units) { return vec4(units) / RADIUS_UNITS_PER_PX; }
vec4 unpack_radii(uvec2 bits) {
    return vec4(float(bits.x & 0xFFFFu), float(bits.x >> 16), float(bits.y & 0xFFFFu), float(bits.y >> 16)) /
           RADIUS_UNITS_PER_PX;
}

// Coverage of the pixel centred at p by the box [lo, hi] with corner radii
// (tl, tr, br, bl). Square corners: the exact pixel area. Round corners: a
// one-pixel ramp of the signed distance, exact along straight edges.
float box_coverage(vec2 p, vec2 lo, vec2 hi, vec4 radii) {
    if (hi.x <= lo.x || hi.y <= lo.y) return 0.0;
    vec2 half_size = (hi - lo) * 0.5;
    vec2 q = p - (lo + hi) * 0.5;
    float r = q.x < 0.0 ? (q.y < 0.0 ? radii.x : radii.w) : (q.y < 0.0 ? radii.y : radii.z);
    r = min(r, min(half_size.x, half_size.y));
    if (r <= 0.0) {
        vec2 covered = clamp(min(p + 0.5, hi) - max(p - 0.5, lo), 0.0, 1.0);
        return covered.x * covered.y;
    }
    vec2 d = abs(q) - half_size + r;
    float distance = length(max(d, 0.0)) + min(max(d.x, d.y), 0.0) - r;
    return clamp(0.5 - distance, 0.0, 1.0);
}

float clip_coverage(vec2 p) {
    float coverage = 1.0;
    uint index = v_clip;
    for (int depth = 0; depth < MAX_CLIP_DEPTH && index != 0u; ++depth) {
        Clip c = clips[index];
        coverage = min(coverage, box_coverage(p, c.box.xy, c.box.zw, unpack_radii(c.radii)));
        index = c.parent;
    }
    return coverage;
}

// ---- occlusion by the scene ---------------------------------------------

// The instance's occluded opacity where the scene's depth at this pixel is
// nearer than the instance's own depth, else 1. Pixels outside the depth
// texture are never occluded.
float occlusion_factor() {
#if LUCID_SCENE_DEPTH == 0
    return 1.0;
#else
    uint depth = v_occlusion & 0xFFFFFFu;
    if (depth == 0u) return 1.0;
    ivec2 t = ivec2(gl_FragCoord.xy) - u_scene_depth_origin;
    if (any(lessThan(t, ivec2(0))) || any(greaterThanEqual(t, u_scene_depth_size))) return 1.0;
    float scene = texelFetch(u_scene_depth, t, 0).r;
    return scene < float(depth) / 16777215.0 ? float(v_occlusion >> 24) / 255.0 : 1.0;
#endif
}

// ---- shadows --------------------------------------------------------------

// erf with max error 1.2e-4 (a rational-exponential fit); GLSL has none.
float erf_approx(float x) {
    float x2 = x * x;
    const float a = 0.147;
    float e = sqrt(1.0 - exp(-x2 * (1.2732395 + a * x2) / (1.0 + a * x2)));
    return x < 0.0 ? -e : e;
}

// The rounded box convolved with a Gaussian of `sigma`: exact (erf) across x
// for each row of the box, integrated over y with a midpoint rule of
// `steps` rows: 8, from the vertex shader, not a constant, on purpose: a
// software rasterizer (llvmpipe) runs every branch of this shader, masked,
// for every fragment of every instance kind, and a loop of known length is
// unrolled into that straight code (a frame of 100k rects took 15x as
// long); a loop of unknown length runs one masked pass where no fragment of
// the vector is a shadow.
float shadow_coverage(vec2 p, vec2 lo, vec2 hi, vec4 radii, float sigma, int steps) {
    if (sigma < 0.01) return box_coverage(p, lo, hi, radii);
    vec2 half_size = (hi - lo) * 0.5;
    vec2 q = p - (lo + hi) * 0.5;
    float r = q.x < 0.0 ? (q.y < 0.0 ? radii.x : radii.w) : (q.y < 0.0 ? radii.y : radii.z);
    r = min(r, min(half_size.x, half_size.y));
    float y0 = max(q.y - 3.0 * sigma, -half_size.y), y1 = min(q.y + 3.0 * sigma, half_size.y);
    if (y1 <= y0) return 0.0;
    float dy = (y1 - y0) / float(steps);
    float k = 0.70710678 / sigma;
    float sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        float y = y0 + (float(i) + 0.5) * dy;                 // a row of the box
        float inset = max(abs(y) - (half_size.y - r), 0.0);   // inside a corner's rows
        float x_extent = half_size.x - r + sqrt(max(r * r - inset * inset, 0.0));
        float across = 0.5 * (erf_approx((q.x + x_extent) * k) - erf_approx((q.x - x_extent) * k));
        float dist = (q.y - y) / sigma;
        sum += across * exp(-0.5 * dist * dist);
    }
    // sqrt(2 pi); 0.9973 is the Gaussian mass within +-3 sigma, the window
    // integrated, so a point deep inside the caster gets exactly 1.
    return sum * dy / (sigma * 2.5066283 * 0.9973002);
}

void main() {
    vec4 P = v_color;
    uint kind = v_kind_flags.x, flags = v_kind_flags.y;
    // Clip and occlusion scale every kind's coverage alike.
    float clip = clip_coverage(v_pixel) * occlusion_factor();
    vec2 lo = v_rect.xy, hi = v_rect.xy + v_rect.zw;
    // A halo is a grey entry of its own (lucid/text/glyph_halo.hpp), drawn
    // as a grayscale glyph: its shifted mean is the halo interpolated across
    // the shift, and its adjustment is 0.
    if (kind == KIND_GLYPH || kind == KIND_GLYPH_HALO) {
        ivec2 p = ivec2(floor(v_pixel - v_rect.xy));
        // The shift runs along the stripes: across a row, or down a column
        // where they are stacked (the texel above holds the subpixels before).
        ivec2 before = (flags & FLAG_STACKED) != 0u ? ivec2(0, 1) : ivec2(1, 0);
        vec3 c = shifted_coverage(glyph_texel(p - 2 * before), glyph_texel(p - before), glyph_texel(p),
                                  glyph_texel(p + before), v_params.x, (flags & FLAG_LINEAR_SHIFT) != 0u);
        c = clamp(adjust_coverage(c, v_params.y, (flags & FLAG_COVERAGE_POW) != 0u), 0.0, 1.0) * clip;
        // The entry holds the subpixels in screen order; the first is blue on BGR displays.
        c = (flags & FLAG_BLUE_FIRST) != 0u ? c.bgr : c;
        float mean = (c.r + c.g + c.b) / 3.0;
        if ((flags & FLAG_GRAYSCALE) != 0u || kind == KIND_GLYPH_HALO) {
            o_color = P * mean;
            o_weight = vec4(P.a * mean);
        } else if ((flags & FLAG_SINGLE_ALPHA) != 0u) {
            o_color = vec4(P.rgb * c, P.a * mean);
            o_weight = vec4(P.a * mean);
        } else {
            o_color = vec4(P.rgb * c, P.a * mean);
            o_weight = vec4(P.a * c, P.a * mean);
        }
    } else if (kind == KIND_IMAGE) {
        // Bilinear inside the entry only: the sample point stays half a texel in.
        vec2 size = vec2(textureSize(u_image_atlas, 0));
        vec2 t = (v_pixel - lo) / max(v_rect.zw, vec2(1e-6)) * vec2(v_atlas.zw);
        t = clamp(t, vec2(0.5), vec2(v_atlas.zw) - 0.5) + vec2(v_atlas.xy);
        vec4 texel = texture(u_image_atlas, t / size);
        vec3 rgb = texel.rgb;
        // One pow for both decodes: exact sRGB's upper segment, or pow 2.2.
        // The decode is a constant of the program, so a perceptual one has
        // no pow at all (llvmpipe would run it for every fragment, uniform
        // branch or not: 10 % of bench_vs_imgui's GPU frame).
        bool exact = u_decode == 1;
        vec3 decoded = pow(exact ? (rgb + 0.055) / 1.055 : rgb, vec3(exact ? 2.4 : 2.2));
        if (exact) {
            rgb = mix(rgb / 12.92, decoded, greaterThan(rgb, vec3(0.04045)));
        } else if (u_decode == 2) {
            rgb = decoded;
        }
        float k = box_coverage(v_pixel, lo, hi, vec4(0.0)) * clip;
        o_color = P * vec4(rgb * texel.a, texel.a) * k;  // the tint multiplies the premultiplied texel
        o_weight = vec4(o_color.a);
    } else if (kind == KIND_SHADOW) {
        float k = shadow_coverage(v_pixel, lo, hi, unpack_radii(v_atlas), v_params.x, v_shadow_steps) * clip;
        o_color = P * k;
        o_weight = vec4(P.a * k);
    } else {
        vec4 radii = unpack_radii(v_atlas);
        float border = v_params.x;
        float outer = box_coverage(v_pixel, lo, hi, radii) * clip;
        float inner = outer;
        if (border > 0.0) {
            inner = box_coverage(v_pixel, lo + border, hi - border, max(radii - border, 0.0)) * clip;
        }
        // Fill inside, border between: two disjoint regions, composited exactly.
        o_color = v_color2 * (outer - inner) + P * inner;
        o_weight = vec4(o_color.a);
    }
}

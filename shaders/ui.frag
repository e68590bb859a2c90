#version 450 core
// Every primitive, one blend state: glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC1_COLOR).
//   result = src0 + dst * (1 - src1)
// Glyphs give each subpixel its own weight (dual-source blending); rects are
// premultiplied "over". gfx/shading_model.cpp is the CPU mirror of this file.

noperspective in vec2 v_local;
flat in vec4 v_color;
flat in vec2 v_size;
flat in uvec4 v_atlas;
flat in vec2 v_shift_adjust;
flat in uvec2 v_kind_flags;

layout(binding = 0) uniform sampler2D u_glyph_atlas;

layout(location = 0, index = 0) out vec4 o_color;   // src0
layout(location = 0, index = 1) out vec4 o_weight;  // src1

const uint KIND_GLYPH = 1u;
const uint FLAG_GRAYSCALE = 1u;
const uint FLAG_COVERAGE_POW = 2u;
const uint FLAG_SINGLE_ALPHA = 4u;

// A texel of this glyph's entry; outside the entry everything is zero, so a
// neighbour in the atlas can never leak in.
vec3 glyph_texel(ivec2 p) {
    if (p.x < 0 || p.y < 0 || p.x >= int(v_atlas.z) || p.y >= int(v_atlas.w)) return vec3(0.0);
    return texelFetch(u_glyph_atlas, ivec2(v_atlas.xy) + p, 0).rgb;
}

// Shifts the subpixel coverages right by `shift` pixels: each subpixel shows
// the coverage found 3*shift subpixels to its left, interpolated linearly
// (Rougier 2013, "Higher Quality 2D Text Rendering", 2.3).
vec3 shifted_coverage(vec3 previous, vec3 current, float shift) {
    float z = shift * 3.0;
    if (z <= 1.0) {
        return vec3(mix(current.r, previous.b, z), mix(current.g, current.r, z), mix(current.b, current.g, z));
    } else if (z <= 2.0) {
        z -= 1.0;
        return vec3(mix(previous.b, previous.g, z), mix(current.r, previous.b, z), mix(current.g, current.r, z));
    }
    z -= 2.0;
    return vec3(mix(previous.g, previous.r, z), mix(previous.b, previous.g, z), mix(current.r, previous.b, z));
}

// Thinner or bolder text by reshaping the edge gradient, not by gamma.
vec3 adjust_coverage(vec3 c, float adjust, bool use_pow) {
    if (use_pow) return pow(c, vec3(adjust));  // exponent > 0; 1 is neutral
    if (adjust >= 0.0) return min(c * (1.0 + adjust), 1.0);
    return max(1.0 - (1.0 - c) * (1.0 - adjust), 0.0);
}

void main() {
    vec4 P = v_color;
    if (v_kind_flags.x == KIND_GLYPH) {
        ivec2 p = ivec2(floor(v_local));
        vec3 c = shifted_coverage(glyph_texel(p - ivec2(1, 0)), glyph_texel(p), v_shift_adjust.x);
        uint flags = v_kind_flags.y;
        c = clamp(adjust_coverage(c, v_shift_adjust.y, (flags & FLAG_COVERAGE_POW) != 0u), 0.0, 1.0);
        float mean = (c.r + c.g + c.b) / 3.0;
        if ((flags & FLAG_GRAYSCALE) != 0u) {
            o_color = P * mean;
            o_weight = vec4(P.a * mean);
        } else if ((flags & FLAG_SINGLE_ALPHA) != 0u) {
            o_color = vec4(P.rgb * c, P.a * mean);
            o_weight = vec4(P.a * mean);
        } else {
            o_color = vec4(P.rgb * c, P.a * mean);
            o_weight = vec4(P.a * c, P.a * mean);
        }
    } else {
        // Exact area of this pixel inside the rect.
        vec2 covered = clamp(min(v_local + 0.5, v_size) - max(v_local - 0.5, vec2(0.0)), 0.0, 1.0);
        float k = covered.x * covered.y;
        o_color = P * k;
        o_weight = vec4(P.a * k);
    }
}

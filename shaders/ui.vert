#version 450 core
// One instance = one quad (a 4-vertex triangle strip). Attribute layout
// mirrors lucid::Instance in lucid/gfx/instance.hpp.

layout(location = 0) in vec4 a_rect;        // x, y, width, height (pixels)
layout(location = 1) in uvec4 a_atlas;      // atlas x, y, w, h (texels) or corner radii (1/16 px)
layout(location = 2) in vec4 a_color;       // straight-alpha sRGB, normalized bytes
layout(location = 3) in vec4 a_color2;      // border colour
layout(location = 4) in vec2 a_params;      // kind-specific (see Instance)
layout(location = 5) in uint a_clip;        // clip table index, 0 = none
layout(location = 6) in uvec2 a_kind_flags; // InstanceKind, InstanceFlag bits
layout(location = 7) in uint a_occlusion;   // scene-depth test word, 0 = none

struct Clip {
    vec4 box;      // x0, y0, x1, y1
    uvec2 radii;   // four uint16 radii, packed
    uint parent;
    uint padding;
};
layout(std430, binding = 0) readonly buffer ClipTable { Clip clips[]; };

uniform vec2 u_target_size;  // framebuffer size in pixels
// Colour decode before blending: 0 none (perceptual), 1 exact sRGB, 2 pow
// 2.2 (both: GL_FRAMEBUFFER_SRGB is on). A constant: the renderer builds a
// program per blend space (gfx/gl_program.hpp).
#ifndef LUCID_DECODE
#define LUCID_DECODE 0
#endif
const int u_decode = LUCID_DECODE;

noperspective out vec2 v_pixel;     // target pixel coordinate (y down)
flat out vec4 v_color;              // premultiplied, in the blend space
flat out vec4 v_color2;
flat out vec4 v_rect;
flat out uvec4 v_atlas;
flat out vec2 v_params;
flat out uint v_clip;
flat out uvec2 v_kind_flags;
flat out uint v_occlusion;
flat out int v_shadow_steps;       // ui.frag's shadow rows, 0 for other kinds

const uint KIND_GLYPH = 1u;
const uint KIND_SHADOW = 3u;
const uint KIND_GLYPH_HALO = 4u;

// How far an instance's pixels reach past its rect (halos: their entry
// holds their reach, as a glyph's holds its bitmap).
float reach(uint kind, vec2 params) { return kind == KIND_SHADOW ? 3.0 * params.x : 0.0; }

vec3 srgb_to_linear(vec3 c) {
    // IEC 61966-2-1, matching GL's own sRGB decode.
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

// BlendSpace::gamma22 is the shortcut that does not match the framebuffer's
// exact encode; it exists to be measured against it.
vec3 decode(vec3 c) {
    if (u_decode == 1) return srgb_to_linear(c);
    if (u_decode == 2) return pow(c, vec3(2.2));
    return c;
}

vec4 premultiply(vec4 straight) {
    vec3 rgb = decode(straight.rgb);
    return vec4(rgb * straight.a, straight.a);  // in float, never in 8 bits
}

void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    // Quads cover whole pixels: glyphs and halos are pixel-aligned already, other
    // kinds grow to the pixels they touch (shadows by their blur reach).
    vec2 lo = a_rect.xy, hi = a_rect.xy + a_rect.zw;
    if (a_kind_flags.x != KIND_GLYPH && a_kind_flags.x != KIND_GLYPH_HALO) {
        float r = reach(a_kind_flags.x, a_params);
        lo = floor(lo - r);
        hi = ceil(hi + r);
    }
    if (a_clip != 0u) {  // no fragment outside the clip's box is ever shaded
        vec4 box = clips[a_clip].box;
        lo = clamp(lo, floor(box.xy), ceil(box.zw));
        hi = clamp(hi, floor(box.xy), ceil(box.zw));
    }
    vec2 pos = mix(lo, hi, corner);
    v_pixel = pos;
    gl_Position = vec4(pos.x / u_target_size.x * 2.0 - 1.0, 1.0 - pos.y / u_target_size.y * 2.0, 0.0, 1.0);

    v_color = premultiply(a_color);
    v_color2 = premultiply(a_color2);
    v_rect = a_rect;
    v_atlas = a_atlas;
    v_params = a_params;
    v_clip = a_clip;
    v_kind_flags = a_kind_flags;
    v_occlusion = a_occlusion;
    v_shadow_steps = a_kind_flags.x == KIND_SHADOW ? 8 : 0;
}

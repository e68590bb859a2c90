#version 450 core
// One instance = one quad (a 4-vertex triangle strip). Attribute layout
// mirrors lucid::Instance in gfx/instance.hpp.

layout(location = 0) in vec4 a_rect;         // x, y, width, height (pixels)
layout(location = 1) in uvec4 a_atlas;       // atlas x, y, w, h (texels)
layout(location = 2) in vec4 a_color;        // straight-alpha sRGB, normalized bytes
layout(location = 3) in vec2 a_shift_adjust; // subpixel shift, coverage adjustment
layout(location = 4) in uvec2 a_kind_flags;  // InstanceKind, InstanceFlag bits

uniform vec2 u_target_size;  // framebuffer size in pixels
uniform bool u_linear_light; // blend in linear light (GL_FRAMEBUFFER_SRGB is on)

noperspective out vec2 v_local;     // pixel position relative to the rect's top-left
flat out vec4 v_color;              // premultiplied, in the blend space
flat out vec2 v_size;
flat out uvec4 v_atlas;
flat out vec2 v_shift_adjust;
flat out uvec2 v_kind_flags;

const uint KIND_GLYPH = 1u;

vec3 srgb_to_linear(vec3 c) {
    // IEC 61966-2-1, matching GL's own sRGB decode; never pow(c, 2.2).
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    // Quads cover whole pixels: glyphs are pixel-aligned already, rects grow
    // to the pixels they touch so their edges can be anti-aliased.
    vec2 lo = a_rect.xy, hi = a_rect.xy + a_rect.zw;
    if (a_kind_flags.x != KIND_GLYPH) {
        lo = floor(lo);
        hi = ceil(hi);
    }
    vec2 pos = mix(lo, hi, corner);
    v_local = pos - a_rect.xy;
    gl_Position = vec4(pos.x / u_target_size.x * 2.0 - 1.0, 1.0 - pos.y / u_target_size.y * 2.0, 0.0, 1.0);

    vec3 rgb = u_linear_light ? srgb_to_linear(a_color.rgb) : a_color.rgb;
    v_color = vec4(rgb * a_color.a, a_color.a);  // premultiply in float
    v_size = a_rect.zw;
    v_atlas = a_atlas;
    v_shift_adjust = a_shift_adjust;
    v_kind_flags = a_kind_flags;
}

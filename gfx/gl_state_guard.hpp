// Lets Lucid draw inside an application's frame (after its 3D pass): saves
// the GL state a Lucid frame changes, pins what its draw depends on to known
// values, and restores the application's values on scope exit.
//
// What is saved and restored (the uploads and the draw change nothing else):
//  - the program, the VAO (which holds the element buffer), GL_TEXTURE_2D
//    and the sampler on units 0, 1 and 2 (glyph atlas, image atlas, scene
//    depth; the active unit is left as it is),
//    shader-storage binding 0 (buffer, offset and size) and the generic
//    shader-storage binding, the pixel-unpack and query buffer bindings
//    (both must be 0 while Lucid uploads client memory or reads its timer);
//  - the four unpack parameters AtlasTexture sets (alignment, row length,
//    skip pixels, skip rows);
//  - what draw_state() pins, below.
// What is pinned for the draw: viewport 0 (only index 0: Lucid's vertex
// shader never picks another), blending and colour mask of draw buffer 0
// (dual-source blending allows one draw buffer, so Lucid touches no other),
// scissor test 0 off, fill polygon mode, lower-left clip origin and -1..1
// depth, GL_FRAMEBUFFER_SRGB per frame, and the capabilities in the table in
// gl_state_guard.cpp (depth, stencil, culling, logic op, multisample and
// sample coverage, dither, rasterizer discard, polygon smoothing, primitive
// restart, clip distances 0..7) off.
// Not touched because nothing Lucid draws depends on it: depth/stencil
// functions, masks and ops (their tests are off), front face (culling is
// off), blend colour (Lucid's factors do not read it), line width, polygon
// offset, depth clamp and range (z is 0), pack parameters, framebuffer
// bindings, other texture units and targets.
#pragma once

#include <array>

#include <epoxy/gl.h>

namespace lucid {

class GlStateGuard {
public:
    GlStateGuard();   // saves
    ~GlStateGuard();  // restores what was saved and what draw_state() changed
    GlStateGuard(const GlStateGuard&) = delete;
    GlStateGuard& operator=(const GlStateGuard&) = delete;

    // Unbinds the pixel-unpack buffer so that uploads read client memory.
    void prepare_upload();
    // Pins the fixed-function state of Lucid's draw (see above).
    void draw_state(int width, int height, bool framebuffer_srgb);
    // Whether the application has a GL_TIME_ELAPSED query running: GL allows
    // one per target, so Lucid's timer must stay off for this frame.
    bool application_timer_running() const { return application_timer_ != 0; }

    // The capabilities draw_state() turns off (gl_state_guard.cpp).
    static constexpr std::size_t capability_count = 23;
    static constexpr int texture_units = 3;  // the units Lucid binds

private:
    // Bindings.
    GLint program_ = 0, vao_ = 0, active_texture_ = GL_TEXTURE0, texture_2d_[texture_units] = {}, sampler_[texture_units] = {};
    GLint storage_buffer0_ = 0, storage_buffer_ = 0, unpack_buffer_ = 0, query_buffer_ = 0;
    GLint64 storage_start0_ = 0, storage_size0_ = 0;
    GLint application_timer_ = 0;
    GLint unpack_alignment_ = 4, unpack_row_length_ = 0, unpack_skip_pixels_ = 0, unpack_skip_rows_ = 0;
    // Draw state: saved by draw_state(), restored only after it ran
    // (drawn_); a capability only where Lucid's value differed.
    GLfloat viewport_[4] = {};
    GLint blend_src_rgb_ = 0, blend_dst_rgb_ = 0, blend_src_alpha_ = 0, blend_dst_alpha_ = 0;
    GLint blend_eq_rgb_ = 0, blend_eq_alpha_ = 0;
    GLint polygon_mode_[2] = {GL_FILL, GL_FILL};
    GLint clip_origin_ = GL_LOWER_LEFT, clip_depth_ = GL_NEGATIVE_ONE_TO_ONE;
    GLboolean blend0_ = GL_FALSE, scissor0_ = GL_FALSE, framebuffer_srgb_ = GL_FALSE;
    GLboolean color_mask0_[4] = {};
    std::array<GLboolean, capability_count> capabilities_{};
    bool drawn_ = false;
};

}  // namespace lucid

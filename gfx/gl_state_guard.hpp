// Saves the GL state the renderer touches and restores it on scope exit, so
// that Lucid can draw inside an application's frame (after its 3D pass).
#pragma once

#include <epoxy/gl.h>

namespace lucid {

class GlStateGuard {
public:
    GlStateGuard();
    ~GlStateGuard();
    GlStateGuard(const GlStateGuard&) = delete;
    GlStateGuard& operator=(const GlStateGuard&) = delete;

private:
    GLint program_, vao_, array_buffer_, active_texture_, texture_2d_[2], sampler_[2], storage_buffer0_, storage_buffer_;
    GLint viewport_[4];
    GLint blend_src_rgb_, blend_dst_rgb_, blend_src_alpha_, blend_dst_alpha_;
    GLint blend_eq_rgb_, blend_eq_alpha_;
    GLint unpack_alignment_, unpack_row_length_, unpack_skip_pixels_, unpack_skip_rows_;
    GLboolean blend_, framebuffer_srgb_, depth_test_, stencil_test_, cull_face_, scissor_test_;
    GLboolean color_mask_[4];
};

}  // namespace lucid

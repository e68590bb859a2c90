#include "gfx/gl_state_guard.hpp"

namespace lucid {

GlStateGuard::GlStateGuard() {
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer_);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture_);
    for (int unit = 0; unit < 2; ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture_2d_[unit]);
        glGetIntegerv(GL_SAMPLER_BINDING, &sampler_[unit]);
    }
    glActiveTexture(static_cast<GLenum>(active_texture_));
    glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, 0, &storage_buffer0_);
    glGetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &storage_buffer_);
    glGetIntegerv(GL_VIEWPORT, viewport_);
    glGetIntegerv(GL_BLEND_SRC_RGB, &blend_src_rgb_);
    glGetIntegerv(GL_BLEND_DST_RGB, &blend_dst_rgb_);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &blend_src_alpha_);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &blend_dst_alpha_);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &blend_eq_rgb_);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blend_eq_alpha_);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack_alignment_);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &unpack_row_length_);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &unpack_skip_pixels_);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &unpack_skip_rows_);
    glGetBooleanv(GL_COLOR_WRITEMASK, color_mask_);
    blend_ = glIsEnabled(GL_BLEND);
    framebuffer_srgb_ = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    depth_test_ = glIsEnabled(GL_DEPTH_TEST);
    stencil_test_ = glIsEnabled(GL_STENCIL_TEST);
    cull_face_ = glIsEnabled(GL_CULL_FACE);
    scissor_test_ = glIsEnabled(GL_SCISSOR_TEST);
}

namespace {
void set_enabled(GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); }
}  // namespace

GlStateGuard::~GlStateGuard() {
    glUseProgram(static_cast<GLuint>(program_));
    glBindVertexArray(static_cast<GLuint>(vao_));
    glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(array_buffer_));
    for (int unit = 0; unit < 2; ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture_2d_[unit]));
        glBindSampler(static_cast<GLuint>(unit), static_cast<GLuint>(sampler_[unit]));
    }
    glActiveTexture(static_cast<GLenum>(active_texture_));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLuint>(storage_buffer0_));
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, static_cast<GLuint>(storage_buffer_));
    glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    glBlendFuncSeparate(static_cast<GLenum>(blend_src_rgb_), static_cast<GLenum>(blend_dst_rgb_),
                        static_cast<GLenum>(blend_src_alpha_), static_cast<GLenum>(blend_dst_alpha_));
    glBlendEquationSeparate(static_cast<GLenum>(blend_eq_rgb_), static_cast<GLenum>(blend_eq_alpha_));
    glPixelStorei(GL_UNPACK_ALIGNMENT, unpack_alignment_);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, unpack_row_length_);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, unpack_skip_pixels_);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, unpack_skip_rows_);
    glColorMask(color_mask_[0], color_mask_[1], color_mask_[2], color_mask_[3]);
    set_enabled(GL_BLEND, blend_);
    set_enabled(GL_FRAMEBUFFER_SRGB, framebuffer_srgb_);
    set_enabled(GL_DEPTH_TEST, depth_test_);
    set_enabled(GL_STENCIL_TEST, stencil_test_);
    set_enabled(GL_CULL_FACE, cull_face_);
    set_enabled(GL_SCISSOR_TEST, scissor_test_);
}

}  // namespace lucid

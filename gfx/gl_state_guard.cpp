#include "gfx/gl_state_guard.hpp"

namespace lucid {

namespace {

// Off for Lucid's draw: each would change or drop its pixels.
constexpr GLenum off_for_draw[] = {
    GL_DEPTH_TEST, GL_STENCIL_TEST,  // the application's buffers would reject the quads
    GL_CULL_FACE,                    // a host may cull the winding Lucid's strips have
    GL_COLOR_LOGIC_OP,               // replaces blending
    GL_RASTERIZER_DISCARD,           // draws nothing
    // Coverage is computed in the shader: on a multisampled target every
    // sample of a pixel then gets the single-sampled value.
    GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_SAMPLE_MASK,
    GL_SAMPLE_SHADING,
    GL_POLYGON_SMOOTH,  // edge coverage on top of the shader's
    GL_DITHER,          // levels must be exact
    // The spec restarts element draws only; off so that no driver's
    // DrawArrays can differ.
    GL_PRIMITIVE_RESTART, GL_PRIMITIVE_RESTART_FIXED_INDEX,
    // ui.vert writes no gl_ClipDistance: enabled ones would be undefined.
    GL_CLIP_DISTANCE0, GL_CLIP_DISTANCE1, GL_CLIP_DISTANCE2, GL_CLIP_DISTANCE3, GL_CLIP_DISTANCE4,
    GL_CLIP_DISTANCE5, GL_CLIP_DISTANCE6, GL_CLIP_DISTANCE7,
};
static_assert(std::size(off_for_draw) == GlStateGuard::capability_count);

void set_enabled(GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); }
void set_enabled(GLenum cap, GLuint index, GLboolean on) { on ? glEnablei(cap, index) : glDisablei(cap, index); }

GLuint name(GLint value) { return static_cast<GLuint>(value); }
GLenum value_enum(GLint value) { return static_cast<GLenum>(value); }

}  // namespace

GlStateGuard::GlStateGuard() {
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture_);
    for (int unit = 0; unit < texture_units; ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture_2d_[unit]);
        glGetIntegerv(GL_SAMPLER_BINDING, &sampler_[unit]);
    }
    glActiveTexture(value_enum(active_texture_));
    glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, 0, &storage_buffer0_);
    glGetInteger64i_v(GL_SHADER_STORAGE_BUFFER_START, 0, &storage_start0_);
    glGetInteger64i_v(GL_SHADER_STORAGE_BUFFER_SIZE, 0, &storage_size0_);
    glGetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &storage_buffer_);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpack_buffer_);
    glGetIntegerv(GL_QUERY_BUFFER_BINDING, &query_buffer_);
    glGetQueryiv(GL_TIME_ELAPSED, GL_CURRENT_QUERY, &application_timer_);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack_alignment_);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &unpack_row_length_);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &unpack_skip_pixels_);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &unpack_skip_rows_);
    // Lucid reads its timer with glGetQueryObject*, which writes into a
    // bound query buffer instead of client memory.
    if (query_buffer_) glBindBuffer(GL_QUERY_BUFFER, 0);
}

void GlStateGuard::prepare_upload() {
    if (unpack_buffer_) glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
}

void GlStateGuard::draw_state(int width, int height, bool framebuffer_srgb) {
    glGetFloati_v(GL_VIEWPORT, 0, viewport_);
    glGetIntegeri_v(GL_BLEND_SRC_RGB, 0, &blend_src_rgb_);
    glGetIntegeri_v(GL_BLEND_DST_RGB, 0, &blend_dst_rgb_);
    glGetIntegeri_v(GL_BLEND_SRC_ALPHA, 0, &blend_src_alpha_);
    glGetIntegeri_v(GL_BLEND_DST_ALPHA, 0, &blend_dst_alpha_);
    glGetIntegeri_v(GL_BLEND_EQUATION_RGB, 0, &blend_eq_rgb_);
    glGetIntegeri_v(GL_BLEND_EQUATION_ALPHA, 0, &blend_eq_alpha_);
    glGetBooleani_v(GL_COLOR_WRITEMASK, 0, color_mask0_);
    glGetIntegerv(GL_POLYGON_MODE, polygon_mode_);
    glGetIntegerv(GL_CLIP_ORIGIN, &clip_origin_);
    glGetIntegerv(GL_CLIP_DEPTH_MODE, &clip_depth_);
    blend0_ = glIsEnabledi(GL_BLEND, 0);
    scissor0_ = glIsEnabledi(GL_SCISSOR_TEST, 0);
    framebuffer_srgb_ = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    for (std::size_t i = 0; i < capability_count; ++i) capabilities_[i] = glIsEnabled(off_for_draw[i]);
    drawn_ = true;

    glViewportIndexedf(0, 0, 0, static_cast<float>(width), static_cast<float>(height));
    glEnablei(GL_BLEND, 0);
    glBlendEquationi(0, GL_FUNC_ADD);
    glBlendFunci(0, GL_ONE, GL_ONE_MINUS_SRC1_COLOR);
    glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (scissor0_) glDisablei(GL_SCISSOR_TEST, 0);
    if (polygon_mode_[0] != GL_FILL) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    if (clip_origin_ != GL_LOWER_LEFT || clip_depth_ != GL_NEGATIVE_ONE_TO_ONE) {
        glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // an upper-left origin would flip the UI
    }
    if (framebuffer_srgb_ != GLboolean(framebuffer_srgb)) set_enabled(GL_FRAMEBUFFER_SRGB, framebuffer_srgb);
    for (std::size_t i = 0; i < capability_count; ++i) {
        if (capabilities_[i]) glDisable(off_for_draw[i]);
    }
}

GlStateGuard::~GlStateGuard() {
    if (drawn_) {
        glViewportIndexedfv(0, viewport_);
        set_enabled(GL_BLEND, 0, blend0_);
        glBlendEquationSeparatei(0, value_enum(blend_eq_rgb_), value_enum(blend_eq_alpha_));
        glBlendFuncSeparatei(0, value_enum(blend_src_rgb_), value_enum(blend_dst_rgb_), value_enum(blend_src_alpha_),
                             value_enum(blend_dst_alpha_));
        glColorMaski(0, color_mask0_[0], color_mask0_[1], color_mask0_[2], color_mask0_[3]);
        if (scissor0_) glEnablei(GL_SCISSOR_TEST, 0);
        if (polygon_mode_[0] != GL_FILL) glPolygonMode(GL_FRONT_AND_BACK, value_enum(polygon_mode_[0]));
        if (clip_origin_ != GL_LOWER_LEFT || clip_depth_ != GL_NEGATIVE_ONE_TO_ONE) {
            glClipControl(value_enum(clip_origin_), value_enum(clip_depth_));
        }
        set_enabled(GL_FRAMEBUFFER_SRGB, framebuffer_srgb_);
        for (std::size_t i = 0; i < capability_count; ++i) {
            if (capabilities_[i]) glEnable(off_for_draw[i]);
        }
    }
    glUseProgram(name(program_));
    glBindVertexArray(name(vao_));
    for (GLuint unit = 0; unit < static_cast<GLuint>(texture_units); ++unit) {
        // glBindTextureUnit(unit, 0) would clear every target of the unit.
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, name(texture_2d_[unit]));
        glBindSampler(unit, name(sampler_[unit]));
    }
    glActiveTexture(value_enum(active_texture_));
    // A range binding of size 0 means the whole buffer (glBindBufferBase).
    if (storage_buffer0_ && storage_size0_ > 0) {
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, 0, name(storage_buffer0_), storage_start0_, storage_size0_);
    } else {
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, name(storage_buffer0_));
    }
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, name(storage_buffer_));  // after: glBindBuffer*Base sets it too
    if (unpack_buffer_) glBindBuffer(GL_PIXEL_UNPACK_BUFFER, name(unpack_buffer_));
    if (query_buffer_) glBindBuffer(GL_QUERY_BUFFER, name(query_buffer_));
    glPixelStorei(GL_UNPACK_ALIGNMENT, unpack_alignment_);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, unpack_row_length_);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, unpack_skip_pixels_);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, unpack_skip_rows_);
}

}  // namespace lucid

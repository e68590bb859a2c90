#include "gfx/renderer.hpp"

#include <string>
#include <vector>

#include <epoxy/gl.h>

#include "gfx/gl_state_guard.hpp"
#include "gfx/shader_sources.hpp"

namespace lucid {

namespace {

Result<GLuint> compile_shader(GLenum stage, const char* source, const char* name) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        return make_error(ErrorCode::gl_shader, std::string("shader ") + name + " failed to compile: " + log);
    }
    return shader;
}

Result<GLuint> link_program() {
    auto vs = compile_shader(GL_VERTEX_SHADER, shaders::ui_vert, "ui.vert");
    if (!vs) return vs.error();
    auto fs = compile_shader(GL_FRAGMENT_SHADER, shaders::ui_frag, "ui.frag");
    if (!fs) {
        glDeleteShader(*vs);
        return fs.error();
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, *vs);
    glAttachShader(program, *fs);
    glLinkProgram(program);
    glDeleteShader(*vs);
    glDeleteShader(*fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program, length, nullptr, log.data());
        glDeleteProgram(program);
        return make_error(ErrorCode::gl_shader, "shader program failed to link: " + log);
    }
    return program;
}

// The attribute layout of lucid::Instance (see the static_asserts there).
void describe_instance_layout(GLuint vao, GLuint buffer) {
    glVertexArrayVertexBuffer(vao, 0, buffer, 0, sizeof(Instance));
    glVertexArrayBindingDivisor(vao, 0, 1);
    struct Attribute { GLuint location; GLint size; GLenum type; bool integer; bool normalized; GLuint offset; };
    const Attribute attributes[] = {
        {0, 4, GL_FLOAT, false, false, offsetof(Instance, x)},
        {1, 4, GL_UNSIGNED_SHORT, true, false, offsetof(Instance, atlas_x)},
        {2, 4, GL_UNSIGNED_BYTE, false, true, offsetof(Instance, color)},
        {3, 2, GL_FLOAT, false, false, offsetof(Instance, shift)},
        {4, 2, GL_UNSIGNED_BYTE, true, false, offsetof(Instance, kind)},
    };
    for (const Attribute& a : attributes) {
        glEnableVertexArrayAttrib(vao, a.location);
        if (a.integer) glVertexArrayAttribIFormat(vao, a.location, a.size, a.type, a.offset);
        else glVertexArrayAttribFormat(vao, a.location, a.size, a.type, a.normalized ? GL_TRUE : GL_FALSE, a.offset);
        glVertexArrayAttribBinding(vao, a.location, 0);
    }
}

}  // namespace

Result<Renderer> Renderer::create() {
    Renderer r;
    r.caps_ = query_gl_capabilities();
    if (auto ok = require_gl_capabilities(r.caps_); !ok) return ok.error();
    auto program = link_program();
    if (!program) return program.error();
    r.program_ = *program;
    r.u_target_size_ = glGetUniformLocation(r.program_, "u_target_size");
    r.u_linear_light_ = glGetUniformLocation(r.program_, "u_linear_light");
    glCreateVertexArrays(1, &r.vao_);
    glCreateBuffers(1, &r.instance_buffer_);
    describe_instance_layout(r.vao_, r.instance_buffer_);
    return r;
}

Renderer::Renderer(Renderer&& o) noexcept
    : caps_(std::move(o.caps_)), program_(o.program_), vao_(o.vao_), instance_buffer_(o.instance_buffer_),
      atlas_texture_(o.atlas_texture_), instance_capacity_bytes_(o.instance_capacity_bytes_),
      atlas_width_(o.atlas_width_), atlas_height_(o.atlas_height_), u_target_size_(o.u_target_size_),
      u_linear_light_(o.u_linear_light_), stats_(o.stats_) {
    o.program_ = o.vao_ = o.instance_buffer_ = o.atlas_texture_ = 0;
}

Renderer::~Renderer() {
    if (program_) glDeleteProgram(program_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (instance_buffer_) glDeleteBuffers(1, &instance_buffer_);
    if (atlas_texture_) glDeleteTextures(1, &atlas_texture_);
}

void Renderer::upload_atlas(GlyphAtlas& atlas) {
    const auto dirty = atlas.take_dirty();
    if (!dirty && atlas_texture_) return;
    const bool recreate = !atlas_texture_ || atlas.width() != atlas_width_ || atlas.height() != atlas_height_;
    AtlasRect rect = dirty ? dirty->rect : AtlasRect{};
    if (recreate) {
        if (atlas_texture_) glDeleteTextures(1, &atlas_texture_);
        glCreateTextures(GL_TEXTURE_2D, 1, &atlas_texture_);
        glTextureStorage2D(atlas_texture_, 1, GL_RGB8, atlas.width(), atlas.height());
        atlas_width_ = atlas.width();
        atlas_height_ = atlas.height();
        rect = {0, 0, static_cast<std::uint16_t>(atlas_width_), static_cast<std::uint16_t>(atlas_height_)};
    }
    if (rect.width == 0 || rect.height == 0) return;
    // Sub-rectangle straight out of the CPU image: rows are atlas-wide.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, atlas.width());
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, rect.x);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, rect.y);
    glTextureSubImage2D(atlas_texture_, 0, rect.x, rect.y, rect.width, rect.height, GL_RGB, GL_UNSIGNED_BYTE,
                        atlas.pixels().data());
    stats_.atlas_bytes_uploaded += static_cast<std::size_t>(rect.width) * rect.height * 3;
}

void Renderer::upload_instances(std::span<const Instance> instances) {
    const std::size_t bytes = instances.size_bytes();
    if (bytes == 0) return;
    if (bytes > instance_capacity_bytes_) {
        instance_capacity_bytes_ = std::max<std::size_t>(bytes + bytes / 2, 64 * sizeof(Instance));
        glNamedBufferData(instance_buffer_, static_cast<GLsizeiptr>(instance_capacity_bytes_), nullptr, GL_DYNAMIC_DRAW);
    }
    glNamedBufferSubData(instance_buffer_, 0, static_cast<GLsizeiptr>(bytes), instances.data());
    stats_.instance_bytes_uploaded += bytes;
}

Status Renderer::render(std::span<const Instance> instances, GlyphAtlas& atlas, const FrameDesc& frame) {
    if (frame.width < 1 || frame.height < 1) {
        return make_error(ErrorCode::invalid_argument, "frame size must be at least 1x1 px");
    }
    stats_ = FrameStats{};
    GlStateGuard guard;
    upload_atlas(atlas);
    upload_instances(instances);
    stats_.instances = instances.size();
    stats_.atlas_occupancy = atlas.occupancy();
    if (instances.empty()) return Ok{};

    glViewport(0, 0, frame.width, frame.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC1_COLOR);
    if (frame.blend == BlendSpace::linear_light) glEnable(GL_FRAMEBUFFER_SRGB);
    else glDisable(GL_FRAMEBUFFER_SRGB);

    glUseProgram(program_);
    glProgramUniform2f(program_, u_target_size_, static_cast<float>(frame.width), static_cast<float>(frame.height));
    glProgramUniform1i(program_, u_linear_light_, frame.blend == BlendSpace::linear_light ? 1 : 0);
    glBindTextureUnit(0, atlas_texture_);
    glBindSampler(0, 0);
    glBindVertexArray(vao_);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(instances.size()));
    ++stats_.draw_calls;
    return Ok{};
}

}  // namespace lucid

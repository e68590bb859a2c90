#include <lucid/gfx/render_target.hpp>

#include <cstring>
#include <string>

#include <epoxy/gl.h>

namespace lucid {

Result<RenderTarget> RenderTarget::create(int width, int height, BlendSpace space) {
    GLint max_size = 0, max_renderbuffer = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer);
    const int limit = std::min(max_size, max_renderbuffer);
    if (width < 1 || height < 1 || width > limit || height > limit) {
        return make_error(ErrorCode::invalid_argument,
                          "render target " + std::to_string(width) + "x" + std::to_string(height) +
                              " is outside 1.." + std::to_string(limit) + " px per side");
    }
    RenderTarget t;
    t.width_ = width;
    t.height_ = height;
    t.space_ = space;
    glCreateTextures(GL_TEXTURE_2D, 1, &t.texture_);
    glTextureStorage2D(t.texture_, 1, blends_in_linear_light(space) ? GL_SRGB8_ALPHA8 : GL_RGBA8, width, height);
    glCreateFramebuffers(1, &t.framebuffer_);
    glNamedFramebufferTexture(t.framebuffer_, GL_COLOR_ATTACHMENT0, t.texture_, 0);
    const GLenum status = glCheckNamedFramebufferStatus(t.framebuffer_, GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        return make_error(ErrorCode::gl_framebuffer,
                          "offscreen framebuffer is incomplete (status 0x" + std::to_string(status) + ")");
    }
    return t;
}

RenderTarget::RenderTarget(RenderTarget&& o) noexcept
    : width_(o.width_), height_(o.height_), space_(o.space_), framebuffer_(o.framebuffer_), texture_(o.texture_) {
    o.framebuffer_ = o.texture_ = 0;
}

RenderTarget::~RenderTarget() {
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (texture_) glDeleteTextures(1, &texture_);
}

void RenderTarget::bind() const { glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_); }

void RenderTarget::clear(Rgba8 c) {
    // With GL_FRAMEBUFFER_SRGB off, the clear value is stored as given.
    const GLboolean srgb_was_on = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_FRAMEBUFFER_SRGB);
    const GLfloat value[4] = {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f};
    glClearNamedFramebufferfv(framebuffer_, GL_COLOR, 0, value);
    if (srgb_was_on) glEnable(GL_FRAMEBUFFER_SRGB);
}

std::vector<std::uint8_t> RenderTarget::read_rgba() const {
    std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width_) * height_ * 4);
    GLint previous_read = 0, previous_pack = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous_read);
    glGetIntegerv(GL_PACK_ALIGNMENT, &previous_pack);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    glPixelStorei(GL_PACK_ALIGNMENT, previous_pack);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous_read));
    // GL's rows run bottom-up; images run top-down.
    std::vector<std::uint8_t> top_down(bottom_up.size());
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y) {
        std::memcpy(&top_down[static_cast<std::size_t>(y) * row],
                    &bottom_up[static_cast<std::size_t>(height_ - 1 - y) * row], row);
    }
    return top_down;
}

}  // namespace lucid

#include "examples/scene_host/scene_target.hpp"

#include <epoxy/gl.h>

#include <cstring>

namespace lucid::scene {

Result<SceneTarget> SceneTarget::create(int width, int height) {
    if (width < 1 || height < 1) return make_error(ErrorCode::invalid_argument, "the HUD target needs a positive size");
    SceneTarget t;
    t.width_ = width;
    t.height_ = height;
    glCreateTextures(GL_TEXTURE_2D, 1, &t.colour_);
    glTextureStorage2D(t.colour_, 1, GL_RGBA8, width, height);
    glCreateRenderbuffers(1, &t.depth_);
    glNamedRenderbufferStorage(t.depth_, GL_DEPTH24_STENCIL8, width, height);
    glCreateFramebuffers(1, &t.framebuffer_);
    glNamedFramebufferTexture(t.framebuffer_, GL_COLOR_ATTACHMENT0, t.colour_, 0);
    glNamedFramebufferRenderbuffer(t.framebuffer_, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, t.depth_);
    if (glCheckNamedFramebufferStatus(t.framebuffer_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        return make_error(ErrorCode::gl_framebuffer, "the HUD's offscreen framebuffer is incomplete");
    }
    return t;
}

SceneTarget::SceneTarget(SceneTarget&& o) noexcept
    : width_(o.width_), height_(o.height_), framebuffer_(o.framebuffer_), colour_(o.colour_), depth_(o.depth_) {
    o.framebuffer_ = o.colour_ = o.depth_ = 0;
}

SceneTarget::~SceneTarget() {
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    if (colour_) glDeleteTextures(1, &colour_);
}

void SceneTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, width_, height_);
}

std::vector<std::uint8_t> SceneTarget::read_rgba() const {
    std::vector<std::uint8_t> rows(static_cast<std::size_t>(width_) * height_ * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glNamedFramebufferReadBuffer(framebuffer_, GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    // GL's rows run bottom up; images here run top down.
    std::vector<std::uint8_t> out(rows.size());
    const std::size_t stride = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y) {
        std::memcpy(&out[y * stride], &rows[(height_ - 1 - y) * stride], stride);
    }
    return out;
}

}  // namespace lucid::scene

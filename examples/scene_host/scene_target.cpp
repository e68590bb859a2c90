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
    glCreateTextures(GL_TEXTURE_2D, 1, &t.depth_);
    glTextureStorage2D(t.depth_, 1, GL_DEPTH24_STENCIL8, width, height);
    glCreateFramebuffers(1, &t.framebuffer_);
    glNamedFramebufferTexture(t.framebuffer_, GL_COLOR_ATTACHMENT0, t.colour_, 0);
    glNamedFramebufferTexture(t.framebuffer_, GL_DEPTH_STENCIL_ATTACHMENT, t.depth_, 0);
    glCreateFramebuffers(1, &t.overlay_);
    glNamedFramebufferTexture(t.overlay_, GL_COLOR_ATTACHMENT0, t.colour_, 0);
    for (const std::uint32_t fbo : {t.framebuffer_, t.overlay_}) {
        if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            return make_error(ErrorCode::gl_framebuffer, "the HUD's offscreen framebuffer is incomplete");
        }
    }
    return t;
}

SceneTarget::SceneTarget(SceneTarget&& o) noexcept
    : width_(o.width_), height_(o.height_), framebuffer_(o.framebuffer_), overlay_(o.overlay_), colour_(o.colour_),
      depth_(o.depth_) {
    o.framebuffer_ = o.overlay_ = o.colour_ = o.depth_ = 0;
}

SceneTarget::~SceneTarget() {
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (overlay_) glDeleteFramebuffers(1, &overlay_);
    if (depth_) glDeleteTextures(1, &depth_);
    if (colour_) glDeleteTextures(1, &colour_);
}

void SceneTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, width_, height_);
}

void SceneTarget::bind_overlay() const {
    glBindFramebuffer(GL_FRAMEBUFFER, overlay_);
    glViewport(0, 0, width_, height_);
}

void SceneTarget::blit_colour_to(std::uint32_t framebuffer, int width, int height) const {
    glBlitNamedFramebuffer(overlay_, framebuffer, 0, 0, width_, height_, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                           GL_LINEAR);
}

std::vector<float> SceneTarget::read_depth() const {
    std::vector<float> rows(static_cast<std::size_t>(width_) * height_);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureSubImage(depth_, 0, 0, 0, 0, width_, height_, 1, GL_DEPTH_COMPONENT, GL_FLOAT,
                         static_cast<GLsizei>(rows.size() * sizeof(float)), rows.data());
    std::vector<float> out(rows.size());
    const auto stride = static_cast<std::size_t>(width_);
    for (int y = 0; y < height_; ++y) {
        std::memcpy(&out[y * stride], &rows[(height_ - 1 - y) * stride], stride * sizeof(float));
    }
    return out;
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

#include "examples/scene_host/scene_picker.hpp"

#include <epoxy/gl.h>

namespace lucid::scene {

ScenePicker::~ScenePicker() { release(); }

void ScenePicker::release() {
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (ids_) glDeleteTextures(1, &ids_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    framebuffer_ = ids_ = depth_ = 0;
    width_ = height_ = 0;
}

Status ScenePicker::resize(int width, int height) {
    if (width == width_ && height == height_ && framebuffer_) return Ok{};
    release();
    glCreateTextures(GL_TEXTURE_2D, 1, &ids_);
    glTextureStorage2D(ids_, 1, GL_R32UI, width, height);
    glCreateRenderbuffers(1, &depth_);
    glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT24, width, height);
    glCreateFramebuffers(1, &framebuffer_);
    glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, ids_, 0);
    glNamedFramebufferRenderbuffer(framebuffer_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    if (glCheckNamedFramebufferStatus(framebuffer_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return make_error(ErrorCode::gl_framebuffer, "the picking framebuffer (R32UI and depth) is incomplete");
    width_ = width;
    height_ = height;
    return Ok{};
}

Result<int> ScenePicker::pick(SceneRenderer& renderer, SceneFrame frame, int x, int y) {
    if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return -1;
    if (auto ok = resize(frame.width, frame.height); !ok) return ok.error();
    GLint draw = 0, read = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
    glDisable(GL_SCISSOR_TEST);
    const GLuint zero[4] = {0, 0, 0, 0};
    const GLfloat far_depth = 1.0f;
    glClearNamedFramebufferuiv(framebuffer_, GL_COLOR, 0, zero);
    glClearNamedFramebufferfv(framebuffer_, GL_DEPTH, 0, &far_depth);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    frame.x = frame.y = 0;
    const Status drawn = renderer.draw_ids(frame);
    GLuint id = 0;
    if (drawn) {
        glNamedFramebufferReadBuffer(framebuffer_, GL_COLOR_ATTACHMENT0);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(x, frame.height - 1 - y, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &id);  // GL's rows run bottom up
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read));
    if (scissor) glEnable(GL_SCISSOR_TEST);
    if (!drawn) return drawn.error();
    return static_cast<int>(id) - 1;
}

}  // namespace lucid::scene

#include <lucid/gfx/gl_context.hpp>

#include <cstring>
#include <mutex>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

namespace lucid {

namespace {

// The surfaceless display is shared by every context of the process and
// initialized once. It is never terminated: eglTerminate unloads Mesa's
// driver, after which its allocations can no longer be attributed (leak
// checkers see an "unknown module"), and re-initializing costs ~100 ms.
std::mutex display_mutex;
EGLDisplay shared_display = EGL_NO_DISPLAY;

std::string egl_error_name(EGLint code) {
    switch (code) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        default: return "EGL error " + std::to_string(code);
    }
}

bool has_word(const char* list, const char* word) {
    if (!list) return false;
    const std::size_t n = std::strlen(word);
    for (const char* p = list; (p = std::strstr(p, word)) != nullptr; p += n) {
        const bool starts = p == list || p[-1] == ' ';
        const bool ends = p[n] == '\0' || p[n] == ' ';
        if (starts && ends) return true;
    }
    return false;
}

Result<EGLDisplay> acquire_display() {
    std::lock_guard lock(display_mutex);
    if (shared_display != EGL_NO_DISPLAY) return shared_display;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_word(client, "EGL_MESA_platform_surfaceless") || !has_word(client, "EGL_EXT_platform_base")) {
        return make_error(ErrorCode::gl_context,
                          "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless); "
                          "install Mesa's EGL driver (libegl-mesa0, libgl1-mesa-dri)");
    }
    EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) {
        return make_error(ErrorCode::gl_context, "eglGetPlatformDisplayEXT(surfaceless) failed: " +
                                                     egl_error_name(eglGetError()));
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        return make_error(ErrorCode::gl_context, "eglInitialize failed: " + egl_error_name(eglGetError()));
    }
    shared_display = display;
    return display;
}

}  // namespace

GlCapabilities query_gl_capabilities() {
    GlCapabilities caps;
    glGetIntegerv(GL_MAJOR_VERSION, &caps.major);
    glGetIntegerv(GL_MINOR_VERSION, &caps.minor);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &caps.max_texture_size);
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "");
    };
    caps.vendor = text(GL_VENDOR);
    caps.renderer = text(GL_RENDERER);
    caps.version = text(GL_VERSION);
    GLint extensions = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &extensions);
    bool has_blend_func_extended = false;
    for (GLint i = 0; i < extensions; ++i) {
        const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
        if (e && std::strcmp(e, "GL_ARB_blend_func_extended") == 0) has_blend_func_extended = true;
    }
    GLint dual_buffers = 0;
    if (has_blend_func_extended) glGetIntegerv(GL_MAX_DUAL_SOURCE_DRAW_BUFFERS, &dual_buffers);
    caps.dual_source_blending = has_blend_func_extended && dual_buffers >= 1;
    return caps;
}

Status require_gl_capabilities(const GlCapabilities& caps) {
    std::string missing;
    if (caps.major < 4 || (caps.major == 4 && caps.minor < 5)) {
        missing = "OpenGL 4.5 (it provides " + std::to_string(caps.major) + "." + std::to_string(caps.minor) + ")";
    }
    if (!caps.dual_source_blending) {
        missing += (missing.empty() ? "" : ", ");
        missing += "dual-source blending (GL_ARB_blend_func_extended)";
    }
    if (missing.empty()) return Ok{};
    return make_error(ErrorCode::gl_missing_capability,
                      "Lucid needs OpenGL 4.5 with dual-source blending; the context (" + caps.renderer +
                          ") is missing " + missing);
}

namespace {

// After a failed 4.5 request: what does the driver offer? A context of
// whatever version it likes tells, so the error can name what is missing.
Error describe_missing_capabilities(EGLDisplay display, EGLint create_error) {
    EGLContext probe = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, nullptr);
    if (probe == EGL_NO_CONTEXT) {
        return make_error(ErrorCode::gl_missing_capability,
                          "could not create an OpenGL 4.5 core context (" + egl_error_name(create_error) +
                              "), nor any OpenGL context to inspect");
    }
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, probe);
    const GlCapabilities caps = query_gl_capabilities();
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, probe);
    auto status = require_gl_capabilities(caps);
    if (!status) return status.error();
    return make_error(ErrorCode::gl_missing_capability,
                      "could not create an OpenGL 4.5 core context (" + egl_error_name(create_error) + ")");
}

}  // namespace

Result<HeadlessGlContext> HeadlessGlContext::create() {
    auto display = acquire_display();
    if (!display) return display.error();
    HeadlessGlContext ctx;
    ctx.display_ = *display;

    if (!eglBindAPI(EGL_OPENGL_API)) {
        return make_error(ErrorCode::gl_context, "eglBindAPI(EGL_OPENGL_API) failed: " + egl_error_name(eglGetError()));
    }
    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION, 4,
        EGL_CONTEXT_MINOR_VERSION, 5,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
        EGL_NONE,
    };
    EGLContext context = eglCreateContext(*display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context == EGL_NO_CONTEXT) return describe_missing_capabilities(*display, eglGetError());
    ctx.context_ = context;
    if (!eglMakeCurrent(*display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        return make_error(ErrorCode::gl_context, "eglMakeCurrent without a surface failed: " +
                                                     egl_error_name(eglGetError()));
    }
    ctx.caps_ = query_gl_capabilities();
    if (auto ok = require_gl_capabilities(ctx.caps_); !ok) return ok.error();
    return ctx;
}

HeadlessGlContext::HeadlessGlContext(HeadlessGlContext&& other) noexcept
    : display_(other.display_), context_(other.context_), caps_(std::move(other.caps_)) {
    other.display_ = nullptr;
    other.context_ = nullptr;
}

HeadlessGlContext::~HeadlessGlContext() {
    if (!display_) return;
    if (context_) {
        if (eglGetCurrentContext() == context_) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        eglDestroyContext(display_, context_);
    }
}

}  // namespace lucid

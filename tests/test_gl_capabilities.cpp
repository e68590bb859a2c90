// Runs under ctest three times: on the real context, and with Mesa told to
// offer only GL 3.3 or no GL_ARB_blend_func_extended (MESA_GL_VERSION_OVERRIDE,
// MESA_EXTENSION_OVERRIDE). Lucid must refuse the latter two with a message
// naming what is missing.
#include <cstdio>
#include <cstring>
#include <string>

#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/renderer.hpp>

int main(int argc, char** argv) {
    const std::string expect = argc > 1 ? argv[1] : "";
    auto ctx = lucid::HeadlessGlContext::create();
    if (expect == "--expect=ok") {
        if (!ctx) {
            std::fprintf(stderr, "FAIL: %s\n", ctx.error().message.c_str());
            return 1;
        }
        auto renderer = lucid::Renderer::create();
        if (!renderer) {
            std::fprintf(stderr, "FAIL: %s\n", renderer.error().message.c_str());
            return 1;
        }
        std::printf("OK: %s\n", ctx->capabilities().version.c_str());
        return 0;
    }
    const char* needle = expect == "--expect=version" ? "missing OpenGL 4.5" : "dual-source blending (GL_ARB";
    if (ctx) {
        std::fprintf(stderr, "FAIL: a context was accepted (%s)\n", ctx->capabilities().version.c_str());
        return 1;
    }
    const auto& e = ctx.error();
    std::printf("refused: %s\n", e.message.c_str());
    if (e.code != lucid::ErrorCode::gl_missing_capability || e.message.find(needle) == std::string::npos) {
        std::fprintf(stderr, "FAIL: expected gl_missing_capability mentioning '%s'\n", needle);
        return 1;
    }
    return 0;
}

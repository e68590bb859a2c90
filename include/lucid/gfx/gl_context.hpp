// A headless OpenGL 4.5 core context through EGL's surfaceless platform
// (Mesa llvmpipe on machines without a GPU), and the capability check that
// every Lucid renderer runs on whatever context it is given.
#pragma once

#include <lucid/export.hpp>

#include <string>

#include <lucid/text/error.hpp>

namespace lucid {

struct GlCapabilities {
    int major = 0, minor = 0;
    bool dual_source_blending = false;  // GL_ARB_blend_func_extended with >= 1 dual-source buffer
    int max_texture_size = 0;
    std::string vendor, renderer, version;
};

// Reads the capabilities of the current context.
LUCID_API GlCapabilities query_gl_capabilities();

// OpenGL 4.5 and dual-source blending, or gl_missing_capability naming what is missing.
LUCID_API Status require_gl_capabilities(const GlCapabilities& caps);

class LUCID_API HeadlessGlContext {
public:
    // Creates a GL 4.5 core context and makes it current on this thread.
    static Result<HeadlessGlContext> create();

    HeadlessGlContext(HeadlessGlContext&& other) noexcept;
    HeadlessGlContext& operator=(HeadlessGlContext&&) = delete;
    ~HeadlessGlContext();

    const GlCapabilities& capabilities() const { return caps_; }

private:
    HeadlessGlContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
    GlCapabilities caps_;
};

}  // namespace lucid

// Builds the one shader program (shaders/ui.vert + ui.frag, embedded).
#pragma once

#include <cstdint>

#include <lucid/text/error.hpp>

namespace lucid {

// What a program is built for, as constants of its shaders, so that it
// never runs code only another one needs (a software rasterizer runs every
// branch, uniform or not).
struct UiProgramVariant {
    int decode = 0;            // LUCID_DECODE: 0 none, 1 exact sRGB, 2 pow 2.2
    bool scene_depth = false;  // LUCID_SCENE_DEPTH: occlusion by a bound scene depth
};

// Compiles and links; gl_shader with the driver's log on failure. Nothing
// is left behind on failure (no shader or program objects) and no binding
// changes.
Result<std::uint32_t> build_ui_program(UiProgramVariant variant = {});

// For tests of a shader that does not build: while one lives,
// build_ui_program on this thread uses these sources instead of the
// embedded ones (null: keep that stage's embedded source).
class ScopedUiShaderSources {
public:
    ScopedUiShaderSources(const char* vert, const char* frag);
    ScopedUiShaderSources(const ScopedUiShaderSources&) = delete;
    ScopedUiShaderSources& operator=(const ScopedUiShaderSources&) = delete;
    ~ScopedUiShaderSources();

private:
    const char* previous_vert_;
    const char* previous_frag_;
};

}  // namespace lucid

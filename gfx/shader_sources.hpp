// GLSL from shaders/, embedded at build time by cmake/EmbedShaders.cmake.
#pragma once

namespace lucid::shaders {
extern const char* const ui_vert;
extern const char* const ui_frag;
}  // namespace lucid::shaders

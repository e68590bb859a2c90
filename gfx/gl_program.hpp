// Builds the one shader program (shaders/ui.vert + ui.frag, embedded).
#pragma once

#include <cstdint>

#include <lucid/text/error.hpp>

namespace lucid {

// Compiles and links; gl_shader with the driver's log on failure.
Result<std::uint32_t> build_ui_program();

}  // namespace lucid

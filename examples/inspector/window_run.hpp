// The inspector in a GLFW window (OpenGL 4.5 core). It sleeps in
// glfwWaitEvents until input arrives and draws only frames in which
// something changed (or the window system asks for a redraw), then prints
// how many it drew when it exits.
#pragma once

#include <optional>

#include "examples/inspector/headless_run.hpp"
#include "examples/inspector/inspector_options.hpp"

namespace lucid::inspector {

// nullopt when no window can be opened (no display): run headless instead.
std::optional<Result<RunSummary>> run_window(const InspectorOptions& options);

}  // namespace lucid::inspector

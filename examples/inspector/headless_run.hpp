// The inspector without a window: frame after frame into an offscreen
// target (lucid::HeadlessSession), scripted input fed in as it comes due,
// screenshots as the script asks and at the end. A frame in which nothing
// changed is not drawn: the count of drawn frames is what idle tests read.
#pragma once

#include <cstdint>
#include <string>

#include "examples/inspector/inspector_options.hpp"
#include <lucid/gfx/renderer.hpp>

namespace lucid::inspector {

struct RunSummary {
    std::uint64_t frames = 0;        // frames run (layout + paint asked)
    std::uint64_t frames_drawn = 0;  // frames in which something changed and was rendered
    std::uint64_t scene_frames_drawn = 0;  // of those, the frames that drew the 3D scene again
    FrameStats last_drawn{};         // the renderer's stats of the last drawn frame
    int width_px = 0, height_px = 0;
    std::string soak;                // --soak: the summary line (examples/common/soak_meter.hpp)
};

Result<RunSummary> run_headless(const InspectorOptions& options);

}  // namespace lucid::inspector

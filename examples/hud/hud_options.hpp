// lucid-hud's command line: argv -> HudOptions, or one clear error.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lucid/text/error.hpp>

namespace lucid::hud {

struct HudOptions {
    std::string scene;            // .gltf or .glb; empty: the project's harbour
    bool headless = false;
    int width = 1280, height = 720;  // pixels
    std::uint64_t frames = 0;     // headless: at least this many (default 1); window: exit after N
    double time = 0;              // the flight's time at frame 0, seconds
    std::string screenshot;       // PNG of the last frame
    std::string script;           // scripted input (docs/SCRIPT_FORMAT.md)
    bool stats = false;           // print the last frame's counts
    bool soak = false;            // headless: seeded random input every frame, and a summary line
    std::uint64_t seed = 0;       // --soak's seed
    bool help = false;
};

extern const char* const hud_usage;

Result<HudOptions> parse_hud_options(const std::vector<std::string>& args);

}  // namespace lucid::hud

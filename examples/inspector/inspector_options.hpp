// lucid-inspector's command line: argv -> InspectorOptions, or one clear error.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lucid/text/error.hpp>
#include <lucid/text/glyph_atlas.hpp>

namespace lucid::inspector {

enum class ThemeName : std::uint8_t { light, dark, overlay };

struct InspectorOptions {
    std::string file;              // the glTF file to open ("": the project's harbour)
    bool headless = false;
    std::uint64_t frames = 0;      // headless: at least this many frames (default 1); window: exit after N
    std::string screenshot;        // PNG of the last frame
    std::string script;            // scripted input (docs/SCRIPT_FORMAT.md)
    std::string dump_layout;       // named boxes of the last frame, one per line
    ThemeName theme = ThemeName::dark;
    float width = 1280, height = 800;  // logical units
    float scale = 1;               // content scale (headless; a window takes its monitor's unless given)
    bool scale_given = false;
    bool soak = false;             // headless: seeded random input every frame, and a summary line
    std::uint64_t seed = 0;        // --soak's seed
    int glyph_atlas_max = GlyphAtlas::default_max_side;  // the glyph atlas's largest side; past it, glyphs are evicted
    bool help = false;
};

extern const char* const inspector_usage;

Result<InspectorOptions> parse_inspector_options(const std::vector<std::string>& args);

const char* theme_name(ThemeName theme);

}  // namespace lucid::inspector

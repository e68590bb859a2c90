// lucid-render's command line: argv -> TextRenderJob, or one clear error.
#pragma once

#include <string>
#include <vector>

#include "tools/lucid_render/text_render_job.hpp"

namespace lucid {

struct RenderCommand {
    TextRenderJob job;
    std::string out_path;
    std::string scene_path;  // --scene: render a scene file instead of one line
    bool print_stats = false;
    bool help = false;
};

extern const char* const lucid_render_usage;

Result<RenderCommand> parse_render_command(const std::vector<std::string>& args);

}  // namespace lucid

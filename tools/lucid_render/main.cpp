// lucid-render: renders text through the real GL path, headless, into a PNG.
#include <cstdio>
#include <string>
#include <vector>

#include "tools/lucid_render/command_line.hpp"
#include "tools/lucid_render/scene_file.hpp"

int main(int argc, char** argv) {
    using namespace lucid;
    std::vector<std::string> args(argv + 1, argv + argc);
    auto cmd = parse_render_command(args);
    if (!cmd) {
        std::fprintf(stderr, "lucid-render: %s\n(run lucid-render --help for usage)\n", cmd.error().message.c_str());
        return 2;
    }
    if (cmd->help) {
        std::fputs(lucid_render_usage, stdout);
        return 0;
    }
    auto out = cmd->scene_path.empty() ? render_text_job(cmd->job) : render_scene_file(cmd->scene_path, cmd->job.target);
    if (!out) {
        std::fprintf(stderr, "lucid-render: %s\n", out.error().message.c_str());
        return 1;
    }
    // A font that asked for too much is drawn as far as it can be; say what was not.
    for (const std::string& w : out->warnings) std::fprintf(stderr, "lucid-render: warning: %s\n", w.c_str());
    if (auto ok = write_png(cmd->out_path, out->image); !ok) {
        std::fprintf(stderr, "lucid-render: %s\n", ok.error().message.c_str());
        return 1;
    }
    if (cmd->print_stats) {
        const FrameStats& s = out->stats;
        std::printf("draw calls: %u\n", s.draw_calls);
        std::printf("instances: %zu\n", s.instances);
        std::printf("bytes uploaded: %zu (instances %zu, atlas %zu)\n", s.bytes_uploaded(),
                    s.instance_bytes_uploaded, s.atlas_bytes_uploaded);
        std::printf("atlas occupancy: %.2f%% of %dx%d (%zu glyphs)\n", s.atlas_occupancy * 100.0,
                    out->atlas_width, out->atlas_height, out->glyphs_cached);
        std::printf("image: %dx%d\n", out->image.width, out->image.height);
    }
    return 0;
}

#include "examples/hud/hud_options.hpp"

#include <charconv>
#include <cmath>

namespace lucid::hud {

const char* const hud_usage =
    "usage: lucid-hud [--scene FILE.gltf|FILE.glb] [--headless] [--size WxH] [--frames N]\n"
    "                 [--time SECONDS] [--screenshot FILE.png] [--script FILE] [--stats] [--soak SEED]\n"
    "  A game-like HUD over a glTF scene (default: the project's harbour), drawn by Lucid\n"
    "  in one draw call over the 3D frame. --time starts the camera flight at that time;\n"
    "  --script feeds scripted input (docs/SCRIPT_FORMAT.md); --stats prints the last\n"
    "  frame's draw calls, bytes uploaded and what the scene loaded. --soak runs headless\n"
    "  with seeded random input every frame (docs/RELIABILITY.md) and prints a summary line.\n";

namespace {

constexpr int max_side = 8192;
constexpr std::uint64_t max_frames = 1'000'000;
constexpr double max_time = 1e6;

Error bad(const std::string& message) { return make_error(ErrorCode::invalid_argument, message); }

template <typename T>
bool parse_whole(std::string_view s, T& out) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc{} && r.ptr == s.data() + s.size();
}

}  // namespace

Result<HudOptions> parse_hud_options(const std::vector<std::string>& args) {
    HudOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--headless") { o.headless = true; continue; }
        if (a == "--stats") { o.stats = true; continue; }
        if (a == "--help" || a == "-h") { o.help = true; continue; }
        const bool takes_value = a == "--scene" || a == "--size" || a == "--frames" || a == "--time" ||
                                 a == "--screenshot" || a == "--script" || a == "--soak";
        if (!takes_value) return bad("unknown option '" + a + "' (--help lists them)");
        if (i + 1 >= args.size()) return bad(a + " needs a value");
        const std::string& v = args[++i];
        if (a == "--size") {
            const std::size_t x = v.find('x');
            int w = 0, h = 0;
            if (x == std::string::npos || !parse_whole(std::string_view(v).substr(0, x), w) ||
                !parse_whole(std::string_view(v).substr(x + 1), h) || w < 1 || h < 1 || w > max_side || h > max_side) {
                return bad("--size needs WxH in pixels, each 1 to 8192, not '" + v + "'");
            }
            o.width = w;
            o.height = h;
        } else if (a == "--frames") {
            if (!parse_whole(v, o.frames) || o.frames == 0 || o.frames > max_frames) {
                return bad("--frames needs a whole number from 1 to 1000000, not '" + v + "'");
            }
        } else if (a == "--soak") {
            if (!parse_whole(v, o.seed)) return bad("--soak needs a seed, a whole number from 0, not '" + v + "'");
            o.soak = true;
            o.headless = true;
        } else if (a == "--time") {
            double t = 0;
            const auto r = std::from_chars(v.data(), v.data() + v.size(), t);
            if (r.ec != std::errc{} || r.ptr != v.data() + v.size() || !std::isfinite(t) || t < 0 || t > max_time) {
                return bad("--time needs seconds from 0 to 1000000, not '" + v + "'");
            }
            o.time = t;
        } else {
            if (v.empty()) return bad(a + " needs a file name");
            (a == "--scene" ? o.scene : a == "--screenshot" ? o.screenshot : o.script) = v;
        }
    }
    return o;
}

}  // namespace lucid::hud

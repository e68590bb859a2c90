#include "examples/inspector/inspector_options.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

namespace lucid::inspector {

const char* const inspector_usage =
    "usage: lucid-inspector [FILE.gltf|FILE.glb] [--open FILE] [--headless] [--frames N] [--screenshot FILE.png]\n"
    "                       [--script FILE] [--theme light|dark] [--size WxH] [--scale S] [--dump-layout FILE]\n"
    "                       [--soak SEED] [--glyph-atlas-max SIDE]\n"
    "  Opens FILE (default: the project's harbour scene) to inspect and edit.\n"
    "  In a window when a display exists (it sleeps until input arrives and prints the\n"
    "  frames it drew on exit); --headless renders offscreen, frame by frame, and writes\n"
    "  --screenshot at the end. --script feeds scripted input (docs/SCRIPT_FORMAT.md);\n"
    "  --dump-layout writes 'name x y width height' for every named box on screen.\n"
    "  --size is in logical units; --scale is the headless content scale (a window\n"
    "  takes its monitor's). --soak runs headless with seeded random input every frame\n"
    "  (docs/RELIABILITY.md) and prints a summary line; it saves nothing.\n"
    "  --glyph-atlas-max caps the glyph atlas at SIDE x SIDE texels (256 to 16384,\n"
    "  default 4096, never past the GL's largest texture); past it, the glyphs\n"
    "  longest unused are evicted.\n";

namespace {

constexpr float max_side = 8192;
constexpr std::uint64_t max_frames = 1'000'000;

Error bad(const std::string& message) { return make_error(ErrorCode::invalid_argument, message); }

std::optional<float> to_float(std::string_view s) {
    float v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc{} || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

}  // namespace

const char* theme_name(ThemeName theme) {
    switch (theme) {
        case ThemeName::light: return "light";
        case ThemeName::dark: return "dark";
        case ThemeName::overlay: return "overlay";
    }
    return "dark";
}

Result<InspectorOptions> parse_inspector_options(const std::vector<std::string>& args) {
    InspectorOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--headless") {
            o.headless = true;
            continue;
        }
        if (a == "--help" || a == "-h") {
            o.help = true;
            continue;
        }
        if (!a.starts_with("-")) {
            if (!o.file.empty()) return bad("one file at a time: '" + o.file + "' and '" + a + "'");
            o.file = a;
            continue;
        }
        const bool takes_value = a == "--open" || a == "--frames" || a == "--screenshot" || a == "--script" || a == "--theme" ||
                                 a == "--size" || a == "--scale" || a == "--dump-layout" || a == "--soak" ||
                                 a == "--glyph-atlas-max";
        if (!takes_value) return bad("unknown option '" + a + "' (--help lists them)");
        if (i + 1 >= args.size()) return bad(a + " needs a value");
        const std::string& v = args[++i];
        if (a == "--open") {
            if (v.empty()) return bad("--open needs a file name");
            o.file = v;
        } else if (a == "--frames") {
            std::uint64_t n = 0;
            const auto r = std::from_chars(v.data(), v.data() + v.size(), n);
            if (r.ec != std::errc{} || r.ptr != v.data() + v.size() || n == 0 || n > max_frames) {
                return bad("--frames needs a whole number from 1 to 1000000, not '" + v + "'");
            }
            o.frames = n;
        } else if (a == "--screenshot" || a == "--script" || a == "--dump-layout") {
            if (v.empty()) return bad(a + " needs a file name");
            (a == "--screenshot" ? o.screenshot : a == "--script" ? o.script : o.dump_layout) = v;
        } else if (a == "--soak") {
            const auto r = std::from_chars(v.data(), v.data() + v.size(), o.seed);
            if (r.ec != std::errc{} || r.ptr != v.data() + v.size()) {
                return bad("--soak needs a seed, a whole number from 0, not '" + v + "'");
            }
            o.soak = true;
            o.headless = true;
        } else if (a == "--glyph-atlas-max") {
            int side = 0;
            const auto r = std::from_chars(v.data(), v.data() + v.size(), side);
            if (r.ec != std::errc{} || r.ptr != v.data() + v.size() || side < 256 || side > 16384) {
                return bad("--glyph-atlas-max needs a side in texels from 256 to 16384, not '" + v + "'");
            }
            o.glyph_atlas_max = side;
        } else if (a == "--theme") {
            if (v == "light") o.theme = ThemeName::light;
            else if (v == "dark") o.theme = ThemeName::dark;
            else if (v == "overlay") o.theme = ThemeName::overlay;
            else return bad("--theme is light, dark or overlay, not '" + v + "'");
        } else if (a == "--size") {
            const std::size_t x = v.find('x');
            const auto w = x == std::string::npos ? std::optional<float>{} : to_float(std::string_view(v).substr(0, x));
            const auto h = x == std::string::npos ? std::optional<float>{} : to_float(std::string_view(v).substr(x + 1));
            if (!w || !h || *w < 1 || *h < 1 || *w > max_side || *h > max_side) {
                return bad("--size is WIDTHxHEIGHT in logical units, each from 1 to 8192, not '" + v + "'");
            }
            o.width = *w;
            o.height = *h;
        } else {  // --scale
            const auto s = to_float(v);
            if (!s || *s <= 0 || *s > 8) return bad("--scale is a content scale above 0 and at most 8, not '" + v + "'");
            o.scale = *s;
            o.scale_given = true;
        }
    }
    if (o.width * o.scale > max_side || o.height * o.scale > max_side) {
        return bad("--size times --scale is more than 8192 pixels on a side");
    }
    return o;
}

}  // namespace lucid::inspector

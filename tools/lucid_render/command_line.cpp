#include "tools/lucid_render/command_line.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>

namespace lucid {

const char* const lucid_render_usage =
    "usage: lucid-render --font FILE|FAMILY --size PX --text UTF8 --out FILE.png\n"
    "       lucid-render --scene FILE.json --out FILE.png [--stats]\n"
    "                    [--x X] [--y Y] [--width W] [--height H]\n"
    "                    [--fg RRGGBB[AA]] [--bg RRGGBB[AA]]\n"
    "                    [--kerning on|off] [--mode subpixel|grayscale]\n"
    "                    [--coverage-adjust K] [--coverage-curve linear|pow]\n"
    "                    [--blend perceptual|linear|gamma22] [--no-subpixel-positioning]\n"
    "                    [--shift-variants 1..4] [--shift-spacing subpixel|pixel]\n"
    "                    [--quality standard|exact] [--shift-kernel cubic|linear]\n"
    "                    [--flatness PX] [--filter default|light|none] [--stats]\n"
    "                    [--wrap WIDTH] [--align start|end|left|center|right]\n"
    "                    [--shaping auto|full|simple]\n"
    "                    [--subpixel-order rgb|bgr|vrgb|vbgr|none|system]\n"
    "Renders one line of text (or a scene file, see docs/SCENE_FORMAT.md) through the\n"
    "OpenGL 4.5 path, headless, into an RGBA PNG.\n"
    "--font is a font file, or else a family name found through fontconfig (\"Noto Sans\",\n"
    "monospace), which also brings installed fonts for characters no --font has.\n"
    "--font may repeat: the first is the primary font, the others fallbacks for\n"
    "characters it lacks. Newlines in --text break lines; --wrap wraps at a width.\n"
    "--shaping: auto (default) shapes with HarfBuzz where the text needs it (Arabic,\n"
    "Indic, ligatures, right-to-left runs...), full always, simple never (comparisons).\n"
    "--x is the pen position of the first glyph origin (fractional: subpixel positioned);\n"
    "--y is the baseline from the top edge (rounded to a whole pixel, but on the\n"
    "vertical orders vrgb and vbgr). Colours are straight-alpha sRGB hex; the default\n"
    "is black on white, kerning on. --subpixel-order is the display's stripe order\n"
    "(default rgb; system: fontconfig's, and grayscale where it says none or nothing);\n"
    "a --bg that is not opaque leaves transparent pixels under the text: grayscale.\n";

namespace {

Error bad(const std::string& message) { return make_error(ErrorCode::invalid_argument, message); }

Result<double> parse_number(const std::string& option, const std::string& text) {
    if (text.empty()) return bad(option + " needs a number");
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size()) return bad(option + " '" + text + "' is not a number");
    if (!std::isfinite(v) || errno == ERANGE) return bad(option + " '" + text + "' is not a finite number");
    return v;
}

Result<int> parse_side(const std::string& option, const std::string& text) {
    auto v = parse_number(option, text);
    if (!v) return v.error();
    if (*v != std::floor(*v) || *v < 1 || *v > max_render_side_px) {
        return bad(option + " '" + text + "' must be a whole number of pixels in 1.." +
                   std::to_string(max_render_side_px));
    }
    return static_cast<int>(*v);
}

}  // namespace

Result<RenderCommand> parse_render_command(const std::vector<std::string>& args) {
    RenderCommand cmd;
    bool have_font = false, have_size = false, have_text = false, have_adjust = false;
    TextRenderJob& job = cmd.job;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> Result<std::string> {
            if (i + 1 >= args.size()) return bad(a + " needs a value");
            return args[++i];
        };
        if (a == "--help" || a == "-h") {
            cmd.help = true;
            return cmd;
        } else if (a == "--stats") {
            cmd.print_stats = true;
        } else if (a == "--no-subpixel-positioning") {
            job.style.subpixel_positioning = false;
        } else {
            auto v = value();
            if (!v) return v.error();
            const std::string& s = *v;
            if (a == "--font") {
                if (s.empty()) return bad("--font needs a file or family name");
                job.font_paths.push_back(s);
                have_font = true;
            } else if (a == "--size") {
                auto n = parse_number(a, s);
                if (!n) return n.error();
                if (auto ok = check_font_size(*n); !ok) return bad("--size: " + ok.error().message);
                job.size_px = *n;
                have_size = true;
            } else if (a == "--text") {
                job.text = s;
                have_text = true;
            } else if (a == "--scene") {
                if (s.empty()) return bad("--scene needs a file name");
                cmd.scene_path = s;
            } else if (a == "--out") {
                if (s.empty()) return bad("--out needs a file name");
                cmd.out_path = s;
            } else if (a == "--wrap") {
                auto n = parse_number(a, s);
                if (!n) return n.error();
                if (*n <= 0 || *n > max_render_side_px) return bad("--wrap must be a width in (0, 16384] px");
                job.wrap = *n;
            } else if (a == "--align") {
                if (s == "left") job.align = TextAlign::left;
                else if (s == "center") job.align = TextAlign::center;
                else if (s == "right") job.align = TextAlign::right;
                else if (s == "start") job.align = TextAlign::start;
                else if (s == "end") job.align = TextAlign::end;
                else return bad("--align must be 'start', 'end', 'left', 'center' or 'right', not '" + s + "'");
            } else if (a == "--shaping") {
                if (s == "auto") job.shaping = Shaping::automatic;
                else if (s == "full") job.shaping = Shaping::full;
                else if (s == "simple") job.shaping = Shaping::simple;
                else return bad("--shaping must be 'auto', 'full' or 'simple', not '" + s + "'");
            } else if (a == "--x" || a == "--y") {
                auto n = parse_number(a, s);
                if (!n) return n.error();
                (a == "--x" ? job.x : job.y.emplace()) = *n;
            } else if (a == "--width" || a == "--height") {
                auto n = parse_side(a, s);
                if (!n) return n.error();
                (a == "--width" ? job.width : job.height) = *n;
            } else if (a == "--fg" || a == "--bg") {
                auto c = parse_hex_color(s);
                if (!c) return bad(a + ": " + c.error().message);
                (a == "--fg" ? job.foreground : job.background) = *c;
            } else if (a == "--kerning") {
                if (s != "on" && s != "off") return bad("--kerning must be 'on' or 'off', not '" + s + "'");
                job.kerning = s == "on";
            } else if (a == "--mode") {
                if (s == "subpixel") job.style.render = TextRender::subpixel;
                else if (s == "grayscale") job.style.render = TextRender::grayscale;
                else return bad("--mode must be 'subpixel' or 'grayscale', not '" + s + "'");
            } else if (a == "--coverage-adjust") {
                auto n = parse_number(a, s);
                if (!n) return n.error();
                job.style.coverage_adjust = static_cast<float>(*n);
                have_adjust = true;
            } else if (a == "--coverage-curve") {
                if (s == "linear") job.style.curve = CoverageCurve::linear;
                else if (s == "pow") job.style.curve = CoverageCurve::pow;
                else return bad("--coverage-curve must be 'linear' or 'pow', not '" + s + "'");
            } else if (a == "--blend") {
                if (s == "perceptual") job.blend = BlendSpace::perceptual;
                else if (s == "linear") job.blend = BlendSpace::linear_light;
                else if (s == "gamma22") job.blend = BlendSpace::gamma22;
                else return bad("--blend must be 'perceptual', 'linear' or 'gamma22', not '" + s + "'");
            } else if (a == "--shift-variants") {
                auto n = parse_number(a, s);
                if (!n) return n.error();
                if (*n != std::floor(*n) || *n < 1 || *n > max_shift_variants) {
                    return bad("--shift-variants must be a whole number in 1.." + std::to_string(max_shift_variants) +
                               ", not '" + s + "'");
                }
                job.style.shift_variants = static_cast<int>(*n);
            } else if (a == "--shift-spacing") {
                if (s == "subpixel") job.style.shift_spacing = ShiftSpacing::subpixel;
                else if (s == "pixel") job.style.shift_spacing = ShiftSpacing::pixel;
                else return bad("--shift-spacing must be 'subpixel' or 'pixel', not '" + s + "'");
            } else if (a == "--quality") {
                if (s == "standard") job.style.quality = TextQuality::standard;
                else if (s == "exact") job.style.quality = TextQuality::exact;
                else return bad("--quality must be 'standard' or 'exact', not '" + s + "'");
            } else if (a == "--shift-kernel") {
                if (s == "cubic") job.style.shift_kernel = ShiftKernel::cubic;
                else if (s == "linear") job.style.shift_kernel = ShiftKernel::linear;
                else return bad("--shift-kernel must be 'cubic' or 'linear', not '" + s + "'");
            } else if (a == "--flatness") {
                auto n = parse_number(a, s);
                if (!n) return n.error();
                if (*n <= 0 || *n > 10) return bad("--flatness must be in (0, 10] px");
                job.style.raster.curve_flatness_px = *n;
            } else if (a == "--filter") {
                if (s == "default") job.style.raster.mode = RasterMode::lcd;
                else if (s == "light") job.style.raster.mode = RasterMode::lcd_light;
                else if (s == "none") job.style.raster.mode = RasterMode::lcd_unfiltered;
                else return bad("--filter must be 'default', 'light' or 'none', not '" + s + "'");
            } else if (a == "--subpixel-order") {
                const auto order = s == "system" ? std::optional(system_subpixel_order()) : parse_subpixel_order(s);
                if (!order || (s != "system" && *order == SubpixelOrder::unknown)) {
                    return bad("--subpixel-order must be 'rgb', 'bgr', 'vrgb', 'vbgr', 'none' or 'system', not '" +
                               s + "'");
                }
                job.target.order = *order;
            } else {
                return bad("unknown option '" + a + "'");
            }
        }
    }
    if (!cmd.scene_path.empty()) {
        if (cmd.out_path.empty()) return bad("--out is required");
        if (have_font || have_size || have_text) return bad("--scene takes its fonts, sizes and text from the file");
        return cmd;
    }
    if (!have_font) return bad("--font is required");
    if (!have_size) return bad("--size is required");
    if (!have_text) return bad("--text is required");
    if (cmd.out_path.empty()) return bad("--out is required");
    // The neutral adjustment differs per curve: 0 for linear, 1 for pow.
    if (!have_adjust && job.style.curve == CoverageCurve::pow) job.style.coverage_adjust = 1.0f;
    if (auto ok = check_text_style(job.style); !ok) return bad("--coverage-adjust: " + ok.error().message);
    return cmd;
}

}  // namespace lucid

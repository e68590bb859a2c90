#include "examples/inspector/sample_content.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace lucid::inspector {

std::vector<SceneItem> sample_scene() {
    using K = SceneKind;
    return {
        {0, "Harbour at dusk", K::group},
        {1, "Cameras", K::group},
        {2, "Main camera", K::camera},
        {2, "Flyby camera", K::camera},
        {1, "Lighting", K::group},
        {2, "Sun", K::light},
        {2, "Lantern (warm)", K::light},
        {2, "Lantern (cold)", K::light},
        {2, "Fill light", K::light},
        {1, "Terrain", K::group},
        {2, "Quay walls", K::mesh},
        {2, "Cobblestones", K::mesh},
        {2, "Sea surface", K::mesh},
        {1, "Boats", K::group},
        {2, "Fishing boat", K::group},
        {3, "Hull", K::mesh},
        {3, "Mast", K::mesh},
        {3, "Sail", K::mesh},
        {3, "Deck lamp", K::light},
        {2, "Rowing boat", K::group},
        {3, "Hull", K::mesh},
        {3, "Oars", K::mesh},
        {1, "Buildings", K::group},
        {2, "Lighthouse", K::group},
        {3, "Tower", K::mesh},
        {3, "Beacon", K::light},
        {2, "Warehouse", K::mesh},
        {2, "Tavern", K::mesh},
        {1, "Props", K::group},
        {2, "Crates", K::mesh},
        {2, "Barrels", K::mesh},
        {2, "Nets", K::mesh},
    };
}

std::string log_line(std::size_t index) {
    // A small integer hash keeps the log varied and the same on every run.
    std::uint32_t h = static_cast<std::uint32_t>(index) + 0x9E3779B9u;
    h = (h ^ (h >> 16)) * 0x85EBCA6Bu;
    h = (h ^ (h >> 13)) * 0xC2B2AE35u;
    h ^= h >> 16;
    static const char* const levels[] = {"INFO", "INFO", "INFO", "DEBUG", "DEBUG", "WARN", "INFO", "ERROR"};
    static const char* const systems[] = {"renderer", "atlas", "layout", "input", "assets", "audio", "scene"};
    static const char* const messages[] = {
        "frame %u: 1 draw call",
        "uploaded %u bytes of glyphs",
        "relaid %u nodes after a resize",
        "pointer captured by node %u",
        "loaded texture lantern_%u.png",
        "stream %u underrun, padding with silence",
        "culled %u objects outside the frustum",
    };
    const std::size_t ms = index * 37 + (h % 29);
    const unsigned minutes = static_cast<unsigned>(ms / 60000), seconds = static_cast<unsigned>(ms / 1000 % 60);
    const std::size_t system = (h >> 8) % 7;
    char text[160];
    char message[96];
    std::snprintf(message, sizeof message, messages[system], static_cast<unsigned>((h >> 12) % 5000));
    // No padding into columns: the list draws in the proportional body font.
    std::snprintf(text, sizeof text, "%05zu  %02u:%02u.%03u  %s  %s: %s", index + 1, minutes, seconds,
                  static_cast<unsigned>(ms % 1000), levels[h % 8], systems[system], message);
    return text;
}

const char* sample_code() {
    return "// Subpixel glyph: shift, filter weights, dual-source output.\n"
           "#version 450 core\n"
           "layout(location = 0) in vec2 v_atlas;\n"
           "layout(location = 1) flat in vec4 v_color;   // premultiplied\n"
           "layout(location = 2) flat in float v_shift;  // [0, 1) px\n"
           "layout(binding = 0) uniform sampler2D u_glyphs;\n"
           "layout(location = 0, index = 0) out vec4 o_color;\n"
           "layout(location = 0, index = 1) out vec4 o_blend;\n"
           "\n"
           "vec3 coverage(vec2 p) {\n"
           "    vec3 here = texelFetch(u_glyphs, ivec2(p), 0).rgb;\n"
           "    vec3 left = texelFetch(u_glyphs, ivec2(p) - ivec2(1, 0), 0).rgb;\n"
           "    // Rougier: move the subpixels right by v_shift.\n"
           "    vec3 from = vec3(left.b, here.r, here.g);\n"
           "    return mix(here, from, v_shift);\n"
           "}\n"
           "\n"
           "void main() {\n"
           "    vec3 c = coverage(v_atlas);\n"
           "    float a = (c.r + c.g + c.b) / 3.0;\n"
           "    o_color = vec4(v_color.rgb * c, v_color.a * a);\n"
           "    o_blend = vec4(v_color.a * c, v_color.a * a);\n"
           "}\n";
}

namespace {

using Shape = std::function<bool(double u, double v)>;  // inside, for (u, v) in [0, 1]^2

// White pixels whose alpha is the shape's coverage, 4x4 samples a pixel.
std::vector<std::uint8_t> rasterize(int side, const Shape& inside) {
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(side) * side * 4, 255);
    for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
            int hits = 0;
            for (int sy = 0; sy < 4; ++sy) {
                for (int sx = 0; sx < 4; ++sx) {
                    hits += inside((x + (sx + 0.5) / 4) / side, (y + (sy + 0.5) / 4) / side) ? 1 : 0;
                }
            }
            rgba[(static_cast<std::size_t>(y) * side + x) * 4 + 3] = static_cast<std::uint8_t>(hits * 255 / 16);
        }
    }
    return rgba;
}

bool in_rounded_box(double u, double v, double x0, double y0, double x1, double y1, double r) {
    const double cx = std::clamp(u, x0 + r, x1 - r), cy = std::clamp(v, y0 + r, y1 - r);
    return u >= x0 && u <= x1 && v >= y0 && v <= y1 && std::hypot(u - cx, v - cy) <= r;
}

bool in_ring(double u, double v, double cx, double cy, double r0, double r1) {
    const double d = std::hypot(u - cx, v - cy);
    return d >= r0 && d <= r1;
}

}  // namespace

Result<Icons> make_icons(ImageAtlas& atlas, int side) {
    const Shape shapes[5] = {
        // group: a folder, its tab on the top left
        [](double u, double v) {
            return in_rounded_box(u, v, 0.08, 0.28, 0.92, 0.84, 0.08) || in_rounded_box(u, v, 0.08, 0.18, 0.45, 0.34, 0.06);
        },
        // mesh: a cube's outline (hexagon) and its three visible edges
        [](double u, double v) {
            const double x = u - 0.5, y = v - 0.5;
            const bool outer = std::abs(x) <= 0.40 && std::abs(y) + std::abs(x) * 0.5774 <= 0.44;
            const bool inner = std::abs(x) <= 0.32 && std::abs(y) + std::abs(x) * 0.5774 <= 0.36;
            const bool edge_v = std::abs(x) <= 0.04 && y >= 0 && y <= 0.4;
            const bool edge_l = x <= 0 && x >= -0.36 && std::abs(y - (-x * 0.5774)) <= 0.045;
            const bool edge_r = x >= 0 && x <= 0.36 && std::abs(y - (x * 0.5774)) <= 0.045;
            return (outer && !inner) || (inner && (edge_v || edge_l || edge_r));
        },
        // light: a sun, a disc and eight rays
        [](double u, double v) {
            const double x = u - 0.5, y = v - 0.5, d = std::hypot(x, y);
            if (d <= 0.2) return true;
            if (d < 0.29 || d > 0.45) return false;
            const double a = std::atan2(y, x) / (3.14159265358979 / 4);
            return std::abs(a - std::round(a)) * d * 0.785 <= 0.035;
        },
        // camera: a body and a lens cone on the right
        [](double u, double v) {
            const bool body = in_rounded_box(u, v, 0.06, 0.28, 0.66, 0.76, 0.08);
            const bool cone = u >= 0.64 && u <= 0.94 && std::abs(v - 0.52) <= 0.08 + (u - 0.64) * 0.6;
            return body || cone;
        },
        // info: a ring with an "i"
        [](double u, double v) {
            return in_ring(u, v, 0.5, 0.5, 0.36, 0.46) || in_rounded_box(u, v, 0.44, 0.43, 0.56, 0.76, 0.04) ||
                   std::hypot(u - 0.5, v - 0.31) <= 0.07;
        },
    };
    Icons icons;
    for (int i = 0; i < 5; ++i) {
        const auto pixels = rasterize(side, shapes[i]);
        auto entry = atlas.insert(side, side, pixels);
        if (!entry) return entry.error();
        (i < 4 ? icons.by_kind[i] : icons.info) = *entry;
    }
    return icons;
}

Result<ImageEntry> make_backdrop(ImageAtlas& atlas, int width, int height) {
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4);
    struct Rgb {
        double r, g, b;
    };
    auto mix = [](Rgb a, Rgb b, double t) { return Rgb{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t}; };
    // Coverage of a shape from its signed distance in pixels (> 0 outside):
    // edges are anti-aliased like everything else Lucid draws.
    auto inside = [](double distance_px) { return std::clamp(0.5 - distance_px, 0.0, 1.0); };
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const double u = (x + 0.5) / width, v = (y + 0.5) / height;
            // Sky: deep blue at the top to amber at the horizon; a sun with a glow.
            Rgb c = mix({18, 30, 84}, {236, 140, 96}, v * v);
            const double sun = std::hypot((u - 0.72) * width / height, v - 0.62);
            c = mix(c, {255, 190, 140}, std::clamp((0.2 - sun) / 0.11, 0.0, 1.0) * 0.5);
            c = mix(c, {255, 214, 150}, inside((sun - 0.09) * height));
            // Two ranges of hills, then the sea with a little swell.
            const double far_hill = 0.62 + 0.05 * std::sin(u * 9.0 + 1.3) + 0.03 * std::sin(u * 23.0);
            const double near_hill = 0.72 + 0.06 * std::sin(u * 5.0 + 0.4) + 0.02 * std::sin(u * 31.0 + 2.0);
            c = mix(c, {70, 52, 84}, inside((far_hill - v) * height));
            c = mix(c, {34, 30, 52}, inside((near_hill - v) * height));
            const double swell = 0.5 + 0.5 * std::sin(u * 140.0 + v * 60.0);
            const Rgb sea = mix({20, 34, 64}, {60, 60, 90}, swell * std::max(0.0, v - 0.8) * 2);
            c = mix(c, sea, inside((0.8 - v) * height));
            std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
            p[0] = static_cast<std::uint8_t>(std::lround(std::clamp(c.r, 0.0, 255.0)));
            p[1] = static_cast<std::uint8_t>(std::lround(std::clamp(c.g, 0.0, 255.0)));
            p[2] = static_cast<std::uint8_t>(std::lround(std::clamp(c.b, 0.0, 255.0)));
            p[3] = 255;
        }
    }
    return atlas.insert(width, height, rgba);
}

}  // namespace lucid::inspector

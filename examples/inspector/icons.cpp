#include "examples/inspector/icons.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace lucid::inspector {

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

}  // namespace lucid::inspector

#include <lucid/gfx/color.hpp>

#include <cmath>
#include <string>

namespace lucid {

namespace {

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

}  // namespace

Result<Rgba8> parse_hex_color(std::string_view text) {
    // Quoted in messages, cut short: the input may be anything, of any length.
    const std::string original(text.substr(0, 24));
    if (!text.empty() && text.front() == '#') text.remove_prefix(1);
    if (text.size() != 6 && text.size() != 8) {
        return make_error(ErrorCode::invalid_argument,
                          "colour '" + original + "' is not RRGGBB or RRGGBBAA hex");
    }
    std::uint8_t v[4] = {0, 0, 0, 255};
    for (std::size_t i = 0; i < text.size(); i += 2) {
        const int hi = hex_digit(text[i]), lo = hex_digit(text[i + 1]);
        if (hi < 0 || lo < 0) {
            return make_error(ErrorCode::invalid_argument,
                              "colour '" + original + "' has a character that is not a hex digit");
        }
        v[i / 2] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    return Rgba8{v[0], v[1], v[2], v[3]};
}

double srgb_to_linear(double e) {
    return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

double linear_to_srgb(double l) {
    return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

double decode_for_blend(double e, BlendSpace space) {
    switch (space) {
        case BlendSpace::linear_light: return srgb_to_linear(e);
        case BlendSpace::gamma22: return std::pow(e, 2.2);
        case BlendSpace::perceptual: break;
    }
    return e;
}

}  // namespace lucid

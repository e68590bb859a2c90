#include <lucid/gfx/subpixel_order.hpp>

#include <array>
#include <memory>
#include <utility>

#include <fontconfig/fontconfig.h>

namespace lucid {

namespace {

constexpr std::array<std::pair<SubpixelOrder, std::string_view>, 6> names{{
    {SubpixelOrder::rgb, "rgb"},
    {SubpixelOrder::bgr, "bgr"},
    {SubpixelOrder::vrgb, "vrgb"},
    {SubpixelOrder::vbgr, "vbgr"},
    {SubpixelOrder::none, "none"},
    {SubpixelOrder::unknown, "unknown"},
}};

struct ConfigDeleter {
    void operator()(FcConfig* c) const { FcConfigDestroy(c); }
};
struct PatternDeleter {
    void operator()(FcPattern* p) const { FcPatternDestroy(p); }
};

SubpixelOrder from_fontconfig(int rgba) {
    switch (rgba) {
        case FC_RGBA_RGB: return SubpixelOrder::rgb;
        case FC_RGBA_BGR: return SubpixelOrder::bgr;
        case FC_RGBA_VRGB: return SubpixelOrder::vrgb;
        case FC_RGBA_VBGR: return SubpixelOrder::vbgr;
        case FC_RGBA_NONE: return SubpixelOrder::none;
        default: return SubpixelOrder::unknown;
    }
}

}  // namespace

std::string_view subpixel_order_name(SubpixelOrder order) {
    for (const auto& [o, name] : names)
        if (o == order) return name;
    return "unknown";
}

std::optional<SubpixelOrder> parse_subpixel_order(std::string_view name) {
    for (const auto& [o, n] : names)
        if (n == name) return o;
    return std::nullopt;
}

SubpixelOrder system_subpixel_order(const char* config_file) {
    // A configuration of our own, never the process-wide one: reading it
    // changes nothing for the application's own use of fontconfig.
    std::unique_ptr<FcConfig, ConfigDeleter> config;
    if (config_file) {
        config.reset(FcConfigCreate());
        if (!config || !FcConfigParseAndLoad(config.get(), reinterpret_cast<const FcChar8*>(config_file), FcTrue))
            return SubpixelOrder::unknown;
    } else {
        config.reset(FcInitLoadConfig());
        if (!config) return SubpixelOrder::unknown;
    }
    std::unique_ptr<FcPattern, PatternDeleter> pattern(FcPatternCreate());
    if (!pattern || !FcConfigSubstitute(config.get(), pattern.get(), FcMatchPattern)) return SubpixelOrder::unknown;
    FcDefaultSubstitute(pattern.get());
    int rgba = FC_RGBA_UNKNOWN;
    if (FcPatternGetInteger(pattern.get(), FC_RGBA, 0, &rgba) != FcResultMatch) return SubpixelOrder::unknown;
    return from_fontconfig(rgba);
}

}  // namespace lucid

// Where text lands, and so whether subpixel text can be right there.
//
// Subpixel text spends each pixel's three colour stripes as three samples
// of the outline, and blends each with its own weight. That is right only
// when the pixels it writes are the display's own, in the display's stripe
// order, over a known opaque background. TextTarget describes the target;
// DrawList::set_text_target applies it to every text added afterwards:
//   - the stripe order picks the raster axis (side by side: 3x
//     horizontally; stacked, on a rotated monitor: 3x vertically) and which
//     colour each sample goes to;
//   - where subpixel text cannot be right (no stripes, an unknown order,
//     transparent pixels under the text, a target transformed after it is
//     drawn), text asked for as subpixel (or single_alpha) is drawn
//     grayscale, with exact per-pixel coverage, in the same draw call.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <optional>
#include <string_view>

namespace lucid {

enum class SubpixelOrder : std::uint8_t {
    rgb,      // stripes side by side, red leftmost (most displays)
    bgr,      // side by side, blue leftmost
    vrgb,     // stacked, red on top (a monitor turned a quarter)
    vbgr,     // stacked, blue on top
    none,     // no stripes to use (projectors, OLED with other layouts, a screenshot to be scaled)
    unknown,  // nobody said: treated as none
};

struct TextTarget {
    SubpixelOrder order = SubpixelOrder::rgb;
    // false: pixels under the text may be transparent (a HUD drawn into a
    // texture that is composited later): a per-stripe weight cannot be
    // stored in one alpha. An application that composites over a known
    // opaque background keeps it true.
    bool opaque_background = true;
    // true: what is drawn is scaled, rotated or placed in 3D afterwards (a
    // world-space panel, a transformed layer): its stripes no longer land
    // on the display's.
    bool transformed = false;
    bool operator==(const TextTarget&) const = default;
};

// Whether subpixel text can be right on `target`.
constexpr bool subpixel_text_possible(const TextTarget& target) {
    const bool striped = target.order == SubpixelOrder::rgb || target.order == SubpixelOrder::bgr ||
                         target.order == SubpixelOrder::vrgb || target.order == SubpixelOrder::vbgr;
    return striped && target.opaque_background && !target.transformed;
}
constexpr bool stacked_stripes(SubpixelOrder order) {
    return order == SubpixelOrder::vrgb || order == SubpixelOrder::vbgr;
}
constexpr bool blue_first(SubpixelOrder order) { return order == SubpixelOrder::bgr || order == SubpixelOrder::vbgr; }

// "rgb", "bgr", "vrgb", "vbgr", "none", "unknown"; parse takes the same words.
LUCID_API std::string_view subpixel_order_name(SubpixelOrder order);
LUCID_API std::optional<SubpixelOrder> parse_subpixel_order(std::string_view name);

// The display's order as fontconfig states it (its `rgba` property, which
// desktop settings write, for the default pattern): unknown where it says
// nothing or cannot be read. `config_file`: a fontconfig file to read
// instead of the system's configuration (tests, or an application's own).
LUCID_API SubpixelOrder system_subpixel_order(const char* config_file = nullptr);

}  // namespace lucid

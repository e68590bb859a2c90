// Themes: named colours (straight RGBA8, as people pick them), font roles,
// spacing and radii. Widgets read every colour and size through a Theme (or
// a per-widget override, lucid/widgets/widget.hpp), never from constants, so a
// theme switch restyles everything. Sizes are logical units; the window's
// content scale is applied by the DrawList (DrawList::set_scale), so a theme
// never changes with it.
#pragma once

#include <lucid/export.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include <lucid/gfx/color.hpp>
#include <lucid/text/text_quality.hpp>

namespace lucid::ui {

enum class ColorRole : std::uint8_t {
    window,          // behind everything
    panel,           // panels and windows (translucent in the overlay theme)
    panel_border,
    title_bar,
    text,
    text_muted,
    text_disabled,
    text_on_accent,
    accent,          // checked boxes, slider fills, the selected tab
    accent_hover,
    control,         // buttons, fields, tracks
    control_hover,
    control_pressed,
    control_border,
    field,           // text fields and list backgrounds
    focus_ring,
    selection,       // selected text and rows
    caret,
    scrollbar,
    scrollbar_hover,
    popup,           // menus, combo lists
    tooltip,
    tooltip_text,
    separator,
    error,
    count,
};
inline constexpr std::size_t color_role_count = static_cast<std::size_t>(ColorRole::count);

LUCID_API std::string_view color_role_name(ColorRole role);                 // "text_muted"
LUCID_API std::optional<ColorRole> color_role_from_name(std::string_view name);

enum class FontRoleName : std::uint8_t { body, small, heading, code, count };
inline constexpr std::size_t font_role_count = static_cast<std::size_t>(FontRoleName::count);

// How one kind of text is set: which fallback chain (the index given to
// Ui::set_font_roles), its size, its coverage adjustment (code text is a
// little bolder, for instance) and its quality (exact for text that must be
// right to the pixel, at an atlas entry per glyph it draws).
struct FontRole {
    std::uint8_t font = 0;
    float size_px = 14;
    float coverage_adjust = 0;  // TextStyle::coverage_adjust, linear curve
    TextQuality quality = TextQuality::standard;  // TextStyle::quality
};

struct LUCID_API Theme {
    std::array<Rgba8, color_role_count> colors{};
    std::array<FontRole, font_role_count> fonts{};
    float padding = 6;          // inside controls
    float gap = 6;              // between controls
    float control_height = 24;
    float control_radius = 4;
    float panel_radius = 6;
    float border_width = 1;
    float focus_ring_width = 2;
    float scrollbar_width = 10;

    Rgba8 color(ColorRole role) const { return colors[static_cast<std::size_t>(role)]; }
    void set_color(ColorRole role, Rgba8 c) { colors[static_cast<std::size_t>(role)] = c; }
    const FontRole& font(FontRoleName role) const { return fonts[static_cast<std::size_t>(role)]; }

    static Theme light();
    static Theme dark();
    static Theme overlay();  // translucent panels for HUDs over a 3D scene
};

// Font chains the built-in themes refer to: FontRole::font indexes these.
inline constexpr std::uint8_t ui_font_chain = 0;
inline constexpr std::uint8_t code_font_chain = 1;

}  // namespace lucid::ui

#include <lucid/ui/theme.hpp>

namespace lucid::ui {
namespace {

constexpr std::array<std::string_view, color_role_count> names{
    "window",  "panel",         "panel_border",    "title_bar",      "text",       "text_muted",
    "text_disabled", "text_on_accent", "accent",   "accent_hover",   "control",    "control_hover",
    "control_pressed", "control_border", "field",  "focus_ring",     "selection",  "caret",
    "scrollbar", "scrollbar_hover", "popup",       "tooltip",        "tooltip_text", "separator",
    "error",
};

// Sizes shared by the three themes; code text is set a touch bolder, as the
// issue asks (coverage adjustment +0.15 on the linear curve).
void set_fonts(Theme& t) {
    t.fonts[static_cast<std::size_t>(FontRoleName::body)] = {ui_font_chain, 14, 0};
    t.fonts[static_cast<std::size_t>(FontRoleName::small)] = {ui_font_chain, 12, 0};
    t.fonts[static_cast<std::size_t>(FontRoleName::heading)] = {ui_font_chain, 17, 0.05f};
    t.fonts[static_cast<std::size_t>(FontRoleName::code)] = {code_font_chain, 13, 0.15f};
}

}  // namespace

std::string_view color_role_name(ColorRole role) {
    const auto i = static_cast<std::size_t>(role);
    return i < names.size() ? names[i] : std::string_view{};
}

std::optional<ColorRole> color_role_from_name(std::string_view name) {
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == name) return static_cast<ColorRole>(i);
    }
    return std::nullopt;
}

Theme Theme::light() {
    Theme t;
    using R = ColorRole;
    t.set_color(R::window, {236, 238, 242, 255});
    t.set_color(R::panel, {250, 251, 253, 255});
    t.set_color(R::panel_border, {200, 204, 212, 255});
    t.set_color(R::title_bar, {226, 230, 238, 255});
    t.set_color(R::text, {28, 30, 36, 255});
    t.set_color(R::text_muted, {96, 102, 114, 255});
    t.set_color(R::text_disabled, {160, 164, 172, 255});
    t.set_color(R::text_on_accent, {255, 255, 255, 255});
    t.set_color(R::accent, {38, 110, 230, 255});
    t.set_color(R::accent_hover, {58, 128, 244, 255});
    t.set_color(R::control, {232, 235, 240, 255});
    t.set_color(R::control_hover, {220, 225, 234, 255});
    t.set_color(R::control_pressed, {204, 211, 224, 255});
    t.set_color(R::control_border, {180, 186, 198, 255});
    t.set_color(R::field, {255, 255, 255, 255});
    t.set_color(R::focus_ring, {38, 110, 230, 160});
    t.set_color(R::selection, {170, 200, 250, 255});
    t.set_color(R::caret, {20, 20, 24, 255});
    t.set_color(R::scrollbar, {180, 186, 198, 200});
    t.set_color(R::scrollbar_hover, {140, 148, 164, 230});
    t.set_color(R::popup, {255, 255, 255, 255});
    t.set_color(R::tooltip, {40, 42, 48, 240});
    t.set_color(R::tooltip_text, {240, 240, 244, 255});
    t.set_color(R::separator, {212, 216, 224, 255});
    t.set_color(R::error, {200, 40, 40, 255});
    set_fonts(t);
    return t;
}

Theme Theme::dark() {
    Theme t;
    using R = ColorRole;
    t.set_color(R::window, {24, 26, 31, 255});
    t.set_color(R::panel, {34, 37, 44, 255});
    t.set_color(R::panel_border, {58, 62, 72, 255});
    t.set_color(R::title_bar, {44, 48, 57, 255});
    t.set_color(R::text, {226, 228, 234, 255});
    t.set_color(R::text_muted, {150, 156, 168, 255});
    t.set_color(R::text_disabled, {96, 100, 110, 255});
    t.set_color(R::text_on_accent, {255, 255, 255, 255});
    t.set_color(R::accent, {64, 132, 240, 255});
    t.set_color(R::accent_hover, {88, 150, 250, 255});
    t.set_color(R::control, {50, 54, 64, 255});
    t.set_color(R::control_hover, {62, 67, 79, 255});
    t.set_color(R::control_pressed, {74, 80, 95, 255});
    t.set_color(R::control_border, {72, 77, 90, 255});
    t.set_color(R::field, {26, 28, 33, 255});
    t.set_color(R::focus_ring, {90, 150, 250, 170});
    t.set_color(R::selection, {48, 86, 150, 255});
    t.set_color(R::caret, {236, 238, 244, 255});
    t.set_color(R::scrollbar, {90, 96, 110, 200});
    t.set_color(R::scrollbar_hover, {120, 128, 146, 230});
    t.set_color(R::popup, {40, 43, 51, 255});
    t.set_color(R::tooltip, {12, 13, 16, 240});
    t.set_color(R::tooltip_text, {236, 238, 244, 255});
    t.set_color(R::separator, {54, 58, 68, 255});
    t.set_color(R::error, {240, 90, 90, 255});
    set_fonts(t);
    return t;
}

Theme Theme::overlay() {
    Theme t = dark();
    using R = ColorRole;
    // Panels let the 3D scene show through; text stays opaque and bright.
    t.set_color(R::window, {0, 0, 0, 0});
    t.set_color(R::panel, {16, 18, 24, 170});
    t.set_color(R::panel_border, {255, 255, 255, 40});
    t.set_color(R::title_bar, {30, 34, 44, 200});
    t.set_color(R::control, {255, 255, 255, 28});
    t.set_color(R::control_hover, {255, 255, 255, 48});
    t.set_color(R::control_pressed, {255, 255, 255, 70});
    t.set_color(R::control_border, {255, 255, 255, 56});
    t.set_color(R::field, {0, 0, 0, 90});
    t.set_color(R::popup, {20, 22, 30, 225});
    return t;
}

}  // namespace lucid::ui

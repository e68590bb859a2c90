#include <lucid/widgets/fixed_text_box.hpp>

#include <algorithm>
#include <cmath>

namespace lucid::widgets {

void fix_text_box(Context& ctx, ui::NodeId text_node, ui::FontRoleName role,
                  std::initializer_list<std::string_view> samples) {
    const ui::FontRole& font = ctx.theme().font(role);
    FontFallback* fonts = ctx.font_chain(font.font);
    if (!fonts) return;
    double width = 0, height = 0;
    for (std::string_view text : samples) {
        auto size = measure_text(*fonts, text, font.size_px);
        if (!size) continue;
        width = std::max(width, size->width);
        height = std::max(height, size->height);
    }
    // Whole units keep the boxes around it on the pixel grid.
    (void)ctx.tree().set_width(text_node, ui::Size::px(static_cast<float>(std::ceil(width))));
    (void)ctx.tree().set_height(text_node, ui::Size::px(static_cast<float>(std::ceil(height))));
}

}  // namespace lucid::widgets

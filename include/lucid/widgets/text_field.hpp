// TextField: a single line of editable text (lucid/widgets/editable_text.hpp has
// the behaviour it shares with TextArea). The line scrolls sideways so the
// caret stays visible; a line break typed or pasted becomes a space; Enter
// fires on_submit. Up/Down are left to whatever contains the field.
#pragma once

#include <lucid/export.hpp>

#include <functional>
#include <string_view>

#include <lucid/widgets/editable_text.hpp>

namespace lucid::widgets {

class LUCID_API TextField : public EditableText {
public:
    static constexpr float default_width = 200;  // logical px

    // Invalid UTF-8 in `text` leaves the field empty (set_text reports why).
    TextField(Context& ctx, ui::NodeId parent, std::string_view text = {}, std::string_view placeholder = {});

    // Any size the layout accepts (fixed, percent, fit; give it grow in a
    // row to fill it). The height follows the theme. A fixed width is the
    // cheapest: the line's viewport is then fixed too, a relayout boundary,
    // so a caret move lays out the caret alone.
    Status set_width(ui::Size width);

    std::function<void(std::string_view text)> on_submit;  // Enter (unset: Enter is not taken)

    void apply_style() override;

protected:
    bool on_enter() override;

private:
    ui::Size width_ = ui::Size::px(default_width);
};

}  // namespace lucid::widgets

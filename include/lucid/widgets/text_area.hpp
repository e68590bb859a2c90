// TextArea: multi-line editable text (lucid/widgets/editable_text.hpp has the
// behaviour it shares with TextField). The text wraps at the viewport's
// width; the view scrolls vertically inside the area's own box (wheel,
// a scrollbar, and the caret: it stays visible); Up/Down and
// PageUp/PageDown move by lines of the layout, keeping the column; Enter
// inserts a line break. Tab still moves the focus (it is never typed).
#pragma once

#include <lucid/export.hpp>

#include <string_view>

#include <lucid/widgets/editable_text.hpp>
#include <lucid/widgets/scrollbar.hpp>

namespace lucid::widgets {

class LUCID_API TextArea : public EditableText {
public:
    static constexpr float default_width = 320, default_height = 160;  // logical px
    static constexpr float wheel_lines = 3;  // lines per wheel step

    // Invalid UTF-8 in `text` leaves the area empty (set_text reports why).
    TextArea(Context& ctx, ui::NodeId parent, std::string_view text = {});

    // Any sizes the layout accepts (fixed, percent; give it grow to fill).
    // Fixed sizes are the cheapest: the viewport is then fixed too, a
    // relayout boundary, so a caret move lays out the caret alone.
    Status set_size(ui::Size width, ui::Size height);

    const Scrollbar& scrollbar() const { return bar_; }

    void apply_style() override;
    bool on_scroll(const ui::Scroll& e) override;

protected:
    bool on_enter() override;
    void on_scrolled() override;

private:
    Scrollbar bar_;
    ui::Size width_ = ui::Size::px(default_width), height_ = ui::Size::px(default_height);
};

}  // namespace lucid::widgets

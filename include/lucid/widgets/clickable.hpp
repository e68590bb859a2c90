// Clickable: the press-and-release behaviour that buttons, checkboxes,
// toggles and radio options share. A left press captures the pointer (the
// widget looks pressed while the button is held, wherever the pointer goes);
// the release activates only when it lands on the widget again, so dragging
// off cancels. Enter or Space activate a focused one. A disabled one ignores
// the pointer (presses pass to what is under it) and the keys.
#pragma once

#include <lucid/export.hpp>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API Clickable : public Widget {
public:
    using Widget::Widget;

    bool on_pointer_button(const ui::PointerButtonEvent& e) override;
    bool on_key(const ui::KeyEvent& e) override;
    bool focusable() const override { return enabled(); }

protected:
    // What a click or Enter/Space does (toggle, select, call on_click).
    virtual void activate() = 0;
    // Whether (x, y) hits this widget's subtree as drawn in the last frame
    // (a popup over it, or a clip, hides it).
    bool hits(float x, float y) const;
};

}  // namespace lucid::widgets

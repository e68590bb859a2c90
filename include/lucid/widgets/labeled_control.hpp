// LabeledControl: the shape that checkboxes, toggles and radio options
// share, a small indicator (box, track or ring) with a one-line label beside
// it, the two centred in a row. The subclass builds and styles what is
// inside the indicator; this styles the row and the label.
#pragma once

#include <lucid/export.hpp>

#include <string_view>

#include <lucid/widgets/clickable.hpp>

namespace lucid::widgets {

class LUCID_API LabeledControl : public Clickable {
public:
    void set_text(std::string_view text);  // invalid UTF-8 shows as U+FFFD
    ui::NodeId label_node() const { return label_; }

protected:
    LabeledControl(Context& ctx, ui::NodeId parent);  // the row, its indicator, then the label
    ui::NodeId indicator() const { return indicator_; }
    // The row's gap and height, the label's font and colour (dimmed when disabled).
    void style_row_and_label();

private:
    ui::NodeId indicator_, label_;
};

}  // namespace lucid::widgets

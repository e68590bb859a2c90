// Panel: a box in the theme's panel colour (translucent in the overlay
// theme) with its border, rounded corners, padding and gap, laying its
// children out as a column (or a row). Children go directly under node().
#pragma once

#include <lucid/export.hpp>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API Panel : public Widget {
public:
    Panel(Context& ctx, ui::NodeId parent, ui::Direction direction = ui::Direction::column);

    ui::NodeId content() const { return node(); }

    void apply_style() override;
};

}  // namespace lucid::widgets

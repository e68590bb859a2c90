// Value labels (a slider's number, a progress bar's percentage) change text
// often; sized for the widest text they can show, their size never changes,
// so new text relays out that one node (a fixed-size node is a relayout
// boundary) and nothing around it moves.
#pragma once

#include <lucid/export.hpp>

#include <initializer_list>
#include <string_view>

#include <lucid/widgets/context.hpp>

namespace lucid::widgets {

// Fixes `text_node`'s width and height to the largest of `samples` set in
// the theme's font `role`. Without fonts for the role the node keeps fitting
// its text.
LUCID_API void fix_text_box(Context& ctx, ui::NodeId text_node, ui::FontRoleName role,
                  std::initializer_list<std::string_view> samples);

}  // namespace lucid::widgets

// Everything Lucid::lucid provides: fonts and text, the draw list and renderer,
// the retained UI core and the widgets. The GLFW adapter (Lucid::glfw) has its
// own header, <lucid/widgets/glfw_adapter.hpp>.
#pragma once

#include <lucid/version.hpp>

#include <lucid/text/atlas_allocator.hpp>
#include <lucid/text/error.hpp>
#include <lucid/text/font.hpp>
#include <lucid/text/font_collection.hpp>
#include <lucid/text/font_fallback.hpp>
#include <lucid/text/font_validation.hpp>
#include <lucid/text/glyph_atlas.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/glyph_placement.hpp>
#include <lucid/text/glyph_raster.hpp>
#include <lucid/text/kerning.hpp>
#include <lucid/text/lcd_filter.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/text_hit_test.hpp>
#include <lucid/text/text_layout.hpp>
#include <lucid/text/utf8.hpp>

#include <lucid/gfx/color.hpp>
#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/image_atlas.hpp>
#include <lucid/gfx/instance.hpp>
#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/gfx/png_io.hpp>
#include <lucid/gfx/render_target.hpp>
#include <lucid/gfx/renderer.hpp>
#include <lucid/gfx/shading_model.hpp>

#include <lucid/ui/click_counter.hpp>
#include <lucid/ui/event.hpp>
#include <lucid/ui/hit_test.hpp>
#include <lucid/ui/input_router.hpp>
#include <lucid/ui/key_chord.hpp>
#include <lucid/ui/layout.hpp>
#include <lucid/ui/node_tree.hpp>
#include <lucid/ui/paint.hpp>
#include <lucid/ui/platform.hpp>
#include <lucid/ui/theme.hpp>
#include <lucid/ui/ui.hpp>

#include <lucid/widgets/button.hpp>
#include <lucid/widgets/checkbox.hpp>
#include <lucid/widgets/clickable.hpp>
#include <lucid/widgets/collapsing_section.hpp>
#include <lucid/widgets/combo_box.hpp>
#include <lucid/widgets/context.hpp>
#include <lucid/widgets/editable_text.hpp>
#include <lucid/widgets/event_script.hpp>
#include <lucid/widgets/fixed_text_box.hpp>
#include <lucid/widgets/image_view.hpp>
#include <lucid/widgets/label.hpp>
#include <lucid/widgets/labeled_control.hpp>
#include <lucid/widgets/list_view.hpp>
#include <lucid/widgets/menu_bar.hpp>
#include <lucid/widgets/panel.hpp>
#include <lucid/widgets/popup.hpp>
#include <lucid/widgets/progress_bar.hpp>
#include <lucid/widgets/radio_group.hpp>
#include <lucid/widgets/scroll_area.hpp>
#include <lucid/widgets/scrollbar.hpp>
#include <lucid/widgets/selection_highlight.hpp>
#include <lucid/widgets/separator.hpp>
#include <lucid/widgets/slider.hpp>
#include <lucid/widgets/tabs.hpp>
#include <lucid/widgets/text_area.hpp>
#include <lucid/widgets/text_edit.hpp>
#include <lucid/widgets/text_field.hpp>
#include <lucid/widgets/toggle.hpp>
#include <lucid/widgets/tooltip.hpp>
#include <lucid/widgets/tree_view.hpp>
#include <lucid/widgets/widget.hpp>
#include <lucid/widgets/window.hpp>

// The inspector's widgets: a menu bar, a scene tree on the left, tabs in
// the centre (properties using every widget, a virtualized log, a code
// view), a status bar and a floating translucent window. Everything a
// script or test needs to find is named in targets() ("props.shadows").
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "examples/inspector/inspector_options.hpp"
#include "examples/inspector/named_targets.hpp"
#include "examples/inspector/sample_content.hpp"
#include <lucid/gfx/image_atlas.hpp>
#include <lucid/widgets/context.hpp>

namespace lucid::inspector {

class InspectorUi {
public:
    // `viewport_width`: the window's logical width as it opens.
    static Result<std::unique_ptr<InspectorUi>> create(widgets::Context& ctx, ImageAtlas& images, ThemeName theme,
                                                       float viewport_width);
    ~InspectorUi();
    InspectorUi(const InspectorUi&) = delete;
    InspectorUi& operator=(const InspectorUi&) = delete;

    const NamedTargets& targets() const { return targets_; }
    ThemeName theme() const { return theme_; }
    void set_theme(ThemeName theme);   // restyles everything; the overlay theme shows the backdrop
    bool quit_requested() const { return quit_; }

private:
    struct Parts;  // the widgets, by role (inspector_ui.cpp)
    InspectorUi(widgets::Context& ctx, ImageAtlas& images);
    Status build(ThemeName theme);
    void build_menu(ui::NodeId root);
    void build_scene(ui::NodeId body);
    void build_properties(ui::NodeId page);
    void build_log(ui::NodeId page);
    void build_code(ui::NodeId page);
    void build_stats_window(ui::NodeId root);
    void expand_scene(bool expanded);
    void show_item(std::size_t index);  // the scene item the properties show
    void reset_properties();
    ui::NodeId add_box(ui::NodeId parent);  // a plain layout node

    widgets::Context& ctx_;
    ImageAtlas& images_;
    NamedTargets targets_;
    std::unique_ptr<Parts> parts_;
    Icons icons_{};
    ImageEntry backdrop_{};
    ThemeName theme_ = ThemeName::dark;
    float viewport_width_ = 0;
    bool quit_ = false;
};

}  // namespace lucid::inspector

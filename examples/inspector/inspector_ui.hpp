// The inspector's widgets over one GltfDocument: a menu bar, the file's
// node hierarchy on the left, the 3D viewport's box in the centre, the
// selected node's properties and the log in tabs on the right, a status
// bar, the floating render-stats window and the file dialog (Open, Save
// As). Everything a script or test needs to find is named in targets()
// ("props.translation.x"). The UI edits the document; what the viewport
// must redraw it reports through on_change; opening and saving, which need
// the GL and the file system, it asks of the app (on_open, on_save_as).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "examples/inspector/gltf_document.hpp"
#include "examples/inspector/icons.hpp"
#include "examples/inspector/inspector_options.hpp"
#include "examples/inspector/named_targets.hpp"
#include "examples/inspector/viewport_panel.hpp"
#include <lucid/gfx/image_atlas.hpp>
#include <lucid/gfx/renderer.hpp>
#include <lucid/widgets/context.hpp>
#include <lucid/widgets/tree_view.hpp>

namespace lucid::inspector {

// The figures the stats window shows, of the last drawn frame.
struct FrameFigures {
    std::size_t ui_instances = 0, bytes_uploaded = 0;
    int scene_draw_calls = 0;
    double frame_ms = 0;
};

class InspectorUi {
public:
    // `viewport_width`: the window's logical width as it opens.
    static Result<std::unique_ptr<InspectorUi>> create(widgets::Context& ctx, ImageAtlas& images, ThemeName theme,
                                                       float viewport_width, ViewportInput& viewport);
    ~InspectorUi();
    InspectorUi(const InspectorUi&) = delete;
    InspectorUi& operator=(const InspectorUi&) = delete;

    // The document the panels show (null: none open); rebuilds the tree.
    void show_document(GltfDocument* doc);
    void select_node(int node);  // in the tree and the properties; -1 clears
    int selected_node() const { return selected_; }
    bool wireframe() const;
    // A line in the Log tab; it keeps the newest max_log_lines (every click
    // and edit logs one: a long session's log must not grow without bound).
    void log(std::string line);
    static constexpr std::size_t max_log_lines = 1000;
    std::size_t log_line_count() const;
    const std::string& log_line(std::size_t i) const;  // 0: the oldest kept
    void set_status(std::string text);          // the status bar, and the log
    void set_figures(const FrameFigures& f);
    std::string title() const;                  // "name.glb (modified) - Lucid inspector"

    const NamedTargets& targets() const { return targets_; }
    widgets::TreeView& scene_tree();  // the node hierarchy (benchmarks scroll it)
    ui::NodeId viewport_node() const;
    ThemeName theme() const { return theme_; }
    void set_theme(ThemeName theme);
    bool quit_requested() const { return quit_; }

    std::function<void(const Change&)> on_change;          // the document changed: refresh the viewport
    std::function<void(const std::string&)> on_open;       // File > Open's path
    std::function<void(const std::string&)> on_save_as;    // File > Save As's path
    std::function<void()> on_frame_selected;               // Edit > Frame selected, F

private:
    struct Parts;  // the widgets, by role (inspector_ui.cpp)
    InspectorUi(widgets::Context& ctx, ImageAtlas& images, ViewportInput& viewport);
    Status build(ThemeName theme);
    void build_menu(ui::NodeId root);
    void build_scene(ui::NodeId body);
    void build_properties(ui::NodeId page);
    void build_log(ui::NodeId page);
    void build_stats_window(ui::NodeId root);
    void build_file_dialog(ui::NodeId root);
    void open_file_dialog(bool save);
    void complete_path(std::string_view typed);
    void refresh_properties();   // from the document, for the selected node
    void edited(Result<Change> change);
    void undo(bool redo);
    void show_thumbnail(int material);
    ui::NodeId add_box(ui::NodeId parent);  // a plain layout node

    widgets::Context& ctx_;
    ImageAtlas& images_;
    ViewportInput& viewport_;
    NamedTargets targets_;
    std::unique_ptr<Parts> parts_;
    Icons icons_{};
    GltfDocument* doc_ = nullptr;
    int selected_ = -1;
    ThemeName theme_ = ThemeName::dark;
    float viewport_width_ = 0;
    bool quit_ = false;
    bool refreshing_ = false;  // panels being filled from the document: not edits
};

}  // namespace lucid::inspector

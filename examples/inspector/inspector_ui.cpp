// [SECTION] markers: Parts, frame (menu bar, body, status bar), scene tree,
// properties, log, code, stats window, themes.
#include "examples/inspector/inspector_ui.hpp"

#include <cmath>

#include "examples/inspector/inspector_app.hpp"
#include <lucid/widgets/button.hpp>
#include <lucid/widgets/checkbox.hpp>
#include <lucid/widgets/collapsing_section.hpp>
#include <lucid/widgets/combo_box.hpp>
#include <lucid/widgets/image_view.hpp>
#include <lucid/widgets/label.hpp>
#include <lucid/widgets/list_view.hpp>
#include <lucid/widgets/menu_bar.hpp>
#include <lucid/widgets/panel.hpp>
#include <lucid/widgets/progress_bar.hpp>
#include <lucid/widgets/radio_group.hpp>
#include <lucid/widgets/scroll_area.hpp>
#include <lucid/widgets/separator.hpp>
#include <lucid/widgets/slider.hpp>
#include <lucid/widgets/tabs.hpp>
#include <lucid/widgets/text_area.hpp>
#include <lucid/widgets/text_field.hpp>
#include <lucid/widgets/toggle.hpp>
#include <lucid/widgets/tooltip.hpp>
#include <lucid/widgets/tree_view.hpp>
#include <lucid/widgets/window.hpp>

namespace lucid::inspector {

using namespace lucid::widgets;

namespace {

constexpr float icon_size = 16;        // logical units
constexpr float scene_panel_width = 250;
constexpr float label_column = 118;    // the property names left of their controls
constexpr float control_width = 230;   // sliders, fields, the combo box
// The overlay theme's painted scene, stretched over the window: made at the
// default window size, where it is drawn 1:1.
constexpr int backdrop_width = 1280, backdrop_height = 800;
constexpr std::size_t named_rows = 40; // list rows a script can click by name ("log.row.3")
constexpr std::uint8_t stats_window_alpha = 215;  // translucent in every theme

const char* const layer_names[] = {"Default", "Environment", "Characters", "Effects", "Interface"};

// The defaults Reset restores.
constexpr double default_position[3] = {2.5, 0.75, -4.2};
constexpr double default_rotation = 45, default_opacity = 0.85, default_bake = 0.62;

const char* kind_name(SceneKind kind) {
    switch (kind) {
        case SceneKind::group: return "Group";
        case SceneKind::mesh: return "Mesh";
        case SceneKind::light: return "Light";
        case SceneKind::camera: return "Camera";
    }
    return "Group";
}

}  // namespace

// [SECTION] Parts -------------------------------------------------------------

struct InspectorUi::Parts {
    MenuBar* menu = nullptr;
    ui::NodeId status_bar;
    Label* status = nullptr;
    // Scene
    TreeView* scene = nullptr;
    std::vector<SceneItem> items;
    std::vector<TreeView::ItemId> item_ids;
    // Properties
    Tabs* tabs = nullptr;
    ImageView* kind_icon = nullptr;
    Label* kind_label = nullptr;
    TextField* name = nullptr;
    TextField* tag = nullptr;
    Checkbox* visible = nullptr;
    Checkbox* shadows = nullptr;
    Toggle* baked = nullptr;
    RadioGroup* mobility = nullptr;
    ComboBox* layer = nullptr;
    Slider* position[3] = {};
    Slider* rotation = nullptr;
    Slider* opacity = nullptr;
    Slider* lod = nullptr;
    ProgressBar* bake = nullptr;
    // Log, code, stats
    ListView* log = nullptr;
    TextArea* code = nullptr;
    Window* stats = nullptr;
};

InspectorUi::InspectorUi(widgets::Context& ctx, ImageAtlas& images)
    : ctx_(ctx), images_(images), targets_(ctx.tree()), parts_(std::make_unique<Parts>()) {}

InspectorUi::~InspectorUi() = default;

Result<std::unique_ptr<InspectorUi>> InspectorUi::create(widgets::Context& ctx, ImageAtlas& images, ThemeName theme,
                                                         float viewport_width) {
    auto ui = std::unique_ptr<InspectorUi>(new InspectorUi(ctx, images));
    ui->viewport_width_ = viewport_width;
    if (auto ok = ui->build(theme); !ok) return ok.error();
    return ui;
}

ui::NodeId InspectorUi::add_box(ui::NodeId parent) {
    auto node = ctx_.tree().create();
    if (!node) return {};
    (void)ctx_.tree().append_child(parent, *node);
    return *node;
}

// [SECTION] frame: menu bar, body, status bar -----------------------------------

Status InspectorUi::build(ThemeName theme) {
    ui::NodeTree& t = ctx_.tree();
    const ui::Theme& th = ctx_.theme();
    Parts& p = *parts_;

    const int icon_px = static_cast<int>(std::ceil(icon_size * std::max(1.0f, ctx_.content_scale())));
    auto icons = make_icons(images_, icon_px);
    if (!icons) return icons.error();
    icons_ = *icons;

    const ui::NodeId root = ctx_.root();
    (void)t.set_direction(root, ui::Direction::column);
    (void)t.set_cross_align(root, ui::CrossAlign::stretch);

    build_menu(root);

    const ui::NodeId body = add_box(root);
    (void)t.set_grow(body, 1);
    (void)t.set_gap(body, th.gap);
    (void)t.set_padding(body, ui::Edges::all(th.gap));
    (void)t.set_cross_align(body, ui::CrossAlign::stretch);
    build_scene(body);

    // The tabs sit on a panel too, so that over the overlay theme's scene
    // they have the same translucent ground as the scene tree.
    auto& centre = ctx_.make<Panel>(body);
    (void)t.set_grow(centre.node(), 1);
    (void)t.set_cross_align(centre.node(), ui::CrossAlign::stretch);
    p.tabs = &ctx_.make<Tabs>(centre.content());
    (void)t.set_grow(p.tabs->node(), 1);
    build_properties(p.tabs->add_tab("Properties"));
    build_log(p.tabs->add_tab("Log"));
    build_code(p.tabs->add_tab("Code"));
    (void)p.tabs->select(0);
    const char* const tab_names[] = {"tabs.properties", "tabs.log", "tabs.code"};
    for (std::size_t i = 0; i < 3; ++i) targets_.add(tab_names[i], p.tabs->tab_node(i));

    p.status_bar = add_box(root);
    (void)t.set_padding(p.status_bar, {th.padding * 2, th.padding * 0.75f, th.padding * 2, th.padding * 0.75f});
    (void)t.set_gap(p.status_bar, th.gap * 3);
    p.status = &ctx_.make<Label>(p.status_bar, "Ready", ui::FontRoleName::small, ui::ColorRole::text_muted);
    ctx_.make<Label>(p.status_bar, std::to_string(sample_log_lines) + " log lines", ui::FontRoleName::small,
                     ui::ColorRole::text_muted);
    ctx_.make<Label>(p.status_bar, "One draw call per frame; nothing is drawn while nothing changes",
                     ui::FontRoleName::small, ui::ColorRole::text_muted);
    targets_.add("status", p.status_bar);
    targets_.add("status.text", p.status->node());

    build_stats_window(root);

    // The first scene item is what the properties show.
    (void)p.scene->select(p.item_ids[6]);
    (void)p.scene->list().set_scroll(0);  // the selection is on the first screen: show the tree from its top
    show_item(6);
    set_theme(theme);
    return Ok{};
}

void InspectorUi::build_menu(ui::NodeId root) {
    Parts& p = *parts_;
    p.menu = &ctx_.make<MenuBar>(root);
    const std::size_t file = p.menu->add_menu("File");
    // The labels are bound as shortcuts too (MenuBar::add_item).
    (void)p.menu->add_item(file, "Reset properties", "Ctrl+R", [this] { reset_properties(); });
    (void)p.menu->add_separator(file);
    (void)p.menu->add_item(file, "Quit", "Ctrl+Q", [this] { quit_ = true; });
    const std::size_t edit = p.menu->add_menu("Edit");
    (void)p.menu->add_item(edit, "Copy selected log line", "", [this] {
        if (const auto row = parts_->log->selected()) ctx_.platform().set_clipboard_text(log_line(*row));
    });
    (void)p.menu->add_item(edit, "Expand scene", "", [this] { expand_scene(true); });
    (void)p.menu->add_item(edit, "Collapse scene", "", [this] { expand_scene(false); });
    const std::size_t view = p.menu->add_menu("View");
    (void)p.menu->add_item(view, "Light theme", "", [this] { set_theme(ThemeName::light); });
    (void)p.menu->add_item(view, "Dark theme", "", [this] { set_theme(ThemeName::dark); });
    (void)p.menu->add_item(view, "Overlay theme", "", [this] { set_theme(ThemeName::overlay); });
    (void)p.menu->add_separator(view);
    (void)p.menu->add_item(view, "Show stats window", "", [this] { parts_->stats->show(); });
    const std::size_t help = p.menu->add_menu("Help");
    (void)p.menu->add_item(help, "About Lucid", "", [this] {
        parts_->status->set_text("Lucid: a retained UI toolkit for OpenGL 4.5 with subpixel text");
    });

    const char* const menus[] = {"menu.file", "menu.edit", "menu.view", "menu.help"};
    for (std::size_t m = 0; m < 4; ++m) targets_.add(menus[m], p.menu->title_node(m));
    targets_.add("menu.file.reset", p.menu->item_node(file, 0));
    targets_.add("menu.file.quit", p.menu->item_node(file, 2));
    targets_.add("menu.view.light", p.menu->item_node(view, 0));
    targets_.add("menu.view.dark", p.menu->item_node(view, 1));
    targets_.add("menu.view.overlay", p.menu->item_node(view, 2));
    targets_.add("menu.view.stats", p.menu->item_node(view, 4));
    targets_.add("menu.view.popup", p.menu->popup_node(view));
}

// [SECTION] scene tree ---------------------------------------------------------

void InspectorUi::build_scene(ui::NodeId body) {
    ui::NodeTree& t = ctx_.tree();
    Parts& p = *parts_;
    auto& panel = ctx_.make<Panel>(body);
    (void)t.set_width(panel.node(), ui::Size::px(scene_panel_width));
    (void)t.set_cross_align(panel.node(), ui::CrossAlign::stretch);
    ctx_.make<Label>(panel.content(), "Scene", ui::FontRoleName::heading);
    p.scene = &ctx_.make<TreeView>(panel.content());
    (void)t.set_grow(p.scene->node(), 1);

    p.items = sample_scene();
    std::vector<TreeView::ItemId> parents;  // by depth
    for (const SceneItem& item : p.items) {
        parents.resize(static_cast<std::size_t>(item.depth));
        const TreeView::ItemId parent = parents.empty() ? TreeView::no_item : parents.back();
        auto id = p.scene->add_item(parent, item.name);
        p.item_ids.push_back(id ? *id : TreeView::no_item);
        parents.push_back(p.item_ids.back());
    }
    expand_scene(true);
    p.scene->on_select = [this](TreeView::ItemId id) {
        const Parts& q = *parts_;
        for (std::size_t i = 0; i < q.item_ids.size(); ++i) {
            if (q.item_ids[i] == id) show_item(i);
        }
    };
    targets_.add("scene", p.scene->node());
    ListView& list = p.scene->list();
    for (std::size_t k = 0; k < named_rows; ++k) {
        targets_.add("scene.row." + std::to_string(k), [&list, k] { return k < list.slot_count() ? list.slot_node(k) : ui::NodeId{}; });
    }
}

void InspectorUi::expand_scene(bool expanded) {
    Parts& p = *parts_;
    for (std::size_t i = 0; i < p.items.size(); ++i) {
        // Top-level groups stay open: collapsing shows the first level.
        const bool has_children = i + 1 < p.items.size() && p.items[i + 1].depth > p.items[i].depth;
        if (has_children) (void)p.scene->set_expanded(p.item_ids[i], expanded || p.items[i].depth == 0);
    }
}

void InspectorUi::show_item(std::size_t index) {
    Parts& p = *parts_;
    const SceneItem& item = p.items[index];
    (void)p.kind_icon->set_image(icons_.by_kind[static_cast<int>(item.kind)]);
    p.kind_label->set_text(kind_name(item.kind));
    (void)p.name->set_text(item.name);
    p.status->set_text("Selected: " + item.name);
}

// [SECTION] properties --------------------------------------------------------

void InspectorUi::build_properties(ui::NodeId page) {
    ui::NodeTree& t = ctx_.tree();
    const ui::Theme& th = ctx_.theme();
    Parts& p = *parts_;
    auto& scroll = ctx_.make<ScrollArea>(page, ScrollAxes::vertical);
    (void)t.set_grow(scroll.node(), 1);
    const ui::NodeId content = scroll.content();
    (void)t.set_gap(content, th.gap);
    (void)t.set_padding(content, {0, 0, th.padding * 2, th.padding});
    targets_.add("props", scroll.node());

    // A row: the property's name in a fixed column, then its control(s).
    auto field = [&](ui::NodeId parent, std::string_view name) {
        const ui::NodeId row = add_box(parent);
        (void)t.set_gap(row, th.gap);
        (void)t.set_cross_align(row, ui::CrossAlign::center);
        auto& label = ctx_.make<Label>(row, name, ui::FontRoleName::body, ui::ColorRole::text_muted);
        (void)t.set_width(label.node(), ui::Size::px(label_column));
        return row;
    };
    auto tip = [&](ui::NodeId target, std::string_view text, const char* name) {
        auto& tooltip = ctx_.make<Tooltip>(text);
        (void)tooltip.attach(target);
        targets_.add(name, tooltip.node());
    };
    auto slider = [&](ui::NodeId parent, std::string_view name, const std::string& target, double min, double max,
                      double step, double value, int decimals) {
        auto& s = ctx_.make<Slider>(field(parent, name));
        (void)s.set_range(min, max);
        (void)s.set_step(step);
        (void)s.set_value(value);
        (void)s.set_length(control_width);
        (void)s.set_value_label(true, decimals);
        targets_.add(target, s.node());
        targets_.add(target + ".track", s.track_node());
        targets_.add(target + ".thumb", s.thumb_node());
        return &s;
    };

    // Object
    auto& object = ctx_.make<CollapsingSection>(content, "Object");
    targets_.add("props.section.object", object.header());
    const ui::NodeId o = object.body();
    {
        const ui::NodeId row = field(o, "Kind");
        p.kind_icon = &ctx_.make<ImageView>(row, icons_.by_kind[0]);
        (void)p.kind_icon->set_size(icon_size, icon_size);
        p.kind_label = &ctx_.make<Label>(row, "Group");
        targets_.add("props.kind_icon", p.kind_icon->node());
        tip(p.kind_icon->node(), "The kind of object: group, mesh, light or camera", "props.kind_icon.tooltip");
    }
    p.name = &ctx_.make<TextField>(field(o, "Name"));
    (void)p.name->set_width(ui::Size::px(control_width));
    p.name->set_validator([](std::string_view proposed) -> Status {
        if (proposed.empty()) return make_error(ErrorCode::invalid_argument, "a name cannot be empty");
        if (proposed.find('/') != std::string_view::npos) {
            return make_error(ErrorCode::invalid_argument, "a name cannot contain '/' (it separates paths)");
        }
        return Ok{};
    });
    p.name->on_reject = [this](const Error& why) { parts_->status->set_text("Name refused: " + why.message); };
    p.name->on_change = [this](std::string_view text) { parts_->status->set_text("Renamed to " + std::string(text)); };
    targets_.add("props.name", p.name->node());
    tip(p.name->node(), "Names must be unique within their group", "props.name.tooltip");
    p.tag = &ctx_.make<TextField>(field(o, "Tag"), "", "Add a tag...");
    (void)p.tag->set_width(ui::Size::px(control_width));
    targets_.add("props.tag", p.tag->node());
    p.visible = &ctx_.make<Checkbox>(field(o, "Visibility"), "Visible", true);
    targets_.add("props.visible", p.visible->node());
    targets_.add("props.visible.box", p.visible->box_node());
    p.shadows = &ctx_.make<Checkbox>(field(o, "Shadows"), "Cast shadows");
    targets_.add("props.shadows", p.shadows->node());
    targets_.add("props.shadows.box", p.shadows->box_node());
    p.baked = &ctx_.make<Toggle>(field(o, "Lightmaps"), "Baked");
    targets_.add("props.baked", p.baked->node());
    targets_.add("props.baked.track", p.baked->track_node());
    p.mobility = &ctx_.make<RadioGroup>(field(o, "Mobility"), std::vector<std::string>{"Static", "Stationary", "Movable"});
    p.mobility->set_direction(ui::Direction::row);
    (void)p.mobility->set_selected(2);
    for (std::size_t i = 0; i < p.mobility->option_count(); ++i) {
        targets_.add("props.mobility." + std::to_string(i), p.mobility->option(i).node());
        targets_.add("props.mobility." + std::to_string(i) + ".ring", p.mobility->option(i).ring_node());
    }
    p.layer = &ctx_.make<ComboBox>(field(o, "Layer"), std::vector<std::string>(std::begin(layer_names), std::end(layer_names)));
    (void)t.set_width(p.layer->node(), ui::Size::px(control_width));
    (void)p.layer->select(0);
    targets_.add("props.layer", p.layer->node());
    targets_.add("props.layer.text", p.layer->text_node());
    targets_.add("props.layer.popup", p.layer->popup_node());
    ListView& layer_list = p.layer->list();
    for (std::size_t k = 0; k < std::size(layer_names); ++k) {
        targets_.add("props.layer.item." + std::to_string(k),
                     [&layer_list, k] { return k < layer_list.slot_count() ? layer_list.slot_node(k) : ui::NodeId{}; });
    }

    ctx_.make<Separator>(content);

    // Transform
    auto& transform = ctx_.make<CollapsingSection>(content, "Transform");
    targets_.add("props.section.transform", transform.header());
    const char* const axes[] = {"Position X", "Position Y", "Position Z"};
    for (int i = 0; i < 3; ++i) {
        p.position[i] = slider(transform.body(), axes[i], "props.position_" + std::string(1, char('x' + i)), -10, 10, 0,
                               default_position[i], 2);
    }
    p.rotation = slider(transform.body(), "Rotation", "props.rotation", 0, 359, 1, default_rotation, 0);

    ctx_.make<Separator>(content);

    // Rendering
    auto& rendering = ctx_.make<CollapsingSection>(content, "Rendering");
    targets_.add("props.section.rendering", rendering.header());
    const ui::NodeId r = rendering.body();
    p.opacity = slider(r, "Opacity", "props.opacity", 0, 1, 0, default_opacity, 2);
    p.lod = slider(r, "LOD bias", "props.lod", -2, 2, 1, 0, 0);
    p.bake = &ctx_.make<ProgressBar>(field(r, "Lightmap"), default_bake);
    p.bake->set_label(true);
    (void)p.bake->set_length(control_width);
    targets_.add("props.bake", p.bake->node());
    targets_.add("props.bake.fill", p.bake->fill_node());
    const ui::NodeId buttons = field(r, "");
    auto& bake = ctx_.make<Button>(buttons, "Bake lighting", true);
    auto& reset = ctx_.make<Button>(buttons, "Reset");
    bake.on_click = [this] {
        (void)parts_->bake->set_value(1.0);
        parts_->status->set_text("Lightmaps baked");
    };
    reset.on_click = [this] { reset_properties(); };
    targets_.add("props.bake_button", bake.node());
    targets_.add("props.reset_button", reset.node());
    tip(bake.node(), "Renders the lightmaps of every static object again", "props.bake_button.tooltip");
    tip(reset.node(), "Restores the values the object was loaded with", "props.reset_button.tooltip");
}

void InspectorUi::reset_properties() {
    Parts& p = *parts_;
    for (int i = 0; i < 3; ++i) (void)p.position[i]->set_value(default_position[i]);
    (void)p.rotation->set_value(default_rotation);
    (void)p.opacity->set_value(default_opacity);
    (void)p.lod->set_value(0);
    (void)p.bake->set_value(default_bake);
    p.visible->set_checked(true);
    p.shadows->set_checked(false);
    p.baked->set_on(false);
    (void)p.mobility->set_selected(2);
    (void)p.layer->select(0);
    (void)p.tag->set_text("");
    p.status->set_text("Properties reset");
}

// [SECTION] log ------------------------------------------------------------------

void InspectorUi::build_log(ui::NodeId page) {
    ui::NodeTree& t = ctx_.tree();
    Parts& p = *parts_;
    p.log = &ctx_.make<ListView>(page, ListModel{[] { return sample_log_lines; },
                                                 [](std::size_t i, ListRow& row) { row.text = log_line(i); }});
    (void)t.set_grow(p.log->node(), 1);
    (void)p.log->set_row_height(ctx_.theme().control_height - 4);
    p.log->refresh();
    p.log->on_select = [this](std::size_t row) {
        parts_->status->set_text("Log line " + std::to_string(row + 1) + " of " + std::to_string(sample_log_lines));
    };
    targets_.add("log", p.log->node());
    ListView& list = *p.log;
    for (std::size_t k = 0; k < named_rows; ++k) {
        targets_.add("log.row." + std::to_string(k), [&list, k] { return k < list.slot_count() ? list.slot_node(k) : ui::NodeId{}; });
    }
}

// [SECTION] code -------------------------------------------------------------------

void InspectorUi::build_code(ui::NodeId page) {
    Parts& p = *parts_;
    p.code = &ctx_.make<TextArea>(page, sample_code());
    p.code->set_font(ui::FontRoleName::code);
    (void)p.code->set_size(ui::Size::percent(100), ui::Size::percent(100));
    targets_.add("code", p.code->node());
}

// [SECTION] stats window -------------------------------------------------------------

void InspectorUi::build_stats_window(ui::NodeId root) {
    ui::NodeTree& t = ctx_.tree();
    Parts& p = *parts_;
    const float width = 300, height = 204;
    // Near the top-right corner of the window as it opens; it stays where it
    // is put when the window resizes, as floating windows do.
    const float x = std::max(0.0f, viewport_width_ - width - 24);
    p.stats = &ctx_.make<Window>(root, "Render stats", x, 96, width, height);
    const ui::NodeId c = p.stats->content();
    ctx_.make<Label>(c, "The whole window is one instance buffer and one draw call; an idle frame draws nothing.",
                     ui::FontRoleName::small, ui::ColorRole::text_muted);
    auto& wire = ctx_.make<Toggle>(c, "Wireframe overlay");
    targets_.add("stats.wireframe", wire.node());
    const ui::NodeId exposure = add_box(c);
    (void)t.set_gap(exposure, ctx_.theme().gap);
    (void)t.set_cross_align(exposure, ui::CrossAlign::center);
    ctx_.make<Label>(exposure, "Exposure");
    auto& s = ctx_.make<Slider>(exposure);
    (void)s.set_range(-3, 3);
    (void)s.set_value(0.5);
    (void)s.set_length(140);
    (void)s.set_value_label(true, 1);
    targets_.add("stats.exposure", s.node());
    ctx_.make<Label>(c, "GPU budget", ui::FontRoleName::small, ui::ColorRole::text_muted);
    auto& budget = ctx_.make<ProgressBar>(c, 0.34);
    budget.set_label(true);
    (void)budget.set_length(200);
    targets_.add("stats", p.stats->node());
    targets_.add("stats.title", p.stats->title_bar());
    targets_.add("stats.close", p.stats->close_button());
    targets_.add("stats.grip", p.stats->resize_grip());
}

// [SECTION] themes --------------------------------------------------------------------

void InspectorUi::set_theme(ThemeName theme) {
    theme_ = theme;
    ctx_.set_theme(theme_for(theme));
    ui::NodeTree& t = ctx_.tree();
    const ui::Theme& th = ctx_.theme();
    // The root paints the window colour; the overlay theme's is transparent,
    // so a painted scene stands in for the game frame it would sit over.
    const ui::NodeId root = ctx_.root();
    (void)t.set_fill(root, th.color(ui::ColorRole::window));
    if (theme == ThemeName::overlay && backdrop_.rect.width == 0) {
        // Made the first time it is needed: 4 MB the other themes never upload.
        if (auto backdrop = make_backdrop(images_, backdrop_width, backdrop_height)) backdrop_ = *backdrop;
    }
    const bool show_backdrop = theme == ThemeName::overlay && backdrop_.rect.width > 0;
    (void)t.set_image(root, show_backdrop ? &backdrop_ : nullptr);
    parts_->kind_icon->set_tint(th.color(ui::ColorRole::text));  // white icons, in the text's colour
    (void)t.set_fill(parts_->status_bar, th.color(ui::ColorRole::title_bar));
    // The floating window is translucent in every theme (an overlay's look).
    for (ui::ColorRole role : {ui::ColorRole::panel, ui::ColorRole::title_bar}) {
        Rgba8 c = th.color(role);
        c.a = std::min(c.a, stats_window_alpha);
        parts_->stats->override_color(role, c);
    }
}

}  // namespace lucid::inspector

// [SECTION] markers: Parts, frame (menu bar, body, status bar), scene tree,
// properties, edits, log, stats window, file dialog, themes.
#include "examples/inspector/inspector_ui.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>

#include "examples/inspector/inspector_app.hpp"
#include "examples/scene_host/node_walk.hpp"
#include <lucid/widgets/button.hpp>
#include <lucid/widgets/collapsing_section.hpp>
#include <lucid/widgets/image_view.hpp>
#include <lucid/widgets/label.hpp>
#include <lucid/widgets/list_view.hpp>
#include <lucid/widgets/menu_bar.hpp>
#include <lucid/widgets/panel.hpp>
#include <lucid/widgets/scroll_area.hpp>
#include <lucid/widgets/separator.hpp>
#include <lucid/widgets/slider.hpp>
#include <lucid/widgets/tabs.hpp>
#include <lucid/widgets/text_field.hpp>
#include <lucid/widgets/toggle.hpp>
#include <lucid/widgets/tree_view.hpp>
#include <lucid/widgets/window.hpp>

namespace lucid::inspector {

using namespace lucid::widgets;

namespace {

constexpr float icon_size = 16;        // logical units
constexpr float scene_panel_width = 260;
constexpr float side_panel_width = 380;
constexpr float label_column = 92;     // the property names left of their controls
constexpr float field_width = 96;      // a number's text field
constexpr float slider_length = 150;
constexpr float thumbnail_size = 64;   // logical units; the atlas copy is at most 128 px
constexpr std::size_t named_rows = 40; // list rows a script can click by name ("scene.row.3")
constexpr std::size_t expand_all_below = 5000;  // larger files open with their roots expanded only
constexpr std::uint8_t stats_window_alpha = 215;
constexpr double pi = 3.14159265358979323846;

// The tree's kind marks, in front of each name (the rows show text).
const char* kind_mark(NodeKind kind) {
    switch (kind) {
        case NodeKind::mesh: return "\u25A3 ";    // a filled square in a square
        case NodeKind::camera: return "\u25C9 ";  // a fisheye
        case NodeKind::empty: break;
    }
    return "\u25CB ";  // a circle
}
const char* kind_name(NodeKind kind) {
    switch (kind) {
        case NodeKind::mesh: return "Mesh";
        case NodeKind::camera: return "Camera";
        case NodeKind::empty: break;
    }
    return "Empty";
}
int icon_of(NodeKind kind) { return kind == NodeKind::mesh ? 1 : kind == NodeKind::camera ? 3 : 0; }

std::optional<double> to_double(std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc{} || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", std::abs(v) < 5e-7 ? 0.0 : v);
    return buf;
}

// 1234567 -> "1,234,567". Built forwards: inserting commas into the digits
// made GCC 12 warn of an overlapping memcpy (-Wrestrict) that cannot happen.
std::string count(std::size_t n) {
    const std::string digits = std::to_string(n);
    std::string s;
    s.reserve(digits.size() + digits.size() / 3);
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) s += ',';
        s += digits[i];
    }
    return s;
}

// Euler angles (degrees, X then Y then Z) <-> the file's quaternion.
glm::dvec3 euler_degrees(const glm::dquat& q) { return glm::degrees(glm::eulerAngles(q)); }
glm::dquat from_euler_degrees(const glm::dvec3& d) { return glm::dquat(glm::radians(d)); }

// A field shows the document's value, committed: its own undo history goes
// (set_text keeps it when the text is the same), so that Ctrl+Z in it is the
// document's Undo until something is typed again.
void show_committed(TextField& field, const std::string& text) {
    if (field.text() == text) (void)field.set_text(text + " ");
    (void)field.set_text(text);
}

}  // namespace

// [SECTION] Parts -------------------------------------------------------------

// A number edited with a field and a slider side by side.
struct NumberRow {
    TextField* field = nullptr;
    Slider* slider = nullptr;
};

struct InspectorUi::Parts {
    MenuBar* menu = nullptr;
    ui::NodeId status_bar, body;
    Label* status = nullptr;
    Label* document = nullptr;
    // Scene
    TreeView* scene = nullptr;
    std::vector<TreeView::ItemId> item_of_node;
    std::vector<int> node_of_item;
    ViewportPanel* viewport = nullptr;
    // Properties
    Tabs* tabs = nullptr;
    ui::NodeId props_content;
    ImageView* kind_icon = nullptr;
    Label* kind_label = nullptr;
    Label* index_label = nullptr;
    TextField* name = nullptr;
    NumberRow translation[3], rotation[3], scale[3], color[4];
    Label* mesh = nullptr;
    Label* mesh_counts = nullptr;
    Label* material = nullptr;
    TextField* material_name = nullptr;
    ImageView* thumbnail = nullptr;
    std::vector<ImageEntry> thumbnails;  // per file image, made when first shown
    // Log, stats, file dialog
    ListView* log = nullptr;
    std::deque<std::string> log_lines;  // the newest max_log_lines
    Window* stats = nullptr;
    Toggle* wireframe = nullptr;
    Label* figures[4] = {};
    Window* dialog = nullptr;
    TextField* path = nullptr;
    ListView* completions = nullptr;
    std::vector<std::string> completion_list;
    bool dialog_saves = false;
};

InspectorUi::InspectorUi(widgets::Context& ctx, ImageAtlas& images, ViewportInput& viewport)
    : ctx_(ctx), images_(images), viewport_(viewport), targets_(ctx.tree()), parts_(std::make_unique<Parts>()) {}

InspectorUi::~InspectorUi() = default;

Result<std::unique_ptr<InspectorUi>> InspectorUi::create(widgets::Context& ctx, ImageAtlas& images, ThemeName theme,
                                                         float viewport_width, ViewportInput& viewport) {
    auto ui = std::unique_ptr<InspectorUi>(new InspectorUi(ctx, images, viewport));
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

ui::NodeId InspectorUi::viewport_node() const { return parts_->viewport->node(); }

bool InspectorUi::wireframe() const { return parts_->wireframe->on(); }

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

    p.body = add_box(root);
    (void)t.set_grow(p.body, 1);
    (void)t.set_gap(p.body, th.gap);
    (void)t.set_padding(p.body, ui::Edges::all(th.gap));
    (void)t.set_cross_align(p.body, ui::CrossAlign::stretch);
    build_scene(p.body);

    // The viewport: a transparent box the scene is drawn into.
    p.viewport = &ctx_.make<ViewportPanel>(p.body, viewport_);
    (void)t.set_grow(p.viewport->node(), 1);
    p.viewport->on_frame_selected = [this] {
        if (on_frame_selected) on_frame_selected();
    };
    targets_.add("scene_view", p.viewport->node());

    auto& side = ctx_.make<Panel>(p.body);
    (void)t.set_width(side.node(), ui::Size::px(side_panel_width));
    (void)t.set_cross_align(side.node(), ui::CrossAlign::stretch);
    p.tabs = &ctx_.make<Tabs>(side.content());
    (void)t.set_grow(p.tabs->node(), 1);
    build_properties(p.tabs->add_tab("Properties"));
    build_log(p.tabs->add_tab("Log"));
    (void)p.tabs->select(0);
    targets_.add("tabs.properties", p.tabs->tab_node(0));
    targets_.add("tabs.log", p.tabs->tab_node(1));

    p.status_bar = add_box(root);
    (void)t.set_padding(p.status_bar, {th.padding * 2, th.padding * 0.75f, th.padding * 2, th.padding * 0.75f});
    (void)t.set_gap(p.status_bar, th.gap * 3);
    p.document = &ctx_.make<Label>(p.status_bar, "No file", ui::FontRoleName::small, ui::ColorRole::text);
    p.status = &ctx_.make<Label>(p.status_bar, "Ready", ui::FontRoleName::small, ui::ColorRole::text_muted);
    targets_.add("status", p.status_bar);
    targets_.add("status.text", p.status->node());
    targets_.add("status.document", p.document->node());

    build_stats_window(root);
    build_file_dialog(root);
    set_theme(theme);
    return Ok{};
}

void InspectorUi::build_menu(ui::NodeId root) {
    Parts& p = *parts_;
    p.menu = &ctx_.make<MenuBar>(root);
    const std::size_t file = p.menu->add_menu("File");
    // The labels are bound as shortcuts too (MenuBar::add_item).
    (void)p.menu->add_item(file, "Open...", "Ctrl+O", [this] { open_file_dialog(false); });
    (void)p.menu->add_item(file, "Save As...", "Ctrl+Shift+S", [this] { open_file_dialog(true); });
    (void)p.menu->add_separator(file);
    (void)p.menu->add_item(file, "Quit", "Ctrl+Q", [this] { quit_ = true; });
    const std::size_t edit = p.menu->add_menu("Edit");
    (void)p.menu->add_item(edit, "Undo", "Ctrl+Z", [this] { undo(false); });
    (void)p.menu->add_item(edit, "Redo", "Ctrl+Shift+Z", [this] { undo(true); });
    (void)p.menu->add_separator(edit);
    (void)p.menu->add_item(edit, "Frame selected", "F", [this] {
        if (on_frame_selected) on_frame_selected();
    });
    // Ctrl+Y redoes too, without a second menu entry.
    (void)ctx_.input().add_shortcut(ui::Key::y, ui::mod_control, [this] { undo(true); });
    const std::size_t view = p.menu->add_menu("View");
    (void)p.menu->add_item(view, "Light theme", "", [this] { set_theme(ThemeName::light); });
    (void)p.menu->add_item(view, "Dark theme", "", [this] { set_theme(ThemeName::dark); });
    (void)p.menu->add_separator(view);
    (void)p.menu->add_item(view, "Show stats window", "", [this] { parts_->stats->show(); });
    const std::size_t help = p.menu->add_menu("Help");
    (void)p.menu->add_item(help, "About Lucid", "", [this] {
        set_status("Lucid: a retained UI toolkit for OpenGL 4.5 with subpixel text");
    });

    const char* const menus[] = {"menu.file", "menu.edit", "menu.view", "menu.help"};
    for (std::size_t m = 0; m < 4; ++m) targets_.add(menus[m], p.menu->title_node(m));
    targets_.add("menu.file.open", p.menu->item_node(file, 0));
    targets_.add("menu.file.save_as", p.menu->item_node(file, 1));
    targets_.add("menu.file.quit", p.menu->item_node(file, 3));
    targets_.add("menu.edit.undo", p.menu->item_node(edit, 0));
    targets_.add("menu.edit.redo", p.menu->item_node(edit, 1));
    targets_.add("menu.edit.frame", p.menu->item_node(edit, 3));
    targets_.add("menu.view.light", p.menu->item_node(view, 0));
    targets_.add("menu.view.dark", p.menu->item_node(view, 1));
    targets_.add("menu.view.stats", p.menu->item_node(view, 3));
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
    p.scene->on_select = [this](TreeView::ItemId id) {
        if (id < parts_->node_of_item.size()) select_node(parts_->node_of_item[id]);
    };
    targets_.add("scene", p.scene->node());
    ListView& list = p.scene->list();
    for (std::size_t k = 0; k < named_rows; ++k) {
        targets_.add("scene.row." + std::to_string(k), [&list, k] { return k < list.slot_count() ? list.slot_node(k) : ui::NodeId{}; });
    }
}

TreeView& InspectorUi::scene_tree() { return *parts_->scene; }

void InspectorUi::show_document(GltfDocument* doc) {
    Parts& p = *parts_;
    doc_ = doc;
    selected_ = -1;
    p.scene->clear();
    p.item_of_node.clear();
    p.node_of_item.clear();
    // The new file's thumbnails take the old ones' space: a session that
    // reopens files would otherwise grow the image atlas to its largest
    // size and then show no thumbnails (found by the soak run).
    for (const ImageEntry& thumbnail : p.thumbnails) {
        if (thumbnail.rect.width > 0) (void)images_.remove(thumbnail);
    }
    p.thumbnails.clear();
    if (!doc_) {
        refresh_properties();
        return;
    }
    const std::size_t n = doc_->node_count();
    p.item_of_node.assign(n, TreeView::no_item);
    p.node_of_item.reserve(n);
    // Parents before children (the tree's items are added collapsed: linear).
    std::vector<std::pair<int, TreeView::ItemId>> stack;
    for (auto it = doc_->roots().rbegin(); it != doc_->roots().rend(); ++it) stack.push_back({*it, TreeView::no_item});
    std::vector<TreeView::ItemId> order;
    while (!stack.empty()) {
        const auto [node, parent] = stack.back();
        stack.pop_back();
        if (node < 0 || static_cast<std::size_t>(node) >= n || p.item_of_node[static_cast<std::size_t>(node)] != TreeView::no_item)
            continue;
        auto id = p.scene->add_item(parent, kind_mark(doc_->kind_of(node)) + doc_->display_name(node));
        if (!id) continue;
        p.item_of_node[static_cast<std::size_t>(node)] = *id;
        p.node_of_item.push_back(node);
        order.push_back(*id);
        const auto& children = doc_->children_of(node);
        for (auto c = children.rbegin(); c != children.rend(); ++c) stack.push_back({*c, *id});
    }
    // Expanded children first, while their ancestors are still collapsed:
    // each expansion then re-lists only the few visible rows.
    const bool all = n <= expand_all_below;
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        if (all || p.scene->parent_of(*it) == TreeView::no_item) (void)p.scene->set_expanded(*it, true);
    }
    (void)p.scene->list().set_scroll(0);
    std::string counts = count(n) + " nodes, " + count(doc_->model().meshes.size()) + " meshes, " +
                         count(doc_->model().materials.size()) + " materials";
    log("Opened " + doc_->path() + ": " + counts);
    for (const std::string& w : doc_->warnings()) log("Warning: " + w);
    set_status("Opened " + std::filesystem::path(doc_->path()).filename().string() + " (" + counts + ")");
    refresh_properties();
}

void InspectorUi::select_node(int node) {
    Parts& p = *parts_;
    if (!doc_ || node < 0 || static_cast<std::size_t>(node) >= doc_->node_count()) node = -1;
    if (doc_) doc_->seal();
    selected_ = node;
    if (node >= 0 && p.item_of_node[static_cast<std::size_t>(node)] != TreeView::no_item &&
        p.scene->selected() != p.item_of_node[static_cast<std::size_t>(node)])
        (void)p.scene->select(p.item_of_node[static_cast<std::size_t>(node)]);
    viewport_.changed = true;  // the highlight moves
    refresh_properties();
    if (node >= 0) set_status("Selected: " + scene::node_label(doc_->model(), node));
}

// [SECTION] properties --------------------------------------------------------

void InspectorUi::build_properties(ui::NodeId page) {
    ui::NodeTree& t = ctx_.tree();
    const ui::Theme& th = ctx_.theme();
    Parts& p = *parts_;
    auto& scroll = ctx_.make<ScrollArea>(page, ScrollAxes::vertical);
    (void)t.set_grow(scroll.node(), 1);
    const ui::NodeId content = scroll.content();
    p.props_content = content;
    (void)t.set_gap(content, th.gap);
    (void)t.set_padding(content, {0, 0, th.padding * 2, th.padding});
    targets_.add("props", scroll.node());

    auto field = [&](ui::NodeId parent, std::string_view name) {
        const ui::NodeId row = add_box(parent);
        (void)t.set_gap(row, th.gap);
        (void)t.set_cross_align(row, ui::CrossAlign::center);
        auto& label = ctx_.make<Label>(row, name, ui::FontRoleName::body, ui::ColorRole::text_muted);
        (void)t.set_width(label.node(), ui::Size::px(label_column));
        return row;
    };
    auto number_row = [&](ui::NodeId parent, std::string_view name, const std::string& target,
                          std::function<void(int, double)> apply, int component) {
        const ui::NodeId row = field(parent, name);
        NumberRow r;
        r.field = &ctx_.make<TextField>(row);
        (void)r.field->set_width(ui::Size::px(field_width));
        r.slider = &ctx_.make<Slider>(row);
        (void)r.slider->set_length(slider_length);
        r.field->on_submit = [this, apply, component](std::string_view text) {
            if (refreshing_) return;
            if (const auto v = to_double(text)) apply(component, *v);
            else set_status("Not a number: '" + std::string(text) + "'");
        };
        r.slider->on_change = [this, apply, component](double v) {
            if (!refreshing_) apply(component, v);
        };
        targets_.add(target, r.field->node());
        targets_.add(target + ".slider", r.slider->node());
        targets_.add(target + ".track", r.slider->track_node());
        targets_.add(target + ".thumb", r.slider->thumb_node());
        return r;
    };

    // Node
    auto& object = ctx_.make<CollapsingSection>(content, "Node");
    const ui::NodeId o = object.body();
    {
        const ui::NodeId row = field(o, "Kind");
        p.kind_icon = &ctx_.make<ImageView>(row, icons_.by_kind[0]);
        (void)p.kind_icon->set_size(icon_size, icon_size);
        p.kind_label = &ctx_.make<Label>(row, "-");
        p.index_label = &ctx_.make<Label>(row, "", ui::FontRoleName::small, ui::ColorRole::text_muted);
        targets_.add("props.kind", p.kind_label->node());
        targets_.add("props.index", p.index_label->node());
    }
    p.name = &ctx_.make<TextField>(field(o, "Name"));
    (void)p.name->set_width(ui::Size::px(field_width + slider_length + th.gap));
    p.name->on_submit = [this](std::string_view text) {
        if (!refreshing_ && doc_ && selected_ >= 0) edited(doc_->set_name(selected_, std::string(text)));
    };
    targets_.add("props.name", p.name->node());

    // Transform
    auto& transform = ctx_.make<CollapsingSection>(content, "Transform");
    const ui::NodeId tb = transform.body();
    const char* const axes[] = {"x", "y", "z"};
    const char* const axis_names[] = {"X", "Y", "Z"};
    auto set_translation = [this](int c, double v) {
        if (!doc_ || selected_ < 0) return;
        glm::dvec3 moved = doc_->transform_of(selected_).translation;
        moved[c] = v;
        edited(doc_->set_translation(selected_, moved));
    };
    auto set_rotation = [this](int c, double v) {
        if (!doc_ || selected_ < 0) return;
        glm::dvec3 e = euler_degrees(doc_->transform_of(selected_).rotation);
        e[c] = v;
        edited(doc_->set_rotation(selected_, from_euler_degrees(e)));
    };
    auto set_scale = [this](int c, double v) {
        if (!doc_ || selected_ < 0) return;
        glm::dvec3 s = doc_->transform_of(selected_).scale;
        s[c] = v;
        edited(doc_->set_scale(selected_, s));
    };
    for (int i = 0; i < 3; ++i)
        p.translation[i] = number_row(tb, std::string("Move ") + axis_names[i],
                                      std::string("props.translation.") + axes[i], set_translation, i);
    for (int i = 0; i < 3; ++i)
        p.rotation[i] = number_row(tb, std::string("Turn ") + axis_names[i] + " \u00B0",
                                   std::string("props.rotation.") + axes[i], set_rotation, i);
    for (int i = 0; i < 3; ++i)
        p.scale[i] = number_row(tb, std::string("Scale ") + axis_names[i], std::string("props.scale.") + axes[i],
                                set_scale, i);

    // Mesh and material
    auto& mesh = ctx_.make<CollapsingSection>(content, "Mesh");
    p.mesh = &ctx_.make<Label>(mesh.body(), "No mesh");
    p.mesh_counts = &ctx_.make<Label>(mesh.body(), "", ui::FontRoleName::small, ui::ColorRole::text_muted);
    targets_.add("props.mesh", p.mesh->node());
    targets_.add("props.mesh_counts", p.mesh_counts->node());
    auto& material = ctx_.make<CollapsingSection>(content, "Material");
    const ui::NodeId mb = material.body();
    p.material = &ctx_.make<Label>(mb, "No material");
    targets_.add("props.material", p.material->node());
    p.material_name = &ctx_.make<TextField>(field(mb, "Name"));
    (void)p.material_name->set_width(ui::Size::px(field_width + slider_length + th.gap));
    p.material_name->on_submit = [this](std::string_view text) {
        if (refreshing_ || !doc_ || selected_ < 0) return;
        const auto materials = doc_->materials_of(selected_);
        if (!materials.empty() && materials[0] >= 0) edited(doc_->set_material_name(materials[0], std::string(text)));
    };
    targets_.add("props.material_name", p.material_name->node());
    auto set_color = [this](int c, double v) {
        if (!doc_ || selected_ < 0) return;
        const auto materials = doc_->materials_of(selected_);
        if (materials.empty() || materials[0] < 0) return;
        const auto& f = doc_->model().materials[static_cast<std::size_t>(materials[0])].pbrMetallicRoughness.baseColorFactor;
        glm::dvec4 rgba(1.0);
        for (int i = 0; i < 4 && i < static_cast<int>(f.size()); ++i) rgba[i] = f[static_cast<std::size_t>(i)];
        rgba[c] = v;
        edited(doc_->set_base_color(materials[0], rgba));
    };
    const char* const channels[] = {"r", "g", "b", "a"};
    const char* const channel_names[] = {"Red", "Green", "Blue", "Alpha"};
    for (int i = 0; i < 4; ++i)
        p.color[i] = number_row(mb, channel_names[i], std::string("props.color.") + channels[i], set_color, i);
    const ui::NodeId thumb_row = field(mb, "Texture");
    p.thumbnail = &ctx_.make<ImageView>(thumb_row, icons_.info);
    (void)p.thumbnail->set_size(thumbnail_size, thumbnail_size);
    targets_.add("props.thumbnail", p.thumbnail->node());
}

void InspectorUi::refresh_properties() {
    Parts& p = *parts_;
    refreshing_ = true;
    const bool has = doc_ && selected_ >= 0;
    (void)ctx_.tree().set_visible(p.props_content, has);
    if (!has) {
        refreshing_ = false;
        return;
    }
    const auto& model = doc_->model();
    const auto& node = model.nodes[static_cast<std::size_t>(selected_)];
    const NodeKind kind = doc_->kind_of(selected_);
    (void)p.kind_icon->set_image(icons_.by_kind[icon_of(kind)]);
    p.kind_label->set_text(kind_name(kind));
    p.index_label->set_text("nodes[" + std::to_string(selected_) + "]");
    show_committed(*p.name, node.name);

    const NodeTransform tr = doc_->transform_of(selected_);
    const double radius = std::max(1.0, doc_->scene().bounds.radius());
    auto show = [](NumberRow& r, double v, double lo, double hi) {
        show_committed(*r.field, number(v));
        (void)r.slider->set_range(std::min(lo, v), std::max(hi, v));
        (void)r.slider->set_value(v);
    };
    for (int i = 0; i < 3; ++i) {
        const double v = tr.translation[i];
        show(p.translation[i], v, v - radius, v + radius);
    }
    const glm::dvec3 euler = euler_degrees(tr.rotation);
    for (int i = 0; i < 3; ++i) show(p.rotation[i], euler[i], -180, 180);
    for (int i = 0; i < 3; ++i) show(p.scale[i], tr.scale[i], 0, std::max(4.0, tr.scale[i] * 2));

    if (node.mesh >= 0 && static_cast<std::size_t>(node.mesh) < model.meshes.size()) {
        const auto& m = model.meshes[static_cast<std::size_t>(node.mesh)];
        std::size_t vertices = 0, indices = 0;
        for (const auto& prim : m.primitives) {
            if (auto it = prim.attributes.find("POSITION"); it != prim.attributes.end() && it->second >= 0 &&
                                                            static_cast<std::size_t>(it->second) < model.accessors.size())
                vertices += model.accessors[static_cast<std::size_t>(it->second)].count;
            if (prim.indices >= 0 && static_cast<std::size_t>(prim.indices) < model.accessors.size())
                indices += model.accessors[static_cast<std::size_t>(prim.indices)].count;
        }
        p.mesh->set_text("meshes[" + std::to_string(node.mesh) + "]" + (m.name.empty() ? "" : " '" + m.name + "'"));
        p.mesh_counts->set_text(std::to_string(m.primitives.size()) + " primitive" + (m.primitives.size() == 1 ? "" : "s") +
                                ", " + count(vertices) + " vertices, " + count(indices) + " indices");
    } else {
        p.mesh->set_text("No mesh");
        p.mesh_counts->set_text("");
    }
    const auto materials = doc_->materials_of(selected_);
    const int mat = materials.empty() ? -1 : materials[0];
    const bool has_material = mat >= 0 && static_cast<std::size_t>(mat) < model.materials.size();
    for (auto& r : p.color) {
        r.field->set_enabled(has_material);
        r.slider->set_enabled(has_material);
    }
    p.material_name->set_enabled(has_material);
    show_committed(*p.material_name, has_material ? model.materials[static_cast<std::size_t>(mat)].name : std::string());
    if (has_material) {
        const auto& m = model.materials[static_cast<std::size_t>(mat)];
        p.material->set_text("materials[" + std::to_string(mat) + "]" + (m.name.empty() ? "" : " '" + m.name + "'"));
        const auto& f = m.pbrMetallicRoughness.baseColorFactor;
        for (int i = 0; i < 4; ++i) show(p.color[i], i < static_cast<int>(f.size()) ? f[static_cast<std::size_t>(i)] : 1.0, 0, 1);
    } else {
        p.material->set_text(materials.empty() ? "No material" : "The default material");
        for (int i = 0; i < 4; ++i) show(p.color[i], 1.0, 0, 1);
    }
    show_thumbnail(has_material ? mat : -1);
    refreshing_ = false;
}

void InspectorUi::show_thumbnail(int material) {
    Parts& p = *parts_;
    const auto& model = doc_->model();
    int image = -1;
    if (material >= 0) {
        const int tex = model.materials[static_cast<std::size_t>(material)].pbrMetallicRoughness.baseColorTexture.index;
        if (tex >= 0 && static_cast<std::size_t>(tex) < model.textures.size()) image = model.textures[static_cast<std::size_t>(tex)].source;
    }
    const bool shown = image >= 0 && static_cast<std::size_t>(image) < model.images.size();
    if (shown) {
        p.thumbnails.resize(model.images.size());
        ImageEntry& entry = p.thumbnails[static_cast<std::size_t>(image)];
        if (entry.rect.width == 0) {
            // The description holds the decoded images the scene reaches, by name.
            for (const auto& img : doc_->scene().images) {
                if (img.name != model.images[static_cast<std::size_t>(image)].name || img.width < 1) continue;
                const int side = 128, w = std::min(side, img.width), h = std::min(side, img.height);
                std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 4);
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x) {  // nearest: a thumbnail, not a resampling
                        const std::size_t s = (static_cast<std::size_t>(y * img.height / h) * img.width + x * img.width / w) * 4;
                        std::copy_n(&img.rgba[s], 4, &px[(static_cast<std::size_t>(y) * w + x) * 4]);
                    }
                if (auto e = images_.insert(w, h, px)) entry = *e;
                break;
            }
        }
        if (entry.rect.width > 0) {
            (void)p.thumbnail->set_image(entry);
            p.thumbnail->set_tint({255, 255, 255, 255});
            (void)p.thumbnail->set_visible(true);
            return;
        }
    }
    (void)p.thumbnail->set_visible(false);
}

// [SECTION] edits ------------------------------------------------------------------

void InspectorUi::edited(Result<Change> change) {
    if (!change) {
        set_status("Edit refused: " + change.error().message);
        return;
    }
    if (change->property == Property::name && selected_ >= 0 &&
        parts_->item_of_node[static_cast<std::size_t>(change->index)] != TreeView::no_item)
        (void)parts_->scene->set_text(parts_->item_of_node[static_cast<std::size_t>(change->index)],
                                      kind_mark(doc_->kind_of(change->index)) + doc_->display_name(change->index));
    if (on_change) on_change(*change);
    // The other control of the pair follows (a slider dragged updates its field).
    refresh_properties();
    parts_->document->set_text(title());
    set_status("Edited " + change->description);
}

void InspectorUi::undo(bool redo) {
    if (!doc_) return;
    auto change = redo ? doc_->redo() : doc_->undo();
    if (!change) {
        set_status(change.error().message);
        return;
    }
    if (change->property == Property::name && parts_->item_of_node[static_cast<std::size_t>(change->index)] != TreeView::no_item)
        (void)parts_->scene->set_text(parts_->item_of_node[static_cast<std::size_t>(change->index)],
                                      kind_mark(doc_->kind_of(change->index)) + doc_->display_name(change->index));
    if (on_change) on_change(*change);
    refresh_properties();
    parts_->document->set_text(title());
    set_status(std::string(redo ? "Redid " : "Undid ") + change->description);
}

std::string InspectorUi::title() const {
    if (!doc_) return "Lucid inspector";
    return std::filesystem::path(doc_->path()).filename().string() + (doc_->modified() ? " (modified)" : "") +
           " - Lucid inspector";
}

// [SECTION] log ------------------------------------------------------------------

void InspectorUi::build_log(ui::NodeId page) {
    ui::NodeTree& t = ctx_.tree();
    Parts& p = *parts_;
    p.log = &ctx_.make<ListView>(page, ListModel{[this] { return parts_->log_lines.size(); },
                                                 [this](std::size_t i, ListRow& row) { row.text = parts_->log_lines[i]; }});
    (void)t.set_grow(p.log->node(), 1);
    (void)p.log->set_row_height(ctx_.theme().control_height - 4);
    targets_.add("log", p.log->node());
    ListView& list = *p.log;
    for (std::size_t k = 0; k < named_rows; ++k) {
        targets_.add("log.row." + std::to_string(k), [&list, k] { return k < list.slot_count() ? list.slot_node(k) : ui::NodeId{}; });
    }
}

void InspectorUi::log(std::string line) {
    auto& lines = parts_->log_lines;
    lines.push_back(std::move(line));
    while (lines.size() > max_log_lines) lines.pop_front();
    parts_->log->refresh();
}

std::size_t InspectorUi::log_line_count() const { return parts_->log_lines.size(); }

const std::string& InspectorUi::log_line(std::size_t i) const { return parts_->log_lines.at(i); }

void InspectorUi::set_status(std::string text) {
    parts_->status->set_text(text);
    parts_->document->set_text(title());
    log(std::move(text));
}

// [SECTION] stats window -------------------------------------------------------------

void InspectorUi::build_stats_window(ui::NodeId root) {
    Parts& p = *parts_;
    const float width = 260, height = 196;
    // Over the viewport's top-right corner as the window opens.
    const float x = std::max(0.0f, viewport_width_ - side_panel_width - width - 24);
    p.stats = &ctx_.make<Window>(root, "Render stats", x, 40, width, height);
    const ui::NodeId c = p.stats->content();
    p.wireframe = &ctx_.make<Toggle>(c, "Wireframe overlay");
    p.wireframe->on_change = [this](bool) { viewport_.changed = true; };
    targets_.add("stats.wireframe", p.wireframe->node());
    const char* const names[] = {"stats.instances", "stats.bytes", "stats.scene_calls", "stats.frame_ms"};
    for (int i = 0; i < 4; ++i) {
        p.figures[i] = &ctx_.make<Label>(c, "-", ui::FontRoleName::small, ui::ColorRole::text_muted);
        targets_.add(names[i], p.figures[i]->node());
    }
    targets_.add("stats", p.stats->node());
    targets_.add("stats.title", p.stats->title_bar());
    targets_.add("stats.close", p.stats->close_button());
}

void InspectorUi::set_figures(const FrameFigures& f) {
    Parts& p = *parts_;
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.2f", f.frame_ms);
    p.figures[0]->set_text("UI: " + count(f.ui_instances) + " instances, 1 draw call");
    p.figures[1]->set_text("Uploaded: " + count(f.bytes_uploaded) + " bytes");
    p.figures[2]->set_text("Scene: " + count(static_cast<std::size_t>(f.scene_draw_calls)) + " draw calls");
    p.figures[3]->set_text(std::string("Frame: ") + ms + " ms on the CPU");
}

// [SECTION] file dialog ---------------------------------------------------------------

void InspectorUi::build_file_dialog(ui::NodeId root) {
    ui::NodeTree& t = ctx_.tree();
    Parts& p = *parts_;
    p.dialog = &ctx_.make<Window>(root, "Open", 300, 120, 520, 320);
    const ui::NodeId c = p.dialog->content();
    ctx_.make<Label>(c, "A path to a .gltf or .glb file; the list completes folder entries.", ui::FontRoleName::small,
                     ui::ColorRole::text_muted);
    p.path = &ctx_.make<TextField>(c);
    (void)p.path->set_width(ui::Size::percent(100));
    p.path->on_change = [this](std::string_view text) { complete_path(text); };
    p.path->on_submit = [this](std::string_view text) {
        const std::string path(text);
        if (path.empty()) return;
        parts_->dialog->close();
        if (parts_->dialog_saves) {
            if (on_save_as) on_save_as(path);
        } else if (on_open) {
            on_open(path);
        }
    };
    p.completions = &ctx_.make<ListView>(c, ListModel{[this] { return parts_->completion_list.size(); },
                                                      [this](std::size_t i, ListRow& row) { row.text = parts_->completion_list[i]; }});
    (void)t.set_grow(p.completions->node(), 1);
    (void)t.set_height(p.completions->node(), ui::Size::px(190));
    (void)t.set_width(p.completions->node(), ui::Size::percent(100));
    p.completions->on_click = [this](std::size_t row) {
        if (row >= parts_->completion_list.size()) return;
        (void)parts_->path->set_text(parts_->completion_list[row]);
        complete_path(parts_->completion_list[row]);
        (void)ctx_.input().focus(parts_->path->node());
    };
    targets_.add("dialog", p.dialog->node());
    targets_.add("dialog.path", p.path->node());
    targets_.add("dialog.completions", p.completions->node());
    ListView& list = *p.completions;
    for (std::size_t k = 0; k < 12; ++k)
        targets_.add("dialog.row." + std::to_string(k), [&list, k] { return k < list.slot_count() ? list.slot_node(k) : ui::NodeId{}; });
    p.dialog->close();
}

void InspectorUi::open_file_dialog(bool save) {
    Parts& p = *parts_;
    p.dialog_saves = save;
    (void)p.dialog->set_title(save ? "Save As (.gltf or .glb)" : "Open");
    const std::string start = doc_ ? doc_->path() : std::string();
    (void)p.path->set_text(start);
    complete_path(start);
    p.dialog->show();
    p.dialog->raise();
    (void)ctx_.input().focus(p.path->node());
}

// The entries of the typed path's folder that start with its last part;
// folders end in '/'.
void InspectorUi::complete_path(std::string_view typed) {
    Parts& p = *parts_;
    p.completion_list.clear();
    const std::string text(typed);
    const std::size_t slash = text.rfind('/');
    const std::string folder = slash == std::string::npos ? "." : text.substr(0, slash + 1);
    const std::string prefix = slash == std::string::npos ? text : text.substr(slash + 1);
    const std::string shown = slash == std::string::npos ? "" : folder;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind(prefix, 0) != 0 || (!prefix.starts_with(".") && name.starts_with("."))) continue;
        std::error_code dir_ec;
        p.completion_list.push_back(shown + name + (it->is_directory(dir_ec) ? "/" : ""));
        if (p.completion_list.size() >= 500) break;
    }
    std::sort(p.completion_list.begin(), p.completion_list.end());
    p.completions->refresh();
}

// [SECTION] themes --------------------------------------------------------------------

void InspectorUi::set_theme(ThemeName theme) {
    theme_ = theme == ThemeName::overlay ? ThemeName::dark : theme;
    ctx_.set_theme(theme_for(theme_));
    ui::NodeTree& t = ctx_.tree();
    const ui::Theme& th = ctx_.theme();
    // The root is transparent: the app clears to the window colour and draws
    // the scene into the viewport's box before the UI is drawn over both.
    (void)t.set_fill(ctx_.root(), Rgba8{0, 0, 0, 0});
    parts_->kind_icon->set_tint(th.color(ui::ColorRole::text));
    (void)t.set_fill(parts_->status_bar, th.color(ui::ColorRole::title_bar));
    for (ui::ColorRole role : {ui::ColorRole::panel, ui::ColorRole::title_bar}) {
        Rgba8 c = th.color(role);
        c.a = std::min(c.a, stats_window_alpha);
        parts_->stats->override_color(role, c);
    }
    viewport_.changed = true;  // the viewport's background follows the theme
}

}  // namespace lucid::inspector

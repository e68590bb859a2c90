// [SECTION] markers: Parts, compass, build (status, compass, feed, captions,
// nameplates, pause panel), input, update.
#include "examples/hud/hud_ui.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "examples/scene_host/scene.hpp"
#include <lucid/widgets/button.hpp>
#include <lucid/widgets/label.hpp>
#include <lucid/widgets/panel.hpp>
#include <lucid/widgets/progress_bar.hpp>

namespace lucid::hud {

using namespace lucid::widgets;

namespace {

constexpr std::size_t max_nameplates = 24;
constexpr std::size_t feed_rows = 4;
constexpr double feed_period = 2.5;      // seconds between kill-feed entries
constexpr double subtitle_period = 4.0;  // seconds a subtitle stays
constexpr float margin = 16;             // from the screen's edges, logical px

// HUD text stays legible over a bright sky and a dark sea alike.
constexpr TextHalo caption_outline{{0, 0, 0, 230}, 1.25f};
constexpr TextHalo caption_shadow{{0, 0, 0, 150}, 2.0f, 1.0f, 2.0f};
constexpr TextHalo plate_outline{{0, 0, 0, 220}, 1.0f};

const char* const subtitles[] = {
    "Harbourmaster: The fog rolls in at dusk. Light the lanterns before it does.",
    "Keeper: The lighthouse lamp is out again. Someone has to climb those stairs.",
    "Harbourmaster: Two boats came in late. Check their moorings on your way.",
    "Keeper: Mind the quay, the stones are slick after the rain.",
};
const char* const feed_verbs[] = {"moored beside", "signalled", "passed", "lit the way for"};

}  // namespace

// [SECTION] Parts -------------------------------------------------------------

struct HudUi::Parts {
    ProgressBar* health = nullptr;
    ProgressBar* stamina = nullptr;
    Label* compass = nullptr;
    Label* counters = nullptr;
    std::vector<Label*> feed;
    Label* objective = nullptr;
    Label* subtitle = nullptr;
    Panel* pause = nullptr;
    std::vector<Button*> pause_buttons;
    std::unique_ptr<WorldAnchors> anchors;
    std::vector<std::string> names;  // of the nameplates, for the feed
    std::size_t plates = 0;
    long feed_shown = -1, subtitle_shown = -1;
    bool paused = false, quit = false;
};

HudUi::HudUi(widgets::Context& ctx) : ctx_(ctx), parts_(std::make_unique<Parts>()) {}
HudUi::~HudUi() = default;

Result<std::unique_ptr<HudUi>> HudUi::create(widgets::Context& ctx, const scene::SceneDescription& scene) {
    auto hud = std::unique_ptr<HudUi>(new HudUi(ctx));
    if (auto ok = hud->build(scene); !ok) return ok.error();
    return hud;
}

bool HudUi::paused() const { return parts_->paused; }
bool HudUi::quit_requested() const { return parts_->quit; }
std::size_t HudUi::nameplate_count() const { return parts_->plates; }
widgets::WorldAnchors& HudUi::anchors() { return *parts_->anchors; }

// [SECTION] compass -----------------------------------------------------------

std::string compass_text(double heading) {
    static const char* const winds[] = {"N", "NE", "E", "SE", "S", "SW", "W", "NW"};
    double degrees = std::fmod(heading * 180.0 / std::numbers::pi, 360.0);
    if (!std::isfinite(degrees)) degrees = 0;
    if (degrees < 0) degrees += 360.0;
    // Marks every 15 degrees, 45 either side of the heading; the winds on
    // multiples of 45, a dot between.
    const int centre = static_cast<int>(std::lround(degrees / 15.0)) * 15;
    std::string text;
    for (int d = centre - 45; d <= centre + 45; d += 15) {
        const int at = ((d % 360) + 360) % 360;
        if (!text.empty()) text += "  ";
        text += at % 45 == 0 ? winds[at / 45] : "\u00B7";
    }
    char deg[16];
    std::snprintf(deg, sizeof deg, "   %03d\u00B0", static_cast<int>(std::lround(degrees)) % 360);
    return text + deg;
}

// [SECTION] build ---------------------------------------------------------------

namespace {

ui::NodeId add_box(ui::NodeTree& t, ui::NodeId parent) {
    auto node = t.create();
    if (!node) return {};
    (void)t.append_child(parent, *node);
    return *node;
}

// Where a nameplate goes: above the top of each named object's geometry.
// Parts named after their object ("Lighthouse Lamp" under "Lighthouse")
// get none, so that an object has one plate.
struct PlateSpot {
    std::string name;
    glm::dvec3 top;
    double half_width = 0;  // of its narrower horizontal side
};

std::vector<PlateSpot> plate_spots(const scene::SceneDescription& scene) {
    std::vector<PlateSpot> spots;
    std::vector<glm::dvec3> lo, hi;
    for (const scene::DrawItem& item : scene.draw_items) {
        if (item.node_name.empty() || item.primitive < 0) continue;
        const scene::ScenePrimitive& prim = scene.primitives[static_cast<std::size_t>(item.primitive)];
        if (prim.positions.empty()) continue;
        std::size_t at = 0;
        while (at < spots.size() && spots[at].name != item.node_name) ++at;
        if (at == spots.size()) {
            spots.push_back({item.node_name, {}});
            lo.emplace_back(std::numeric_limits<double>::max());
            hi.emplace_back(std::numeric_limits<double>::lowest());
        }
        for (const glm::vec3& p : prim.positions) {
            const glm::dvec3 w(item.world * glm::dvec4(glm::dvec3(p), 1.0));
            lo[at] = glm::min(lo[at], w);
            hi[at] = glm::max(hi[at], w);
        }
    }
    for (std::size_t i = 0; i < spots.size(); ++i) {
        spots[i].top = {(lo[i].x + hi[i].x) * 0.5, hi[i].y, (lo[i].z + hi[i].z) * 0.5};
        spots[i].half_width = std::min(hi[i].x - lo[i].x, hi[i].z - lo[i].z) * 0.5;
    }
    std::erase_if(spots, [&](const PlateSpot& s) {
        return std::any_of(spots.begin(), spots.end(), [&](const PlateSpot& o) {
            return &o != &s && s.name.size() > o.name.size() && s.name.starts_with(o.name + " ");
        });
    });
    if (spots.size() > max_nameplates) spots.resize(max_nameplates);
    return spots;
}

void set_halo(Label& label, const TextHalo& outline, const TextHalo& shadow) {
    (void)label.context().tree().set_text_halo(label.text_node(), outline, shadow);
}

}  // namespace

Status HudUi::build(const scene::SceneDescription& scene) {
    ui::NodeTree& t = ctx_.tree();
    const ui::Theme& th = ctx_.theme();
    Parts& p = *parts_;
    const ui::NodeId root = ctx_.root();
    (void)t.set_fill(root, {0, 0, 0, 0});  // the 3D frame shows through

    // Status: health and stamina, top left.
    auto& status = ctx_.make<Panel>(root);
    (void)t.set_anchor(status.node(), ui::Anchor::top_left, margin, margin);
    (void)t.set_width(status.node(), ui::Size::px(240));
    (void)t.set_cross_align(status.node(), ui::CrossAlign::stretch);
    ctx_.make<Label>(status.content(), "Health", ui::FontRoleName::small);
    p.health = &ctx_.make<ProgressBar>(status.content(), 0.8);
    ctx_.make<Label>(status.content(), "Stamina", ui::FontRoleName::small);
    p.stamina = &ctx_.make<ProgressBar>(status.content(), 0.6);

    // Compass: a full-width strip at the top, its text centred.
    const ui::NodeId top = add_box(t, root);
    (void)t.set_anchor(top, ui::Anchor::top_left, 0, margin);
    (void)t.set_width(top, ui::Size::percent(100));
    (void)t.set_main_align(top, ui::MainAlign::center);
    auto& compass = ctx_.make<Panel>(top);
    p.compass = &ctx_.make<Label>(compass.content(), compass_text(0), ui::FontRoleName::code);

    // Kill feed and counters, top right.
    auto& feed = ctx_.make<Panel>(root);
    (void)t.set_anchor(feed.node(), ui::Anchor::top_right, margin, margin);
    (void)t.set_cross_align(feed.node(), ui::CrossAlign::end);
    p.counters = &ctx_.make<Label>(feed.content(), "", ui::FontRoleName::code, ui::ColorRole::text_muted);
    for (std::size_t i = 0; i < feed_rows; ++i) {
        p.feed.push_back(&ctx_.make<Label>(feed.content(), "", ui::FontRoleName::small));
    }

    // Objective and subtitles: centred near the bottom, outlined and shadowed.
    const ui::NodeId bottom = add_box(t, root);
    (void)t.set_anchor(bottom, ui::Anchor::bottom_left, 0, margin * 2);
    (void)t.set_width(bottom, ui::Size::percent(100));
    (void)t.set_direction(bottom, ui::Direction::column);
    (void)t.set_cross_align(bottom, ui::CrossAlign::center);
    (void)t.set_gap(bottom, th.gap);
    p.objective = &ctx_.make<Label>(bottom, "Objective: reach the lighthouse before dusk", ui::FontRoleName::heading);
    p.subtitle = &ctx_.make<Label>(bottom, "", ui::FontRoleName::body);
    set_halo(*p.objective, caption_outline, caption_shadow);
    set_halo(*p.subtitle, caption_outline, caption_shadow);

    // Crew chat, bottom left, as a localized game shows it: Arabic (right to
    // left, joined) and Hindi (conjuncts), shaped by HarfBuzz in the same draw call.
    auto& chat = ctx_.make<Panel>(root);
    (void)t.set_anchor(chat.node(), ui::Anchor::bottom_left, margin, margin * 2 + 96);
    (void)t.set_cross_align(chat.node(), ui::CrossAlign::stretch);
    ctx_.make<Label>(chat.content(), "Crew", ui::FontRoleName::small, ui::ColorRole::text_muted);
    ctx_.make<Label>(chat.content(), "\u0644\u064A\u0644\u0649: \u0627\u0644\u0636\u0628\u0627\u0628 "
                                     "\u064A\u0642\u062A\u0631\u0628\u060C \u0623\u0634\u0639\u0644 "
                                     "\u0627\u0644\u0641\u0648\u0627\u0646\u064A\u0633!",
                     ui::FontRoleName::body);  // "Layla: the fog is coming, light the lanterns!"
    ctx_.make<Label>(chat.content(), "\u0905\u0930\u094D\u091C\u0941\u0928: \u0926\u0940\u092A\u0915 "
                                     "\u092B\u093F\u0930 \u0938\u0947 \u092C\u0941\u091D "
                                     "\u0917\u092F\u093E \u0939\u0948\u0964",
                     ui::FontRoleName::body);  // "Arjun: the lamp has gone out again."

    // Nameplates on the scene's named nodes, placed by the anchors each frame.
    p.anchors = std::make_unique<WorldAnchors>(ctx_);
    const double reach = std::max(scene.bounds.radius(), 1.0);
    for (const PlateSpot& spot : plate_spots(scene)) {
        auto& plate = ctx_.make<Label>(root, spot.name, ui::FontRoleName::small);
        set_halo(plate, plate_outline, {});
        WorldAnchorOptions options;
        options.offset = {0, -6};
        options.fade = true;
        options.fade_near = reach;
        options.fade_far = reach * 3.0;
        // Behind a hull or the lighthouse a plate shows faintly, in the same
        // draw call. Its point is the middle of its object's top, so it is
        // tested as far nearer as the object is half wide: its own top never
        // hides it.
        options.occlusion = true;
        options.occluded_opacity = 0.3f;
        options.occlusion_bias = spot.half_width + reach * 0.01;
        auto id = p.anchors->anchor(plate, spot.top, options);
        if (!id) return id.error();
        p.names.push_back(spot.name);
        ++p.plates;
    }

    // The pause/inventory panel: hidden until Esc or Start.
    const ui::NodeId centre = add_box(t, root);
    (void)t.set_anchor(centre, ui::Anchor::center);
    (void)t.set_layer(centre, Layer::overlay);  // above the nameplates and captions
    p.pause = &ctx_.make<Panel>(centre);
    (void)t.set_width(p.pause->node(), ui::Size::px(320));
    (void)t.set_cross_align(p.pause->node(), ui::CrossAlign::stretch);
    ctx_.make<Label>(p.pause->content(), "Paused", ui::FontRoleName::heading);
    ctx_.make<Label>(p.pause->content(), "Inventory", ui::FontRoleName::small, ui::ColorRole::text_muted);
    for (const char* item : {"Lantern oil \u00D7 3", "Rope, 20 m", "Harbour map"}) {
        p.pause_buttons.push_back(&ctx_.make<Button>(p.pause->content(), item));
    }
    auto& resume = ctx_.make<Button>(p.pause->content(), "Resume", /*accent=*/true);
    resume.on_click = [this] { set_paused(false); };
    auto& quit = ctx_.make<Button>(p.pause->content(), "Quit to the quay");
    quit.on_click = [this] { parts_->quit = true; };
    p.pause_buttons.insert(p.pause_buttons.begin(), &resume);
    p.pause_buttons.push_back(&quit);
    (void)p.pause->set_visible(false);
    // Esc reaches the shortcuts when no focused widget takes it (a text
    // field would), in a window and in scripts alike.
    auto esc = ctx_.input().add_shortcut(ui::Key::escape, ui::mod_none, [this] { toggle_pause(); });
    if (!esc) return esc.error();
    return Ok{};
}

// [SECTION] input ---------------------------------------------------------------

void HudUi::set_paused(bool paused) {
    Parts& p = *parts_;
    p.paused = paused;
    (void)p.pause->set_visible(paused);
    if (paused) {
        (void)ctx_.input().focus(p.pause_buttons.front()->node());  // keyboard and gamepad start here
    } else {
        ctx_.input().clear_focus();
    }
}

void HudUi::toggle_pause() { set_paused(!parts_->paused); }

bool HudUi::handle(const ui::Event& event) {
    const auto* g = std::get_if<ui::GamepadEvent>(&event);
    if (!g || g->button != ui::GamepadButton::start || !g->pressed) return false;
    toggle_pause();
    return true;
}

// [SECTION] update --------------------------------------------------------------

Status HudUi::update(const HudFrame& f) {
    Parts& p = *parts_;
    const double t = f.time;
    if (auto ok = p.health->set_value(std::clamp(0.65 + 0.25 * std::sin(0.7 * t), 0.0, 1.0)); !ok) return ok;
    if (auto ok = p.stamina->set_value(std::clamp(0.5 + 0.45 * std::sin(1.9 * t), 0.0, 1.0)); !ok) return ok;
    p.compass->set_text(compass_text(f.heading));

    char counters[64];
    const double ms = std::max(f.frame_ms, 0.001);
    std::snprintf(counters, sizeof counters, "%5.2f ms  %4.0f fps", ms, 1000.0 / ms);
    p.counters->set_text(counters);

    const long entry = static_cast<long>(std::floor(t / feed_period));
    if (entry != p.feed_shown && !p.names.empty()) {
        p.feed_shown = entry;
        for (std::size_t row = 0; row < feed_rows; ++row) {
            const long e = entry - static_cast<long>(row);
            if (e < 0) {
                p.feed[row]->set_text("");
                continue;
            }
            const std::size_t n = p.names.size();
            const std::string& a = p.names[static_cast<std::size_t>(e * 7) % n];
            const std::string& b = p.names[static_cast<std::size_t>(e * 3 + 1) % n];
            p.feed[row]->set_text(a + " " + feed_verbs[e % 4] + " " + b);
        }
    }
    const long line = static_cast<long>(std::floor(t / subtitle_period)) % 4;
    if (line != p.subtitle_shown) {
        p.subtitle_shown = line;
        p.subtitle->set_text(subtitles[line]);
    }

    if (auto ok = p.anchors->set_viewport(0, 0, f.width, f.height); !ok) return ok;
    return p.anchors->set_view_projection(f.view_projection);
}

}  // namespace lucid::hud

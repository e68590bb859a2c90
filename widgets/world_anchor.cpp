// Projection and placement of world-anchored widgets. Everything is double
// until it becomes a node translation, which NodeTree checks again.
#include <lucid/widgets/world_anchor.hpp>

#include <algorithm>
#include <cmath>

#include <lucid/gfx/instance.hpp>
#include <lucid/widgets/context.hpp>
#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {
namespace {

// Beyond this no float instance holds whole pixels (NodeTree's own limit).
constexpr double coordinate_limit = 1 << 24;

Status bad(const char* sentence) { return make_error(ErrorCode::invalid_argument, sentence); }

bool finite(double v) { return std::isfinite(v); }
bool finite(const glm::dvec2& v) { return finite(v.x) && finite(v.y); }
bool finite(const glm::dvec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }
bool finite(const glm::dvec4& v) { return finite(v.x) && finite(v.y) && finite(v.z) && finite(v.w); }

// Where the line from the centre c towards p leaves the box [lo, hi] (p is
// outside it); an empty box collapses to its centre.
glm::dvec2 onto_edge(glm::dvec2 c, glm::dvec2 p, glm::dvec2 lo, glm::dvec2 hi) {
    hi = glm::max(lo, hi);
    const glm::dvec2 half = (hi - lo) * 0.5;
    const glm::dvec2 d = p - c;
    double t = 1;
    if (std::fabs(d.x) > half.x) t = std::min(t, half.x / std::fabs(d.x));
    if (std::fabs(d.y) > half.y) t = std::min(t, half.y / std::fabs(d.y));
    return glm::clamp(c + d * t, lo, hi);  // the clamp only absorbs rounding
}

float fade_opacity(const WorldAnchorOptions& o, double distance) {
    if (!o.fade) return 1;
    const double t = std::clamp((distance - o.fade_near) / (o.fade_far - o.fade_near), 0.0, 1.0);
    // In whole alpha steps: a slowly moving camera rewrites alpha only when a byte changes.
    return static_cast<float>(std::round((1 - t) * 255) / 255);
}

double distance_scale(const WorldAnchorOptions& o, double distance) {
    const double t = std::clamp((distance - o.scale_near) / (o.scale_far - o.scale_near), 0.0, 1.0);
    const double f = 1 + (o.scale_min - 1) * t;
    return std::clamp(std::round(f / o.scale_step) * o.scale_step, o.scale_min, 1.0);
}

}  // namespace

std::optional<ProjectedPoint> project_to_viewport(const glm::dmat4& vp, const glm::dvec3& point,
                                                  const glm::dvec4& viewport) {
    const glm::dvec4 clip = vp * glm::dvec4(point, 1.0);
    if (!finite(clip) || !(clip.w > 0)) return std::nullopt;        // behind the camera, or no projection
    if (clip.z < -clip.w || clip.z > clip.w) return std::nullopt;   // nearer than near, beyond far
    const glm::dvec2 ndc{clip.x / clip.w, clip.y / clip.w};
    const glm::dvec2 screen{viewport.x + (ndc.x + 1) * 0.5 * viewport.z, viewport.y + (1 - ndc.y) * 0.5 * viewport.w};
    if (!finite(screen)) return std::nullopt;  // w so small that the point is infinitely far out
    return ProjectedPoint{screen, clip.w};
}

Status check_world_anchor_options(const WorldAnchorOptions& o) {
    if (!finite(o.pivot) || !finite(o.offset)) return bad("world anchor: pivot and offset must be finite");
    if (!finite(o.edge_margin) || o.edge_margin < 0) return bad("world anchor: the edge margin must be finite and not negative");
    if (o.off_screen != OffScreen::hide && o.off_screen != OffScreen::clamp) {
        return bad("world anchor: off_screen must be hide or clamp");
    }
    if (o.fade && !(finite(o.fade_near) && finite(o.fade_far) && o.fade_near >= 0 && o.fade_far > o.fade_near)) {
        return bad("world anchor: fade needs finite distances with 0 <= fade_near < fade_far");
    }
    if (o.scale) {
        if (!(finite(o.scale_near) && finite(o.scale_far) && o.scale_near >= 0 && o.scale_far > o.scale_near)) {
            return bad("world anchor: scale needs finite distances with 0 <= scale_near < scale_far");
        }
        if (!(o.scale_min > 0 && o.scale_min <= 1)) return bad("world anchor: scale_min must be within (0, 1]");
        if (!(o.scale_step > 0 && o.scale_step <= 1)) return bad("world anchor: scale_step must be within (0, 1]");
        if (!o.apply_scale) return bad("world anchor: scale needs apply_scale, which resizes the widget");
    }
    if (!(o.occluded_opacity >= 0 && o.occluded_opacity <= 1)) {
        return bad("world anchor: occluded_opacity must be within [0, 1]");
    }
    if (!(finite(o.occlusion_bias) && o.occlusion_bias >= 0)) {
        return bad("world anchor: occlusion_bias must be finite and not negative");
    }
    return Ok{};
}

WorldAnchors::WorldAnchors(Context& ctx) : ctx_(ctx) {
    hook_ = ctx_.ui().add_before_paint([this] { return update(); });
}

WorldAnchors::~WorldAnchors() { ctx_.ui().remove_before_paint(hook_); }

Status WorldAnchors::set_view_projection(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c) {
        if (!finite(m[c])) return bad("world anchors: the view-projection matrix must be finite");
    }
    view_projection_ = m;
    // The camera maps to clip (0, 0, c, 0): it is the inverse's image of +z at infinity.
    camera_ = glm::inverse(m) * glm::dvec4(0, 0, 1, 0);
    return Ok{};
}

Status WorldAnchors::set_viewport(double x, double y, double width, double height) {
    const bool ok = finite(x) && finite(y) && finite(width) && finite(height) && width > 0 && height > 0 &&
                    std::fabs(x) + width <= coordinate_limit && std::fabs(y) + height <= coordinate_limit;
    if (!ok) return bad("world anchors: the viewport must be finite, with positive sizes, within +-2^24 px");
    viewport_ = glm::dvec4(x, y, width, height);
    return Ok{};
}

WorldAnchors::Entry* WorldAnchors::find(WorldAnchorId id) {
    if (id.index >= entries_.size()) return nullptr;
    Entry& e = entries_[id.index];
    return e.alive && e.generation == id.generation ? &e : nullptr;
}

const WorldAnchors::Entry* WorldAnchors::find(WorldAnchorId id) const {
    return const_cast<WorldAnchors*>(this)->find(id);
}

std::size_t WorldAnchors::size() const {
    return static_cast<std::size_t>(std::count_if(entries_.begin(), entries_.end(), [](const Entry& e) { return e.alive; }));
}

Result<WorldAnchorId> WorldAnchors::anchor(Widget& widget, const glm::dvec3& point, WorldAnchorOptions options) {
    const ui::NodeId node = widget.node();
    if (!ctx_.tree().valid(node)) return bad("world anchor: the widget's node is stale").error();
    if (!finite(point)) return bad("world anchor: the point must be finite").error();
    if (auto ok = check_world_anchor_options(options); !ok) return ok.error();
    for (const Entry& e : entries_) {
        if (e.alive && e.node == node) return bad("world anchor: the widget is anchored already").error();
    }
    // Out of its parent's flow, at the parent's top-left: the translation does the rest.
    if (auto ok = ctx_.tree().set_anchor(node, ui::Anchor::top_left); !ok) return ok.error();
    auto slot = std::find_if(entries_.begin(), entries_.end(), [](const Entry& e) { return !e.alive; });
    if (slot == entries_.end()) slot = entries_.insert(entries_.end(), Entry{});
    const std::uint32_t generation = slot->generation + 1;
    *slot = Entry{true, generation, node, point, std::move(options), {}, 1};
    return WorldAnchorId{static_cast<std::uint32_t>(slot - entries_.begin()), generation};
}

Status WorldAnchors::move(WorldAnchorId id, const glm::dvec3& point) {
    Entry* e = find(id);
    if (!e) return bad("world anchor: the anchor id is stale or invalid");
    if (!finite(point)) return bad("world anchor: the point must be finite");
    e->point = point;
    return Ok{};
}

Status WorldAnchors::set_options(WorldAnchorId id, WorldAnchorOptions options) {
    Entry* e = find(id);
    if (!e) return bad("world anchor: the anchor id is stale or invalid");
    if (auto ok = check_world_anchor_options(options); !ok) return ok;
    if (!options.scale && e->applied_scale != 1 && e->options.apply_scale) e->options.apply_scale(1);
    if (!options.scale) e->applied_scale = 1;
    e->options = std::move(options);
    return Ok{};
}

Status WorldAnchors::remove(WorldAnchorId id) {
    Entry* e = find(id);
    if (!e) return bad("world anchor: the anchor id is stale or invalid");
    e->alive = false;
    ui::NodeTree& t = ctx_.tree();
    if (!t.valid(e->node)) return Ok{};
    if (auto ok = t.set_translation(e->node, 0, 0); !ok) return ok;
    if (auto ok = t.set_opacity(e->node, 1); !ok) return ok;
    if (auto ok = t.set_occlusion(e->node, 0); !ok) return ok;
    return t.set_visible(e->node, true);
}

Result<WorldAnchorState> WorldAnchors::state(WorldAnchorId id) const {
    const Entry* e = find(id);
    if (!e) return bad("world anchor: the anchor id is stale or invalid").error();
    return e->state;
}

Status WorldAnchors::update() {
    const glm::dvec4 viewport = viewport_ ? *viewport_
                                          : glm::dvec4(0, 0, ctx_.ui().viewport_width(), ctx_.ui().viewport_height());
    for (Entry& e : entries_) {
        if (!e.alive) continue;
        if (!ctx_.tree().valid(e.node)) {  // its widget was destroyed
            e.alive = false;
            continue;
        }
        if (auto ok = place(e, viewport); !ok) return ok;
    }
    return Ok{};
}

Status WorldAnchors::place(Entry& e, const glm::dvec4& viewport) {
    ui::NodeTree& t = ctx_.tree();
    const WorldAnchorOptions& o = e.options;
    WorldAnchorState s{};
    s.scale = e.applied_scale;
    const std::optional<ProjectedPoint> p = project_to_viewport(view_projection_, e.point, viewport);
    bool show = false;
    if (p) {
        s.in_front = true;
        s.screen = p->screen;
        s.distance = p->distance;
        if (o.scale) {
            const double f = distance_scale(o, p->distance);
            if (f != e.applied_scale) {
                e.applied_scale = f;
                o.apply_scale(f);  // relaid out before paint; the next round places the new size
            }
            s.scale = f;
        }
        const ui::Node* n = t.get(e.node);
        const glm::dvec2 size{n->rect.width, n->rect.height};
        const glm::dvec2 lo{viewport.x, viewport.y}, hi = lo + glm::dvec2(viewport.z, viewport.w);
        glm::dvec2 box = p->screen - o.pivot * size + o.offset;
        if (o.off_screen == OffScreen::hide) {
            show = box.x < hi.x && box.x + size.x > lo.x && box.y < hi.y && box.y + size.y > lo.y;
        } else {
            // Inside the inset the box sits on its point; outside, the point
            // slides along the line from the centre onto the inset's edge.
            const glm::dvec2 in_lo = lo + o.edge_margin, in_hi = glm::max(in_lo, hi - o.edge_margin);
            const glm::dvec2 at = p->screen;
            s.clamped = at.x < in_lo.x || at.x > in_hi.x || at.y < in_lo.y || at.y > in_hi.y;
            if (s.clamped) {
                const glm::dvec2 c = (lo + hi) * 0.5;
                s.direction = std::atan2(at.y - c.y, at.x - c.x);
                box = onto_edge(c, at, in_lo, in_hi) - o.pivot * size + o.offset;
            }
            // The whole box inside the inset (its left/top edge when it is larger).
            box = glm::max(in_lo, glm::min(box, in_hi - size));
            show = true;
        }
        if (show) s.box = box;
    }
    s.visible = show;
    s.opacity = show ? fade_opacity(o, s.distance) : 1;
    if (show && o.occlusion) s.depth = occlusion_depth(e.point, o.occlusion_bias);
    e.state = s;

    if (t.get(e.node)->layout.visible != show) {
        if (auto ok = t.set_visible(e.node, show); !ok) return ok;
    }
    if (!show) return Ok{};
    // The translation that puts the box's top-left at s.box: from the place
    // layout gave it (its absolute place less its own translation).
    auto abs = t.absolute_position(e.node);
    if (!abs) return abs.error();
    const ui::Node* n = t.get(e.node);
    const double base_x = abs->first - n->translate_x, base_y = abs->second - n->translate_y;
    if (auto ok = t.set_translation(e.node, s.box.x - base_x, s.box.y - base_y); !ok) return ok;
    if (auto ok = t.set_opacity(e.node, s.opacity); !ok) return ok;
    return t.set_occlusion(e.node, o.occlusion ? pack_occlusion(s.depth, o.occluded_opacity) : 0);
}

double WorldAnchors::occlusion_depth(const glm::dvec3& point, double bias) const {
    glm::dvec3 p = point;
    if (bias > 0 && finite(camera_)) {
        // Towards the camera: to its point, or against the view direction.
        const glm::dvec3 to_camera = camera_.w != 0 ? glm::dvec3(camera_) / camera_.w - point : -glm::dvec3(camera_);
        const double length = glm::length(to_camera);
        if (finite(length) && length > 0) p += to_camera * (std::min(bias, length) / length);
    }
    const glm::dvec4 clip = view_projection_ * glm::dvec4(p, 1.0);
    if (!finite(clip) || !(clip.w > 0)) return 0;  // at or behind the camera: nothing can be in front
    return std::clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
}

}  // namespace lucid::widgets

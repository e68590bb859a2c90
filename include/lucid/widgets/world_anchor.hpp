// WorldAnchors: widgets pinned to 3D points, for game HUDs (nameplates and
// health bars over objects). Each frame the application gives the camera's
// view-projection (and, optionally, the viewport rectangle the 3D view
// occupies); in every Context::frame, after layout and before paint, each
// anchored widget's point is projected and the widget placed on it:
//
//   widgets::WorldAnchors world(ctx);
//   auto& plate = ctx.make<Label>(ctx.root(), "Grimbold");
//   auto id = world.anchor(plate, {12, 3, -40}, {}).value();
//   for (;;) { (void)world.set_view_projection(proj * view);
//              (void)world.move(id, position_of_grimbold);
//              ctx.frame(list, cache); }
//
// Placement is a paint-only translation of the widget's root node
// (NodeTree::set_translation): a moving anchor moves the widget's cached
// instances and never lays out, shapes or paints it again. The widget leaves
// its parent's flow (it is anchored to the parent's top-left) and its
// visibility belongs to the anchor while anchored.
//
// Projection (all in double, so points at 1e7 units and degenerate matrices
// give no NaN): clip = view_projection * (point, 1). Hidden when any clip
// component is not finite, w <= 0 (behind the camera), or z is outside
// [-w, w] (nearer than the near plane or beyond the far plane; on a plane
// counts as inside). The point on screen is GL's viewport transform with y
// down: x = vx + (ndc.x + 1) / 2 * vw, y = vy + (1 - ndc.y) / 2 * vh, in the
// Ui's logical units. The widget's box is put with its pivot (a fraction of
// its size) on that point, plus the pixel offset.
//
// Off screen (the box does not meet the viewport): hidden, or with
// OffScreen::clamp the point is pulled along the line from the viewport's
// centre onto the viewport inset by edge_margin, the box kept inside that
// inset, and the anchor reports clamped with the direction to the real
// point (radians, 0 = right, pi/2 = down) for an arrow.
//
// Distance is the clip w: the eye-space depth for perspective projections
// (1 for orthographic ones). Fade: opacity 1 up to fade_near, 0 from fade_far,
// linear between, in 1/255 steps; it rewrites the alpha of the widget's
// instances only. Scale: a factor from 1 at scale_near to scale_min at
// scale_far, in steps of scale_step, handed to apply_scale when the step
// changes. Scaling changes sizes, so it re-lays out (and repaints) the widget
// in that frame; the anchor then places the new size.
//
// Occlusion by the scene: with `occlusion`, the widget is tested against
// the scene's depth buffer (FrameDesc::scene_depth, which the application
// passes to the Renderer) pixel by pixel, inside Lucid's one draw call:
// where scene geometry is nearer than the anchor, its pixels are multiplied
// by occluded_opacity (0 hides them). The widget counts as a billboard at
// its anchor's depth, the point moved occlusion_bias world units towards
// the camera first (so that a label on its object's surface is not hidden
// by that surface). The camera is the view-projection's centre of
// projection: inverse(vp) * (0, 0, 1, 0), a point for perspective
// projections and a direction for orthographic ones. Window depth is GL's
// default: ndc.z * 0.5 + 0.5 (clip control -1..1, depth range 0..1).
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include <lucid/text/error.hpp>
#include <lucid/ui/node_tree.hpp>

namespace lucid::widgets {

class Context;
class Widget;

enum class OffScreen : std::uint8_t {
    hide,   // the widget is hidden while its box is outside the viewport
    clamp,  // the widget stays on the viewport's edge, pointing at its point
};

struct WorldAnchorOptions {
    glm::dvec2 pivot{0.5, 1.0};   // the box's point on the anchor: (0, 0) top-left, (0.5, 1) bottom-centre
    glm::dvec2 offset{0, 0};      // logical px added on screen (y down), e.g. {0, -8} lifts it
    OffScreen off_screen = OffScreen::hide;
    double edge_margin = 8;       // clamp: inset from the viewport's edges, px
    bool fade = false;
    double fade_near = 0, fade_far = 0;     // distances; fade_far > fade_near
    bool scale = false;
    double scale_near = 0, scale_far = 0;   // distances; scale_far > scale_near
    double scale_min = 0.5;                 // at scale_far and beyond, in (0, 1]
    double scale_step = 0.125;              // quantum of the factor, in (0, 1]
    std::function<void(double)> apply_scale;  // required with scale: resizes the widget by the factor
    bool occlusion = false;
    float occluded_opacity = 0.25f;         // within [0, 1]: 0 hides what the scene covers
    double occlusion_bias = 0;              // world units towards the camera, >= 0
};

struct WorldAnchorState {
    bool visible = false;     // placed and shown this frame
    bool in_front = false;    // the point is in front of the camera, between near and far
    bool clamped = false;     // OffScreen::clamp moved it onto the viewport's edge
    double direction = 0;     // clamped: towards the real point, radians, 0 = right, pi/2 = down
    glm::dvec2 screen{0, 0};  // the projected point (in_front), logical px
    glm::dvec2 box{0, 0};     // the box's top-left as placed (visible), logical px
    double distance = 0;      // clip w
    float opacity = 1;
    double scale = 1;
    double depth = 0;         // occlusion: the window depth tested (biased), in [0, 1]; else 0
};

struct WorldAnchorId {
    std::uint32_t index = 0xffffffffu;
    std::uint32_t generation = 0;
    friend bool operator==(WorldAnchorId, WorldAnchorId) = default;
};

// What one projection gives, before any widget is involved (for tests and
// for applications that draw their own markers). nullopt: hidden (behind,
// outside near/far, or not finite).
struct ProjectedPoint {
    glm::dvec2 screen;
    double distance;
};
LUCID_API std::optional<ProjectedPoint> project_to_viewport(const glm::dmat4& view_projection, const glm::dvec3& point,
                                                            const glm::dvec4& viewport);

class LUCID_API WorldAnchors {
public:
    explicit WorldAnchors(Context& ctx);  // places its widgets in every ctx.frame
    ~WorldAnchors();
    WorldAnchors(const WorldAnchors&) = delete;
    WorldAnchors& operator=(const WorldAnchors&) = delete;

    // Every element finite; otherwise invalid_argument and the old one stays.
    // A finite but degenerate matrix (all zeros) is accepted: it hides everything.
    Status set_view_projection(const glm::dmat4& view_projection);
    Status set_view_projection(const glm::mat4& view_projection) { return set_view_projection(glm::dmat4(view_projection)); }
    // The 3D view's rectangle in the Ui's logical units (x, y, width, height);
    // finite, sizes > 0. Until set, the Ui's whole viewport.
    Status set_viewport(double x, double y, double width, double height);

    // The widget's root node is anchored; a widget anchored twice, a stale
    // one or bad options are invalid_argument.
    Result<WorldAnchorId> anchor(Widget& widget, const glm::dvec3& point, WorldAnchorOptions options = {});
    Status move(WorldAnchorId id, const glm::dvec3& point);  // finite
    Status set_options(WorldAnchorId id, WorldAnchorOptions options);
    Status remove(WorldAnchorId id);  // the widget stays where it is, visible, back at its laid-out place
    Result<WorldAnchorState> state(WorldAnchorId id) const;  // as of the last frame
    std::size_t size() const;

    // Places every anchor now (Context::frame calls it; tests may too).
    // Anchors whose widget was destroyed are dropped.
    Status update();

private:
    struct Entry {
        bool alive = false;
        std::uint32_t generation = 0;
        ui::NodeId node{};
        glm::dvec3 point{0};
        WorldAnchorOptions options{};
        WorldAnchorState state{};
        double applied_scale = 1;
    };
    Entry* find(WorldAnchorId id);
    const Entry* find(WorldAnchorId id) const;
    Status place(Entry& e, const glm::dvec4& viewport);
    double occlusion_depth(const glm::dvec3& point, double bias) const;

    Context& ctx_;
    std::uint64_t hook_ = 0;
    glm::dmat4 view_projection_{1.0};
    // The centre of projection, homogeneous: w != 0 a point (perspective),
    // w == 0 the direction away from the camera (orthographic); NaN: none.
    glm::dvec4 camera_{0, 0, 1, 0};
    std::optional<glm::dvec4> viewport_;
    std::vector<Entry> entries_;
};

LUCID_API Status check_world_anchor_options(const WorldAnchorOptions& options);

}  // namespace lucid::widgets

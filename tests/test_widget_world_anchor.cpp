// widgets/world_anchor: projection to exact pixels for a known
// view-projection; behind the camera, outside near/far and degenerate or
// huge projections are hidden with no NaN anywhere; off-screen anchors hide
// or clamp to the inset edge with the right direction; moving anchors
// translate (no layout, no paint) and equal a fresh paint; fade and scale;
// and a rendered nameplate read back from GL moves pixel for pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "support/widget_gl.hpp"
#include "support/widget_harness.hpp"
#include <lucid/widgets/widget.hpp>
#include <lucid/widgets/world_anchor.hpp>

namespace lucid::widgets {
namespace {

// A name over a health bar, in a rounded dark box.
class Nameplate : public Widget {
public:
    Nameplate(Context& ctx, ui::NodeId parent, std::string_view name, float health) : Widget(ctx, parent) {
        ui::NodeTree& t = tree();
        (void)t.set_direction(node(), ui::Direction::column);
        (void)t.set_padding(node(), ui::Edges::all(4));
        (void)t.set_gap(node(), 3);
        (void)t.set_fill(node(), Rgba8{10, 10, 20, 255});
        (void)t.set_radii(node(), CornerRadii::all(3));
        name_ = add_node(node());
        set_font_role(name_, ui::FontRoleName::body);
        (void)t.set_text(name_, name);
        (void)t.set_text_color(name_, Rgba8{255, 255, 255, 255});
        track_ = add_node(node());
        (void)t.set_width(track_, ui::Size::px(80));
        (void)t.set_height(track_, ui::Size::px(6));
        (void)t.set_fill(track_, Rgba8{40, 40, 40, 255});
        fill_ = add_node(track_);
        (void)t.set_width(fill_, ui::Size::percent(health * 100));
        (void)t.set_height(fill_, ui::Size::percent(100));
        (void)t.set_fill(fill_, Rgba8{0, 255, 0, 255});
    }
    ui::NodeId name_node() const { return name_; }
    ui::NodeId fill_node() const { return fill_; }

private:
    ui::NodeId name_, track_, fill_;
};

// Camera at the origin looking down -z: clip = (x, y, -2z - 3, -z), so
// ndc = (x / -z, y / -z), near plane at z = -1, far plane at z = -3, all exact.
glm::dmat4 exact_projection() {
    glm::dmat4 m(0.0);
    m[0][0] = 1;
    m[1][1] = 1;
    m[2][2] = -2;
    m[3][2] = -3;
    m[2][3] = -1;
    return m;
}

bool all_finite(const std::vector<Instance>& instances) {
    for (const Instance& i : instances) {
        for (float v : {i.x, i.y, i.width, i.height, i.param0, i.param1}) {
            if (!std::isfinite(v)) return false;
        }
    }
    return true;
}

struct WorldAnchorTest : ::testing::Test {
    test::WidgetHarness h{800, 600};
    WorldAnchors world{h.ctx};
    Nameplate& plate = h.ctx.make<Nameplate>(h.ctx.root(), "Grimbold", 0.75f);

    void SetUp() override { ASSERT_TRUE(world.set_view_projection(exact_projection()).ok()); }
    const ui::Node& node(ui::NodeId n) { return *h.ctx.tree().get(n); }
    WorldAnchorState state(WorldAnchorId id) { return world.state(id).value(); }
    // Instances the plate's nodes hold in the list, with no NaN.
    void expect_no_nan() { EXPECT_TRUE(all_finite(h.list.flattened())); }
};

TEST_F(WorldAnchorTest, ProjectsToExactPixels) {
    const glm::dvec4 viewport{0, 0, 800, 600};
    // (1, 0.5, -2): ndc (0.5, 0.25) -> x = 1.5 / 2 * 800, y = 0.75 / 2 * 600.
    const auto p = project_to_viewport(exact_projection(), {1, 0.5, -2}, viewport);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->screen.x, 600);
    EXPECT_EQ(p->screen.y, 225);
    EXPECT_EQ(p->distance, 2);
    const auto q = project_to_viewport(exact_projection(), {-0.5, -0.25, -2}, {100, 50, 400, 300});
    ASSERT_TRUE(q);
    EXPECT_EQ(q->screen.x, 100 + 0.75 / 2 * 400);  // ndc (-0.25, -0.125)
    EXPECT_EQ(q->screen.y, 50 + 1.125 / 2 * 300);

    WorldAnchorOptions o;
    o.offset = {0, -4};  // bottom-centre (the default pivot), 4 px above the point
    const WorldAnchorId id = world.anchor(plate, {1, 0.5, -2}, o).value();
    h.frame();
    const ui::Node& n = node(plate.node());
    ASSERT_GT(n.rect.width, 80);
    const WorldAnchorState s = state(id);
    EXPECT_TRUE(s.visible);
    EXPECT_FALSE(s.clamped);
    EXPECT_EQ(s.box.x, 600 - n.rect.width / 2.0);
    EXPECT_EQ(s.box.y, 225 - n.rect.height - 4.0);
    EXPECT_EQ(n.abs_x, s.box.x);
    EXPECT_EQ(n.abs_y, s.box.y);
    // Top-left pivot on a sub-viewport.
    ASSERT_TRUE(world.set_viewport(100, 50, 400, 300).ok());
    o.pivot = {0, 0};
    o.offset = {0, 0};
    ASSERT_TRUE(world.set_options(id, o).ok());
    ASSERT_TRUE(world.move(id, {-0.5, -0.25, -2}).ok());
    h.frame();
    EXPECT_EQ(node(plate.node()).abs_x, 250);
    EXPECT_EQ(node(plate.node()).abs_y, 50 + 1.125 / 2 * 300);
}

TEST_F(WorldAnchorTest, BehindTheCameraOrOutsideNearAndFarIsHidden) {
    WorldAnchorOptions o;
    o.off_screen = OffScreen::clamp;  // even clamped anchors hide behind the camera
    const WorldAnchorId id = world.anchor(plate, {0, 0, -2}, o).value();
    h.frame();
    ASSERT_TRUE(state(id).visible);
    const std::size_t shown = h.list.size();
    struct Case { glm::dvec3 p; bool visible; const char* what; };
    const Case cases[] = {
        {{0, 0, 2}, false, "behind"},           {{0, 0, 0}, false, "at the eye (w = 0)"},
        {{0, 0, -1}, true, "on the near plane"}, {{0, 0, -0.999}, false, "nearer than near"},
        {{0, 0, -3}, true, "on the far plane"},  {{0, 0, -3.001}, false, "beyond far"},
        {{5, 5, 4}, false, "behind, off axis"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        ASSERT_TRUE(world.move(id, c.p).ok());
        h.frame();
        EXPECT_EQ(state(id).visible, c.visible);
        EXPECT_EQ(state(id).in_front, c.visible);
        EXPECT_EQ(node(plate.node()).layout.visible, c.visible);
        // Hidden: none of its instances are drawn.
        EXPECT_EQ(h.list.size() < shown, !c.visible);
        expect_no_nan();
    }
}

TEST_F(WorldAnchorTest, OffScreenHidesByDefault) {
    const WorldAnchorId id = world.anchor(plate, {3, 0, -1}, {}).value();  // ndc x = 3
    h.frame();
    EXPECT_TRUE(state(id).in_front);
    EXPECT_FALSE(state(id).visible);
    EXPECT_FALSE(node(plate.node()).layout.visible);
    // Its box just meeting the right edge (the point 1 px right of it, pivot centred): shown.
    const double w = node(plate.node()).rect.width;
    const double x = (800 + w / 2 - 1) / 400 - 1;  // ndc of that point
    ASSERT_TRUE(world.move(id, {x * 1.5, 0, -1.5}).ok());
    h.frame();
    EXPECT_TRUE(state(id).visible);
}

TEST_F(WorldAnchorTest, OffScreenClampsToTheInsetEdgeWithItsDirection) {
    WorldAnchorOptions o;
    o.off_screen = OffScreen::clamp;
    o.edge_margin = 8;
    const WorldAnchorId id = world.anchor(plate, {3, 0, -1}, o).value();  // screen (1600, 300)
    h.frame();
    const ui::Node& n = node(plate.node());
    WorldAnchorState s = state(id);
    EXPECT_TRUE(s.visible);
    EXPECT_TRUE(s.clamped);
    EXPECT_EQ(s.screen.x, 1600);
    EXPECT_EQ(s.direction, 0);  // straight right
    EXPECT_EQ(n.abs_x, 800 - 8 - n.rect.width);  // its right edge on the inset
    EXPECT_EQ(n.abs_y, 300 - n.rect.height);     // still bottom-centred on the line
    // Up and left, beyond the corner: the direction to (-800, -600) from the
    // centre, and the box in the inset's top-left corner.
    ASSERT_TRUE(world.move(id, {-3, 3, -1}).ok());
    h.frame();
    s = state(id);
    EXPECT_TRUE(s.clamped);
    EXPECT_DOUBLE_EQ(s.direction, std::atan2(-900.0, -1200.0));
    EXPECT_EQ(n.abs_x, 8);
    EXPECT_EQ(n.abs_y, 8);
    // Below the screen, straight down: pi / 2, the box's bottom on the inset.
    ASSERT_TRUE(world.move(id, {0, -3, -1}).ok());
    h.frame();
    s = state(id);
    EXPECT_DOUBLE_EQ(s.direction, std::acos(0.0));
    EXPECT_EQ(n.abs_y, 600 - 8 - n.rect.height);
    EXPECT_EQ(n.abs_x, 400 - n.rect.width / 2.0);
    // Back on screen: not clamped, on its point.
    ASSERT_TRUE(world.move(id, {0, 0, -2}).ok());
    h.frame();
    EXPECT_FALSE(state(id).clamped);
    EXPECT_EQ(n.abs_y, 300 - n.rect.height);
}

TEST_F(WorldAnchorTest, FarAndDegenerateProjectionsGiveNoNaN) {
    WorldAnchorOptions o;
    o.off_screen = OffScreen::clamp;
    o.occlusion = true;  // its depth and bias must stay finite too
    o.occlusion_bias = 1;
    const WorldAnchorId id = world.anchor(plate, {0, 0, -2}, o).value();
    h.frame();
    // 1e7 units away from the origin, with the camera there too (float and double matrices).
    const glm::dvec3 eye{1e7, 2e7, -1e7};
    const glm::dmat4 view = glm::lookAt(eye, eye + glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
    const glm::dmat4 proj = glm::perspective(glm::radians(60.0), 800.0 / 600.0, 0.1, 1e9);
    ASSERT_TRUE(world.set_view_projection(proj * view).ok());
    ASSERT_TRUE(world.move(id, eye + glm::dvec3(0, 0, -50)).ok());
    h.frame();
    EXPECT_TRUE(state(id).visible);
    EXPECT_NEAR(state(id).screen.x, 400, 1e-6);  // straight ahead: the centre, within 1e-6 px
    EXPECT_NEAR(state(id).screen.y, 300, 1e-6);
    EXPECT_NEAR(state(id).distance, 50, 1e-6);
    {
        // Tested 1 unit nearer, at 49: GL's depth of a glm::perspective(0.1, 1e9) point.
        const double n = 0.1, f = 1e9, d = 49;
        const double ndc = (f + n) / (f - n) - 2 * f * n / ((f - n) * d);
        EXPECT_NEAR(state(id).depth, ndc * 0.5 + 0.5, 1e-9);
    }
    expect_no_nan();
    // A point 1e7 units ahead of a camera at the origin.
    ASSERT_TRUE(world.set_view_projection(glm::mat4(proj)).ok());
    ASSERT_TRUE(world.move(id, {1e6, 0, -1e7}).ok());
    h.frame();
    EXPECT_TRUE(state(id).visible);
    expect_no_nan();

    struct Case { glm::dmat4 m; const char* what; };
    glm::dmat4 tiny_w(0.0);  // w = 1e-300: finite, but the point is astronomically far off screen
    tiny_w[0][0] = 1;
    tiny_w[3][3] = 1e-300;
    glm::dmat4 overflow = tiny_w;  // x / w overflows to infinity
    overflow[0][0] = 1e300;
    for (const Case& c : {Case{glm::dmat4(0.0), "all zero"}, Case{tiny_w, "w = 1e-300"}, Case{overflow, "x / w = inf"}}) {
        SCOPED_TRACE(c.what);
        ASSERT_TRUE(world.set_view_projection(c.m).ok());
        ASSERT_TRUE(world.move(id, {1, 0, 0}).ok());
        h.frame();
        const WorldAnchorState s = state(id);
        EXPECT_TRUE(std::isfinite(s.box.x) && std::isfinite(s.box.y) && std::isfinite(s.direction));
        EXPECT_TRUE(s.depth >= 0 && s.depth <= 1) << s.depth;
        const ui::Node& n = node(plate.node());
        EXPECT_TRUE(std::isfinite(n.abs_x) && std::isfinite(n.abs_y));
        expect_no_nan();
        if (c.m == glm::dmat4(0.0)) {
            EXPECT_FALSE(s.visible);
        }
        if (c.m == tiny_w) {  // clamped onto the right edge, pointing right
            EXPECT_TRUE(s.clamped);
            EXPECT_EQ(s.direction, 0);
            EXPECT_EQ(n.abs_x, 800 - 8 - n.rect.width);
        }
        if (c.m == overflow) {
            EXPECT_FALSE(s.visible);
        }
    }
    // Matrices with NaN or Inf are refused; the last good one stays.
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (double bad : {nan, inf}) {
        glm::dmat4 m = exact_projection();
        m[1][2] = bad;
        const Status st = world.set_view_projection(m);
        ASSERT_FALSE(st.ok());
        EXPECT_NE(st.error().message.find("must be finite"), std::string::npos);
        EXPECT_FALSE(project_to_viewport(m, {0, 0, -2}, {0, 0, 800, 600}));  // hidden if used directly
    }
    EXPECT_FALSE(world.set_view_projection(glm::mat4(std::numeric_limits<float>::quiet_NaN())).ok());
    ASSERT_TRUE(world.set_view_projection(exact_projection()).ok());
    ASSERT_TRUE(world.move(id, {0, 0, -2}).ok());
    h.frame();
    EXPECT_TRUE(state(id).visible);
}

TEST_F(WorldAnchorTest, MovingAnchorsTranslateWithoutLayoutOrPaint) {
    Nameplate& b = h.ctx.make<Nameplate>(h.ctx.root(), "Ysolde", 0.3f);
    Nameplate& c = h.ctx.make<Nameplate>(h.ctx.root(), "Orc #12", 1.0f);
    const WorldAnchorId ids[] = {world.anchor(plate, {0, 0, -2}, {}).value(), world.anchor(b, {0.5, 0, -2}, {}).value(),
                                 world.anchor(c, {-0.5, 0.2, -2}, {}).value()};
    h.frame();
    for (int k = 1; k <= 12; ++k) {
        const double t = k * 0.0371;
        for (int i = 0; i < 3; ++i) ASSERT_TRUE(world.move(ids[i], {0.3 * i - 0.3 + t, 0.1 * i - t, -2 + t}).ok());
        ASSERT_TRUE(h.frame());
        const ui::FrameStats& s = h.ctx.ui().stats();
        EXPECT_EQ(s.layout_calls, 0u) << k;
        EXPECT_EQ(s.paint_calls, 0u) << k;
        EXPECT_EQ(s.translated, 3u * 4);  // 3 plates of 4 nodes
    }
    // Nothing moved: nothing happens.
    EXPECT_FALSE(h.frame());

    // A fresh context with the plates placed there from the start paints the same bytes.
    test::WidgetHarness fresh{800, 600};
    WorldAnchors fresh_world{fresh.ctx};
    ASSERT_TRUE(fresh_world.set_view_projection(exact_projection()).ok());
    Nameplate* plates[] = {&fresh.ctx.make<Nameplate>(fresh.ctx.root(), "Grimbold", 0.75f),
                           &fresh.ctx.make<Nameplate>(fresh.ctx.root(), "Ysolde", 0.3f),
                           &fresh.ctx.make<Nameplate>(fresh.ctx.root(), "Orc #12", 1.0f)};
    const double t = 12 * 0.0371;
    for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(fresh_world.anchor(*plates[i], {0.3 * i - 0.3 + t, 0.1 * i - t, -2 + t}, {}).ok());
    }
    fresh.frame();
    EXPECT_GT(fresh.ctx.ui().stats().paint_calls, 0u);
    const auto a = h.list.flattened(), f = fresh.list.flattened();
    ASSERT_EQ(a.size(), f.size());
    EXPECT_EQ(std::memcmp(a.data(), f.data(), a.size() * sizeof(Instance)), 0);
}

TEST_F(WorldAnchorTest, FadeChangesAlphaOnly) {
    WorldAnchorOptions o;
    o.fade = true;
    o.fade_near = 1.5;
    o.fade_far = 2.5;
    const WorldAnchorId id = world.anchor(plate, {0, 0, -1.2}, o).value();
    h.frame();
    EXPECT_EQ(state(id).opacity, 1);
    const std::vector<Instance> near = h.list.flattened();
    ASSERT_TRUE(world.move(id, {0, 0, -2}).ok());  // halfway: 128/255
    h.frame();
    EXPECT_EQ(state(id).opacity, 128.0f / 255);
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 0u);
    const ui::Node& fill = node(plate.fill_node());
    const Instance& bar = h.list.layer_instances(Layer::content)[fill.first_instance];
    EXPECT_EQ(bar.color >> 24, static_cast<std::uint32_t>(std::lround(255 * (128.0f / 255))));
    EXPECT_EQ(bar.color & 0xffffffu, pack_rgba8(Rgba8{0, 255, 0, 0}));
    ASSERT_TRUE(world.move(id, {0, 0, -2.9}).ok());
    h.frame();
    EXPECT_EQ(state(id).opacity, 0);
}

TEST_F(WorldAnchorTest, DistanceScaleRelaysOutAndPlacesTheNewSize) {
    const float body = node(plate.name_node()).layout.font_size;
    WorldAnchorOptions o;
    o.scale = true;
    o.scale_near = 1;
    o.scale_far = 3;
    o.scale_min = 0.5;
    o.scale_step = 0.25;
    o.apply_scale = [&](double f) { (void)h.ctx.tree().set_font_size(plate.name_node(), static_cast<float>(body * f)); };
    const WorldAnchorId id = world.anchor(plate, {0, 0, -1}, o).value();
    h.frame();
    EXPECT_EQ(state(id).scale, 1);
    const float wide = node(plate.node()).rect.width;
    ASSERT_TRUE(world.move(id, {0, 0, -3}).ok());
    h.frame();
    EXPECT_EQ(state(id).scale, 0.5);
    EXPECT_EQ(node(plate.name_node()).layout.font_size, body * 0.5f);
    EXPECT_GT(h.ctx.ui().stats().layout_calls, 0u);  // documented: scaling re-lays out
    const ui::Node& n = node(plate.node());
    EXPECT_LE(n.rect.width, wide);
    EXPECT_EQ(n.abs_x, 400 - n.rect.width / 2.0);  // placed by its new size in the same frame
    EXPECT_EQ(n.abs_y, 300 - n.rect.height);
    // Within one step: nothing is rescaled, so nothing is laid out.
    ASSERT_TRUE(world.move(id, {0.01, 0, -2.9}).ok());
    h.frame();
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);
}

TEST_F(WorldAnchorTest, BadInputsAreRefusedWithReasons) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(world.anchor(plate, {nan, 0, 0}, {}).ok());
    WorldAnchorOptions o;
    o.pivot = {nan, 0};
    EXPECT_FALSE(world.anchor(plate, {0, 0, -2}, o).ok());
    o = {};
    o.edge_margin = -1;
    EXPECT_FALSE(world.anchor(plate, {0, 0, -2}, o).ok());
    o = {};
    o.fade = true;
    o.fade_near = 5;
    o.fade_far = 5;
    auto r = world.anchor(plate, {0, 0, -2}, o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("fade_near < fade_far"), std::string::npos) << r.error().message;
    o = {};
    o.scale = true;
    o.scale_near = 1;
    o.scale_far = 2;
    r = world.anchor(plate, {0, 0, -2}, o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("apply_scale"), std::string::npos) << r.error().message;
    EXPECT_FALSE(world.set_viewport(0, 0, 0, 100).ok());
    EXPECT_FALSE(world.set_viewport(nan, 0, 10, 100).ok());

    const WorldAnchorId id = world.anchor(plate, {0, 0, -2}, {}).value();
    EXPECT_FALSE(world.anchor(plate, {0, 0, -2}, {}).ok());  // twice
    EXPECT_FALSE(world.move(id, {0, nan, 0}).ok());
    EXPECT_FALSE(world.move(WorldAnchorId{}, {0, 0, -2}).ok());
    EXPECT_EQ(world.size(), 1u);
    h.frame();
    // The widget destroyed: its anchor is dropped at the next frame, the id goes stale.
    h.ctx.destroy(plate);
    h.frame();
    EXPECT_EQ(world.size(), 0u);
    EXPECT_FALSE(world.state(id).ok());
    EXPECT_FALSE(world.move(id, {0, 0, -2}).ok());
}

TEST_F(WorldAnchorTest, RemovingAnAnchorRestoresTheWidget) {
    const WorldAnchorId id = world.anchor(plate, {0, 0, 2}, {}).value();  // behind: hidden
    h.frame();
    EXPECT_FALSE(node(plate.node()).layout.visible);
    ASSERT_TRUE(world.remove(id).ok());
    h.frame();
    EXPECT_TRUE(node(plate.node()).layout.visible);
    EXPECT_EQ(node(plate.node()).abs_x, 0);
    EXPECT_FALSE(world.remove(id).ok());
}

TEST_F(WorldAnchorTest, OcclusionTestsTheAnchorsBiasedDepthInEveryInstance) {
    // exact_projection: the camera at the origin; (0, 0, -2) has clip z 1,
    // w 2, so window depth (0.5 + 1) / 2 = 0.75.
    Nameplate& other = h.ctx.make<Nameplate>(h.ctx.root(), "Ysolde", 0.3f);
    WorldAnchorOptions o;
    o.occlusion = true;
    o.occluded_opacity = 0.3f;
    const WorldAnchorId id = world.anchor(plate, {0, 0, -2}, o).value();
    const WorldAnchorId plain = world.anchor(other, {0.5, 0, -2}, {}).value();
    h.frame();
    EXPECT_EQ(state(id).depth, 0.75);
    EXPECT_EQ(state(plain).depth, 0);
    auto words_of = [&](const Widget& w) {
        std::vector<std::uint32_t> words;
        const auto content = h.list.layer_instances(Layer::content);
        std::vector<ui::NodeId> stack{w.node()}, children;
        while (!stack.empty()) {
            const ui::NodeId at = stack.back();
            stack.pop_back();
            const ui::Node& n = node(at);
            for (std::size_t k = 0; k < n.instances.size(); ++k) words.push_back(content[n.first_instance + k].occlusion);
            EXPECT_TRUE(h.ctx.tree().children(at, children).ok());
            stack.insert(stack.end(), children.begin(), children.end());
        }
        return words;
    };
    const auto words = words_of(plate);
    ASSERT_GT(words.size(), 3u);  // box, name, track, fill
    for (std::uint32_t w : words) EXPECT_EQ(w, pack_occlusion(0.75, 0.3f));
    for (std::uint32_t w : words_of(other)) EXPECT_EQ(w, 0u);

    // Moving rewrites the words with the slots: no layout, no paint.
    ASSERT_TRUE(world.move(id, {0.1, 0, -1.5}).ok());  // clip z 0: depth 0.5
    h.frame();
    EXPECT_EQ(state(id).depth, 0.5);
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 0u);
    for (std::uint32_t w : words_of(plate)) EXPECT_EQ(w, pack_occlusion(0.5, 0.3f));

    // The bias moves the point towards the camera along its ray: (1, 0, -2)
    // by a quarter of its distance is (0.75, 0, -1.5), depth 0.5 again.
    o.occlusion_bias = std::sqrt(5.0) / 4;
    ASSERT_TRUE(world.set_options(id, o).ok());
    ASSERT_TRUE(world.move(id, {1, 0, -2}).ok());
    h.frame();
    EXPECT_EQ(state(id).depth, 0.5);
    // A bias past the camera: at the camera nothing is in front, no test.
    o.occlusion_bias = 10;
    ASSERT_TRUE(world.set_options(id, o).ok());
    h.frame();
    EXPECT_EQ(state(id).depth, 0);
    for (std::uint32_t w : words_of(plate)) EXPECT_EQ(w, 0u);

    // Orthographic: the bias runs against the view direction. glm::ortho's
    // z maps -1 -> near, -3 -> far: (0, 0, -2) is at depth 0.5, 0.5 nearer 0.25.
    ASSERT_TRUE(world.set_view_projection(glm::ortho(-4.0, 4.0, -3.0, 3.0, 1.0, 3.0)).ok());
    o.occlusion_bias = 0.5;
    ASSERT_TRUE(world.set_options(id, o).ok());
    ASSERT_TRUE(world.move(id, {0, 0, -2}).ok());
    h.frame();
    EXPECT_NEAR(state(id).depth, 0.25, 1e-12);

    // Turned off or removed: the words are cleared.
    o.occlusion = false;
    ASSERT_TRUE(world.set_options(id, o).ok());
    h.frame();
    for (std::uint32_t w : words_of(plate)) EXPECT_EQ(w, 0u);
    o.occlusion = true;
    ASSERT_TRUE(world.set_options(id, o).ok());
    h.frame();
    ASSERT_TRUE(world.remove(id).ok());
    h.frame();
    for (std::uint32_t w : words_of(plate)) EXPECT_EQ(w, 0u);
}

TEST_F(WorldAnchorTest, BadOcclusionOptionsAreRefused) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    WorldAnchorOptions o;
    o.occlusion = true;
    o.occluded_opacity = 1.5f;
    auto r = world.anchor(plate, {0, 0, -2}, o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("occluded_opacity"), std::string::npos) << r.error().message;
    o.occluded_opacity = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(world.anchor(plate, {0, 0, -2}, o).ok());
    o.occluded_opacity = 0;
    o.occlusion_bias = -1;
    r = world.anchor(plate, {0, 0, -2}, o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("occlusion_bias"), std::string::npos) << r.error().message;
    o.occlusion_bias = nan;
    EXPECT_FALSE(world.anchor(plate, {0, 0, -2}, o).ok());
    // A degenerate projection with a bias: hidden, and no NaN in the words.
    o.occlusion_bias = 1;
    const WorldAnchorId id = world.anchor(plate, {0, 0, -2}, {}).value();
    ASSERT_TRUE(world.set_options(id, o).ok());
    ASSERT_TRUE(world.set_view_projection(glm::dmat4(0.0)).ok());
    h.frame();
    EXPECT_FALSE(state(id).visible);
    EXPECT_EQ(state(id).depth, 0);
}

struct WorldAnchorPixels : test::WidgetGlTest {};

// A nameplate rendered by the real renderer, moved by whole pixels: the
// second image is the first one shifted, pixel for pixel.
TEST_F(WorldAnchorPixels, ARenderedNameplateMovesPixelForPixel) {
    test::WidgetHarness h{320, 200};
    WorldAnchors world{h.ctx};
    ASSERT_TRUE(world.set_view_projection(exact_projection()).ok());
    Nameplate& plate = h.ctx.make<Nameplate>(h.ctx.root(), "Grimbold", 0.5f);
    WorldAnchorOptions o;
    o.pivot = {0, 0};
    // ndc (-0.5, 0.5) -> (80, 50) on the 320x200 target.
    const WorldAnchorId id = world.anchor(plate, {-1, 1, -2}, o).value();
    const test::WidgetImage first = render_widgets(h, 320, 200, "world_anchor_at_80_50");
    const ui::Node& fill = *h.ctx.tree().get(plate.fill_node());
    // The health bar's fill is pure green inside, the plate dark; far from it, the window colour.
    const int fx = static_cast<int>(fill.abs_x) + 5, fy = static_cast<int>(fill.abs_y) + 3;
    EXPECT_LE(test::color_distance(first.at(fx, fy), Rgba8{0, 255, 0, 255}), 1);
    EXPECT_LE(test::color_distance(first.at(82, 52), Rgba8{10, 10, 20, 255}), 1);
    const Rgba8 window = h.ctx.theme().color(ui::ColorRole::window);
    EXPECT_LE(test::color_distance(first.at(300, 190), window), 1);
    // Some text pixels are bright in the name's row.
    const ui::Node& name = *h.ctx.tree().get(plate.name_node());
    int bright = 0;
    for (int y = static_cast<int>(name.abs_y); y < static_cast<int>(name.abs_y + name.rect.height); ++y) {
        for (int x = static_cast<int>(name.abs_x); x < static_cast<int>(name.abs_x + name.rect.width); ++x) {
            bright += first.at(x, y).g > 160;
        }
    }
    EXPECT_GT(bright, 20);

    // 40 px right, 30 px down: ndc (-0.25, 0.2).
    ASSERT_TRUE(world.move(id, {-0.5, 0.4, -2}).ok());
    const test::WidgetImage second = render_widgets(h, 320, 200, "world_anchor_at_120_80");
    EXPECT_EQ(h.ctx.ui().stats().paint_calls, 0u);
    EXPECT_EQ(h.ctx.ui().stats().layout_calls, 0u);
    const int w = static_cast<int>(h.ctx.tree().get(plate.node())->rect.width) + 2;
    const int ht = static_cast<int>(h.ctx.tree().get(plate.node())->rect.height) + 2;
    int differing = 0;
    for (int y = 48; y < 50 + ht; ++y) {
        for (int x = 78; x < 80 + w; ++x) differing += first.at(x, y) != second.at(x + 40, y + 30);
    }
    EXPECT_EQ(differing, 0);
    EXPECT_LE(test::color_distance(second.at(82, 52), window), 1);  // it left its old place
}

}  // namespace
}  // namespace lucid::widgets

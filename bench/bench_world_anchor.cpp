// World-anchored nameplates (a name over a health bar) that all move every
// frame, 10, 100 and 1,000 of them on a 1920x1080 HUD:
//
//   BM_AnchorsMove      WorldAnchors: each plate's instances are translated
//                       (no layout, no paint);
//   BM_LayoutPositioned the same plates placed through layout instead
//                       (NodeTree::set_anchor offsets each frame): the
//                       plates lay out and repaint every frame;
//   BM_Recreated        the plates destroyed and made again every frame;
//   BM_AnchorsMoveOccluded  as BM_AnchorsMove with occlusion by the scene's
//                       depth on: each plate's depth is projected too and its
//                       occlusion word written with its slots.
//
// Time: the toolkit's CPU time per frame (moving the points or setting the
// offsets, then Context::frame), glyph cache warm. Counters: bytes_changed,
// the instance bytes the DrawList marks dirty in one frame (what the
// renderer's sub-data upload sends; a rebuilt list is all dirty), plates,
// and the frame's layout, paint and translate counts (Ui::stats).
//
//   build/bench/bench_world_anchor --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include <lucid/text/glyph_atlas.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/widgets/context.hpp>
#include <lucid/widgets/widget.hpp>
#include <lucid/widgets/world_anchor.hpp>

using namespace lucid;
using namespace lucid::widgets;

namespace {

constexpr float viewport_w = 1920, viewport_h = 1080;

int fail(const std::string& message) {
    std::fprintf(stderr, "bench_world_anchor: %s\n", message.c_str());
    std::exit(1);
}

class Nameplate : public Widget {
public:
    Nameplate(Context& ctx, ui::NodeId parent, const std::string& name, float health) : Widget(ctx, parent) {
        ui::NodeTree& t = tree();
        (void)t.set_anchor(node(), ui::Anchor::top_left);
        (void)t.set_direction(node(), ui::Direction::column);
        (void)t.set_padding(node(), ui::Edges::all(4));
        (void)t.set_gap(node(), 3);
        (void)t.set_fill(node(), Rgba8{10, 10, 20, 220});
        (void)t.set_radii(node(), CornerRadii::all(3));
        const ui::NodeId label = add_node(node());
        set_font_role(label, ui::FontRoleName::body);
        (void)t.set_text(label, name);
        (void)t.set_text_color(label, Rgba8{255, 240, 200, 255});
        const ui::NodeId track = add_node(node());
        (void)t.set_width(track, ui::Size::px(80));
        (void)t.set_height(track, ui::Size::px(6));
        (void)t.set_fill(track, Rgba8{40, 40, 40, 255});
        const ui::NodeId fill = add_node(track);
        (void)t.set_width(fill, ui::Size::percent(health * 100));
        (void)t.set_height(fill, ui::Size::percent(100));
        (void)t.set_fill(fill, Rgba8{220, 40, 40, 255});
    }
};

struct Shared {
    std::unique_ptr<Font> sans;
    std::optional<FontFallback> fonts;
    GlyphAtlas atlas;
    std::optional<GlyphCache> cache;
};

Shared& shared() {
    static std::unique_ptr<Shared> s = [] {
        auto out = std::make_unique<Shared>();
        auto sans = Font::load_file(std::string(LUCID_DEJAVU_DIR) + "/DejaVuSans.ttf");
        if (!sans) fail(sans.error().message);
        out->sans = std::make_unique<Font>(std::move(sans).value());
        out->fonts.emplace(FontFallback::create({out->sans.get()}).value());
        out->cache.emplace(out->atlas);
        return out;
    }();
    return *s;
}

std::string plate_name(int i) { return "Raider " + std::to_string(i + 1) + " of the Ashen Vale"; }

// N plates, their world points on a grid 20 units ahead, circling a little each frame.
struct Hud {
    ui::MemoryPlatform platform;
    Context ctx;
    WorldAnchors world{ctx};
    DrawList list;
    std::vector<Nameplate*> plates;
    std::vector<WorldAnchorId> ids;
    glm::dmat4 view_projection;
    int count;
    int frame_no = 0;

    explicit Hud(int n) : ctx({ui::Theme::dark(), {&*shared().fonts, &*shared().fonts}, &platform}), count(n) {
        ctx.handle(ui::Resize{viewport_w, viewport_h});
        const glm::dmat4 view = glm::lookAt(glm::dvec3(0, 0, 0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
        view_projection = glm::perspective(glm::radians(60.0), double(viewport_w) / viewport_h, 0.1, 1000.0) * view;
        if (auto ok = world.set_view_projection(view_projection); !ok) fail(ok.error().message);
        make_plates(true);
    }

    void make_plates(bool anchored) {
        for (int i = 0; i < count; ++i) {
            plates.push_back(&ctx.make<Nameplate>(ctx.root(), plate_name(i), 0.2f + 0.8f * float(i % 10) / 10));
            if (anchored) ids.push_back(world.anchor(*plates.back(), point(i, 0), {}).value());
        }
    }

    glm::dvec3 point(int i, int frame) const {
        const int side = static_cast<int>(std::ceil(std::sqrt(double(count))));
        const double gx = (i % side) / double(side) - 0.5, gy = (i / side) / double(side) - 0.5;
        const double a = frame * 0.05 + i;
        return {gx * 20 + 0.3 * std::cos(a), gy * 11 + 0.3 * std::sin(a), -20};
    }

    Result<bool> frame() {
        shared().cache->begin_frame();
        return ctx.frame(list, *shared().cache);
    }

    // Dirty bytes of this frame, then marked uploaded as the renderer would.
    std::size_t take_dirty_bytes() {
        std::size_t n = 0;
        for (Layer l : {Layer::content, Layer::overlay, Layer::popup, Layer::tooltip}) {
            for (const InstanceRange& r : list.dirty_ranges(l)) n += r.count * sizeof(Instance);
        }
        list.mark_uploaded();
        return n;
    }
};

void must(const Result<bool>& r) {
    if (!r) fail(r.error().message);
}

void set_counters(benchmark::State& state, Hud& hud, double bytes) {
    state.counters["bytes_changed"] = bytes;
    state.counters["plates"] = hud.count;
    state.counters["layout_calls"] = hud.ctx.ui().stats().layout_calls;
    state.counters["paint_calls"] = hud.ctx.ui().stats().paint_calls;
    state.counters["translated"] = hud.ctx.ui().stats().translated;
}

std::unique_ptr<Hud> ready(int n) {
    auto hud = std::make_unique<Hud>(n);
    must(hud->frame());
    hud->take_dirty_bytes();
    return hud;
}

// Every anchor moves every frame.
void move_every_frame(benchmark::State& state, Hud& hud) {
    std::size_t bytes = 0;
    for (auto _ : state) {
        ++hud.frame_no;
        for (int i = 0; i < hud.count; ++i) (void)hud.world.move(hud.ids[i], hud.point(i, hud.frame_no));
        must(hud.frame());
        bytes = hud.take_dirty_bytes();
    }
    set_counters(state, hud, static_cast<double>(bytes));
}

void BM_AnchorsMove(benchmark::State& state) { move_every_frame(state, *ready(static_cast<int>(state.range(0)))); }

void BM_AnchorsMoveOccluded(benchmark::State& state) {
    auto hud = ready(static_cast<int>(state.range(0)));
    WorldAnchorOptions occluded;
    occluded.occlusion = true;
    occluded.occlusion_bias = 0.5;
    for (auto id : hud->ids) (void)hud->world.set_options(id, occluded);
    must(hud->frame());
    hud->take_dirty_bytes();
    move_every_frame(state, *hud);
}

// The same screen positions, reached through layout offsets.
void BM_LayoutPositioned(benchmark::State& state) {
    auto hud = ready(static_cast<int>(state.range(0)));
    for (auto id : hud->ids) (void)hud->world.remove(id);
    must(hud->frame());
    hud->take_dirty_bytes();
    std::size_t bytes = 0;
    for (auto _ : state) {
        ++hud->frame_no;
        for (int i = 0; i < hud->count; ++i) {
            const auto p = project_to_viewport(hud->view_projection, hud->point(i, hud->frame_no),
                                               {0, 0, viewport_w, viewport_h});
            const ui::Node* n = hud->ctx.tree().get(hud->plates[i]->node());
            const double x = p ? p->screen.x - n->rect.width / 2.0 : 0, y = p ? p->screen.y - n->rect.height : 0;
            (void)hud->ctx.tree().set_anchor(hud->plates[i]->node(), ui::Anchor::top_left, float(x), float(y));
        }
        must(hud->frame());
        bytes = hud->take_dirty_bytes();
    }
    set_counters(state, *hud, static_cast<double>(bytes));
}

void BM_Recreated(benchmark::State& state) {
    auto hud = ready(static_cast<int>(state.range(0)));
    std::size_t bytes = 0;
    for (auto _ : state) {
        ++hud->frame_no;
        for (auto id : hud->ids) (void)hud->world.remove(id);
        for (Nameplate* p : hud->plates) hud->ctx.destroy(*p);
        hud->plates.clear();
        hud->ids.clear();
        hud->make_plates(false);
        for (int i = 0; i < hud->count; ++i) {
            hud->ids.push_back(hud->world.anchor(*hud->plates[i], hud->point(i, hud->frame_no), {}).value());
        }
        must(hud->frame());
        bytes = hud->take_dirty_bytes();
    }
    set_counters(state, *hud, static_cast<double>(bytes));
}

}  // namespace

BENCHMARK(BM_AnchorsMove)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnchorsMoveOccluded)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LayoutPositioned)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Recreated)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();

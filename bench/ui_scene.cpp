#include "bench/ui_scene.hpp"

#include <cstdio>
#include <cstdlib>

#include <lucid/widgets/button.hpp>
#include <lucid/widgets/checkbox.hpp>
#include <lucid/widgets/label.hpp>
#include <lucid/widgets/slider.hpp>
#include <lucid/widgets/text_field.hpp>

namespace lucid::bench {

const char* const label_texts[labels_per_panel] = {
    "Ambient occlusion radius in world units",  "Shadow cascade split distribution",
    "Maximum number of dynamic lights",         "Texture streaming pool size (MB)",
    "Anisotropic filtering for distant ground", "Screen-space reflections quality",
    "Depth of field focus distance (m)",        "Motion blur shutter angle in degrees",
    "Subsurface scattering profile of skin",    "Volumetric fog density near the water",
};
const char* const button_texts[buttons_per_panel] = {"Apply", "Revert", "Bake", "Export"};
const char* const check_texts[checks_per_panel] = {"Cast shadows", "Receive decals", "Use occlusion", "Static batching"};
const char* const field_texts[fields_per_panel] = {"harbour_lantern_01", "materials/brass_aged", "Lantern, warm light"};

std::string panel_title(int panel) { return "Panel " + std::to_string(panel + 1) + " settings"; }
double initial_slider_value(int slider_in_panel) { return 0.25 * (slider_in_panel + 1); }

void fail(const std::string& message) {
    std::fprintf(stderr, "benchmark setup failed: %s\n", message.c_str());
    std::exit(1);
}

void must(const Result<bool>& r) {
    if (!r) fail(r.error().message);
}

Shared& shared() {
    static std::unique_ptr<Shared> s = [] {
        auto out = std::make_unique<Shared>();
        auto session = HeadlessSession::create();
        if (!session) fail(session.error().message);
        out->gl = std::move(session).value();
        auto target = RenderTarget::create(target_w, target_h, BlendSpace::perceptual);
        if (!target) fail(target.error().message);
        out->target.emplace(std::move(target).value());
        out->sans_path = std::string(LUCID_DEJAVU_DIR) + "/DejaVuSans.ttf";
        auto sans = Font::load_file(out->sans_path);
        auto mono = Font::load_file(std::string(LUCID_DEJAVU_DIR) + "/DejaVuSansMono.ttf");
        if (!sans) fail(sans.error().message);
        if (!mono) fail(mono.error().message);
        out->sans = std::make_unique<Font>(std::move(sans).value());
        out->mono = std::make_unique<Font>(std::move(mono).value());
        out->ui_fonts.emplace(FontFallback::create({out->sans.get()}).value());
        out->code_fonts.emplace(FontFallback::create({out->mono.get(), out->sans.get()}).value());
        return out;
    }();
    return *s;
}

UiScene::UiScene(const ui::Theme& theme) : ctx({theme, {&*shared().ui_fonts, &*shared().code_fonts}, &platform}) {
    using namespace widgets;
    ctx.handle(ui::Resize{viewport_w, viewport_h});
    ui::NodeTree& t = ctx.tree();
    const ui::Theme& th = ctx.theme();
    (void)t.set_wrap(ctx.root(), true);
    (void)t.set_gap(ctx.root(), th.gap);
    (void)t.set_padding(ctx.root(), ui::Edges::all(th.gap));
    for (int p = 0; p < panel_count; ++p) {
        // A panel: a column in the panel colour, with a title.
        const ui::NodeId box = *t.create();
        panels.push_back(box);
        (void)t.append_child(ctx.root(), box);
        (void)t.set_direction(box, ui::Direction::column);
        (void)t.set_width(box, ui::Size::px(panel_width));
        (void)t.set_gap(box, th.gap);
        (void)t.set_padding(box, ui::Edges::all(th.padding * 2));
        (void)t.set_fill(box, th.color(ui::ColorRole::panel));
        (void)t.set_border(box, th.border_width, th.color(ui::ColorRole::panel_border));
        (void)t.set_radii(box, CornerRadii::all(th.panel_radius));
        ctx.make<Label>(box, panel_title(p), ui::FontRoleName::heading);
        for (int i = 0; i < labels_per_panel; ++i) labels.push_back(&ctx.make<Label>(box, label_texts[i]));
        const ui::NodeId buttons = *t.create();
        (void)t.append_child(box, buttons);
        (void)t.set_gap(buttons, th.gap);
        for (int i = 0; i < buttons_per_panel; ++i) ctx.make<Button>(buttons, button_texts[i], i == 0);
        for (int i = 0; i < checks_per_panel; ++i) ctx.make<Checkbox>(box, check_texts[i], i % 2 == 0);
        for (int i = 0; i < sliders_per_panel; ++i) {
            auto& s = ctx.make<Slider>(box);
            (void)s.set_value(initial_slider_value(i));
            (void)s.set_value_label(true, slider_decimals);
            sliders.push_back(&s);
        }
        for (int i = 0; i < fields_per_panel; ++i) ctx.make<TextField>(box, field_texts[i]);
        widgets += widgets_per_panel;
    }
}

Result<bool> UiScene::frame() {
    shared().gl->cache.begin_frame();
    return ctx.frame(list, shared().gl->cache);
}

std::size_t UiScene::render() {
    Shared& s = shared();
    s.target->bind();
    s.target->clear({0, 0, 0, 255});
    if (auto ok = s.gl->renderer.render(list, s.gl->glyphs, {target_w, target_h}); !ok) fail(ok.error().message);
    const std::size_t bytes = s.gl->renderer.last_frame().bytes_uploaded();
    // llvmpipe rasterizes on CPU threads after render() returns: let it
    // finish, or it competes with the next frame being timed.
    (void)s.gl->renderer.wait_for_gpu_time_ns();
    return bytes;
}

std::size_t UiScene::nodes() {
    std::size_t n = 0;
    for (const ui::Node& node : ctx.tree().nodes()) n += node.alive;
    return n;
}

std::size_t UiScene::glyphs() const {
    std::size_t n = 0;
    for (Layer layer : {Layer::content, Layer::overlay, Layer::popup, Layer::tooltip}) {
        for (const Instance& i : list.layer_instances(layer)) n += i.kind == static_cast<std::uint8_t>(InstanceKind::glyph);
    }
    return n;
}

}  // namespace lucid::bench

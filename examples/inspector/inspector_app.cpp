#include "examples/inspector/inspector_app.hpp"

#include <epoxy/gl.h>

#include <cmath>
#include <filesystem>

#include "examples/scene_host/orbit_camera.hpp"

namespace lucid::inspector {
namespace {

constexpr double view_yaw = 0.6, view_pitch = 0.35;  // the three-quarter view a file opens in
constexpr double framing_margin = 1.4;  // the viewport is often taller than wide: room at the sides

}  // namespace

ui::Theme theme_for(ThemeName name) {
    switch (name) {
        case ThemeName::light: return ui::Theme::light();
        case ThemeName::overlay: return ui::Theme::overlay();
        case ThemeName::dark: break;
    }
    return ui::Theme::dark();
}

InspectorApp::InspectorApp(std::unique_ptr<InspectorFonts> fonts, const InspectorOptions& options, ui::Platform* platform)
    : fonts_(std::move(fonts)), ctx_({theme_for(options.theme), {&fonts_->ui, &fonts_->code}, platform}) {}

InspectorApp::~InspectorApp() {
    ui_.reset();  // its widgets before the Context
}

Result<std::unique_ptr<InspectorApp>> InspectorApp::create(const InspectorOptions& options, ui::Platform* platform) {
    auto fonts = InspectorFonts::load();
    if (!fonts) return fonts.error();
    auto app = std::unique_ptr<InspectorApp>(new InspectorApp(std::move(fonts).value(), options, platform));
    app->ctx_.handle(ui::ContentScale{options.scale});
    app->ctx_.handle(ui::Resize{options.width, options.height});
    auto ui = InspectorUi::create(app->ctx_, app->images_, options.theme, options.width, app->viewport_);
    if (!ui) return ui.error();
    app->ui_ = std::move(ui).value();
    InspectorApp* a = app.get();
    a->ui_->on_change = [a](const Change& c) { a->apply(c); };
    a->ui_->on_open = [a](const std::string& path) { (void)a->open(path); };
    a->ui_->on_save_as = [a](const std::string& path) { (void)a->save_as(path); };
    a->ui_->on_frame_selected = [a] { a->frame_selected(); };
    const std::string file = options.file.empty() ? std::string(LUCID_HARBOUR_GLB) : options.file;
    if (auto ok = app->open(file); !ok) return ok.error();
    return app;
}

Status InspectorApp::open(const std::string& path) {
    auto doc = GltfDocument::open(path);
    if (!doc) {
        ui_->set_status("Cannot open: " + doc.error().message);
        return doc.error();
    }
    auto renderer = scene::SceneRenderer::create((*doc)->scene());
    if (!renderer) {
        ui_->set_status("Cannot draw " + path + ": " + renderer.error().message);
        return renderer.error();
    }
    ui_->show_document(nullptr);
    scene_renderer_.reset();
    scene_renderer_.emplace(std::move(renderer).value());
    doc_ = std::move(doc).value();
    ui_->show_document(doc_.get());
    viewport_.camera = scene::OrbitCamera::framing(doc_->scene().bounds, view_yaw, view_pitch);
    viewport_.camera.distance *= framing_margin;
    viewport_.changed = true;
    return Ok{};
}

Status InspectorApp::save_as(const std::string& path) {
    if (!doc_) return make_error(ErrorCode::invalid_argument, "no file is open");
    if (auto ok = doc_->save_as(path); !ok) {
        ui_->set_status("Cannot save: " + ok.error().message);
        return ok;
    }
    ui_->set_status("Saved " + path);
    return Ok{};
}

void InspectorApp::handle(const ui::Event& e) {
    input_since_draw_ = true;
    ctx_.handle(e);
}

void InspectorApp::apply(const Change& change) {
    if (!scene_renderer_ || !doc_) return;
    for (std::size_t item : change.moved) (void)scene_renderer_->set_world(item, doc_->scene().draw_items[item].world);
    if (change.property == Property::base_color && change.scene_material >= 0)
        (void)scene_renderer_->set_material_factor(static_cast<std::size_t>(change.scene_material),
                                                   doc_->scene().materials[static_cast<std::size_t>(change.scene_material)].base_color_factor);
    // A name (node or material) changes nothing drawn in the scene.
    if (change.property != Property::name && change.property != Property::material_name) viewport_.changed = true;
}

void InspectorApp::frame_selected() {
    if (!doc_) return;
    const int node = ui_->selected_node();
    const scene::SceneBounds b = node >= 0 ? doc_->bounds_of(node) : doc_->scene().bounds;
    const auto& c = viewport_.camera;
    viewport_.camera = scene::OrbitCamera::framing(b.empty ? doc_->scene().bounds : b, c.yaw, c.pitch, c.fov_y);
    viewport_.camera.distance *= framing_margin;
    viewport_.changed = true;
}

std::optional<ui::NodeRect> InspectorApp::viewport_px(int height_px) const {
    const auto box = ui_->targets().on_screen("scene_view");
    if (!box) return std::nullopt;
    const float s = ctx_.content_scale();
    const float x0 = std::round(box->x * s), y0 = std::round(box->y * s);
    const float x1 = std::round((box->x + box->width) * s), y1 = std::round((box->y + box->height) * s);
    if (x1 - x0 < 1 || y1 - y0 < 1) return std::nullopt;
    return ui::NodeRect{x0, static_cast<float>(height_px) - y1, x1 - x0, y1 - y0};
}

scene::SceneFrame InspectorApp::scene_frame(int width, int height) const {
    scene::SceneFrame f;
    const auto& camera = viewport_.camera;
    f.view = camera.view();
    const auto range = scene::fit_clip_range(doc_ ? doc_->scene().bounds : scene::SceneBounds{}, camera.eye());
    f.projection = glm::mat4(scene::perspective(camera.fov_y, double(width) / double(height), range));
    f.width = width;
    f.height = height;
    f.highlight_node = ui_->selected_node();
    f.wireframe = ui_->wireframe();
    return f;
}

Status InspectorApp::draw_scene(int width, int height) {
    if (!scene_target_ || scene_target_->width() != width || scene_target_->height() != height) {
        scene_target_.reset();
        auto t = scene::SceneTarget::create(width, height);
        if (!t) return t.error();
        scene_target_.emplace(std::move(t).value());
    }
    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    scene_target_->bind();
    const Rgba8 bg = ctx_.theme().color(ui::ColorRole::panel);
    glClearColor(bg.r / 255.0f * 0.6f, bg.g / 255.0f * 0.6f, bg.b / 255.0f * 0.6f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    Status drawn = Ok{};
    figures_.scene_draw_calls = 0;
    if (scene_renderer_) {
        drawn = scene_renderer_->draw(scene_frame(width, height));
        figures_.scene_draw_calls = scene_renderer_->last_draw_calls();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    return drawn;
}

Result<FrameResult> InspectorApp::frame(DrawList& list, GlyphCache& cache, GlyphAtlas& glyphs, Renderer& renderer,
                                        int width, int height, bool force) {
    const auto start = std::chrono::steady_clock::now();
    FrameResult result;
    // A click in the viewport: the ID buffer, drawn and read for that pixel only.
    if (viewport_.pick && scene_renderer_) {
        const auto click = *viewport_.pick;
        viewport_.pick.reset();
        if (const auto vp = viewport_px(height)) {
            const float s = ctx_.content_scale();
            const auto box = ui_->targets().on_screen("scene_view");
            const int px = static_cast<int>((click.first - box->x) * s), py = static_cast<int>((click.second - box->y) * s);
            auto node = picker_.pick(*scene_renderer_, scene_frame(static_cast<int>(vp->width), static_cast<int>(vp->height)), px, py);
            if (!node) ui_->set_status("Picking failed: " + node.error().message);
            else if (*node >= 0) ui_->select_node(*node);
            else ui_->set_status("Nothing under the pointer");
        }
    }
    // The figures of the last drawn frame, shown when input brings a new one
    // (showing them unasked would itself be a change, every frame).
    if (input_since_draw_) ui_->set_figures(figures_);
    cache.begin_frame();
    auto changed = ctx_.frame(list, cache);
    if (!changed) return changed.error();
    const auto vp = viewport_px(height);
    const bool resized = vp && (!scene_target_ || scene_target_->width() != static_cast<int>(vp->width) ||
                                scene_target_->height() != static_cast<int>(vp->height));
    if (!*changed && !viewport_.changed && !resized && !force) return result;

    if (vp && (viewport_.changed || resized)) {
        if (auto ok = draw_scene(static_cast<int>(vp->width), static_cast<int>(vp->height)); !ok) return ok.error();
        result.scene_drawn = true;
        viewport_.changed = false;
    }
    GLint framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    glViewport(0, 0, width, height);
    const Rgba8 window = ctx_.theme().color(ui::ColorRole::window);
    glClearColor(window.r / 255.0f, window.g / 255.0f, window.b / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (vp && scene_target_) {
        const int x = static_cast<int>(vp->x), y = static_cast<int>(vp->y);
        scene_target_->bind_overlay();
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(framebuffer));
        glBlitFramebuffer(0, 0, scene_target_->width(), scene_target_->height(), x, y, x + scene_target_->width(),
                          y + scene_target_->height(), GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(framebuffer));
    }
    glViewport(0, 0, width, height);
    if (auto ok = renderer.render(list, glyphs, {width, height}, &images_); !ok) return ok.error();
    figures_.ui_instances = renderer.last_frame().instances;
    figures_.bytes_uploaded = renderer.last_frame().bytes_uploaded();
    figures_.frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    input_since_draw_ = false;
    result.drawn = true;
    return result;
}

}  // namespace lucid::inspector

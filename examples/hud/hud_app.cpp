#include "examples/hud/hud_app.hpp"

#include <epoxy/gl.h>

#include <cmath>

#include "examples/scene_host/orbit_camera.hpp"
#include "examples/scene_host/scene_loader.hpp"

namespace lucid::hud {

namespace {

// The flight: a slow orbit around the scene, a little above it.
constexpr double flight_yaw_per_second = 0.12;  // radians
constexpr double flight_pitch = 0.34;
constexpr double flight_distance = 0.42;  // of the distance that frames the whole scene: closer in
constexpr std::array<float, 4> sky{0.52f, 0.66f, 0.82f, 1.0f};  // the clear colour above the horizon

std::string default_scene() {
#ifdef LUCID_HARBOUR_GLB
    return LUCID_HARBOUR_GLB;
#else
    return {};
#endif
}

}  // namespace

HudApp::HudApp(std::unique_ptr<examples::ExampleFonts> fonts, scene::SceneDescription scene,
               scene::SceneRenderer scene_renderer, Renderer renderer, ui::Platform* platform)
    : fonts_(std::move(fonts)),
      scene_(std::move(scene)),
      scene_renderer_(std::move(scene_renderer)),
      renderer_(std::move(renderer)),
      ctx_({ui::Theme::overlay(), {&fonts_->ui, &fonts_->code}, platform}) {}

Result<std::unique_ptr<HudApp>> HudApp::create(const HudOptions& options, ui::Platform* platform) {
    const std::string path = options.scene.empty() ? default_scene() : options.scene;
    if (path.empty()) return make_error(ErrorCode::invalid_argument, "no scene given and no default scene was built");
    auto scene = scene::load_scene_file(path);
    if (!scene) return scene.error();
    auto scene_renderer = scene::SceneRenderer::create(*scene);
    if (!scene_renderer) return scene_renderer.error();
    auto renderer = Renderer::create();
    if (!renderer) return renderer.error();
    auto fonts = examples::ExampleFonts::load();
    if (!fonts) return fonts.error();
    auto app = std::unique_ptr<HudApp>(new HudApp(std::move(fonts).value(), std::move(scene).value(),
                                                  std::move(scene_renderer).value(), std::move(renderer).value(),
                                                  platform));
    app->ctx_.handle(ui::Resize{static_cast<float>(options.width), static_cast<float>(options.height)});
    auto ui = HudUi::create(app->ctx_, app->scene_);
    if (!ui) return ui.error();
    app->ui_ = std::move(ui).value();
    return app;
}

HudApp::~HudApp() {
    if (scene_query_) glDeleteQueries(1, &scene_query_);
}

std::pair<std::uint64_t, std::uint64_t> HudApp::wait_for_gpu_times() {
    GLuint64 scene_ns = 0;
    if (scene_query_) glGetQueryObjectui64v(scene_query_, GL_QUERY_RESULT, &scene_ns);
    return {scene_ns, hud_shown_ ? renderer_.wait_for_gpu_time_ns() : 0};
}

bool HudApp::handle(const ui::Event& event) {
    if (ui_->handle(event)) return true;
    return ctx_.handle(event);
}

Status HudApp::frame(double time, double frame_ms, const scene::SceneTarget& target, bool to_window) {
    const int width_px = target.width(), height_px = target.height();
    // The game's 3D frame, with its own GL state and draw calls.
    target.bind();
    const double aspect = static_cast<double>(width_px) / std::max(height_px, 1);
    const double yaw = flight_yaw_per_second * time + yaw_offset_;
    scene::OrbitCamera camera = scene::OrbitCamera::framing(scene_.bounds, yaw, flight_pitch);
    camera.distance *= flight_distance;
    const scene::ClipRange range = scene::fit_clip_range(scene_.bounds, camera.eye());
    const glm::dmat4 projection = scene::perspective(camera.fov_y, aspect, range);
    glViewport(0, 0, width_px, height_px);
    glClearColor(sky[0], sky[1], sky[2], sky[3]);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene::SceneFrame frame;
    frame.view = camera.view();
    frame.projection = glm::mat4(projection);
    frame.width = width_px;
    frame.height = height_px;
    if (!scene_query_) glCreateQueries(GL_TIME_ELAPSED, 1, &scene_query_);
    glBeginQuery(GL_TIME_ELAPSED, scene_query_);
    const Status drawn = scene_renderer_.draw(frame);
    glEndQuery(GL_TIME_ELAPSED);
    if (!drawn) return drawn;
    stats_.scene_draw_calls = scene_renderer_.last_draw_calls();
    if (to_window) {
        target.blit_colour_to(0, width_px, height_px);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    } else {
        target.bind_overlay();
    }
    if (!hud_shown_) {
        stats_.hud = {};
        return Ok{};
    }

    // Lucid's HUD over it: the anchors take this frame's camera.
    HudFrame hud;
    hud.time = time;
    hud.frame_ms = frame_ms;
    hud.heading = yaw;
    hud.view_projection = projection * camera.view();
    hud.width = width_px / ctx_.content_scale();
    hud.height = height_px / ctx_.content_scale();
    if (auto ok = ui_->update(hud); !ok) return ok;
    cache_.begin_frame();
    auto changed = ctx_.frame(list_, cache_);
    if (!changed) return changed.error();
    const FrameDesc desc{width_px, height_px, BlendSpace::perceptual, {target.depth_texture(), 0, 0}};
    if (auto ok = renderer_.render(list_, glyphs_, desc); !ok) return ok;
    stats_.hud = renderer_.last_frame();
    return Ok{};
}

}  // namespace lucid::hud

#include "examples/inspector/window_run.hpp"

#include <cstdio>
#include <cstdlib>
#include <optional>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "examples/inspector/inspector_app.hpp"
#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/widgets/event_script.hpp>
#include <lucid/widgets/glfw_adapter.hpp>

namespace lucid::inspector {

namespace {

// A connected pad has no callbacks: poll it this often while waiting.
constexpr double gamepad_poll_seconds = 1.0 / 30;

struct GlfwSession {
    GLFWwindow* window = nullptr;
    ~GlfwSession() {
        if (window) glfwDestroyWindow(window);
        glfwTerminate();
    }
};

Result<RunSummary> run_loop(GLFWwindow* window, const InspectorOptions& options) {
    widgets::EventScript script;
    if (!options.script.empty()) {
        auto loaded = widgets::load_event_script(options.script);
        if (!loaded) return loaded.error();
        script = std::move(loaded).value();
    }
    auto renderer = Renderer::create();
    if (!renderer) return renderer.error();
    GlyphAtlas glyphs = GlyphAtlas::bounded(std::min(options.glyph_atlas_max, renderer->capabilities().max_texture_size));
    GlyphCache cache(glyphs);

    widgets::GlfwAdapter adapter(window);
    auto app = InspectorApp::create(options, &adapter);
    if (!app) return app.error();
    InspectorUi& ui = (*app)->ui();
    adapter.install((*app)->context());

    widgets::ScriptPlayer player(script, [&](std::string_view name) { return ui.targets().on_screen(name); });
    const widgets::EventSink sink = [&](const ui::Event& e) { (*app)->handle(e); };
    // Where to stop without being closed: after --frames, or with
    // --screenshot once the script is done. 0: run until closed (a script
    // alone plays, then the window stays interactive).
    std::uint64_t last_frame = 0;
    if (options.frames) last_frame = std::max(options.frames, script.last_frame() + 1);
    else if (!options.screenshot.empty()) last_frame = script.last_frame() + 1;

    RunSummary summary;
    DrawList list;
    std::vector<std::string> shots;
    while (!glfwWindowShouldClose(window)) {
        shots.clear();
        if (auto ok = player.play(summary.frames, sink, shots); !ok) return ok.error();
        adapter.poll_gamepad();
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        const bool redraw = adapter.take_redraw_request();
        if (w > 0 && h > 0) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            auto drawn = (*app)->frame(list, cache, glyphs, *renderer, w, h, redraw);
            if (!drawn) return drawn.error();
            if (drawn->drawn) {
                glfwSwapBuffers(window);
                glfwSetWindowTitle(window, ui.title().c_str());
                ++summary.frames_drawn;
                summary.scene_frames_drawn += drawn->scene_drawn;
                summary.last_drawn = renderer->last_frame();
                summary.width_px = w;
                summary.height_px = h;
            }
        }
        ++summary.frames;
        const bool finished = last_frame && summary.frames >= last_frame;
        if (finished && !options.screenshot.empty()) shots.push_back(options.screenshot);
        for (const std::string& path : shots) {
            // The frame drawn again offscreen: the window's own pixels may
            // be covered by other windows.
            auto target = RenderTarget::create(w, h, BlendSpace::perceptual);
            if (!target) return target.error();
            target->bind();
            if (auto again = (*app)->frame(list, cache, glyphs, *renderer, w, h, true); !again) return again.error();
            auto image = std::optional<ImageRgba8>(ImageRgba8{w, h, target->read_rgba()});
            if (auto ok = write_png(path, *image); !ok) return ok.error();
            std::printf("screenshot: %s\n", path.c_str());
        }
        if (finished || ui.quit_requested()) break;
        // Scripted input is due, a frame count is to be reached, or glyphs
        // the raster budget deferred are still to be drawn: keep going.
        // Otherwise sleep until the next event.
        if (!player.done() || last_frame || (*app)->context().ui().glyphs_pending()) glfwPollEvents();
        else if (adapter.gamepad_connected()) glfwWaitEventsTimeout(gamepad_poll_seconds);
        else glfwWaitEvents();
    }
    return summary;
}

}  // namespace

std::optional<Result<RunSummary>> run_window(const InspectorOptions& options) {
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) return std::nullopt;
    if (!glfwInit()) return std::nullopt;
    GlfwSession session;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // the logical size, at the monitor's content scale
    session.window = glfwCreateWindow(static_cast<int>(options.width), static_cast<int>(options.height),
                                      "Lucid inspector", nullptr, nullptr);
    if (!session.window) return std::nullopt;
    glfwMakeContextCurrent(session.window);
    glfwSwapInterval(1);
    return run_loop(session.window, options);
}

}  // namespace lucid::inspector

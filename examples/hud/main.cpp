// lucid-hud: a game-like HUD over a glTF scene. The scene is the game's
// (the glTF scene host under examples/scene_host draws it with its own GL
// state and draw calls); Lucid draws the whole HUD over it in one call and
// restores the game's GL state. Headless (EGL surfaceless, no display) or in
// a GLFW window.
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "examples/common/random_input.hpp"
#include "examples/common/soak_meter.hpp"
#include "examples/hud/hud_app.hpp"
#include "examples/scene_host/scene_target.hpp"
#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/png_io.hpp>
#include <lucid/widgets/event_script.hpp>
#include <lucid/widgets/glfw_adapter.hpp>

using namespace lucid;
using namespace lucid::hud;

namespace {

constexpr double fps = 60.0;  // the game's fixed time step (headless frames, scripts)

int fail(const std::string& message) {
    std::fprintf(stderr, "lucid-hud: %s\n", message.c_str());
    return 1;
}

void print_stats(HudApp& app) {
    const auto [scene_ns, hud_ns] = app.wait_for_gpu_times();
    const HudFrameStats& s = app.last_frame();
    const scene::SceneStats& loaded = app.scene().stats;
    std::printf("hud draw calls: %u\n", s.hud.draw_calls);
    std::printf("scene draw calls: %d\n", s.scene_draw_calls);
    std::printf("hud bytes uploaded: %zu (instances %zu, atlas %zu, clips %zu)\n", s.hud.bytes_uploaded(),
                s.hud.instance_bytes_uploaded, s.hud.atlas_bytes_uploaded, s.hud.clip_bytes_uploaded);
    std::printf("hud instances: %zu\n", s.hud.instances);
    std::printf("nameplates: %zu\n", app.ui().nameplate_count());
    // On Mesa llvmpipe these are software rasterization times on the CPU.
    std::printf("scene gpu time: %.3f ms\nhud gpu time: %.3f ms\n", scene_ns / 1e6, hud_ns / 1e6);
    std::printf("loaded: %d of %d meshes, %d of %d textures, %zu bytes\n", loaded.meshes_loaded, loaded.meshes_in_file,
                loaded.textures_loaded, loaded.textures_in_file, loaded.vertex_bytes + loaded.index_bytes);
    if (!app.scene().warning.empty()) std::printf("scene warning: %s\n", app.scene().warning.c_str());
}

Result<widgets::EventScript> load_script(const HudOptions& options) {
    if (options.script.empty()) return widgets::EventScript{};
    return widgets::load_event_script(options.script);
}

int run_headless(const HudOptions& options) {
    auto script = load_script(options);
    if (!script) return fail(script.error().message);
    auto context = HeadlessGlContext::create();
    if (!context) return fail(context.error().message);
    auto made = scene::SceneTarget::create(options.width, options.height);
    if (!made) return fail(made.error().message);
    std::optional<scene::SceneTarget> target(std::move(made).value());
    auto app = HudApp::create(options, nullptr);
    if (!app) return fail(app.error().message);

    // Scripts address positions and keys; the HUD names no targets.
    widgets::ScriptPlayer player(*script, [](std::string_view) { return std::optional<ui::NodeRect>{}; });
    // The window as input changes it (a soak's resizes and content scales);
    // the target follows it before the next frame, as the window runner's does.
    float width = static_cast<float>(options.width), height = static_cast<float>(options.height), scale = 1;
    const widgets::EventSink sink = [&](const ui::Event& e) {
        if (const auto* r = std::get_if<ui::Resize>(&e)) width = r->width, height = r->height;
        if (const auto* c = std::get_if<ui::ContentScale>(&e)) scale = c->scale;
        (void)(*app)->handle(e);
    };
    const std::uint64_t frames = std::max<std::uint64_t>(options.frames ? options.frames : 1, script->last_frame() + 1);
    // --soak: seeded random input every frame (the HUD has one theme, so no theme switches).
    std::optional<examples::RandomInput> random;
    std::optional<examples::SoakMeter> meter;
    examples::RandomFrame input;
    std::uint64_t quits = 0;
    if (options.soak) {
        examples::RandomInputDesc desc;
        desc.width = width;
        desc.height = height;
        random.emplace(options.seed, desc);
        meter.emplace("hud", options.seed, frames);
        examples::stop_soak_on_signal();
    }
    // The HUD's own figures in the soak's progress lines and summary.
    const auto soak_fields = [&]() -> examples::SoakFields {
        const GlyphAtlas& atlas = (*app)->glyph_atlas();
        const GlyphCache& cache = (*app)->glyph_cache();
        const auto n = [](auto v) { return std::to_string(v); };
        return {{"atlas", n(atlas.width()) + "x" + n(atlas.height())},
                {"atlas_bytes", n(atlas.pixels().size())},
                {"atlas_max_side", n(atlas.max_side())},
                {"glyphs", n(cache.size())},
                {"evictions", n(cache.stats().evictions)},
                {"image_atlas_bytes", "0"},
                {"events", n(random->counts().events())},
                {"input_digest", n(random->digest())},
                {"quit_frames", n(quits)}};
    };
    std::vector<std::string> shots;
    double frame_ms = 1000.0 / fps;
    std::uint64_t f = 0;
    for (; f < frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        shots.clear();
        if (random) {
            random->next(input);
            for (const ui::Event& e : input.events) sink(e);
        }
        if (auto ok = player.play(f, sink, shots); !ok) return fail(ok.error().message);
        const int w = std::max(1, static_cast<int>(std::lround(width * scale)));
        const int h = std::max(1, static_cast<int>(std::lround(height * scale)));
        if (target->width() != w || target->height() != h) {
            target.reset();
            auto resized = scene::SceneTarget::create(w, h);
            if (!resized) return fail(resized.error().message);
            target.emplace(std::move(resized).value());
        }
        if (auto ok = (*app)->frame(options.time + static_cast<double>(f) / fps, frame_ms, *target); !ok) {
            return fail(ok.error().message);
        }
        for (const std::string& path : shots) {
            if (auto ok = write_png(path, {target->width(), target->height(), target->read_rgba()}); !ok) {
                return fail(ok.error().message);
            }
            std::printf("screenshot: %s (frame %llu)\n", path.c_str(), static_cast<unsigned long long>(f));
        }
        if ((*app)->ui().quit_requested()) {
            if (!random) break;
            ++quits;  // a soak goes on: the pause panel's Quit, once pressed, stays pressed
        }
        frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (meter) meter->frame_done(f, frame_ms * 1000.0, soak_fields);
        if (random && examples::soak_stop_requested()) {
            ++f;  // this frame was run
            break;
        }
    }
    if (!options.screenshot.empty()) {
        if (auto ok = write_png(options.screenshot, {target->width(), target->height(), target->read_rgba()}); !ok) {
            return fail(ok.error().message);
        }
        std::printf("screenshot: %s\n", options.screenshot.c_str());
    }
    if (options.stats) print_stats(**app);
    if (meter) std::printf("%s\n", meter->summary(f, soak_fields()).c_str());
    return 0;
}

int run_window(const HudOptions& options) {
    if (!glfwInit()) return fail("GLFW could not start (no display?); use --headless");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_DEPTH_BITS, 0);  // the scene's depth is in its offscreen target
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, "lucid-hud", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        return fail("no OpenGL 4.5 window could be created; use --headless");
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    int status = 0;
    {
        widgets::GlfwAdapter adapter(window);
        auto app = HudApp::create(options, &adapter);
        if (!app) {
            status = fail(app.error().message);
        } else {
            widgets::Context& ctx = (*app)->context();
            adapter.install(ctx);
            const double start = glfwGetTime();
            double last = start, drag_x = 0;
            bool dragging = false, start_was_down = false;
            std::uint64_t frames = 0;
            std::optional<scene::SceneTarget> target;
            while (!glfwWindowShouldClose(window) && !(*app)->ui().quit_requested()) {
                glfwPollEvents();
                // Start on the first gamepad opens the pause panel (the adapter
                // feeds the widgets; Start is the game's).
                GLFWgamepadstate pad{};
                const bool start_down = glfwGetGamepadState(GLFW_JOYSTICK_1, &pad) && pad.buttons[GLFW_GAMEPAD_BUTTON_START];
                if (start_down && !start_was_down) (*app)->ui().toggle_pause();
                start_was_down = start_down;
                // The game orbits its camera with the left mouse button, unless the UI has the mouse.
                double x = 0, y = 0;
                glfwGetCursorPos(window, &x, &y);
                const bool down = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
                if (down && !dragging && !ctx.wants_mouse()) dragging = true, drag_x = x;
                if (!down) dragging = false;
                if (dragging) (*app)->orbit((x - drag_x) * 0.005), drag_x = x;
                int w = 0, h = 0;
                glfwGetFramebufferSize(window, &w, &h);
                if (w < 1 || h < 1) {  // minimized: nothing to draw
                    glfwWaitEvents();
                    continue;
                }
                // The scene goes offscreen (its depth is the HUD's occlusion
                // test), sized to the window's framebuffer.
                if (!target || target->width() != w || target->height() != h) {
                    target.reset();
                    auto made = scene::SceneTarget::create(w, h);
                    if (!made) {
                        status = fail(made.error().message);
                        break;
                    }
                    target.emplace(std::move(made).value());
                }
                const double now = glfwGetTime();
                if (auto ok = (*app)->frame(now - start, (now - last) * 1000.0, *target, true); !ok) {
                    status = fail(ok.error().message);
                    break;
                }
                last = now;
                glfwSwapBuffers(window);
                if (options.frames && ++frames >= options.frames) break;
            }
            if (options.stats && status == 0) print_stats(**app);
        }
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    auto options = parse_hud_options(std::vector<std::string>(argv + 1, argv + argc));
    if (!options) {
        std::fprintf(stderr, "lucid-hud: %s\n%s", options.error().message.c_str(), hud_usage);
        return 2;
    }
    if (options->help) {
        std::printf("%s", hud_usage);
        return 0;
    }
    const bool headless = options->headless || !std::getenv("DISPLAY");
    return headless ? run_headless(*options) : run_window(*options);
}

// lucid-showcase: the article's comparison, live. In a window when a display
// exists (GLFW, OpenGL 4.5 core), otherwise rendered headlessly to a PNG.
//
//   lucid-showcase [--headless] [--out FILE.png] [--screenshot FILE.png] [--frames N]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "examples/showcase/comparison_scene.hpp"
#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/png_io.hpp>
#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/gfx/renderer.hpp>

#ifndef LUCID_FONT_DIR
#error "LUCID_FONT_DIR must name the DejaVu font directory"
#endif

using namespace lucid;

namespace {

struct Options {
    bool headless = false;
    std::string out;         // headless PNG
    std::string screenshot;  // window: save the first frame, then exit
    int frames = 0;          // window: exit after N frames (0: run until closed)
};

struct Fonts {
    Font sans, sans_bold, serif;
    showcase::SceneFonts view() const { return {&sans, &sans_bold, &serif}; }
};

int fail(const std::string& message) {
    std::fprintf(stderr, "lucid-showcase: %s\n", message.c_str());
    return 1;
}

std::optional<Fonts> load_fonts(std::string& error) {
    const std::string dir = LUCID_FONT_DIR;
    auto sans = Font::load_file(dir + "/DejaVuSans.ttf");
    auto bold = Font::load_file(dir + "/DejaVuSans-Bold.ttf");
    auto serif = Font::load_file(dir + "/DejaVuSerif.ttf");
    for (auto* r : {&sans, &bold, &serif}) {
        if (!*r) {
            error = r->error().message;
            return std::nullopt;
        }
    }
    return Fonts{std::move(sans).value(), std::move(bold).value(), std::move(serif).value()};
}

std::string default_png_path() {
    std::error_code ec;
    const auto exe = std::filesystem::canonical("/proc/self/exe", ec);
    return ((ec ? std::filesystem::current_path() : exe.parent_path()) / "showcase.png").string();
}

// The scene, then a first rendering offscreen to take the magnified spots
// from; the frame itself is still one draw call.
Status build_scene(Renderer& renderer, GlyphAtlas& atlas, GlyphCache& cache, const Fonts& fonts, DrawList& list) {
    std::vector<showcase::MagnifierSpot> spots;
    if (auto ok = showcase::build_comparison_scene(list, cache, fonts.view(), spots); !ok) return ok;
    auto first = render_offscreen(renderer, list, atlas, showcase::scene_width, showcase::scene_height, {0, 0, 0, 255});
    if (!first) return first.error();
    return showcase::add_magnifiers(list, spots, first->pixels, first->width, first->height);
}

Status render_headless(const Fonts& fonts, const std::string& path) {
    auto session = HeadlessSession::create();
    if (!session) return session.error();
    HeadlessSession& h = **session;
    DrawList list;
    if (auto ok = build_scene(h.renderer, h.glyphs, h.cache, fonts, list); !ok) return ok;
    auto image = render_offscreen(h.renderer, list, h.glyphs, showcase::scene_width, showcase::scene_height, {0, 0, 0, 255});
    if (!image) return image.error();
    const FrameStats& s = h.renderer.last_frame();
    std::printf("%zu instances, %u draw call, %zu bytes uploaded\n", s.instances, s.draw_calls, s.bytes_uploaded());
    return write_png(path, *image);
}

Status save_window(int width, int height, const std::string& path) {
    std::vector<std::uint8_t> rows(static_cast<std::size_t>(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    ImageRgba8 image{width, height, std::vector<std::uint8_t>(rows.size())};
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y) {
        std::memcpy(&image.pixels[static_cast<std::size_t>(y) * row], &rows[static_cast<std::size_t>(height - 1 - y) * row], row);
    }
    return write_png(path, image);
}

// Returns nullopt when no window could be opened (no display): the caller
// falls back to headless rendering.
std::optional<int> run_window(const Fonts& fonts, const Options& options) {
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) return std::nullopt;
    if (!glfwInit()) return std::nullopt;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(showcase::scene_width, showcase::scene_height, "Lucid showcase", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        return std::nullopt;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    int code = 0;
    {
        auto renderer = Renderer::create();
        if (!renderer) {
            code = fail(renderer.error().message);
        } else {
            GlyphAtlas atlas(1024, 256, renderer->capabilities().max_texture_size);
            GlyphCache cache(atlas);
            DrawList list;
            if (auto ok = build_scene(*renderer, atlas, cache, fonts, list); !ok) code = fail(ok.error().message);
            for (int frame = 0; code == 0 && !glfwWindowShouldClose(window); ++frame) {
                int w = 0, h = 0;
                glfwGetFramebufferSize(window, &w, &h);
                if (w > 0 && h > 0) {
                    glBindFramebuffer(GL_FRAMEBUFFER, 0);
                    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
                    glClear(GL_COLOR_BUFFER_BIT);
                    if (auto ok = renderer->render(list, atlas, {w, h}); !ok) code = fail(ok.error().message);
                    if (frame == 0 && !options.screenshot.empty()) {
                        if (auto ok = save_window(w, h, options.screenshot); !ok) code = fail(ok.error().message);
                        else std::printf("screenshot: %s\n", options.screenshot.c_str());
                        break;
                    }
                }
                glfwSwapBuffers(window);
                if (options.frames > 0 && frame + 1 >= options.frames) break;
                glfwWaitEvents();  // a static UI: sleep until something happens
            }
        }
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (a == "--headless") {
            options.headless = true;
        } else if (a == "--out" || a == "--screenshot" || a == "--frames") {
            const char* v = next();
            if (!v) return fail(a + " needs a value");
            if (a == "--out") options.out = v;
            else if (a == "--screenshot") options.screenshot = v;
            else if ((options.frames = std::atoi(v)) <= 0) return fail("--frames needs a positive count");
        } else {
            return fail("unknown option '" + a + "' (use --headless, --out, --screenshot, --frames)");
        }
    }
    std::string error;
    auto fonts = load_fonts(error);
    if (!fonts) return fail(error);
    if (!options.headless) {
        if (auto code = run_window(*fonts, options)) return *code;
        std::printf("no display: rendering headlessly\n");
    }
    const std::string path = options.out.empty() ? default_png_path() : options.out;
    if (auto ok = render_headless(*fonts, path); !ok) return fail(ok.error().message);
    std::printf("showcase written to %s\n", path.c_str());
    return 0;
}

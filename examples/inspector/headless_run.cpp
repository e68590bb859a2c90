#include "examples/inspector/headless_run.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <optional>

#include "examples/common/random_input.hpp"
#include "examples/common/soak_meter.hpp"
#include "examples/inspector/inspector_app.hpp"
#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/widgets/event_script.hpp>

namespace lucid::inspector {

namespace {

int pixels(float logical, float scale) { return std::max(1, static_cast<int>(std::lround(logical * scale))); }

}  // namespace

Result<RunSummary> run_headless(const InspectorOptions& options) {
    widgets::EventScript script;
    if (!options.script.empty()) {
        auto loaded = widgets::load_event_script(options.script);
        if (!loaded) return loaded.error();
        script = std::move(loaded).value();
    }
    auto session = HeadlessSession::create(options.glyph_atlas_max);
    if (!session) return session.error();
    HeadlessSession& gl = **session;
    auto app = InspectorApp::create(options, nullptr);
    if (!app) return app.error();
    InspectorUi& ui = (*app)->ui();

    float width = options.width, height = options.height, scale = options.scale;
    widgets::ScriptPlayer player(script, [&](std::string_view name) { return ui.targets().on_screen(name); });
    const widgets::EventSink sink = [&](const ui::Event& e) {
        if (auto* r = std::get_if<ui::Resize>(&e)) width = r->width, height = r->height;
        if (auto* s = std::get_if<ui::ContentScale>(&e)) scale = s->scale;
        (*app)->handle(e);
    };

    // --soak: seeded random input every frame, theme switches between the
    // View menu's two; nothing is saved (Save As only says so) and Open
    // reopens the file under inspection whatever path was typed, so that a
    // run depends on its seed alone and writes no files. Quit is counted and
    // the run goes on.
    std::optional<examples::RandomInput> random;
    std::optional<examples::SoakMeter> meter;
    examples::RandomFrame input;
    std::uint64_t saves = 0, opens = 0, quits = 0, glyphs_missing = 0;
    const std::uint64_t frames = std::max<std::uint64_t>(options.frames ? options.frames : 1, script.last_frame() + 1);
    if (options.soak) {
        examples::RandomInputDesc desc;
        desc.width = width;
        desc.height = height;
        desc.themes = 2;
        random.emplace(options.seed, desc);
        meter.emplace("inspector", options.seed, frames);
        examples::stop_soak_on_signal();
        InspectorApp* a = app->get();
        ui.on_save_as = [&ui, &saves](const std::string&) {
            ++saves;
            ui.set_status("Not saved: a soak run writes no files");
        };
        const std::string file = (*app)->document() ? (*app)->document()->path() : std::string();
        ui.on_open = [a, file, &opens](const std::string&) {
            ++opens;
            (void)a->open(file);
        };
    }

    RunSummary summary;
    // The inspector's own figures in the soak's progress lines and summary.
    const auto soak_fields = [&]() -> examples::SoakFields {
        const auto n = [](auto v) { return std::to_string(v); };
        const ImageAtlas& images = (*app)->images();
        return {{"atlas", n(gl.glyphs.width()) + "x" + n(gl.glyphs.height())},
                {"atlas_bytes", n(gl.glyphs.pixels().size())},
                {"atlas_max_side", n(gl.glyphs.max_side())},
                {"glyphs", n(gl.cache.size())},
                {"evictions", n(gl.cache.stats().evictions)},
                {"glyphs_missing", n(glyphs_missing)},
                {"image_atlas", n(images.width()) + "x" + n(images.height())},
                {"image_atlas_bytes", n(images.pixels().size())},
                {"events", n(random->counts().events())},
                {"input_digest", n(random->digest())},
                {"frames_drawn", n(summary.frames_drawn)},
                {"log_lines", n(ui.log_line_count())},
                {"opens", n(opens)},
                {"saves", n(saves)},
                {"quit_frames", n(quits)}};
    };
    std::optional<RenderTarget> target;
    DrawList list;
    std::vector<std::string> shots;
    for (std::uint64_t f = 0; f < frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        shots.clear();
        if (random) {
            random->next(input);
            if (input.theme >= 0) ui.set_theme(input.theme == 0 ? ThemeName::light : ThemeName::dark);
            for (const ui::Event& e : input.events) sink(e);
        }
        if (auto ok = player.play(f, sink, shots); !ok) return ok.error();
        const int w = pixels(width, scale), h = pixels(height, scale);
        const bool resized = !target || target->width() != w || target->height() != h;
        if (resized) {
            target.reset();
            auto t = RenderTarget::create(w, h, BlendSpace::perceptual);
            if (!t) return t.error();
            target.emplace(std::move(t).value());
        }
        target->bind();
        auto drawn = (*app)->frame(list, gl.cache, gl.glyphs, gl.renderer, w, h, resized);
        if (!drawn) return drawn.error();
        glyphs_missing += (*app)->context().ui().stats().glyphs_missing;
        if (drawn->drawn) {
            ++summary.frames_drawn;
            summary.last_drawn = gl.renderer.last_frame();
        }
        summary.scene_frames_drawn += drawn->scene_drawn;
        ++summary.frames;
        for (const std::string& path : shots) {
            if (auto ok = write_png(path, {w, h, target->read_rgba()}); !ok) return ok.error();
            std::printf("screenshot: %s (frame %llu)\n", path.c_str(), static_cast<unsigned long long>(f));
        }
        summary.width_px = w;
        summary.height_px = h;
        if (ui.quit_requested()) {
            if (!random) break;  // File > Quit, scripted
            ++quits;
        }
        if (meter) {
            meter->frame_done(f, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count(),
                              soak_fields);
        }
        if (random && examples::soak_stop_requested()) break;
    }
    if (meter) summary.soak = meter->summary(summary.frames, soak_fields());
    if (!options.screenshot.empty()) {
        if (auto ok = write_png(options.screenshot, {target->width(), target->height(), target->read_rgba()}); !ok) {
            return ok.error();
        }
        std::printf("screenshot: %s\n", options.screenshot.c_str());
    }
    if (!options.dump_layout.empty()) {
        std::ofstream out(options.dump_layout);
        out << "viewport " << width << ' ' << height << " scale " << scale << '\n';
        ui.targets().dump(out, (*app)->context().input().focused());
        out.close();
        if (!out) return make_error(ErrorCode::file_unwritable, "cannot write the layout to '" + options.dump_layout + "'");
    }
    return summary;
}

}  // namespace lucid::inspector

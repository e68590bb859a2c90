// One running inspector, whatever it draws into: its fonts, the widget
// Context, the image atlas, the UI, the open GltfDocument and the scene
// host's renderer of it. frame() is the whole frame for both runners
// (window_run.hpp, headless_run.hpp): picking at a click, layout, and, only
// when something changed, the scene into its cached target (only when the
// camera, the scene or the viewport's size changed), that target copied
// into the viewport's box, and the UI over everything in one draw call.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "examples/common/example_fonts.hpp"
#include "examples/inspector/gltf_document.hpp"
#include "examples/inspector/inspector_options.hpp"
#include "examples/inspector/inspector_ui.hpp"
#include "examples/scene_host/scene_picker.hpp"
#include "examples/scene_host/scene_renderer.hpp"
#include "examples/scene_host/scene_target.hpp"
#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/image_atlas.hpp>
#include <lucid/gfx/renderer.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/ui/platform.hpp>
#include <lucid/widgets/context.hpp>

namespace lucid::inspector {

using InspectorFonts = examples::ExampleFonts;

struct FrameResult {
    bool drawn = false;         // anything was rendered into the framebuffer
    bool scene_drawn = false;   // the scene itself was drawn again
};

class InspectorApp {
public:
    // `platform`: the window's (clipboard, cursors); null: in memory. Opens
    // options.file (else the project's harbour); needs a current GL 4.5 context.
    static Result<std::unique_ptr<InspectorApp>> create(const InspectorOptions& options, ui::Platform* platform);
    ~InspectorApp();

    // Opens a file; on failure the open document stays and the error is in
    // the status bar and the log (and returned).
    Status open(const std::string& path);
    Status save_as(const std::string& path);

    void handle(const ui::Event& e);  // input: to the widgets
    // One frame into the bound framebuffer of `width` x `height` pixels;
    // `force` renders even when nothing changed (a new or resized target).
    Result<FrameResult> frame(DrawList& list, GlyphCache& cache, GlyphAtlas& glyphs, Renderer& renderer, int width,
                              int height, bool force);

    widgets::Context& context() { return ctx_; }
    InspectorUi& ui() { return *ui_; }
    ImageAtlas& images() { return images_; }
    GltfDocument* document() { return doc_.get(); }

private:
    InspectorApp(std::unique_ptr<InspectorFonts> fonts, const InspectorOptions& options, ui::Platform* platform);
    void frame_selected();
    void apply(const Change& change);
    Status draw_scene(int width, int height);
    scene::SceneFrame scene_frame(int width, int height) const;
    std::optional<ui::NodeRect> viewport_px(int height_px) const;  // GL's bottom-up pixels

    std::unique_ptr<InspectorFonts> fonts_;
    ImageAtlas images_;
    widgets::Context ctx_;
    ViewportInput viewport_;
    std::unique_ptr<InspectorUi> ui_;
    std::unique_ptr<GltfDocument> doc_;
    std::optional<scene::SceneRenderer> scene_renderer_;
    std::optional<scene::SceneTarget> scene_target_;
    scene::ScenePicker picker_;
    FrameFigures figures_;
    bool input_since_draw_ = false;
};

ui::Theme theme_for(ThemeName name);

}  // namespace lucid::inspector

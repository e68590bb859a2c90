// One running inspector, whatever it draws into: its fonts, the widget
// Context over them, the image atlas of its icons, and the UI. The window
// and headless runners (window_run.hpp, headless_run.hpp) own one each.
#pragma once

#include <memory>

#include "examples/common/example_fonts.hpp"
#include "examples/inspector/inspector_options.hpp"
#include "examples/inspector/inspector_ui.hpp"
#include <lucid/gfx/image_atlas.hpp>
#include <lucid/text/font_fallback.hpp>
#include <lucid/ui/platform.hpp>
#include <lucid/widgets/context.hpp>

namespace lucid::inspector {

using InspectorFonts = examples::ExampleFonts;

class InspectorApp {
public:
    // `platform`: the window's (clipboard, cursors); null: in memory.
    static Result<std::unique_ptr<InspectorApp>> create(const InspectorOptions& options, ui::Platform* platform);

    widgets::Context& context() { return ctx_; }
    InspectorUi& ui() { return *ui_; }
    ImageAtlas& images() { return images_; }

private:
    InspectorApp(std::unique_ptr<InspectorFonts> fonts, const InspectorOptions& options, ui::Platform* platform);

    std::unique_ptr<InspectorFonts> fonts_;
    ImageAtlas images_;
    widgets::Context ctx_;
    std::unique_ptr<InspectorUi> ui_;
};

ui::Theme theme_for(ThemeName name);

}  // namespace lucid::inspector

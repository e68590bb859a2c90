#include "examples/inspector/inspector_app.hpp"

namespace lucid::inspector {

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

Result<std::unique_ptr<InspectorApp>> InspectorApp::create(const InspectorOptions& options, ui::Platform* platform) {
    auto fonts = InspectorFonts::load();
    if (!fonts) return fonts.error();
    auto app = std::unique_ptr<InspectorApp>(new InspectorApp(std::move(fonts).value(), options, platform));
    app->ctx_.handle(ui::ContentScale{options.scale});
    app->ctx_.handle(ui::Resize{options.width, options.height});
    auto ui = InspectorUi::create(app->ctx_, app->images_, options.theme, options.width);
    if (!ui) return ui.error();
    app->ui_ = std::move(ui).value();
    return app;
}

}  // namespace lucid::inspector

#include "examples/inspector/inspector_app.hpp"

#ifndef LUCID_FONT_DIR
#error "LUCID_FONT_DIR must name the DejaVu font directory"
#endif

namespace lucid::inspector {

Result<std::unique_ptr<InspectorFonts>> InspectorFonts::load() {
    const std::string dir = LUCID_FONT_DIR;
    auto sans = Font::load_file(dir + "/DejaVuSans.ttf");
    if (!sans) return sans.error();
    auto mono = Font::load_file(dir + "/DejaVuSansMono.ttf");
    if (!mono) return mono.error();
    auto sans_font = std::make_unique<Font>(std::move(sans).value());
    auto mono_font = std::make_unique<Font>(std::move(mono).value());
    auto ui_chain = FontFallback::create({sans_font.get()});
    if (!ui_chain) return ui_chain.error();
    auto code_chain = FontFallback::create({mono_font.get(), sans_font.get()});
    if (!code_chain) return code_chain.error();
    auto fonts = std::unique_ptr<InspectorFonts>(new InspectorFonts{
        std::move(sans_font), std::move(mono_font), std::move(ui_chain).value(), std::move(code_chain).value()});
    return fonts;
}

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

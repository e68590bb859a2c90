#include "examples/common/example_fonts.hpp"

#include <string>

#ifndef LUCID_FONT_DIR
#error "LUCID_FONT_DIR must name the DejaVu font directory"
#endif

namespace lucid::examples {

Result<std::unique_ptr<ExampleFonts>> ExampleFonts::load() {
    const std::string dir = LUCID_FONT_DIR;
    auto sans = Font::load_file(dir + "/DejaVuSans.ttf");
    if (!sans) return sans.error();
    auto mono = Font::load_file(dir + "/DejaVuSansMono.ttf");
    if (!mono) return mono.error();
    auto sans_font = std::make_unique<Font>(std::move(sans).value());
    auto mono_font = std::make_unique<Font>(std::move(mono).value());
    std::unique_ptr<FontCollection> installed;
    if (auto collection = FontCollection::create()) installed = std::make_unique<FontCollection>(std::move(collection).value());
    FallbackSource* source = installed ? &installed->fallback_source() : nullptr;
    auto ui_chain = FontFallback::create({sans_font.get()}, source);
    if (!ui_chain) return ui_chain.error();
    auto code_chain = FontFallback::create({mono_font.get(), sans_font.get()}, source);
    if (!code_chain) return code_chain.error();
    return std::unique_ptr<ExampleFonts>(new ExampleFonts{std::move(sans_font), std::move(mono_font), std::move(installed),
                                                          std::move(ui_chain).value(), std::move(code_chain).value()});
}

}  // namespace lucid::examples

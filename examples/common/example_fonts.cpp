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
    auto ui_chain = FontFallback::create({sans_font.get()});
    if (!ui_chain) return ui_chain.error();
    auto code_chain = FontFallback::create({mono_font.get(), sans_font.get()});
    if (!code_chain) return code_chain.error();
    return std::unique_ptr<ExampleFonts>(new ExampleFonts{std::move(sans_font), std::move(mono_font),
                                                          std::move(ui_chain).value(), std::move(code_chain).value()});
}

}  // namespace lucid::examples

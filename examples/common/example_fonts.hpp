// The fonts every example's widgets use: DejaVu Sans for the UI chain and
// DejaVu Sans Mono (falling back to Sans) for the code chain, in the order a
// widgets::Context takes them ({&fonts->ui, &fonts->code}).
#pragma once

#include <memory>

#include <lucid/text/font.hpp>
#include <lucid/text/font_fallback.hpp>

namespace lucid::examples {

struct ExampleFonts {
    std::unique_ptr<Font> sans, mono;  // on the heap: the chains point at them
    FontFallback ui, code;
    static Result<std::unique_ptr<ExampleFonts>> load();  // from LUCID_FONT_DIR
};

}  // namespace lucid::examples

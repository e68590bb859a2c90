// The fonts every example's widgets use: DejaVu Sans for the UI chain and
// DejaVu Sans Mono (falling back to Sans) for the code chain, in the order a
// widgets::Context takes them ({&fonts->ui, &fonts->code}). Characters
// neither has (Devanagari, Thai...) come from the installed fonts
// (FontCollection), when fontconfig works.
#pragma once

#include <memory>

#include <lucid/text/font.hpp>
#include <lucid/text/font_collection.hpp>
#include <lucid/text/font_fallback.hpp>

namespace lucid::examples {

struct ExampleFonts {
    std::unique_ptr<Font> sans, mono;  // on the heap: the chains point at them
    std::unique_ptr<FontCollection> installed;  // the chains' fallback source; null without fontconfig
    FontFallback ui, code;
    static Result<std::unique_ptr<ExampleFonts>> load();  // from LUCID_FONT_DIR
};

}  // namespace lucid::examples

// The simple layout path against HarfBuzz on Latin, Greek and Cyrillic: for
// every line of the corpus (the accuracy corpus's fonts, prose in a dozen
// languages, four sizes, kerning on and off), Shaping::automatic gives what
// Shaping::full gives, glyph for glyph. Where automatic keeps the simple
// path, that is the proof its output is HarfBuzz's; the test also shows
// that it keeps it for most of the corpus (else the fast path is moot).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <lucid/text/font_fallback.hpp>
#include <lucid/text/text_layout.hpp>

#include "support/prose.hpp"
#include "support/test_fonts.hpp"
#include "text/shaped_layout.hpp"

namespace lucid {
namespace {

const char* const identity_corpus[] = {
    "Hamburgefonstiv AVA 0.1",
    "The quick brown fox jumps over the lazy dog. WAVE Tower, Yacht: \"quoted\" (paren) [bracket] {brace}",
    "Portez ce vieux whisky au juge blond qui fume. L'été à Noël, où ça?",
    "Zwölf Boxkämpfer jagen Viktor quer über den großen Sylter Deich.",
    "Pchnąć w tę łódź jeża lub ośm skrzyń fig. Příliš žluťoučký kůň úpěl ďábelské ódy.",
    "Árvíztűrő tükörfúrógép. Høj bly gom vandt fræk sexquiz på wc. Ærøskøbing.",
    "Tiếng Việt có dấu: Nguyễn Thị Minh Khai, Đà Nẵng, Huế.",
    "Ξεσκεπάζω την ψυχοφθόρα βδελυγμία. Γαζέες καὶ μυρτιὲς δὲν θὰ βρῶ πιὰ στὸ χρυσαφὶ ξέφωτο.",
    "Съешь же ещё этих мягких французских булок, да выпей чаю. Ґанок, їжак, європейський.",
    "Prices: $12.50, €9.99, £7, ¥300 — 50% off! 1/2 + 3/4 = 1¼; x² ≥ 0; a→b; ©®™",
    "AT&T, VAV, Tj, LT, P., Yo, We, Te, r., y., \"Av\", 'Ta', T-shirt, f(x) = 42",
    "	tab	separated		values and    runs of   spaces   ",
};

struct FontCase {
    const char* file;
    bool liberation;
};
const FontCase identity_fonts[] = {
    {"DejaVuSans.ttf", false},      {"DejaVuSerif.ttf", false},
    {"DejaVuSansMono.ttf", false},  {"DejaVuSans-Bold.ttf", false},
    {"LiberationSans-Regular.ttf", true}, {"LiberationSansNarrow-Regular.ttf", true},
    {"LiberationSerif-Regular.ttf", true},
};

void expect_same_layout(const TextLayout& a, const TextLayout& b) {
    ASSERT_EQ(a.lines.size(), b.lines.size());
    ASSERT_EQ(a.glyphs.size(), b.glyphs.size());
    for (std::size_t i = 0; i < a.glyphs.size(); ++i) {
        EXPECT_EQ(a.glyphs[i].glyph, b.glyphs[i].glyph) << "glyph " << i;
        EXPECT_EQ(a.glyphs[i].cluster, b.glyphs[i].cluster) << "glyph " << i;
        EXPECT_NEAR(a.glyphs[i].x, b.glyphs[i].x, 1e-9) << "glyph " << i;
        EXPECT_NEAR(a.glyphs[i].advance, b.glyphs[i].advance, 1e-9) << "glyph " << i;
        EXPECT_EQ(a.glyphs[i].y, b.glyphs[i].y) << "glyph " << i;
    }
    for (std::size_t i = 0; i < a.lines.size(); ++i) {
        EXPECT_EQ(a.lines[i].begin, b.lines[i].begin);
        EXPECT_EQ(a.lines[i].end, b.lines[i].end);
        EXPECT_NEAR(a.lines[i].width, b.lines[i].width, 1e-9);
        EXPECT_NEAR(a.lines[i].hang, b.lines[i].hang, 1e-9);
    }
}

TEST(ShapingIdentity, AutomaticEqualsHarfBuzzOnEveryLineAndMostStaySimple) {
    std::size_t lines = 0, simple = 0;
    std::vector<std::string> texts(std::begin(identity_corpus), std::end(identity_corpus));
    texts.push_back(test::prose(600));
    for (const FontCase& f : identity_fonts) {
        const Font font = test::load_font(f.liberation ? test::liberation(f.file) : test::dejavu(f.file));
        auto fonts = FontFallback::create({&font});
        ASSERT_TRUE(fonts);
        for (const std::string& text : texts) {
            for (const double size : {9.0, 12.0, 16.0, 24.5}) {
                for (const bool kerning : {true, false}) {
                    SCOPED_TRACE(std::string(f.file) + " " + std::to_string(size) + " px: " + text);
                    TextLayoutOptions automatic;
                    automatic.kerning = kerning;
                    automatic.max_width = 240;  // wrapped: line ends too
                    TextLayoutOptions full = automatic;
                    full.shaping = Shaping::full;
                    auto a = layout_text(*fonts, text, size, automatic);
                    auto b = layout_text(*fonts, text, size, full);
                    ASSERT_TRUE(a && b);
                    expect_same_layout(*a, *b);
                    ++lines;
                    simple += takes_simple_path(*fonts, text, size, automatic) ? 1 : 0;
                }
            }
        }
    }
    // Ligature-rich fonts send words with "fi" and the like to HarfBuzz; the rest stays.
    EXPECT_GT(simple * 2, lines) << simple << " of " << lines << " lines took the simple path";
    std::printf("%zu of %zu corpus lines took the simple path\n", simple, lines);
}

}  // namespace
}  // namespace lucid

#include <lucid/text/font_fallback.hpp>

#include <gtest/gtest.h>

#include "support/test_fonts.hpp"

using namespace lucid;

namespace {

// Coverage facts of the installed fonts these tests rely on, checked first
// so a changed font package fails here with a clear message.
void expect_coverage(const Font& font, char32_t cp, bool has) {
    ASSERT_EQ(font.glyph_for(cp) != 0, has) << font.name() << (has ? " lacks U+" : " has U+") << std::hex
                                            << static_cast<unsigned>(cp);
}

}  // namespace

TEST(FontFallback, ThePrimaryFontAnswersWhatItHas) {
    const Font sans = test::load_font(test::dejavu_sans());
    const Font liberation = test::load_font(test::liberation("LiberationSans-Regular.ttf"));
    auto chain = FontFallback::create({&sans, &liberation});
    ASSERT_TRUE(chain);
    const FallbackGlyph a = chain->resolve(U'a');
    EXPECT_EQ(a.font, 0);
    EXPECT_EQ(a.glyph, sans.glyph_for(U'a'));
    EXPECT_EQ(a.advance_units, sans.advance_units(sans.glyph_for(U'a')));
}

TEST(FontFallback, ACharacterThePrimaryLacksComesFromTheNextFont) {
    const Font liberation = test::load_font(test::liberation("LiberationSans-Regular.ttf"));
    const Font sans = test::load_font(test::dejavu_sans());
    expect_coverage(liberation, 0x0301, false);  // combining acute
    expect_coverage(sans, 0x0301, true);
    auto chain = FontFallback::create({&liberation, &sans});
    ASSERT_TRUE(chain);
    const FallbackGlyph acute = chain->resolve(0x0301);
    EXPECT_EQ(acute.font, 1);
    EXPECT_EQ(acute.glyph, sans.glyph_for(0x0301));
    EXPECT_EQ(acute.advance_units, sans.advance_units(acute.glyph));
    EXPECT_EQ(chain->resolve(U'a').font, 0);
}

TEST(FontFallback, TheFirstFontInChainOrderWins) {
    // U+01FA is in DejaVu Sans and Liberation Sans but not DejaVu Sans Mono.
    const Font mono = test::load_font(test::dejavu("DejaVuSansMono.ttf"));
    const Font sans = test::load_font(test::dejavu_sans());
    const Font liberation = test::load_font(test::liberation("LiberationSans-Regular.ttf"));
    expect_coverage(mono, 0x01FA, false);
    expect_coverage(sans, 0x01FA, true);
    expect_coverage(liberation, 0x01FA, true);
    auto liberation_first = FontFallback::create({&mono, &liberation, &sans});
    auto sans_first = FontFallback::create({&mono, &sans, &liberation});
    ASSERT_TRUE(liberation_first && sans_first);
    EXPECT_EQ(liberation_first->resolve(0x01FA).font, 1);
    EXPECT_EQ(liberation_first->resolve(0x01FA).glyph, liberation.glyph_for(0x01FA));
    EXPECT_EQ(sans_first->resolve(0x01FA).font, 1);
    EXPECT_EQ(sans_first->resolve(0x01FA).glyph, sans.glyph_for(0x01FA));
}

TEST(FontFallback, NoFontHasItGivesThePrimarysNotdef) {
    const Font liberation = test::load_font(test::liberation("LiberationSans-Regular.ttf"));
    const Font sans = test::load_font(test::dejavu_sans());
    expect_coverage(sans, 0x1AB0, false);
    expect_coverage(liberation, 0x1AB0, false);
    auto chain = FontFallback::create({&liberation, &sans});
    ASSERT_TRUE(chain);
    for (const char32_t cp : {char32_t{0x1AB0}, char32_t{0x10FFFD}, char32_t{0x110000}, char32_t{0xFFFFFFFF}}) {
        const FallbackGlyph g = chain->resolve(cp);
        EXPECT_EQ(g.font, 0);
        EXPECT_EQ(g.glyph, 0u);
        EXPECT_EQ(g.advance_units, liberation.advance_units(0));
    }
}

TEST(FontFallback, CachedAnswersEqualTheRuleForEveryBmpCodePoint) {
    const Font liberation = test::load_font(test::liberation("LiberationSans-Regular.ttf"));
    const Font sans = test::load_font(test::dejavu_sans());
    auto chain = FontFallback::create({&liberation, &sans});
    ASSERT_TRUE(chain);
    for (int pass = 0; pass < 2; ++pass) {  // the first fills the cache, the second reads it
        for (char32_t cp = 0; cp < 0x10000; ++cp) {
            const FallbackGlyph cached = chain->resolve(cp), rule = chain->find(cp);
            ASSERT_EQ(cached.font, rule.font) << std::hex << static_cast<unsigned>(cp);
            ASSERT_EQ(cached.glyph, rule.glyph);
            ASSERT_EQ(cached.advance_units, rule.advance_units);
        }
    }
}

TEST(FontFallback, RejectsAnEmptyChain) {
    auto chain = FontFallback::create({});
    ASSERT_FALSE(chain);
    EXPECT_EQ(chain.error().code, ErrorCode::invalid_argument);
    EXPECT_NE(chain.error().message.find("at least one font"), std::string::npos);
}

TEST(FontFallback, RejectsANullFont) {
    const Font sans = test::load_font(test::dejavu_sans());
    auto chain = FontFallback::create({&sans, nullptr});
    ASSERT_FALSE(chain);
    EXPECT_EQ(chain.error().code, ErrorCode::invalid_argument);
    EXPECT_NE(chain.error().message.find("font 1"), std::string::npos);
}

TEST(FontFallback, RejectsMoreFontsThanTheLimit) {
    const Font sans = test::load_font(test::dejavu_sans());
    EXPECT_TRUE(FontFallback::create(std::vector<const Font*>(max_fallback_fonts, &sans)));
    auto chain = FontFallback::create(std::vector<const Font*>(max_fallback_fonts + 1, &sans));
    ASSERT_FALSE(chain);
    EXPECT_EQ(chain.error().code, ErrorCode::invalid_argument);
}

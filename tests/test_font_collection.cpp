// FontCollection against the real fontconfig and the fonts tools/dev.sh
// installs (DejaVu, Liberation, Noto core); FontFallback growing from a
// FallbackSource; lucid-render's family names, its one user here. The
// skipped-font tests point fontconfig at a folder of their own
// (FONTCONFIG_FILE).
#include <lucid/text/font_collection.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "broken_fonts.hpp"
#include "support/test_fonts.hpp"
#include "tools/lucid_render/text_render_job.hpp"

using namespace lucid;
namespace fs = std::filesystem;

namespace {

FontCollection make_collection() {
    auto collection = FontCollection::create();
    if (!collection) {
        ADD_FAILURE() << collection.error().message;
        std::abort();
    }
    return std::move(collection).value();
}

std::string file_of(const Font& font) { return fs::path(font.name()).filename().string(); }

const Font& found(Result<const Font*> font) {
    if (!font) {
        ADD_FAILURE() << font.error().message;
        std::abort();
    }
    return **font;
}

void expect_coverage(const Font& font, char32_t cp, bool has) {
    ASSERT_EQ(font.glyph_for(cp) != 0, has) << font.name() << (has ? " lacks U+" : " has U+") << std::hex
                                            << static_cast<unsigned>(cp);
}

// Counts what a chain asks its source.
class CountingSource final : public FallbackSource {
public:
    explicit CountingSource(FallbackSource& inner) : inner_(inner) {}
    const Font* font_for(char32_t cp) override {
        ++asked;
        return inner_.font_for(cp);
    }
    int asked = 0;

private:
    FallbackSource& inner_;
};

// A source that always answers with one font, whatever it has.
class FixedSource final : public FallbackSource {
public:
    explicit FixedSource(const Font* font) : font_(font) {}
    const Font* font_for(char32_t) override { return font_; }

private:
    const Font* font_;
};

constexpr char32_t arabic_meem = 0x0645, arabic_beh = 0x0628;
constexpr char32_t devanagari_ka = 0x0915, devanagari_kha = 0x0916;
constexpr char32_t thai_ko_kai = 0x0E01;

}  // namespace

TEST(FontCollection, FindsAFamilyByName) {
    FontCollection fonts = make_collection();
    const Font& sans = found(fonts.find({"DejaVu Sans"}));
    EXPECT_EQ(file_of(sans), "DejaVuSans.ttf");
    EXPECT_NE(sans.glyph_for(U'a'), 0u);
}

TEST(FontCollection, FindsTheNearestWeightAndSlant) {
    FontCollection fonts = make_collection();
    EXPECT_EQ(file_of(found(fonts.find({"DejaVu Sans", 700}))), "DejaVuSans-Bold.ttf");
    EXPECT_EQ(file_of(found(fonts.find({"Liberation Sans", 400, FontSlant::italic}))), "LiberationSans-Italic.ttf");
    EXPECT_EQ(file_of(found(fonts.find({"Liberation Sans", 700, FontSlant::italic}))), "LiberationSans-BoldItalic.ttf");
    EXPECT_EQ(file_of(found(fonts.find({"Liberation Sans", 400, FontSlant::oblique}))), "LiberationSans-Italic.ttf");
    EXPECT_EQ(file_of(found(fonts.find({"Liberation Serif", 900}))), "LiberationSerif-Bold.ttf");  // its heaviest
}

TEST(FontCollection, LoadsEachFileOnce) {
    FontCollection fonts = make_collection();
    const Font* first = &found(fonts.find({"DejaVu Sans"}));
    EXPECT_EQ(&found(fonts.find({"dejavu sans"})), first);  // family names ignore case
    EXPECT_EQ(&found(fonts.find({"DejaVu Sans", 450})), first);
    EXPECT_EQ(fonts.loaded_font_count(), 1u);
}

TEST(FontCollection, AnUnknownFamilyIsAnErrorNamingIt) {
    FontCollection fonts = make_collection();
    auto font = fonts.find({"No Such Family 123"});
    ASSERT_FALSE(font);
    EXPECT_EQ(font.error().code, ErrorCode::file_not_found);
    EXPECT_NE(font.error().message.find("'No Such Family 123'"), std::string::npos) << font.error().message;
    EXPECT_EQ(fonts.loaded_font_count(), 0u);  // fontconfig's substitute is not even loaded
}

TEST(FontCollection, RejectsAMalformedQuery) {
    FontCollection fonts = make_collection();
    for (const FontQuery& query : {FontQuery{""}, FontQuery{"DejaVu Sans", 0}, FontQuery{"DejaVu Sans", 1001}}) {
        auto font = fonts.find(query);
        ASSERT_FALSE(font);
        EXPECT_EQ(font.error().code, ErrorCode::invalid_argument);
    }
}

TEST(FontCollection, GenericFamiliesGiveFontconfigsChoice) {
    FontCollection fonts = make_collection();
    for (const char* generic : {"sans-serif", "serif", "monospace", "system-ui", "Sans-Serif"}) {
        auto font = fonts.find({generic});
        ASSERT_TRUE(font) << generic << ": " << font.error().message;
        EXPECT_NE((*font)->glyph_for(U'a'), 0u) << generic;
    }
}

TEST(FontCollection, TheDefaultUiFontIsAReadableFont) {
    FontCollection fonts = make_collection();
    const Font& ui = found(fonts.default_ui_font());
    EXPECT_NE(ui.glyph_for(U'a'), 0u);
    EXPECT_EQ(&found(fonts.default_ui_font()), &ui);
}

TEST(FontCollection, FontForGivesAnInstalledFontThatCoversTheCodePoint) {
    FontCollection fonts = make_collection();
    for (const char32_t cp : {arabic_meem, devanagari_ka, thai_ko_kai, char32_t{U'a'}}) {
        const Font* font = fonts.font_for(cp);
        ASSERT_NE(font, nullptr) << std::hex << static_cast<unsigned>(cp);
        EXPECT_NE(font->glyph_for(cp), 0u) << font->name();
    }
}

TEST(FontCollection, FontForRemembersItsAnswers) {
    FontCollection fonts = make_collection();
    const Font* meem = fonts.font_for(arabic_meem);
    ASSERT_NE(meem, nullptr);
    const std::size_t loaded = fonts.loaded_font_count();
    EXPECT_EQ(fonts.font_for(arabic_meem), meem);
    EXPECT_EQ(fonts.font_for(arabic_beh), meem);  // the script's font, not one per letter
    EXPECT_EQ(fonts.loaded_font_count(), loaded);
}

TEST(FontCollection, FontForACodePointNoFontDrawsIsNull) {
    FontCollection fonts = make_collection();
    // Unassigned, a noncharacter, a surrogate, past Unicode; a newline, a
    // joiner and a variation selector, which some font lists but none draws.
    for (const char32_t cp : {char32_t{0x0378}, char32_t{0x10FFFF}, char32_t{0xD800}, char32_t{0x110000},
                              char32_t{U'\n'}, char32_t{0x200D}, char32_t{0xFE0F}}) {
        EXPECT_EQ(fonts.font_for(cp), nullptr) << std::hex << static_cast<unsigned>(cp);
        EXPECT_EQ(fonts.font_for(cp), nullptr);
    }
}

TEST(FontCollection, TheCollectionOutlivesItsMoves) {
    FontCollection fonts = make_collection();
    const Font* sans = &found(fonts.find({"DejaVu Sans"}));
    auto chain = FontFallback::create({sans}, &fonts.fallback_source());
    ASSERT_TRUE(chain);
    FontCollection moved = std::move(fonts);
    const FallbackGlyph ka = chain->resolve(devanagari_ka);
    EXPECT_EQ(ka.font, 1);
    EXPECT_NE(ka.glyph, 0u);
    EXPECT_EQ(&found(moved.find({"DejaVu Sans"})), sans);
}

TEST(FontCollection, AChainGrowsWithTheFontsItsSourceFinds) {
    FontCollection fonts = make_collection();
    auto chain = fonts.fallback({"Liberation Sans"});
    ASSERT_TRUE(chain);
    const Font& liberation = chain->primary();
    ASSERT_EQ(file_of(liberation), "LiberationSans-Regular.ttf");
    for (const char32_t cp : {arabic_meem, arabic_beh, devanagari_ka, devanagari_kha, thai_ko_kai})
        expect_coverage(liberation, cp, false);

    std::set<const Font*> added;
    for (int pass = 0; pass < 2; ++pass) {  // the second answers from the cache
        for (const char32_t cp : {arabic_meem, devanagari_ka, thai_ko_kai, arabic_beh, devanagari_kha}) {
            const FallbackGlyph g = chain->resolve(cp);
            ASSERT_GE(g.font, 1) << std::hex << static_cast<unsigned>(cp);
            ASSERT_LT(g.font, chain->size());
            const Font& font = chain->font(g.font);
            EXPECT_NE(g.glyph, 0u);
            EXPECT_EQ(g.glyph, font.glyph_for(cp));
            EXPECT_EQ(g.advance_units, font.advance_units(g.glyph));
            added.insert(&font);
        }
    }
    EXPECT_EQ(chain->size(), 1 + added.size());  // no font twice
    EXPECT_LE(added.size(), 3u);                  // at most one per script
    EXPECT_EQ(chain->resolve(arabic_beh).font, chain->resolve(arabic_meem).font);
    EXPECT_EQ(chain->resolve(U'a').font, 0);
    // find() reads the chain as it has grown, and never asks the source.
    EXPECT_EQ(chain->find(devanagari_ka).font, chain->resolve(devanagari_ka).font);
}

TEST(FontFallbackSource, IsAskedOnlyForWhatNoFontOfTheChainHas) {
    FontCollection fonts = make_collection();
    CountingSource source(fonts.fallback_source());
    const Font* sans = &found(fonts.find({"DejaVu Sans"}));
    auto chain = FontFallback::create({sans}, &source);
    ASSERT_TRUE(chain);
    (void)chain->resolve(U'a');
    (void)chain->resolve(arabic_meem);  // DejaVu Sans has Arabic
    EXPECT_EQ(source.asked, 0);
    (void)chain->resolve(devanagari_ka);
    (void)chain->resolve(devanagari_ka);
    (void)chain->resolve(0x0378);
    (void)chain->resolve(0x0378);
    EXPECT_EQ(source.asked, 2);  // once per code point: the answer is cached, a miss too
    (void)chain->resolve(devanagari_kha);  // the appended font has it
    EXPECT_EQ(source.asked, 2);
    EXPECT_EQ(chain->size(), 2u);
}

TEST(FontFallbackSource, TheChainStopsGrowingAtTheLimit) {
    FontCollection fonts = make_collection();
    CountingSource source(fonts.fallback_source());
    const Font* liberation = &found(fonts.find({"Liberation Sans"}));
    auto chain = FontFallback::create(std::vector<const Font*>(max_fallback_fonts - 1, liberation), &source);
    ASSERT_TRUE(chain);
    const FallbackGlyph ka = chain->resolve(devanagari_ka);
    EXPECT_EQ(ka.font, max_fallback_fonts - 1);
    EXPECT_NE(ka.glyph, 0u);
    ASSERT_EQ(chain->size(), max_fallback_fonts);
    expect_coverage(chain->font(ka.font), thai_ko_kai, false);
    const FallbackGlyph ko = chain->resolve(thai_ko_kai);  // a full chain: .notdef, and no question
    EXPECT_EQ(ko.font, 0);
    EXPECT_EQ(ko.glyph, 0u);
    EXPECT_EQ(chain->size(), max_fallback_fonts);
    EXPECT_EQ(source.asked, 1);
    EXPECT_EQ(chain->resolve(devanagari_kha).font, max_fallback_fonts - 1);  // what it has still counts
}

TEST(FontFallbackSource, AWrongAnswerAddsNothing) {
    const Font liberation = test::load_font(test::liberation("LiberationSans-Regular.ttf"));
    const Font mono = test::load_font(test::dejavu("DejaVuSansMono.ttf"));
    expect_coverage(mono, devanagari_ka, false);
    for (const Font* answer : {&liberation, &mono}) {  // a font of the chain; one that lacks it
        FixedSource source(answer);
        auto chain = FontFallback::create({&liberation}, &source);
        ASSERT_TRUE(chain);
        const FallbackGlyph ka = chain->resolve(devanagari_ka);
        EXPECT_EQ(ka.font, 0);
        EXPECT_EQ(ka.glyph, 0u);
        EXPECT_EQ(chain->size(), 1u);
    }
}

TEST(FontFallbackSource, SettingASourceForgetsTheCachedMisses) {
    const Font liberation = test::load_font(test::liberation("LiberationSans-Regular.ttf"));
    const Font sans = test::load_font(test::dejavu_sans());
    expect_coverage(liberation, 0x0416, true);
    expect_coverage(liberation, 0x05D0, false);  // Hebrew alef
    expect_coverage(sans, 0x05D0, true);
    auto chain = FontFallback::create({&liberation});
    ASSERT_TRUE(chain);
    EXPECT_EQ(chain->resolve(0x05D0).glyph, 0u);
    FixedSource source(&sans);
    chain->set_source(&source);
    EXPECT_EQ(chain->source(), &source);
    EXPECT_EQ(chain->resolve(0x05D0).font, 1);
    EXPECT_EQ(chain->resolve(0x05D0).glyph, sans.glyph_for(0x05D0));
    chain->set_source(nullptr);
    EXPECT_EQ(chain->resolve(0x05D0).font, 1);  // the fonts it added stay
}

// fontconfig reading only `files`, copied into a folder of their own, for
// as long as the object lives.
class OwnFontconfig {
public:
    explicit OwnFontconfig(const std::vector<std::pair<std::string, test_fonts::Bytes>>& files) {
        dir_ = fs::temp_directory_path() /
               ("lucid-font-collection-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "cache");
        for (const auto& [name, bytes] : files) {
            std::ofstream out(dir_ / name, std::ios::binary);
            out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        }
        std::ofstream(dir_ / "fonts.conf") << "<?xml version=\"1.0\"?>\n<fontconfig><dir>" << dir_.string()
                                           << "</dir><cachedir>" << (dir_ / "cache").string()
                                           << "</cachedir></fontconfig>\n";
        if (const char* old = std::getenv("FONTCONFIG_FILE")) old_ = old;
        ::setenv("FONTCONFIG_FILE", (dir_ / "fonts.conf").c_str(), 1);
    }
    ~OwnFontconfig() {
        if (old_) ::setenv("FONTCONFIG_FILE", old_->c_str(), 1);
        else ::unsetenv("FONTCONFIG_FILE");
        fs::remove_all(dir_);
    }

private:
    fs::path dir_;
    std::optional<std::string> old_;
};

// DejaVu Sans with an 'hhea' ascender below its descender: FreeType, and so
// fontconfig, list it; Lucid's validation refuses it.
test_fonts::Bytes refused_dejavu_sans() {
    return test_fonts::with_table_u16(test_fonts::read_file(test::dejavu_sans()), "hhea", 4, 0xF000);
}

TEST(FontCollection, AFontThatFailsToLoadIsSkippedForTheNextCandidate) {
    ASSERT_FALSE(Font::load_memory(refused_dejavu_sans()));
    const OwnFontconfig config({{"DejaVuSans.ttf", refused_dejavu_sans()},
                                {"DejaVuSans-Bold.ttf", test_fonts::read_file(test::dejavu("DejaVuSans-Bold.ttf"))}});
    FontCollection fonts = make_collection();
    // The regular face is the nearest; the bold one is what loads.
    EXPECT_EQ(file_of(found(fonts.find({"DejaVu Sans"}))), "DejaVuSans-Bold.ttf");
    const Font* zhe = fonts.font_for(0x0416);
    ASSERT_NE(zhe, nullptr);
    EXPECT_EQ(file_of(*zhe), "DejaVuSans-Bold.ttf");
    EXPECT_EQ(fonts.loaded_font_count(), 1u);
}

TEST(FontCollection, AFamilyNoFontOfWhichLoadsIsAnErrorSayingWhy) {
    const OwnFontconfig config({{"DejaVuSans.ttf", refused_dejavu_sans()}});
    FontCollection fonts = make_collection();
    auto font = fonts.find({"DejaVu Sans"});
    ASSERT_FALSE(font);
    EXPECT_EQ(font.error().code, ErrorCode::corrupt_font);
    EXPECT_NE(font.error().message.find("'DejaVu Sans'"), std::string::npos) << font.error().message;
    EXPECT_NE(font.error().message.find("hhea"), std::string::npos) << font.error().message;
    EXPECT_EQ(fonts.font_for(0x0416), nullptr);
}

namespace {

// lucid-render's --font takes a family name where it is no file.
TextRenderJob thai_job(std::string font) {
    TextRenderJob job;
    job.font_paths = {std::move(font)};
    job.size_px = 20;
    job.text = "Thai \u0E01";
    return job;
}

}  // namespace

TEST(LucidRenderFamilies, AFamilyDrawsAsItsFile) {
    TextRenderJob by_name = thai_job("DejaVu Sans"), by_file = thai_job(test::dejavu_sans());
    by_name.text = by_file.text = "Hello, subpixel world";
    auto a = render_text_job(by_name), b = render_text_job(by_file);
    ASSERT_TRUE(a && b) << (a ? b.error().message : a.error().message);
    EXPECT_EQ(a->image.pixels, b->image.pixels);
}

TEST(LucidRenderFamilies, AFamilyBringsInstalledFontsForWhatItLacks) {
    const Font liberation = test::load_font(test::liberation("LiberationSans-Regular.ttf"));
    expect_coverage(liberation, thai_ko_kai, false);
    auto by_name = render_text_job(thai_job("Liberation Sans"));
    auto by_file = render_text_job(thai_job(test::liberation("LiberationSans-Regular.ttf")));
    ASSERT_TRUE(by_name && by_file) << (by_name ? by_file.error().message : by_name.error().message);
    // The file alone draws .notdef's box: exactly its own font.
    EXPECT_NE(by_name->image.pixels, by_file->image.pixels);
}

TEST(LucidRenderFamilies, AnUnknownFamilyIsAnErrorNamingIt) {
    auto out = render_text_job(thai_job("No Such Family 123"));
    ASSERT_FALSE(out);
    EXPECT_NE(out.error().message.find("'No Such Family 123'"), std::string::npos) << out.error().message;
    auto missing_file = render_text_job(thai_job("no-such-font.ttf"));  // a font file's name is a file
    ASSERT_FALSE(missing_file);
    EXPECT_EQ(missing_file.error().code, ErrorCode::file_not_found);
    EXPECT_NE(missing_file.error().message.find("does not exist"), std::string::npos);
}

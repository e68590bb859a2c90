// Text layout throughput: a 1000-character English paragraph in DejaVu Sans
// at 16 px, wrapped at 400 px, kerning on, with the fallback chain's cache
// warm and the TextLayout reused (the steady state of a frame that lays its
// text out again). The time_per_glyph counter is the figure to read; target:
// 50 ns or better.
//
//   bench_text_layout --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Also: the same paragraph measured only (measure_text), and laid out on a
// single line (no wrapping), to show what wrapping costs.
//
// Shaping (issue #14): the paragraph through each Shaping mode (automatic,
// the default, keeps it on the simple path: HarfBuzz would give the same),
// and a paragraph of each script HarfBuzz shapes, in Debian's Noto fonts,
// wrapped the same way: BM_ShapedScript/<script>.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>

#include <lucid/text/text_layout.hpp>

using namespace lucid;

namespace {

constexpr double size_px = 16;
constexpr double wrap_width = 400;

// A font the benchmarks cannot run without: a failed load ends the program.
Font load_or_exit(const std::string& path) {
    auto loaded = Font::load_file(path);
    if (!loaded) {
        std::fprintf(stderr, "bench_text_layout: %s\n", loaded.error().message.c_str());
        std::exit(1);
    }
    return std::move(loaded).value();
}

const Font& sans() {
    static const Font font = load_or_exit(std::string(LUCID_DEJAVU_DIR) + "/DejaVuSans.ttf");
    return font;
}

// Ordinary prose with capitals and punctuation (so kerned pairs such as
// "To", "Wa", "y." occur), cut to exactly 1000 characters.
std::string paragraph() {
    const std::string sentences =
        "To wrap a paragraph, the layout walks every character once, looks its glyph up in the "
        "fallback chain, adds the kerning with the glyph before it, and ends the line at the last "
        "space that fits. Wide words such as internationalization or counterrevolutionary test the "
        "breaking rules; short ones (a, I, to, of) test the overhead per glyph. Very few paragraphs "
        "are written without commas, full stops, quotes \"like these\" or numbers like 1,234.56. ";
    std::string text;
    while (text.size() < 1000) text += sentences;
    text.resize(1000);
    return text;
}

void run(benchmark::State& state, const TextLayoutOptions& options, bool measure_only, const Font& font = sans(),
         const std::string& text = paragraph()) {
    auto fonts = FontFallback::create({&font});
    if (!fonts) {
        state.SkipWithError(fonts.error().message.c_str());
        return;
    }
    TextLayout layout;
    if (!layout_text(layout, *fonts, text, size_px, options)) {  // warms the cache, sizes the vectors
        state.SkipWithError("layout failed");
        return;
    }
    const auto glyphs = static_cast<double>(layout.glyphs.size());
    for (auto _ : state) {
        if (measure_only) {
            auto size = measure_text(*fonts, text, size_px, options);
            benchmark::DoNotOptimize(size);
        } else {
            auto ok = layout_text(layout, *fonts, text, size_px, options);
            benchmark::DoNotOptimize(ok);
            benchmark::DoNotOptimize(layout.glyphs.data());
        }
    }
    state.counters["glyphs"] = glyphs;
    state.counters["lines"] = static_cast<double>(layout.lines.size());
    state.counters["time_per_glyph"] =
        benchmark::Counter(glyphs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_LayoutParagraphWrapped(benchmark::State& state) {
    TextLayoutOptions options;
    options.max_width = wrap_width;
    options.kerning = true;
    run(state, options, false);
}

void BM_MeasureParagraphWrapped(benchmark::State& state) {
    TextLayoutOptions options;
    options.max_width = wrap_width;
    run(state, options, true);
}

void BM_LayoutParagraphOneLine(benchmark::State& state) {
    run(state, TextLayoutOptions{}, false);
}

// The same paragraph in Liberation Sans, which has no ligatures: automatic
// keeps it on the simple path whatever the words (DejaVu Sans ligates "fi"
// and "fl", so its paragraph, with "fits", is shaped by HarfBuzz).
const Font& liberation_sans() {
    static const Font font = load_or_exit(std::string(LUCID_LIBERATION_DIR) + "/LiberationSans-Regular.ttf");
    return font;
}

// The paragraph wrapped in `font` through the Shaping mode the range names.
void run_shaping(benchmark::State& state, const Font& font, const std::string& font_name) {
    TextLayoutOptions options;
    options.max_width = wrap_width;
    options.shaping = static_cast<Shaping>(state.range(0));
    state.SetLabel(font_name + ", " +
                   (options.shaping == Shaping::automatic ? "automatic"
                    : options.shaping == Shaping::full    ? "full (HarfBuzz)"
                                                          : "simple"));
    run(state, options, false, font);
}

void BM_LayoutParagraphWrappedNoLigatures(benchmark::State& state) {
    run_shaping(state, liberation_sans(), "Liberation Sans");
}

void BM_LayoutParagraphWrappedShaping(benchmark::State& state) { run_shaping(state, sans(), "DejaVu Sans"); }

struct ScriptSample {
    const char* name;
    const char* font;   // in Debian's Noto folder
    const char* words;  // repeated to 1000 bytes or more, cut at a space
};
constexpr ScriptSample script_samples[] = {
    {"Arabic", "NotoSansArabic-Regular.ttf", "السلام عليكم ورحمة الله وبركاته كتب الطالب الدرس في المكتبة "},
    {"Hebrew", "NotoSansHebrew-Regular.ttf", "שלום עולם זהו משפט לדוגמה בעברית עם כמה מילים "},
    {"Devanagari", "NotoSansDevanagari-Regular.ttf", "नमस्ते दुनिया क्षत्रिय हिन्दी श्री किताब पढ़ो "},
    {"Bengali", "NotoSansBengali-Regular.ttf", "আমার সোনার বাংলা ক্ষমা বিজ্ঞান "},
    {"Thai", "NotoSansThai-Regular.ttf", "สวัสดีชาวโลก ภาษาไทยเป็นภาษาที่ไม่มีช่องว่างระหว่างคำ "},
    {"Latin (ligatures)", "NotoSans-Regular.ttf", "office affine fluffy stiff flow fifty "},
};

void BM_ShapedScript(benchmark::State& state) {
    const ScriptSample& sample = script_samples[state.range(0)];
    auto font = Font::load_file(std::string(LUCID_NOTO_DIR) + "/" + sample.font);
    if (!font) {
        state.SkipWithError(font.error().message.c_str());
        return;
    }
    std::string text;
    while (text.size() < 1000) text += sample.words;
    state.SetLabel(sample.name);
    TextLayoutOptions options;
    options.max_width = wrap_width;
    run(state, options, false, *font, text);
}

}  // namespace

BENCHMARK(BM_LayoutParagraphWrapped);
BENCHMARK(BM_LayoutParagraphWrappedShaping)->DenseRange(0, 2);
BENCHMARK(BM_LayoutParagraphWrappedNoLigatures)->DenseRange(0, 2);
BENCHMARK(BM_ShapedScript)->DenseRange(0, static_cast<int>(std::size(script_samples)) - 1);
BENCHMARK(BM_MeasureParagraphWrapped);
BENCHMARK(BM_LayoutParagraphOneLine);

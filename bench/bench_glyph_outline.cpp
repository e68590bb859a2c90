// The cost of Lucid's half-unit glyph outlines (text/glyph_outline.hpp, the
// exact implied points) against stb_truetype's own stbtt_GetGlyphShape, per
// glyph: printable ASCII of DejaVu Sans and DejaVu Serif, 188 glyphs an
// iteration. The outline is built on glyph-cache misses only, next to a
// raster + LCD filter of several microseconds (bench_flatness).
//
//   bench_glyph_outline --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "text/stb_truetype.hpp"

#include "text/glyph_outline.hpp"

using namespace lucid;

namespace {

struct Mix {
    std::vector<Font> fonts;
    std::vector<std::pair<const Font*, GlyphId>> glyphs;
};

const Mix& mix() {
    static const Mix m = [] {
        Mix out;
        const std::string dejavu = LUCID_DEJAVU_DIR;
        for (const std::string& path : {dejavu + "/DejaVuSans.ttf", dejavu + "/DejaVuSerif.ttf"}) {
            auto font = Font::load_file(path);
            if (!font) {
                std::fprintf(stderr, "bench_glyph_outline: %s\n", font.error().message.c_str());
                std::exit(1);
            }
            out.fonts.push_back(std::move(font).value());
        }
        for (const Font& f : out.fonts)
            for (char32_t c = U'!'; c <= U'~'; ++c) out.glyphs.emplace_back(&f, f.glyph_for(c));
        return out;
    }();
    return m;
}

// items_per_second: glyphs per second (1e9 / that: ns per glyph).
void per_glyph(benchmark::State& state) {
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mix().glyphs.size()));
    state.counters["glyphs"] = static_cast<double>(mix().glyphs.size());
}

void BM_OutlineStb(benchmark::State& state) {
    for (auto _ : state) {
        for (const auto& [font, glyph] : mix().glyphs) {
            stbtt_vertex* v = nullptr;
            const int n = stbtt_GetGlyphShape(&font->stb_info(), static_cast<int>(glyph), &v);
            benchmark::DoNotOptimize(n);
            stbtt_FreeShape(&font->stb_info(), v);
        }
    }
    per_glyph(state);
}

void BM_OutlineHalfUnits(benchmark::State& state) {
    for (auto _ : state) {
        for (const auto& [font, glyph] : mix().glyphs) {
            auto outline = half_unit_outline(*font, glyph);
            benchmark::DoNotOptimize(outline);
        }
    }
    per_glyph(state);
}

}  // namespace

BENCHMARK(BM_OutlineStb)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OutlineHalfUnits)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();

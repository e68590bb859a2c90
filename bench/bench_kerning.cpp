// Kerning: what a font load pays for the table, and what layout pays per
// pair. Run by hand: build/bench/bench_kerning (DejaVu Sans, the largest GPOS
// of the test fonts).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <lucid/text/font.hpp>
#include <lucid/text/kerning.hpp>
#include <lucid/text/line_layout.hpp>

namespace {

using namespace lucid;

std::vector<std::uint8_t> dejavu_sans_bytes() {
    std::ifstream in(std::string(LUCID_DEJAVU_DIR) + "/DejaVuSans.ttf", std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const Font& dejavu_sans() {
    static const Font font = [] {
        auto f = Font::load_memory(dejavu_sans_bytes());
        if (!f) std::abort();
        return std::move(f).value();
    }();
    return font;
}

// The whole load (validation, stb init, kerning table), for comparison.
void BM_FontLoad(benchmark::State& state) {
    const std::vector<std::uint8_t> bytes = dejavu_sans_bytes();
    for (auto _ : state) {
        auto font = Font::load_memory(bytes);
        benchmark::DoNotOptimize(font);
    }
}
BENCHMARK(BM_FontLoad)->Unit(benchmark::kMicrosecond);

void BM_KerningTableBuild(benchmark::State& state) {
    const std::vector<std::uint8_t> bytes = dejavu_sans_bytes();
    const std::uint32_t glyphs = dejavu_sans().glyph_count();
    for (auto _ : state) {
        auto table = KerningTable::build(bytes, 0, glyphs);
        benchmark::DoNotOptimize(table);
    }
    const KerningTable& t = dejavu_sans().kerning();
    state.counters["pairs"] = static_cast<double>(t.pair_count());
    state.counters["bytes"] = static_cast<double>(t.memory_bytes());
}
BENCHMARK(BM_KerningTableBuild)->Unit(benchmark::kMicrosecond);

// Pairs of printable ASCII, as Latin text meets them: mostly unkerned.
void BM_LookupAsciiPairs(benchmark::State& state) {
    const Font& font = dejavu_sans();
    std::vector<GlyphId> glyphs;
    for (char32_t c = 0x20; c < 0x7F; ++c) glyphs.push_back(font.glyph_for(c));
    for (auto _ : state)
        for (const GlyphId l : glyphs)
            for (const GlyphId r : glyphs) benchmark::DoNotOptimize(font.kerning_units(l, r));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(glyphs.size() * glyphs.size()));
}
BENCHMARK(BM_LookupAsciiPairs);

void BM_LayoutLine(benchmark::State& state) {
    const Font& font = dejavu_sans();
    const std::u32string text = U"AVATAR Type \"LTA\" Wolf, y. The quick brown fox jumps over the lazy dog.";
    const LineLayoutOptions options{state.range(0) != 0};
    for (auto _ : state) {
        auto line = layout_line(font, 15, text, options);
        benchmark::DoNotOptimize(line);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_LayoutLine)->Arg(0)->Arg(1);

}  // namespace

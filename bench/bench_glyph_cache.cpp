// Glyph atlas and cache: packing occupancy on a realistic mix, the cost of a
// cache miss and of a hit, and the atlas bytes uploaded per frame for a few
// dirty-rectangle limits.
//
//   bench_glyph_cache --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// The mix: DejaVu Sans, Serif, Sans Mono, Sans Bold and Liberation Sans at
// 18 sizes from 8 to 48 px, each with the Latin, Greek and Cyrillic
// alphabets (upper and lower case), digits and common punctuation.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <lucid/text/glyph_cache.hpp>

using namespace lucid;

namespace {

const char32_t* const mix_text =
    U"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789.,;:!?-()'\"&%/"
    U"ΑΒΓΔΕΖΗΘΙΚΛΜΝΞΟΠΡΣΤΥΦΧΨΩαβγδεζηθικλμνξοπρσςτυφχψω"
    U"АБВГДЕЁЖЗИЙКЛМНОПРСТУФХЦЧШЩЪЫЬЭЮЯабвгдеёжзийклмнопрстуфхцчшщъыьэюя";
const double mix_sizes[] = {8, 9, 10, 11, 12, 13, 14, 15, 16, 18, 20, 22, 24, 28, 32, 36, 40, 48};

const std::vector<Font>& fonts() {
    static const std::vector<Font> loaded = [] {
        std::vector<Font> out;
        const std::string dejavu = LUCID_DEJAVU_DIR, liberation = LUCID_LIBERATION_DIR;
        for (const std::string& path : {dejavu + "/DejaVuSans.ttf", dejavu + "/DejaVuSerif.ttf",
                                        dejavu + "/DejaVuSansMono.ttf", dejavu + "/DejaVuSans-Bold.ttf",
                                        liberation + "/LiberationSans-Regular.ttf"}) {
            auto font = Font::load_file(path);
            if (!font) {
                std::fprintf(stderr, "bench_glyph_cache: %s\n", font.error().message.c_str());
                std::exit(1);
            }
            out.push_back(std::move(font).value());
        }
        return out;
    }();
    return loaded;
}

struct MixGlyph {
    const Font* font;
    double size_px;
    GlyphId glyph;
};

// Every (font, size, glyph) of the mix, in a fixed shuffled order: the order
// in which text on screen would first ask for them.
const std::vector<MixGlyph>& mix() {
    static const std::vector<MixGlyph> all = [] {
        std::vector<MixGlyph> out;
        for (const Font& f : fonts())
            for (double size : mix_sizes)
                for (const char32_t* c = mix_text; *c; ++c) out.push_back({&f, size, f.glyph_for(*c)});
        std::shuffle(out.begin(), out.end(), std::mt19937(7));
        return out;
    }();
    return all;
}

// The mix rasterized once (the occupancy benchmarks time the atlas only).
const std::vector<GlyphBitmap>& mix_bitmaps() {
    static const std::vector<GlyphBitmap> all = [] {
        std::vector<GlyphBitmap> out;
        for (const MixGlyph& g : mix()) {
            auto b = rasterize_glyph(*g.font, g.glyph, g.size_px);
            if (b && !b->empty()) out.push_back(std::move(b).value());
        }
        return out;
    }();
    return all;
}

// A fixed 1024x1024 page filled with the shuffled mix until the first entry
// does not fit: the packing a cache gets before it has to evict.
void BM_OccupancyFillOnePage(benchmark::State& state) {
    const auto& bitmaps = mix_bitmaps();
    double occupancy = 0, glyphs = 0;
    for (auto _ : state) {
        GlyphAtlas atlas(1024, 1024, 1024);
        for (const GlyphBitmap& b : bitmaps) {
            if (!atlas.insert(b.width, b.height, b.rgb)) break;
        }
        occupancy = atlas.occupancy();
        glyphs = static_cast<double>(atlas.entry_count());
    }
    state.counters["occupancy_pct"] = occupancy * 100;
    state.counters["glyphs"] = glyphs;
}
BENCHMARK(BM_OccupancyFillOnePage)->Unit(benchmark::kMillisecond)->Iterations(1);

// The whole mix (17k glyphs) into an atlas that starts at 1024x256 and
// doubles its height: occupancy of the final page, so it also shows how
// much of the last doubling is still empty.
void BM_OccupancyWholeMixGrowing(benchmark::State& state) {
    const auto& bitmaps = mix_bitmaps();
    double occupancy = 0, height = 0;
    for (auto _ : state) {
        GlyphAtlas atlas(1024, 256, 16384);
        for (const GlyphBitmap& b : bitmaps) {
            if (!atlas.insert(b.width, b.height, b.rgb)) state.SkipWithError("atlas full");
        }
        occupancy = atlas.occupancy();
        height = atlas.height();
    }
    state.counters["occupancy_pct"] = occupancy * 100;
    state.counters["height"] = height;
    state.counters["glyphs"] = static_cast<double>(bitmaps.size());
}
BENCHMARK(BM_OccupancyWholeMixGrowing)->Unit(benchmark::kMillisecond)->Iterations(1);

// Steady state under eviction: a 1024x1024 cache through 3000 frames of a
// session. The screen shows 6 styles, each a (font, size) with one script;
// every 5th frame one of them changes, the popular styles (small sizes)
// coming back far more often than the rare ones. Occupancy at the end shows
// what eviction, freeing and merging leave of the packing.
void BM_OccupancyAfterEvictionChurn(benchmark::State& state) {
    const std::u32string text(mix_text);
    const std::size_t script_starts[] = {0, text.find(U'Α'), text.find(U'А'), text.size()};  // Latin, Greek, Cyrillic
    const std::size_t style_count = fonts().size() * std::size(mix_sizes) * 3;
    double occupancy = 0, mean_occupancy = 0, evictions = 0, hit_pct = 0;
    for (auto _ : state) {
        GlyphAtlas atlas(1024, 1024, 1024);
        GlyphCache cache(atlas);
        std::mt19937 rng(11);
        std::geometric_distribution<std::size_t> popularity(0.02);
        std::size_t screen[6];
        for (std::size_t& s : screen) s = popularity(rng) % style_count;
        double evicting_sum = 0;  // occupancy summed over the frames since eviction began
        int evicting_frames = 0;
        for (int frame = 0; frame < 3000; ++frame) {
            if (cache.stats().evictions > 0) {
                evicting_sum += atlas.occupancy();
                ++evicting_frames;
            }
            cache.begin_frame();
            if (frame % 5 == 0) screen[rng() % 6] = popularity(rng) % style_count;
            for (std::size_t style : screen) {
                const Font& font = fonts()[style % fonts().size()];
                const double size = mix_sizes[style / fonts().size() % std::size(mix_sizes)];
                const std::size_t script = style / (fonts().size() * std::size(mix_sizes));
                for (std::size_t i = script_starts[script]; i < script_starts[script + 1]; ++i) {
                    if (!cache.get_or_insert(font, font.glyph_for(text[i]), size)) {
                        state.SkipWithError("atlas full within one frame");
                        return;
                    }
                }
            }
        }
        occupancy = atlas.occupancy();
        mean_occupancy = evicting_frames ? evicting_sum / evicting_frames : 0;
        evictions = static_cast<double>(cache.stats().evictions);
        hit_pct = 100.0 * static_cast<double>(cache.stats().hits) /
                  static_cast<double>(cache.stats().hits + cache.stats().misses);
    }
    state.counters["occupancy_pct"] = occupancy * 100;
    state.counters["mean_evicting_occupancy_pct"] = mean_occupancy * 100;
    state.counters["evictions"] = evictions;
    state.counters["hit_pct"] = hit_pct;
}
BENCHMARK(BM_OccupancyAfterEvictionChurn)->Unit(benchmark::kMillisecond)->Iterations(1);

// The glyphs a miss benchmark cycles through: the mix's alphabets in DejaVu Sans.
std::vector<GlyphId> sans_glyphs() {
    std::vector<GlyphId> out;
    for (const char32_t* c = mix_text; *c; ++c) out.push_back(fonts()[0].glyph_for(*c));
    return out;
}

// A miss: rasterize at 3x, LCD filter, insert into the atlas. Each pass over
// the alphabet uses a size 1/64 px larger, so every lookup is a new key.
void BM_CacheMiss(benchmark::State& state) {
    constexpr std::size_t size_steps = 8;  // 8 x 190 keys fit one 1024x4096 page even at 48 px
    const Font& font = fonts()[0];
    const auto glyphs = sans_glyphs();
    const double size = static_cast<double>(state.range(0));
    auto atlas = std::make_unique<GlyphAtlas>(1024, 4096, 4096);
    auto cache = std::make_unique<GlyphCache>(*atlas);
    std::size_t i = 0;
    for (auto _ : state) {
        const double step = static_cast<double>(i / glyphs.size()) / glyph_size_steps_per_px;
        auto r = cache->get_or_insert(font, glyphs[i % glyphs.size()], size + step);
        if (!r) state.SkipWithError(r.error().message.c_str());
        benchmark::DoNotOptimize(r);
        if (++i == glyphs.size() * size_steps) {  // every key used: start again, untimed
            state.PauseTiming();
            i = 0;
            cache.reset();
            atlas = std::make_unique<GlyphAtlas>(1024, 4096, 4096);
            cache = std::make_unique<GlyphCache>(*atlas);
            state.ResumeTiming();
        }
    }
}
BENCHMARK(BM_CacheMiss)->Arg(12)->Arg(16)->Arg(24)->Arg(48)->Unit(benchmark::kMicrosecond);

// The raster part of a miss alone, to tell it from the atlas insert.
void BM_Rasterize(benchmark::State& state) {
    const Font& font = fonts()[0];
    const auto glyphs = sans_glyphs();
    std::size_t i = 0;
    for (auto _ : state) {
        auto b = rasterize_glyph(font, glyphs[i++ % glyphs.size()], static_cast<double>(state.range(0)));
        benchmark::DoNotOptimize(b);
    }
}
BENCHMARK(BM_Rasterize)->Arg(12)->Arg(16)->Arg(24)->Arg(48)->Unit(benchmark::kMicrosecond);

// A hit: hash lookup and LRU touch, cycling through 190 cached glyphs.
void BM_CacheHit(benchmark::State& state) {
    const Font& font = fonts()[0];
    const auto glyphs = sans_glyphs();
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    for (GlyphId g : glyphs) (void)cache.get_or_insert(font, g, 16);
    std::size_t i = 0;
    for (auto _ : state) {
        if (i % glyphs.size() == 0) cache.begin_frame();  // each pass is a frame: touches move entries
        auto r = cache.get_or_insert(font, glyphs[i++ % glyphs.size()], 16);
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_CacheHit);

// Upload bytes per frame for a dirty-rectangle limit (the argument; 1 is a
// single union). The workload: a first screen, then 300 frames where new
// glyphs trickle in (typing, new words: 0-12 new glyphs of the visible
// styles) and every 50th frame a style change (zoom: a whole alphabet at a
// new size). Texels uploaded include what merging adds between entries.
void BM_DirtyUploadBytes(benchmark::State& state) {
    const int limit = static_cast<int>(state.range(0));
    const auto& all = mix();
    double bytes_per_frame = 0, rects_per_frame = 0, changed_bytes_per_frame = 0;
    for (auto _ : state) {
        GlyphAtlas atlas(1024, 2048, 2048);
        atlas.set_max_dirty_rects(limit);
        GlyphCache cache(atlas);
        std::mt19937 rng(5);
        std::size_t next = 0;
        std::uint64_t bytes = 0, rects = 0, changed = 0;
        auto add = [&](const MixGlyph& g) {
            const auto misses = cache.stats().misses;
            auto r = cache.get_or_insert(*g.font, g.glyph, g.size_px);
            if (r && cache.stats().misses != misses) changed += std::uint64_t{r->rect.width} * r->rect.height * 3;
        };
        for (; next < 600; ++next) add(all[next]);  // the first screen
        (void)atlas.take_dirty();                    // uploaded whole on texture creation
        changed = 0;
        const int frames = 300;
        for (int frame = 1; frame <= frames; ++frame) {
            cache.begin_frame();
            if (frame % 50 == 0) {
                const MixGlyph& style = all[next++];
                for (const char32_t* c = mix_text; *c; ++c) add({style.font, style.size_px + 0.5, style.font->glyph_for(*c)});
            } else {
                for (int n = static_cast<int>(rng() % 13); n > 0; --n) add(all[next++]);
            }
            if (auto d = atlas.take_dirty()) {
                for (const AtlasRect& r : d->rects) bytes += std::uint64_t{r.width} * r.height * 3;
                rects += d->rects.size();
            }
        }
        bytes_per_frame = static_cast<double>(bytes) / frames;
        rects_per_frame = static_cast<double>(rects) / frames;
        changed_bytes_per_frame = static_cast<double>(changed) / frames;
    }
    state.counters["upload_bytes_per_frame"] = bytes_per_frame;
    state.counters["entry_bytes_per_frame"] = changed_bytes_per_frame;
    state.counters["uploads_per_frame"] = rects_per_frame;
}
BENCHMARK(BM_DirtyUploadBytes)->Arg(1)->Arg(4)->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

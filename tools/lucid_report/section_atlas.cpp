// Section 80: the glyph atlas's page size and eviction policy on a scrolling
// workload. A long log (several fonts and sizes) scrolls through a viewport
// frame by frame; each page size and policy gives a re-raster rate, raster
// time, upload bytes and atlas bytes, all measured in one run.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <tuple>
#include <string>
#include <vector>

#include <lucid/text/utf8.hpp>
#include "tools/lucid_report/line_error.hpp"
#include "tools/lucid_report/report.hpp"
#include "tools/lucid_report/trade_timing.hpp"

namespace lucid::report {
namespace {

// [SECTION] The workload

constexpr int viewport_w = 800, viewport_h = 600;
constexpr double scroll_px_per_frame = 23;  // not a line height: every line lands on many baselines
constexpr double sizes_px[] = {11, 13, 16.5};
constexpr const CorpusFontSpec* log_fonts[] = {&corpus_fonts[0], &corpus_fonts[2], &corpus_fonts[1]};
// A log's sections, one font and size each (shorter in quick runs, so their short log still cycles).
int lines_per_block(bool quick) { return quick ? 12 : 40; }

struct LogLine {
    std::size_t font, size;  // indices into the fonts and sizes_px
    double top, bottom;      // of its line box, document px
    double baseline;
    LineLayout layout;
};

struct Workload {
    std::vector<CorpusFont> fonts;
    std::vector<LogLine> lines;
    double height = 0;
    int frames = 0;
};

// A deterministic log: timestamps, levels, component names, words, hex ids,
// numbers and a few accented words, so glyph sets and widths vary.
std::string log_text(std::uint64_t& state, int index) {
    const auto next = [&state](std::uint64_t n) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<std::size_t>((state >> 33) % n);
    };
    static const char* const levels[] = {"INFO ", "DEBUG", "WARN ", "ERROR", "TRACE"};
    static const char* const parts[] = {"scheduler", "renderer", "net.http", "db-pool", "glyph-cache", "auth"};
    static const char* const words[] = {"request",   "served",  "queued", "retrying", "flushed", "élan",    "Größe",
                                        "connection", "timeout", "frame",  "upload",   "Ürün",    "naïve",   "span",
                                        "deadline",  "batch",   "QUOTA",  "Zephyr",   "jumps",   "quickly", "façade"};
    char head[64];
    std::snprintf(head, sizeof head, "[%02d:%02d:%02d.%03d] %s %-11s ", (index / 3600) % 24, (index / 60) % 60,
                  index % 60, static_cast<int>(next(1000)), levels[next(5)], parts[next(6)]);
    std::string line = head;
    const std::size_t count = 4 + next(9);
    for (std::size_t w = 0; w < count; ++w) {
        switch (next(4)) {
            case 0: {
                char hex[16];
                std::snprintf(hex, sizeof hex, "0x%04zx ", next(65536));
                line += hex;
                break;
            }
            case 1: line += std::to_string(next(100000)) + (next(2) ? " ms " : "% "); break;
            default: line += std::string(words[next(std::size(words))]) + " "; break;
        }
    }
    return line;
}

Result<Workload> build_workload(const Context& ctx) {
    Workload w;
    for (const CorpusFontSpec* spec : log_fonts) {
        auto font = open_corpus_font(*spec, ctx.dejavu_dir, ctx.liberation_dir);
        if (!font) return font.error();
        w.fonts.push_back(std::move(font).value());
    }
    const int line_count = ctx.quick ? 120 : 1500;
    std::uint64_t state = 0x5EED;
    double y = 0;
    for (int i = 0; i < line_count; ++i) {
        const int block = i / lines_per_block(ctx.quick);
        LogLine line;
        line.font = static_cast<std::size_t>(block) % w.fonts.size();
        line.size = static_cast<std::size_t>(block / 2) % std::size(sizes_px);
        auto layout = layout_line(w.fonts[line.font].font(), sizes_px[line.size], decode_utf8(log_text(state, i)));
        if (!layout) return layout.error();
        line.layout = std::move(layout).value();
        line.top = y;
        line.baseline = y + std::ceil(line.layout.ascent);
        y += std::ceil(line.layout.ascent + line.layout.descent) + 2;
        line.bottom = y;
        w.lines.push_back(std::move(line));
    }
    w.height = y;
    // Down to the end and back up to the top: a reader going back brings
    // evicted glyphs back, which is where the policies differ.
    w.frames = 2 * (static_cast<int>((w.height - viewport_h) / scroll_px_per_frame) + 1);
    return w;
}

// [SECTION] One scroll through one atlas

struct AtlasConfig {
    std::string label;
    int page;  // the atlas's maximum side: it starts at page x min(page, 256) and grows to page x page
    EvictionPolicy policy;
    bool library_default = false;  // GlyphAtlas's own defaults instead of `page`
};

struct ScrollResult {
    std::uint64_t misses = 0, evictions = 0, flushes = 0;
    std::uint64_t rerasters = 0;          // misses of glyphs rasterized before: misses - first rasters
    int frames_rerastering = 0;
    std::uint64_t worst_frame_rerasters = 0;
    std::size_t upload_bytes = 0;
    std::size_t atlas_bytes = 0;
    std::string failure;  // set when a frame's glyphs cannot fit at all
};

// Every glyph (font, size, glyph) the scroll has drawn so far, to tell a
// first raster from a re-raster. Only the counting runs keep one; the timed
// runs pass none.
using SeenGlyphs = std::set<std::tuple<std::size_t, std::size_t, GlyphId>>;

double frame_offset(const Workload& w, int frame) {
    const int down = w.frames / 2;
    return (frame < down ? frame : w.frames - 1 - frame) * scroll_px_per_frame;
}

// Draws every frame of the scroll into one DrawList; `cache` may be warm.
ScrollResult scroll(const Workload& w, GlyphCache& cache, SeenGlyphs* seen = nullptr) {
    ScrollResult r;
    DrawList list;
    for (int frame = 0; frame < w.frames; ++frame) {
        const double offset = frame_offset(w, frame);
        cache.begin_frame();
        list.clear();
        const std::uint64_t misses_before = cache.stats().misses;
        std::uint64_t first_rasters = 0;
        // Lines are sorted by top: find the first whose box reaches the viewport.
        auto it = std::partition_point(w.lines.begin(), w.lines.end(),
                                       [offset](const LogLine& l) { return l.bottom <= offset; });
        for (; it != w.lines.end() && it->top < offset + viewport_h; ++it) {
            const LogLine& line = *it;
            if (auto ok = list.add_text(cache, w.fonts[line.font].font(), sizes_px[line.size], line.layout, 6,
                                        line.baseline - offset, TextStyle{});
                !ok) {
                r.failure = ok.error().message;
                return r;
            }
            if (seen) {
                for (const PositionedGlyph& g : line.layout.glyphs)
                    first_rasters += seen->insert({line.font, line.size, g.glyph}).second;
            }
        }
        const std::uint64_t frame_misses = cache.stats().misses - misses_before;
        const std::uint64_t again = frame_misses - std::min(frame_misses, first_rasters);
        r.rerasters += again;
        r.frames_rerastering += again > 0;
        r.worst_frame_rerasters = std::max(r.worst_frame_rerasters, again);
        if (auto dirty = cache.atlas().take_dirty()) {
            for (const AtlasRect& rect : dirty->rects) r.upload_bytes += std::size_t{rect.width} * rect.height * 3;
        }
    }
    r.misses = cache.stats().misses;
    r.evictions = cache.stats().evictions;
    r.flushes = cache.stats().flushes;
    r.atlas_bytes = static_cast<std::size_t>(cache.atlas().width()) * cache.atlas().height() * 3;
    return r;
}

ScrollResult cold_scroll(const Workload& w, const AtlasConfig& c, SeenGlyphs* seen = nullptr) {
    GlyphAtlas atlas = c.library_default ? GlyphAtlas() : GlyphAtlas(c.page, std::min(c.page, 256), c.page);
    GlyphCache cache(atlas, c.policy);
    return scroll(w, cache, seen);
}

std::string kib(std::size_t bytes) { return fixed(static_cast<double>(bytes) / 1024.0, 0) + " KiB"; }

Result<std::vector<Section>> atlas_section(Context& ctx) {
    auto workload = build_workload(ctx);
    if (!workload) return workload.error();
    const Workload& w = *workload;

    // Last, the library's defaults (GlyphAtlas(), default_eviction_policy):
    // large enough never to evict here, the floor every other row is held against.
    std::vector<AtlasConfig> configs;
    // Pages around the size of one screen's glyphs, where the policies differ
    // (above them nothing is evicted, below them a frame does not fit).
    const std::vector<int> pages =
        ctx.quick ? std::vector<int>{256, 320, 512} : std::vector<int>{192, 224, 240, 256, 288, 512};
    for (int page : pages) {
        configs.push_back({std::to_string(page) + " px, LRU", page, EvictionPolicy::lru});
        configs.push_back({std::to_string(page) + " px, flush stale", page, EvictionPolicy::flush_stale});
    }
    const GlyphAtlas defaults;
    configs.push_back({"defaults: " + std::to_string(defaults.width()) + " wide, grows to " +
                           std::to_string(defaults.max_side()) + ", " +
                           (default_eviction_policy == EvictionPolicy::lru ? "LRU" : "flush stale"),
                       defaults.max_side(), default_eviction_policy, true});

    std::vector<ScrollResult> results;
    for (const AtlasConfig& c : configs) {
        SeenGlyphs seen;
        results.push_back(cold_scroll(w, c, &seen));
    }
    const ScrollResult& unbounded = results.back();
    if (!unbounded.failure.empty()) return make_error(ErrorCode::atlas_full, unbounded.failure);
    if (unbounded.evictions != 0)
        return make_error(ErrorCode::invalid_argument, "the default atlas evicted on the scroll, so it cannot "
                                                       "count the distinct glyphs; shorten the workload");
    const std::uint64_t distinct = unbounded.misses;  // nothing evicted: every miss a first raster

    // Time: every cold scroll, and the same scroll on a warm cache (no
    // misses), interleaved; the difference is what misses cost.
    GlyphAtlas warm_atlas(4096, 256, 4096);
    GlyphCache warm_cache(warm_atlas);
    (void)scroll(w, warm_cache);
    std::vector<std::function<void()>> runs;
    for (const AtlasConfig& c : configs) runs.push_back([&w, c] { (void)cold_scroll(w, c); });
    runs.push_back([&] { (void)scroll(w, warm_cache); });
    // The counting scrolls above were the warm-up.
    const std::vector<double> seconds = interleaved_median_seconds(ctx.repetitions, runs, false);
    const double warm_ms_per_frame = 1e3 * seconds.back() / w.frames;

    const int screen_sections =
        static_cast<int>(std::ceil(viewport_h / (w.height / static_cast<double>(w.lines.size())) /
                                   lines_per_block(ctx.quick))) + 1;
    Section sec;
    sec.document = Document::performance;
    sec.title = "Atlas page size and eviction policy";
    sec.body =
        "A scrolling workload: a log of " + std::to_string(w.lines.size()) + " lines (" +
        std::to_string(lines_per_block(ctx.quick)) + "-line sections, each in one of " + std::to_string(w.fonts.size()) +
        " fonts and " + std::to_string(std::size(sizes_px)) +
        " sizes, so a screen of about " + fixed(viewport_h / (w.height / static_cast<double>(w.lines.size())), 0) +
        " lines shows up to " + std::to_string(screen_sections) +
        " of them; timestamps, levels, components, hex ids, numbers and a few accented words) scrolled through an " +
        std::to_string(viewport_w) + "x" + std::to_string(viewport_h) + " viewport, " +
        fixed(scroll_px_per_frame, 0) + " px per frame, " + std::to_string(w.frames) +
        " frames, each one `begin_frame()` and the visible lines' `add_text` (layout done once, outside). Each "
        "atlas starts at page x 256 texels and grows up to page x page (`GlyphAtlas(width, initial_height, "
        "max_side)`); when full, the cache evicts by `EvictionPolicy` (`GlyphCache(atlas, policy)`): **LRU** "
        "drops the least recently used glyphs one by one until the new one fits; **flush stale** drops every "
        "glyph not used in this frame at once, as simple renderers clear a full atlas. Neither ever drops a "
        "glyph of the current frame.\n\n"
        "The scroll goes down to the end and back up to the top (a reader going back brings evicted glyphs "
        "back). Re-rasters are misses of glyphs rasterized before (the scroll needs " +
        std::to_string(distinct) +
        " distinct glyphs, what a never-full atlas rasterizes); 'worst frame' is the most re-rasters in one "
        "frame. Upload: the dirty "
        "rectangles' bytes sent to the texture over the scroll. Time: the whole scroll, median of " +
        std::to_string(ctx.repetitions) +
        " interleaved rounds (steady clock); 'miss ms' is that time minus the same scroll on a warm cache (" +
        fixed(warm_ms_per_frame, 3) + " ms per frame), i.e. what rasterizing, inserting and evicting cost.";

    Table t;
    t.header = {"atlas, policy", "atlas bytes", "re-rasters", "per frame", "worst frame", "frames re-rastering",
                "evictions", "flushes", "upload per frame", "ms per frame", "miss ms per frame"};
    std::size_t default_row = configs.size() - 1;
    for (std::size_t i = 0; i < configs.size(); ++i) {
        const ScrollResult& r = results[i];
        const bool is_default = i == default_row;
        const std::string label = is_default ? "**" + configs[i].label + "**" : configs[i].label;
        if (!r.failure.empty()) {
            t.rows.push_back({label, kib(static_cast<std::size_t>(configs[i].page) * configs[i].page * 3),
                              "does not fit one frame", "", "", "", "", "", "", "", ""});
            continue;
        }
        const double ms = 1e3 * seconds[i] / w.frames;
        t.rows.push_back({label, kib(r.atlas_bytes), std::to_string(r.rerasters),
                          fixed(static_cast<double>(r.rerasters) / w.frames, 2), std::to_string(r.worst_frame_rerasters),
                          fixed(100.0 * r.frames_rerastering / w.frames, 1) + " %", std::to_string(r.evictions),
                          std::to_string(r.flushes), kib(r.upload_bytes / static_cast<std::size_t>(w.frames)),
                          fixed(ms, 3), fixed(std::max(0.0, ms - warm_ms_per_frame), 3)});
    }
    sec.tables.push_back(std::move(t));

    Chart chart;
    chart.file = "trade_atlas_eviction.png";
    chart.title = "Atlas: re-rasters per frame against atlas memory";
    chart.x_label = "atlas KiB (log)";
    chart.y_label = "re-rasters per frame";
    chart.log_x = true;
    for (std::size_t i = 0; i < configs.size(); ++i) {
        if (!results[i].failure.empty()) continue;
        const ScrollResult& r = results[i];
        const char* policy = configs[i].policy == EvictionPolicy::lru ? " LRU" : " flush";
        chart.points.push_back({i == default_row ? std::string("default") : std::to_string(configs[i].page) + policy,
                                r.atlas_bytes / 1024.0,
                                static_cast<double>(r.rerasters) / w.frames,
                                i == default_row});
    }
    sec.charts.push_back(std::move(chart));

    // Every page where a policy evicted or failed: how the two compare.
    std::string comparison;
    int lru_fewer = 0, flush_fewer = 0, lru_only_fails = 0, flush_only_fails = 0, lru_calmer = 0, flush_calmer = 0;
    int compared = 0;  // pages where both policies fit every frame and at least one evicted
    const auto page_count = [](int n) { return std::to_string(n) + (n == 1 ? " page" : " pages"); };
    for (std::size_t i = 0; i + 1 < configs.size(); i += 2) {
        const ScrollResult &lru = results[i], &flush = results[i + 1];
        const bool lru_fits = lru.failure.empty(), flush_fits = flush.failure.empty();
        if (!lru_fits && !flush_fits) continue;
        if (lru_fits && flush_fits && lru.evictions + flush.evictions == 0) continue;
        const auto side = [&](const ScrollResult& r) {
            return r.failure.empty() ? std::to_string(r.rerasters) + " (worst frame " +
                                           std::to_string(r.worst_frame_rerasters) + ")"
                                     : std::string("cannot fit a frame");
        };
        comparison += std::string(comparison.empty() ? "" : "; ") + std::to_string(configs[i].page) + " px: LRU " +
                      side(lru) + ", flush " + side(flush);
        if (lru_fits && !flush_fits) ++flush_only_fails;
        if (!lru_fits && flush_fits) ++lru_only_fails;
        if (lru_fits && flush_fits) {
            ++compared;
            lru_fewer += lru.rerasters < flush.rerasters;
            flush_fewer += flush.rerasters < lru.rerasters;
            lru_calmer += lru.worst_frame_rerasters < flush.worst_frame_rerasters;
            flush_calmer += flush.worst_frame_rerasters < lru.worst_frame_rerasters;
        }
    }
    const ScrollResult& d = results[default_row];
    std::uint64_t worst_rerasters = 0;
    for (const ScrollResult& r : results)
        if (r.failure.empty()) worst_rerasters = std::max<std::uint64_t>(worst_rerasters, r.rerasters);
    sec.conclusion =
        "**Default: LRU eviction, and an atlas that grows on demand** (1024 texels wide from 256 high, up to "
        "4096, or the GL's largest texture in `HeadlessSession`). On this scroll it reaches " +
        kib(d.atlas_bytes) + " and re-rasters " + std::to_string(d.rerasters) +
        ": at the default size the policy never runs. The policies differ only on pages about one screen's "
        "glyphs in size. Re-rasters over the scroll there: " +
        (comparison.empty() ? std::string("no page here evicted") : comparison) + ". " +
        (compared == 0 ? std::string()
                       : "Of the " + page_count(compared) + " where both fit a frame, LRU re-rasters fewer glyphs at " +
                             std::to_string(lru_fewer) + " and flushing at " + std::to_string(flush_fewer) +
                             "; LRU has the smaller worst frame at " + std::to_string(lru_calmer) +
                             " and flushing at " + std::to_string(flush_calmer) + ". ") +
        (lru_only_fails ? "At " + page_count(lru_only_fails) +
                              " LRU runs out of room for a frame that flushing still draws: LRU frees one glyph's "
                              "space at a time, so the page fragments, while a flush empties it and packs the frame "
                              "anew. "
                        : std::string()) +
        (flush_only_fails ? "At " + page_count(flush_only_fails) + " only LRU fits a frame. " : std::string()) +
        (lru_fewer == 0 && lru_calmer == 0 && flush_only_fails == 0 && flush_fewer + flush_calmer + lru_only_fails > 0
             ? std::string("**Here flushing did at least as well at every such page.** ")
             : std::string()) +
        "The default stays LRU: the default atlas never evicts on this workload, so the policy matters only to an "
        "application that fixes a small page, and one that does should measure its own workload and may choose "
        "`EvictionPolicy::flush_stale`.";
    sec.defaults.push_back({"glyph atlas and eviction (`GlyphAtlas`, `EvictionPolicy`)",
                            "1024 texels wide, grows to 4096; LRU",
                            std::to_string(d.rerasters) + " re-rasters over the scroll (a too-small fixed page: up to " +
                                std::to_string(worst_rerasters) + ")",
                            kib(d.atlas_bytes) + " of atlas on the scroll"});
    return std::vector<Section>{std::move(sec)};
}

}  // namespace

LUCID_REPORT_SECTION(80, atlas, atlas_section);

}  // namespace lucid::report

#include "tools/lucid_report/trade_timing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "tools/lucid_report/report.hpp"

namespace lucid::report {

std::vector<double> interleaved_median_seconds(int repetitions, const std::vector<std::function<void()>>& fns,
                                               bool warm_up) {
    if (warm_up)
        for (const auto& fn : fns) fn();  // warm caches, allocators and lazily built state
    std::vector<std::vector<double>> seconds(fns.size());
    for (int round = 0; round < std::max(1, repetitions); ++round) {
        for (std::size_t i = 0; i < fns.size(); ++i) {
            const auto start = std::chrono::steady_clock::now();
            fns[i]();
            seconds[i].push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
    }
    std::vector<double> medians;
    for (auto& s : seconds) medians.push_back(median(std::move(s)));
    return medians;
}

Result<std::vector<std::vector<LineLayout>>> layout_corpus_lines(const std::vector<CorpusFont>& fonts,
                                                                 const LineCorpus& corpus, const std::u32string& text) {
    std::vector<std::vector<LineLayout>> lines;
    for (const CorpusFont& font : fonts) {
        lines.emplace_back();
        for (double size : corpus.sizes) {
            auto line = layout_line(font.font(), size, text);
            if (!line) return line.error();
            lines.back().push_back(std::move(line).value());
        }
    }
    return lines;
}

Status fill_cold_cache(const std::vector<CorpusFont>& fonts, const std::vector<std::vector<LineLayout>>& lines,
                       const LineCorpus& corpus, const TextStyle& style, ColdFill& fill, const TextTarget& target,
                       double (*baseline_fraction)(double pen)) {
    GlyphAtlas atlas;
    GlyphCache cache(atlas);
    DrawList list;
    list.set_text_target(target);
    for (std::size_t f = 0; f < fonts.size(); ++f) {
        for (std::size_t s = 0; s < corpus.sizes.size(); ++s) {
            for (double pen : corpus.pens) {
                const double baseline = 20 + (baseline_fraction ? baseline_fraction(pen) : 0.0);
                if (auto ok = list.add_text(cache, fonts[f].font(), corpus.sizes[s], lines[f][s], line_margin_px + pen,
                                            baseline, style);
                    !ok)
                    return ok;
            }
        }
    }
    fill.entries = atlas.entry_count();
    fill.atlas_kib = atlas.occupancy() * atlas.width() * atlas.height() * 3 / 1024.0;
    fill.rasters = cache.stats().misses;
    return Ok{};
}

Result<DrawList> text_page(HeadlessSession& gl, const Font& font, double size_px, const std::u32string& text,
                           const TextStyle& style, int width, int height, const TextTarget& target) {
    auto line = layout_line(font, size_px, text);
    if (!line) return line.error();
    const double row = std::ceil(line->ascent + line->descent);
    DrawList list;
    list.set_text_target(target);
    int index = 0;
    for (double baseline = std::ceil(line->ascent); baseline + line->descent <= height; baseline += row, ++index) {
        // Pens step by an irrational-looking fraction: no two rows share a shift.
        const double pen = 2.0 + std::fmod(index * 0.3719, 1.0);
        for (double x = pen; x < width; x += line->advance + size_px) {
            if (auto ok = list.add_text(gl.cache, font, size_px, *line, x, baseline, style); !ok) return ok.error();
        }
    }
    return list;
}

Result<std::vector<double>> interleaved_median_gpu_ms(HeadlessSession& gl, const std::vector<GpuFrame>& frames,
                                                      int repetitions) {
    std::vector<RenderTarget> targets;
    targets.reserve(frames.size());
    for (const GpuFrame& f : frames) {
        if (!f.list) return make_error(ErrorCode::invalid_argument, "a timed frame needs a draw list");
        auto target = RenderTarget::create(f.width, f.height, f.blend);
        if (!target) return target.error();
        targets.push_back(std::move(target).value());
    }
    std::vector<std::vector<double>> ms(frames.size());
    for (int round = 0; round <= std::max(1, repetitions); ++round) {
        for (std::size_t i = 0; i < frames.size(); ++i) {
            const GpuFrame& f = frames[i];
            targets[i].bind();
            targets[i].clear(f.background);
            if (auto ok = gl.renderer.render(*f.list, gl.glyphs, {f.width, f.height, f.blend}); !ok) return ok.error();
            const std::uint64_t ns = gl.renderer.wait_for_gpu_time_ns();  // blocks until the draw is done
            if (round > 0) ms[i].push_back(static_cast<double>(ns) * 1e-6);  // round 0 uploaded everything
        }
    }
    std::vector<double> medians;
    for (auto& m : ms) medians.push_back(median(std::move(m)));
    return medians;
}

}  // namespace lucid::report

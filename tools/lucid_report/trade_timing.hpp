// Timing the two sides of a trade's cost for the trade sections (40..80).
//
// CPU work (raster, cache, layout): the settings of a trade are timed in
// interleaved rounds, so load that comes and goes on a shared machine falls
// on every setting alike, and each gets the median of its rounds.
//
// Shader work: a frame filled with text, drawn again and again, timed by the
// renderer's GPU timer query (FrameStats' gpu_time_ns, waited for). On
// llvmpipe the "GPU" is the CPU's shader JIT, so these are CPU milliseconds
// of fragment work; ratios between settings measured alongside are what the
// sections compare.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/offscreen_render.hpp>
#include "tools/lucid_report/line_error.hpp"

namespace lucid::report {

// Each corpus font's line of `text` at each corpus size, [font][size]: laid
// out once, outside the timed fills. Errors: those of layout_line.
Result<std::vector<std::vector<LineLayout>>> layout_corpus_lines(const std::vector<CorpusFont>& fonts,
                                                                 const LineCorpus& corpus, const std::u32string& text);

// What a cold cache holds after a corpus: atlas entries, their texels
// (RGB8, KiB) and the rasters made.
struct ColdFill {
    std::size_t entries = 0;
    double atlas_kib = 0;
    std::uint64_t rasters = 0;
};
// Every line of the corpus (each pen of each font and size, from `lines`)
// through a fresh atlas and cache, in a list drawing for `target`, its
// baseline at 20 px plus baseline_fraction(pen) when given: what the style
// stores (into `fill`) and, timed by the caller, what filling it costs.
// Errors: those of add_text.
Status fill_cold_cache(const std::vector<CorpusFont>& fonts, const std::vector<std::vector<LineLayout>>& lines,
                       const LineCorpus& corpus, const TextStyle& style, ColdFill& fill, const TextTarget& target = {},
                       double (*baseline_fraction)(double pen) = nullptr);

// Runs every fn once untimed (unless the caller has just run them, warm_up
// false), then `repetitions` rounds of all of them in order; returns each
// one's median in seconds (steady clock).
std::vector<double> interleaved_median_seconds(int repetitions, const std::vector<std::function<void()>>& fns,
                                               bool warm_up = true);

// Rows of `text` at size_px, one line box apart, filling width x height;
// each row's pen has a different fraction, so every shift occurs. The list
// draws for `target`. Errors: those of layout_line and add_text.
Result<DrawList> text_page(HeadlessSession& gl, const Font& font, double size_px, const std::u32string& text,
                           const TextStyle& style, int width, int height, const TextTarget& target = {});

// One frame to time: a list drawn into a width x height target cleared to
// `background`, blended in `blend`.
struct GpuFrame {
    DrawList* list = nullptr;
    int width = 0, height = 0;
    Rgba8 background{255, 255, 255, 255};
    BlendSpace blend = BlendSpace::perceptual;
};

// Each frame's median GPU time in milliseconds: one untimed draw of each
// (it uploads everything), then `repetitions` interleaved rounds. Errors:
// those of the render target and the renderer.
Result<std::vector<double>> interleaved_median_gpu_ms(HeadlessSession& gl, const std::vector<GpuFrame>& frames,
                                                      int repetitions);

}  // namespace lucid::report

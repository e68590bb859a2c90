// Curve flatness: the cost of rasterize_glyph (3x raster + LCD filter) per
// flatness value, for choosing RasterSettings::curve_flatness_px (issue #3).
// The error of the same values, next to their cost timed alongside, is
// lucid-report's flatness section (docs/ACCURACY.md).
//
//   bench_flatness --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
//
// The mix: printable ASCII (U+0021..U+007E) of DejaVu Sans and DejaVu Serif,
// 188 glyphs; one iteration rasterizes all of them. After the usual console
// output a Markdown table gives ns per glyph (median of the repetitions, CPU
// time) and the ratio against stb's 0.35 px measured in the same run.
// Random interleaving runs the repetitions of all benchmarks in random order,
// so a slow phase of the machine does not land on one flatness value.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include <lucid/text/glyph_raster.hpp>

using namespace lucid;

namespace {

// The issue asks for 0.35 .. 0.01; the error (docs/ACCURACY.md) still
// falls at 0.01, so the list goes on to where it stops falling.
constexpr double flatness_values[] = {stb_default_flatness_px, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001};
constexpr int sizes_px[] = {12, 16, 24, 48};
constexpr char32_t first_code_point = U'!', last_code_point = U'~';

struct MixGlyph {
    const Font* font;
    GlyphId glyph;
};

const std::vector<Font>& fonts() {
    static const std::vector<Font> loaded = [] {
        std::vector<Font> out;
        const std::string dejavu = LUCID_DEJAVU_DIR;
        for (const std::string& path : {dejavu + "/DejaVuSans.ttf", dejavu + "/DejaVuSerif.ttf"}) {
            auto font = Font::load_file(path);
            if (!font) {
                std::fprintf(stderr, "bench_flatness: %s\n", font.error().message.c_str());
                std::exit(1);
            }
            out.push_back(std::move(font).value());
        }
        return out;
    }();
    return loaded;
}

const std::vector<MixGlyph>& mix() {
    static const std::vector<MixGlyph> all = [] {
        std::vector<MixGlyph> out;
        for (const Font& f : fonts())
            for (char32_t c = first_code_point; c <= last_code_point; ++c) out.push_back({&f, f.glyph_for(c)});
        return out;
    }();
    return all;
}

// One iteration: the whole mix at one size and flatness.
void rasterize_mix(benchmark::State& state, double size_px, double flatness_px) {
    const RasterSettings settings{RasterMode::lcd, flatness_px};
    for (auto _ : state) {
        for (const MixGlyph& g : mix()) {
            auto bitmap = rasterize_glyph(*g.font, g.glyph, size_px, settings);
            if (!bitmap) {
                state.SkipWithError(bitmap.error().message.c_str());
                return;
            }
            benchmark::DoNotOptimize(bitmap);
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mix().size()));
}

std::string benchmark_name(int size_px, double flatness_px) {
    char name[96];
    std::snprintf(name, sizeof name, "BM_RasterizeMix/size:%d/flatness:%g", size_px, flatness_px);
    return name;
}

// The console output, then the Markdown table from the medians (or from the
// single runs when there are no repetitions).
class TableReporter : public benchmark::ConsoleReporter {
public:
    // A custom display reporter does not see --benchmark_color: colour only on a terminal.
    TableReporter() : ConsoleReporter(isatty(fileno(stdout)) ? OO_Defaults : OO_Tabular) {}

    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& run : runs) {
            const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
            const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
            if (run.error_occurred || !(median || single)) continue;
            int size = 0;
            double flatness = 0;
            if (std::sscanf(run.run_name.function_name.c_str(), "BM_RasterizeMix/size:%d/flatness:%lf", &size,
                            &flatness) != 2)
                continue;
            const double ns_per_iteration =
                run.GetAdjustedCPUTime() * benchmark::GetTimeUnitMultiplier(benchmark::kNanosecond) /
                benchmark::GetTimeUnitMultiplier(run.time_unit);
            ns_per_glyph_[{size, flatness}] = ns_per_iteration / static_cast<double>(mix().size());
        }
    }

    void Finalize() override {
        ConsoleReporter::Finalize();
        std::printf("\nns per glyph (CPU time, median), %zu glyphs per iteration; ratio against %g px\n\n",
                    mix().size(), stb_default_flatness_px);
        std::printf("| flatness px |");
        for (int size : sizes_px) std::printf(" %d px | ratio |", size);
        std::printf("\n|---|");
        for (std::size_t i = 0; i < std::size(sizes_px); ++i) std::printf("---:|---:|");
        std::printf("\n");
        for (double flatness : flatness_values) {
            std::printf("| %g |", flatness);
            for (int size : sizes_px) {
                const auto it = ns_per_glyph_.find({size, flatness});
                const auto base = ns_per_glyph_.find({size, stb_default_flatness_px});
                if (it == ns_per_glyph_.end()) {
                    std::printf(" - | - |");
                } else if (base == ns_per_glyph_.end()) {
                    std::printf(" %.0f | - |", it->second);
                } else {
                    std::printf(" %.0f | %.2f |", it->second, it->second / base->second);
                }
            }
            std::printf("\n");
        }
    }

private:
    std::map<std::pair<int, double>, double> ns_per_glyph_;
};

}  // namespace

int main(int argc, char** argv) {
    // Size-major order: without interleaving, the values for one size run
    // back to back.
    for (int size : sizes_px) {
        for (double flatness : flatness_values) {
            benchmark::RegisterBenchmark(benchmark_name(size, flatness).c_str(), rasterize_mix,
                                         static_cast<double>(size), flatness)
                ->Unit(benchmark::kMicrosecond);
        }
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    (void)mix();  // load the fonts before the first timing
    TableReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}

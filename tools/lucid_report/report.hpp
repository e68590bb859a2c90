// lucid-report: the measured speed/accuracy trades (issue #6) and the
// figures of docs/ACCURACY.md and docs/PERFORMANCE.md, generated in one run.
//
// Each trade is a Section in its own file (section_*.cpp) that registers
// itself with LUCID_REPORT_SECTION; main.cpp runs the registered sections in
// `order`, draws their charts with Lucid (chart.cpp) and writes both
// documents (markdown.cpp). A section measures both sides of its trade in
// the same run: cost (medians of repetitions, ratios against a baseline
// measured alongside) and error (against the exact reference renderer in
// tests/reference, or a stated ground truth).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/text/error.hpp>

namespace lucid::report {

enum class Document { accuracy, performance };

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;  // each as long as header
    std::string caption;                         // optional: a paragraph printed above the table
};

// One measured setting on an error-against-cost chart.
struct ChartPoint {
    std::string label;
    double cost = 0;   // x
    double error = 0;  // y
    bool is_default = false;
};

struct Chart {
    std::string file;            // PNG name under docs/images/, e.g. "trade_flatness.png"
    std::string title, x_label, y_label;
    bool log_x = false;
    std::vector<ChartPoint> points;
    bool connect_points = false;  // a line through the points in their order (one parameter swept)
};

// One chosen default, for the summary table at the top of its document.
struct DefaultChoice {
    std::string setting;  // "Curve flatness (`RasterSettings::curve_flatness_px`)"
    std::string value;    // "0.005 px"
    std::string error;    // its measured error, with the unit: "1.64 levels (stb's 0.35 px: 6.83)"
    std::string cost;     // its measured cost: "1.9x stb's raster cost at 12 px"
};

struct Section {
    Document document = Document::accuracy;
    std::string title;           // "## " heading
    std::string body;            // Markdown: method, command, what the numbers say
    std::vector<Table> tables;
    std::vector<Chart> charts;
    std::string conclusion;      // the stated default, its error and cost, and why
    std::vector<DefaultChoice> defaults;  // optional: listed in the document's summary, linked to this section
};

// What every section may use.
struct Context {
    HeadlessSession& gl;         // a GL 4.5 context, renderer, glyph atlas and cache
    std::string dejavu_dir, liberation_dir;
    int repetitions = 5;         // timings are medians of this many runs
    bool quick = false;          // --quick: smaller corpora, for the ctest smoke run
    std::string bench_json_dir;  // --bench-json: Google Benchmark JSON files; empty when not given
};

// Helpers shared by the sections (report_util.cpp).
double median(std::vector<double> values);
std::string fixed(double value, int decimals);  // "%.*f"; "inf" / "nan" for those
std::string trimmed(double value, int max_decimals = 3);  // fixed() without trailing zeros: "12", "24.5", "0.005"

// The median of `repetitions` timed calls of fn, in seconds of the calling
// thread's CPU time (CLOCK_THREAD_CPUTIME_ID): on a shared machine, time the
// load takes away does not count. Work on other threads (llvmpipe's) is not
// counted either: time GL work with the renderer's GPU timer instead. Time a
// batch inside fn when one call is too short to time on its own.
double median_seconds(int repetitions, const std::function<void()>& fn);

using SectionFn = std::function<Result<std::vector<Section>>(Context&)>;
struct SectionRegistration {
    SectionRegistration(int order, const char* name, SectionFn fn);
};
#define LUCID_REPORT_SECTION(order, name, fn) \
    static const ::lucid::report::SectionRegistration lucid_report_section_##name{order, #name, fn}

// Every section registered so far, sorted by order (then name).
struct RegisteredSection {
    int order = 0;
    std::string name;
    SectionFn fn;
};
std::vector<RegisteredSection> registered_sections();

}  // namespace lucid::report

// Section 90: docs/PERFORMANCE.md's benchmark tables, from the Google
// Benchmark JSON files that tools/make_docs.sh writes (--bench-json DIR,
// one bench_<name>.json per program, run with --benchmark_repetitions and
// --benchmark_report_aggregates_only=true). Every figure is a "median"
// aggregate; every ratio is between two entries of the same run.
//
// A program whose file is missing gets a sentence saying so; an entry
// missing from a file that is there is an error (the bench and this section
// disagree, and the document would be silently stale).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include <lucid/gfx/instance.hpp>
#include <lucid/text/glyph_raster.hpp>
#include "tools/lucid_report/report.hpp"

namespace lucid::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// [SECTION] Reading the files


// Google Benchmark writes a NaN or infinite statistic (the "cv" of a
// counter whose mean is 0) as a bare NaN / Infinity, which is not JSON:
// outside strings, those become null (no median is ever one of them).
std::string without_bare_non_numbers(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    bool in_string = false;
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (in_string) {
            out += c;
            if (c == '\\' && i + 1 < text.size()) out += text[++i];
            else if (c == '"') in_string = false;
            ++i;
            continue;
        }
        in_string = c == '"';
        bool replaced = false;
        for (const std::string_view word : {"-Infinity", "Infinity", "-NaN", "NaN", "-nan", "nan", "-inf", "inf"}) {
            if (text.compare(i, word.size(), word) == 0) {
                out += "null";
                i += word.size();
                replaced = true;
                break;
            }
        }
        if (!replaced) out += text[i++];
    }
    return out;
}

class BenchFile {
public:
    static Result<BenchFile> load(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        if (!in) return make_error(ErrorCode::file_unreadable, "cannot read " + path.string());
        std::stringstream text;
        text << in.rdbuf();
        BenchFile f;
        f.name_ = path.filename().string();
        try {
            const json doc = json::parse(without_bare_non_numbers(text.str()));
            f.context_ = doc.at("context");
            for (const json& b : doc.at("benchmarks")) {
                if (b.value("run_type", "") != "aggregate" || b.value("aggregate_name", "") != "median") continue;
                f.medians_[b.at("run_name").get<std::string>()] = b;
            }
        } catch (const json::exception& e) {
            return make_error(ErrorCode::invalid_argument, path.string() + " is not Google Benchmark JSON: " + e.what());
        }
        if (f.medians_.empty())
            return make_error(ErrorCode::invalid_argument,
                              path.string() + " has no median aggregates: run the benchmark with "
                                              "--benchmark_repetitions=5 (or more)");
        return f;
    }

    const std::string& name() const { return name_; }
    const std::map<std::string, json>& medians() const { return medians_; }

    // A field of one run's median: "real_time" / "cpu_time" in nanoseconds,
    // anything else a counter as stored.
    Result<double> value(const std::string& run, const std::string& field) const {
        const auto it = medians_.find(run);
        if (it == medians_.end())
            return make_error(ErrorCode::invalid_argument, name_ + " has no median of " + run);
        const json& b = it->second;
        if (!b.contains(field) || !b.at(field).is_number())
            return make_error(ErrorCode::invalid_argument, name_ + ": " + run + " has no number \"" + field + "\"");
        double v = b.at(field).get<double>();
        if (field == "real_time" || field == "cpu_time") v *= ns_per_unit(b.value("time_unit", "ns"));
        return v;
    }

    int repetitions() const { return medians_.begin()->second.value("repetitions", 0); }

    // --benchmark_min_time as tools/make_docs.sh records it (a context entry); empty when absent.
    std::string min_time() const {
        return context_.contains("min_time") && context_.at("min_time").is_string()
                   ? context_.at("min_time").get<std::string>()
                   : "";
    }

    // "load average 3.1, 2.9, 2.5 (2 CPUs at 2096 MHz)", as the file recorded it.
    std::string conditions() const {
        std::string out;
        if (context_.contains("load_avg") && context_.at("load_avg").is_array()) {
            out = "load average when it ran ";
            bool first = true;
            for (const json& l : context_.at("load_avg")) {
                if (!l.is_number()) continue;
                out += (first ? "" : ", ") + fixed(l.get<double>(), 1);
                first = false;
            }
        }
        if (context_.contains("date") && context_.at("date").is_string())
            out += (out.empty() ? "" : "; ") + std::string("at ") + context_.at("date").get<std::string>();
        return out;
    }

    static double ns_per_unit(const std::string& unit) {
        if (unit == "us") return 1e3;
        if (unit == "ms") return 1e6;
        if (unit == "s") return 1e9;
        return 1;
    }

private:
    std::string name_;
    json context_;
    std::map<std::string, json> medians_;  // run_name -> its median aggregate
};

// The files of one run; absent programs are remembered, not errors.
struct BenchSet {
    std::map<std::string, BenchFile> files;  // by program name ("bench_renderer")
    std::map<std::string, std::string> failed;  // program -> why, from <program>.failed
    int repetitions = 0;                     // what this run asked for
    const BenchFile* find(const std::string& program) const {
        const auto it = files.find(program);
        return it == files.end() ? nullptr : &it->second;
    }
};

Result<BenchSet> load_all(const std::string& dir, int repetitions) {
    BenchSet set;
    set.repetitions = repetitions;
    std::error_code error;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, error)) {
        if (e.is_regular_file() && e.path().extension() == ".failed") {
            std::ifstream in(e.path());
            std::string reason;
            std::getline(in, reason);
            set.failed[e.path().stem().string()] = reason.empty() ? "no reason given" : reason;
            continue;
        }
        if (!e.is_regular_file() || e.path().extension() != ".json") continue;
        auto f = BenchFile::load(e.path());
        if (!f) return f.error();
        set.files.emplace(e.path().stem().string(), std::move(f).value());
    }
    if (error) return make_error(ErrorCode::file_unreadable, "cannot list " + dir + ": " + error.message());
    return set;
}

// [SECTION] Formatting

// Nanoseconds as the unit that reads best.
std::string duration(double ns) {
    if (ns >= 1e9) return fixed(ns / 1e9, 2) + " s";
    if (ns >= 1e6) return fixed(ns / 1e6, ns >= 1e8 ? 0 : 1) + " ms";
    if (ns >= 1e3) return fixed(ns / 1e3, ns >= 1e5 ? 0 : 1) + " us";
    return fixed(ns, ns >= 100 ? 0 : 1) + " ns";
}

std::string bytes(double b) {
    if (b >= 1e6) return fixed(b / 1e6, 1) + " MB";
    if (b >= 1e4) return fixed(b / 1e3, 1) + " KB";
    return fixed(b, 0) + " B";
}

// How tools/make_docs.sh ran the program, with the repetitions of its file
// (or of this run, when there is none).
std::string command_line(const std::string& program, const BenchSet& set) {
    const BenchFile* f = set.find(program);
    const std::string min_time = f && !f->min_time().empty() ? " --benchmark_min_time=" + f->min_time() : "";
    return "    build/bench/" + program + " --benchmark_repetitions=" +
           std::to_string(f ? f->repetitions() : set.repetitions) + min_time +
           " --benchmark_report_aggregates_only=true --benchmark_out_format=json --benchmark_out=" + program +
           ".json\n";
}

std::string missing(const std::string& program, const BenchSet& set) {
    const auto failed = set.failed.find(program);
    if (failed != set.failed.end())
        return "*No results*: `" + program + "` **failed in this run** (" + failed->second +
               "); its output is `" + program + ".log` in the benchmark directory.";
    return "*No results*: the benchmark directory of this run has no `" + program + ".json` (`" + program +
           "` was not built or not run). `tools/make_docs.sh` runs every bench program the build defines.";
}

std::string run_note(const BenchFile& f) {
    return "medians of " + std::to_string(f.repetitions()) + " repetitions; " + f.conditions() + ".";
}

// Every figure a section needs comes through here, so the first one
// missing ends the section with its name.
class Figures {
public:
    explicit Figures(const BenchFile& f) : file_(f) {}
    double operator()(const std::string& run, const std::string& field) {
        if (!error_.empty()) return 0;
        auto v = file_.value(run, field);
        if (!v) {
            error_ = v.error().message;
            return 0;
        }
        return *v;
    }
    Status status() const {
        if (error_.empty()) return Ok{};
        return make_error(ErrorCode::invalid_argument, error_ + " (a stale JSON file? rerun tools/make_docs.sh)");
    }

private:
    const BenchFile& file_;
    std::string error_;
};

// [SECTION] The sections

Result<Section> renderer_section(const BenchSet& set) {
    Section s;
    s.document = Document::performance;
    s.title = "Instances and frames";
    const BenchFile* f = set.find("bench_renderer");
    s.body = command_line("bench_renderer", set) + "\n";
    if (!f) {
        s.body += missing("bench_renderer", set);
        return s;
    }
    Figures v(*f);
    // An inverted rate counter: seconds per instance.
    const double build_10k = 1e9 * v("BM_BuildDrawList/10000", "ns_per_instance");
    const double build_100k = 1e9 * v("BM_BuildDrawList/100000", "ns_per_instance");
    const double build_1m = 1e9 * v("BM_BuildDrawList/1000000", "ns_per_instance");
    const double one_changed = v("BM_FrameOneChanged_SubData/100000/real_time", "bytes_uploaded");
    const double rebuilt = v("BM_FrameRebuilt_SubData/100000/real_time", "bytes_uploaded");
    s.body += "Measured: " + run_note(*f) + "\n\n- **" + std::to_string(sizeof(Instance)) +
              " bytes per instance** (glyph, rect, image or shadow); " + std::to_string(sizeof(ClipRect)) +
              " bytes per clip.\n- Building a DrawList (rounded/bordered and plain rects): " + fixed(build_10k, 0) +
              " / " + fixed(build_100k, 0) + " / " + fixed(build_1m, 0) +
              " ns per instance at 10k / 100k / 1M (CPU time).\n- Bytes uploaded when **one instance in 100,000 "
              "changes: " +
              fixed(one_changed, 0) + "** (the dirty range alone), against " + bytes(rebuilt) + " for a rebuilt frame.";

    Table t;
    t.caption = "Frames into a 1920x1080 target (wall time includes waiting in `glFinish`; on llvmpipe the GPU "
                "time is software rasterization):";
    t.header = {"frame", "upload", "wall time", "llvmpipe GPU time", "persistent / sub-data"};
    struct Row {
        const char* what;
        const char* run;  // without the strategy
        const char* arg;
    };
    const Row rows[] = {{"10k instances rebuilt", "BM_FrameRebuilt", "10000"},
                        {"100k instances rebuilt", "BM_FrameRebuilt", "100000"},
                        {"1M instances rebuilt", "BM_FrameRebuilt", "1000000"},
                        {"100k, one instance changed", "BM_FrameOneChanged", "100000"}};
    double lowest_ratio = 1e9, highest_ratio = 0;
    for (const Row& r : rows) {
        const std::string sub = std::string(r.run) + "_SubData/" + r.arg + "/real_time";
        const std::string per = std::string(r.run) + "_Persistent/" + r.arg + "/real_time";
        const double sub_ns = v(sub, "real_time"), per_ns = v(per, "real_time");
        const double ratio = sub_ns > 0 ? per_ns / sub_ns : 0;
        lowest_ratio = std::min(lowest_ratio, ratio);
        highest_ratio = std::max(highest_ratio, ratio);
        t.rows.push_back({r.what, "sub-data", duration(sub_ns), duration(v(sub, "gpu_ms") * 1e6), ""});
        t.rows.push_back({r.what, "persistent map", duration(per_ns), duration(v(per, "gpu_ms") * 1e6),
                          fixed(ratio, 2)});
    }
    if (auto ok = v.status(); !ok) return ok.error();
    s.tables.push_back(std::move(t));
    s.defaults.push_back({"instance upload (`RendererDesc::upload`)", "sub-data (`glNamedBufferSubData`)",
                          "none: both strategies draw identical pixels (tested)",
                          "persistent map / sub-data wall time " + fixed(lowest_ratio, 2) + " to " +
                              fixed(highest_ratio, 2) + "; " + fixed(one_changed, 0) +
                              " bytes when one instance in 100k changes"});
    s.conclusion =
        "**Upload strategy: sub-data (the default).** In this run a frame with the persistent map takes " +
        fixed(lowest_ratio, 2) + " to " + fixed(highest_ratio, 2) +
        " times as long as with sub-data (last column). Sub-data needs no synchronisation of Lucid's own: with "
        "dirty ranges, a single "
        "persistently mapped buffer must wait on the previous frame's fence before writing (the CPU then waits for "
        "the GPU every frame), and triple buffering would have to replay each frame's dirty ranges into every "
        "copy. The driver already does that copy-on-write for `glNamedBufferSubData`. The persistent path stays "
        "available (`RendererDesc::upload`) and is tested to draw identical pixels.";
    return s;
}

Result<Section> glyph_cache_section(const BenchSet& set) {
    Section s;
    s.document = Document::performance;
    s.title = "Glyph atlas and cache";
    const BenchFile* f = set.find("bench_glyph_cache");
    s.body = command_line("bench_glyph_cache", set) + "\n";
    if (!f) {
        s.body += missing("bench_glyph_cache", set);
        return s;
    }
    Figures v(*f);
    s.body += "Measured: " + run_note(*f);
    constexpr double occupancy_target_pct = 80;  // issue #2's target for one page
    const std::string one_page = "BM_OccupancyFillOnePage/iterations:1";
    const std::string growing = "BM_OccupancyWholeMixGrowing/iterations:1";
    const std::string churn = "BM_OccupancyAfterEvictionChurn/iterations:1";
    const double page_pct = v(one_page, "occupancy_pct");
    Table t;
    t.header = {"figure", "median"};
    t.rows.push_back({"occupancy, one 1024x1024 page filled with a realistic mix (5 fonts, 8-48 px, Latin + Greek "
                      "+ Cyrillic) until the first failure",
                      "**" + fixed(page_pct, 1) + " %** (target " + fixed(occupancy_target_pct, 0) + " %: " +
                          (page_pct >= occupancy_target_pct ? "met" : "**missed**") + ")"});
    t.rows.push_back({"the whole mix (" + fixed(v(growing, "glyphs"), 0) + " glyphs) into a growing atlas",
                      fixed(v(growing, "occupancy_pct"), 1) + " % of 1024x" + fixed(v(growing, "height"), 0)});
    t.rows.push_back({"eviction churn (" + fixed(v(churn, "evictions"), 0) + " evictions)",
                      fixed(v(churn, "hit_pct"), 1) + " % hits, " + fixed(v(churn, "mean_evicting_occupancy_pct"), 1) +
                          " % mean occupancy while evicting"});
    t.rows.push_back({"cache hit", duration(v("BM_CacheHit", "cpu_time")) + ", no allocation (tested)"});
    std::string miss, raster;
    for (const char* size : {"12", "16", "24", "48"}) {
        miss += (miss.empty() ? "" : " / ") + duration(v(std::string("BM_CacheMiss/") + size, "cpu_time"));
        raster += (raster.empty() ? "" : " / ") + duration(v(std::string("BM_Rasterize/") + size, "cpu_time"));
    }
    t.rows.push_back({"cache miss (raster + filter + insert), 12 / 16 / 24 / 48 px, CPU", miss});
    t.rows.push_back({"raster + filter alone, same sizes", raster});
    s.tables.push_back(std::move(t));

    Table d;
    d.caption = "Atlas upload bytes per frame on a growing workload, by how many dirty rectangles are kept apart "
                "(1: one union):";
    d.header = {"dirty rectangles", "uploaded per frame", "new entries per frame", "uploaded / new"};
    constexpr const char* default_dirty_rects = "16";  // text/glyph_atlas.cpp's default_max_dirty_rects
    for (const char* n : {"1", "4", "16", "64"}) {
        const std::string run = std::string("BM_DirtyUploadBytes/") + n + "/iterations:1";
        const double up = v(run, "upload_bytes_per_frame"), entries = v(run, "entry_bytes_per_frame");
        const bool is_default = std::string(n) == default_dirty_rects;
        d.rows.push_back({is_default ? std::string("**") + n + "** (default)" : n, bytes(up), bytes(entries),
                          fixed(entries > 0 ? up / entries : 0, 2)});
        if (is_default)
            s.defaults.push_back({"atlas dirty rectangles kept apart (`GlyphAtlas::set_max_dirty_rects`)", n,
                                  "none: every changed texel is uploaded either way",
                                  bytes(up) + " uploaded per frame for " + bytes(entries) + " of new entries (" +
                                      fixed(entries > 0 ? up / entries : 0, 2) + "x)"});
    }
    if (auto ok = v.status(); !ok) return ok.error();
    s.tables.push_back(std::move(d));
    return s;
}

Result<Section> layout_section(const BenchSet& set) {
    Section s;
    s.document = Document::performance;
    s.title = "Text layout and kerning";
    s.body = command_line("bench_text_layout", set) + command_line("bench_kerning", set) + "\n";
    const BenchFile* layout = set.find("bench_text_layout");
    const BenchFile* kerning = set.find("bench_kerning");
    if (!layout) s.body += missing("bench_text_layout", set) + "\n\n";
    if (!kerning) s.body += missing("bench_kerning", set) + "\n\n";
    Table t;
    t.header = {"figure", "median"};
    if (layout) {
        Figures v(*layout);
        constexpr double target_ns = 50;  // issue #2's target per glyph
        // time_per_glyph is an inverted rate counter: seconds per glyph.
        const double wrapped = v("BM_LayoutParagraphWrapped", "time_per_glyph") * 1e9;
        t.rows.push_back({"multi-line layout, " + fixed(v("BM_LayoutParagraphWrapped", "glyphs"), 0) +
                              "-glyph paragraph wrapped into " + fixed(v("BM_LayoutParagraphWrapped", "lines"), 0) +
                              " lines, kerning on, cached glyphs",
                          "**" + fixed(wrapped, 1) + " ns per glyph** (target " + fixed(target_ns, 0) + " ns: " +
                              (wrapped <= target_ns ? "met" : "**missed**") + ")"});
        t.rows.push_back({"the same paragraph on one line",
                          fixed(v("BM_LayoutParagraphOneLine", "time_per_glyph") * 1e9, 1) + " ns per glyph"});
        t.rows.push_back({"measuring only (no glyph output)",
                          fixed(v("BM_MeasureParagraphWrapped", "time_per_glyph") * 1e9, 1) + " ns per glyph"});
        if (auto ok = v.status(); !ok) return ok.error();
        s.body += "Layout: " + run_note(*layout) + " ";
    }
    if (kerning) {
        Figures v(*kerning);
        const double pairs_per_s = v("BM_LookupAsciiPairs", "items_per_second");
        t.rows.push_back({"single-line layout (`layout_line`), kerning off / on",
                          duration(v("BM_LayoutLine/0", "cpu_time")) + " / " +
                              duration(v("BM_LayoutLine/1", "cpu_time"))});
        t.rows.push_back({"kerning lookup, all ASCII pairs of DejaVu Sans",
                          fixed(pairs_per_s > 0 ? 1e9 / pairs_per_s : 0, 1) + " ns per pair (" +
                              fixed(pairs_per_s / 1e6, 0) + " M/s)"});
        t.rows.push_back({"building DejaVu Sans's kerning table (" + fixed(v("BM_KerningTableBuild", "pairs"), 0) +
                              " pairs, " + fixed(v("BM_KerningTableBuild", "bytes") / 1024, 0) + " KiB)",
                          duration(v("BM_KerningTableBuild", "cpu_time"))});
        t.rows.push_back({"loading DejaVu Sans (validation + kerning)", duration(v("BM_FontLoad", "cpu_time"))});
        if (auto ok = v.status(); !ok) return ok.error();
        s.body += "Kerning: " + run_note(*kerning);
    }
    if (!t.rows.empty()) s.tables.push_back(std::move(t));
    return s;
}

// bench_flatness times the same trade as the accuracy document's flatness
// section, in its own process: a second opinion on the cost side.
Result<Section> flatness_bench_section(const BenchSet& set) {
    Section s;
    s.document = Document::performance;
    s.title = "Curve flatness: raster cost (bench_flatness)";
    const BenchFile* f = set.find("bench_flatness");
    s.body = command_line("bench_flatness", set) + "\n";
    if (!f) {
        s.body += missing("bench_flatness", set);
        return s;
    }
    // Runs are named BM_RasterizeMix/size:S/flatness:F.
    std::set<int> sizes;
    std::map<double, std::map<int, double>> ns;  // flatness -> size -> CPU ns per glyph
    for (const auto& [run, b] : f->medians()) {
        int size = 0;
        double flatness = 0;
        if (std::sscanf(run.c_str(), "BM_RasterizeMix/size:%d/flatness:%lf", &size, &flatness) != 2) continue;
        auto cpu = f->value(run, "cpu_time");
        auto glyphs_per_s = f->value(run, "items_per_second");
        if (!cpu || !glyphs_per_s) return (cpu ? glyphs_per_s : cpu).error();
        sizes.insert(size);
        ns[flatness][size] = 1e9 / *glyphs_per_s;
    }
    if (ns.empty()) return make_error(ErrorCode::invalid_argument, f->name() + " has no BM_RasterizeMix runs");
    const double stb = stb_default_flatness_px;
    if (!ns.count(stb))
        return make_error(ErrorCode::invalid_argument, f->name() + " has no run at stb's " + fixed(stb, 2) + " px");
    s.body += "Measured: " + run_note(*f) +
              " Raster + LCD filter per glyph (CPU time), printable ASCII of DejaVu Sans and Serif; ratio against "
              "stb's 0.35 px in the same run. The accuracy document's flatness section measures the same in its "
              "own run, next to the error.";
    Table t;
    t.header = {"flatness px"};
    for (int size : sizes) {
        t.header.push_back(std::to_string(size) + " px");
        t.header.push_back("ratio");
    }
    for (auto it = ns.rbegin(); it != ns.rend(); ++it) {  // coarsest first
        std::vector<std::string> row{trimmed(it->first)};
        for (int size : sizes) {
            const auto v = it->second.find(size);
            const auto base = ns.at(stb).find(size);
            const bool have = v != it->second.end() && base != ns.at(stb).end();
            row.push_back(have ? duration(v->second) : "-");
            row.push_back(have ? fixed(v->second / base->second, 2) : "-");
        }
        t.rows.push_back(std::move(row));
    }
    s.tables.push_back(std::move(t));
    return s;
}

Section generic_section(const std::string& program, const BenchFile* f, const BenchSet& set,
                        const std::string& title);

// The same UI's first frame with an empty glyph cache, at standard and
// exact text quality (TextQuality::exact: an entry per pen phase of a glyph).
Table cold_text_table(const BenchFile& f) {
    Figures v(f);
    Table t;
    t.caption = "The first frame with an empty glyph cache and atlas, every text at standard quality and in the "
                "exact mode (`TextQuality::exact`, docs/ACCURACY.md, \"Subpixel positioning\"; `BM_UiColdText/0` and "
                "`/1`): each glyph is rasterized at every pen phase the UI draws it at, so the atlas holds an "
                "entry per phase; ratios against standard quality in the same run.";
    t.header = {"text quality", "first frame", "ratio", "atlas entries", "atlas KiB", "ratio", "rasters"};
    const double base_ns = v("BM_UiColdText/0", "cpu_time"), base_kib = v("BM_UiColdText/0", "atlas_kib");
    for (const auto& [name, run] : {std::pair<const char*, const char*>{"standard", "BM_UiColdText/0"},
                                    {"exact", "BM_UiColdText/1"}}) {
        const double ns = v(run, "cpu_time"), kib = v(run, "atlas_kib");
        t.rows.push_back({name, duration(ns), fixed(ns / std::max(base_ns, 1.0), 2) + "x",
                          fixed(v(run, "atlas_entries"), 0), fixed(kib, 1),
                          fixed(kib / std::max(base_kib, 1e-9), 2) + "x", fixed(v(run, "rasters"), 0)});
    }
    return t;
}

// bench_ui: the retained UI's frame (widgets::Context::frame) on a
// tool-sized UI, against issue #5's targets. The program is young: when its
// entries are not the expected ones, the generic table says what it has.
Section ui_section(const BenchSet& set) {
    const std::string title = "UI frames (bench_ui)";
    const BenchFile* f = set.find("bench_ui");
    if (!f) return generic_section("bench_ui", f, set, title);
    Figures v(*f);
    // CPU time of Context::frame; a run timed by hand (UseManualTime, a
    // "/manual_time" suffix: the bench has had both forms) has its time as wall time.
    const auto run_named = [&](const std::string& base) {
        return f->medians().count(base + "/manual_time") ? base + "/manual_time" : base;
    };
    const auto frame_ns = [&](const std::string& run) {
        return v(run, run.ends_with("/manual_time") ? "real_time" : "cpu_time");
    };
    const std::string full = run_named("BM_UiFullBuild"), idle = run_named("BM_UiNothingChanged"),
                      one = run_named("BM_UiOneLabelChanged"), resize = run_named("BM_UiResize");
    const double widgets = v(full, "widgets"), glyphs = v(full, "glyphs"), nodes = v(full, "nodes");
    struct Frame {
        const char* what;
        double ns, bytes, layout_calls, paint_calls;
    };
    std::vector<Frame> frames;
    for (const auto& [what, run] : {std::pair<const char*, std::string>{"first full build", full},
                                    {"nothing changed", idle},
                                    {"one label's text changed", one},
                                    {"window resized (panels rewrap)", resize}}) {
        frames.push_back({what, frame_ns(run), v(run, "bytes_uploaded"), v(run, "layout_calls"),
                          v(run, "paint_calls")});
    }
    if (!v.status()) {
        Section s = generic_section("bench_ui", f, set, title);
        s.body += "\n\nThe file lacks an entry the dedicated table needs (" + v.status().error().message +
                  "), so its medians are shown as they are.";
        return s;
    }
    const double full_ns = frames[0].ns, idle_ns = frames[1].ns, one_ns = frames[2].ns;
    const double full_bytes = frames[0].bytes, idle_bytes = frames[1].bytes, one_bytes = frames[2].bytes;
    const double resize_bytes = frames[3].bytes;
    constexpr double idle_target_ns = 1000;   // issue #5: nothing changed < 1 us ...
    constexpr double one_label_target = 0.02;  // ... and one changed label < 2 % of a full build
    const bool idle_met = idle_ns < idle_target_ns && idle_bytes == 0;
    const bool one_met = one_ns < one_label_target * full_ns;
    Section s;
    s.document = Document::performance;
    s.title = title;
    s.body = command_line("bench_ui", set) + "\nMeasured: " + run_note(*f) + " A " + fixed(widgets, 0) +
             "-widget UI (labels, buttons, checkboxes, sliders and text fields in wrapping panels; " +
             fixed(nodes, 0) + " nodes, " + fixed(glyphs, 0) +
             " glyphs), glyph cache and renderer warm. Time is the toolkit's CPU time for `Context::frame` "
             "(layout + paint + the DrawList update); bytes are what the renderer uploads for such a frame; "
             "layout and paint calls are that frame's.";
    Table t;
    t.header = {"frame", "toolkit time", "bytes uploaded", "layout calls", "paint calls"};
    for (const Frame& fr : frames) {
        std::string time = duration(fr.ns);
        if (&fr == &frames[2]) time += " (" + fixed(100 * fr.ns / full_ns, 2) + " % of a full build)";
        const bool target_row = &fr == &frames[1] || &fr == &frames[2];
        t.rows.push_back({fr.what, target_row ? "**" + time + "**" : time, fixed(fr.bytes, 0),
                          fixed(fr.layout_calls, 0), fixed(fr.paint_calls, 0)});
    }
    s.tables.push_back(std::move(t));
    const double one_instances = one_bytes / static_cast<double>(sizeof(Instance));
    s.conclusion = std::string(idle_met && one_met ? "Both targets of issue #5 hold" :
                                                     "**Not every target of issue #5 holds**") +
                   ": a frame with nothing changed costs " + duration(idle_ns) + " (target under " +
                   duration(idle_target_ns) + ") and uploads " + fixed(idle_bytes, 0) +
                   " bytes (target 0); one changed label costs " + fixed(100 * one_ns / full_ns, 2) +
                   " % of a full build (target under " + fixed(100 * one_label_target, 0) + " %): its layout up to "
                   "the nearest fixed-size boundary, one repaint, its slots rewritten in place (" +
                   fixed(one_bytes, 0) + " bytes, " + fixed(one_instances, 0) + " instances of " +
                   std::to_string(sizeof(Instance)) + " bytes). " +
                   (resize_bytes == full_bytes
                        ? "A resize moves every panel, so the whole list is uploaded again."
                        : "A resize uploads " + bytes(resize_bytes) + " against " + bytes(full_bytes) +
                              " for a full build.");
    if (f->medians().count("BM_UiColdText/0") && f->medians().count("BM_UiColdText/1")) s.tables.push_back(cold_text_table(*f));
    return s;
}

// bench_vs_imgui: Lucid and Dear ImGui on the same UI, against issue #13's
// targets (ratios Lucid / ImGui in the same run).
Section vs_imgui_section(const BenchSet& set) {
    const std::string program = "bench_vs_imgui", title = "Lucid and Dear ImGui (bench_vs_imgui)";
    const BenchFile* f = set.find(program);
    if (!f) return generic_section(program, f, set, title);
    struct Workload {
        const char* name;
        const char* what;
        double cpu_target, bytes_target;  // the issue's: ratio at most
    };
    static const Workload workloads[] = {
        {"idle", "nothing changed (ImGui: a frame of the same UI)", 0.001, 0},
        {"one_label", "one label's text changes", 0.02, 0.01},
        {"animate_10pct", "a tenth of the sliders move", 0.25, 0.1},
        {"animate_all", "every slider and value text changes", 1.0, 0.5},
        {"resize", "the viewport's width changes", 1.0, 0.5},
        {"full_build", "the first frame of a new UI", 1.5, 0.6},
    };
    Figures v(*f);
    struct Row {
        const Workload* w;
        double lucid_ns, imgui_ns, lucid_bytes, imgui_bytes, lucid_draws, imgui_draws;
    };
    std::vector<Row> rows;
    for (const Workload& w : workloads) {
        const std::string l = std::string("lucid/") + w.name, i = std::string("imgui/") + w.name;
        rows.push_back({&w, v(l, "cpu_time"), v(i, "cpu_time"), v(l, "bytes"), v(i, "bytes"), v(l, "draws"),
                        v(i, "draws")});
    }
    // The GPU runs' names carry their iteration count ("lucid/gpu/animate_all/iterations:5/manual_time").
    const auto gpu_run = [&](const std::string& side) {
        for (const auto& [run, b] : f->medians())
            if (run.starts_with(side + "/gpu/animate_all")) return run;
        return side + "/gpu/animate_all";
    };
    const double lucid_gpu = v(gpu_run("lucid"), "real_time"), imgui_gpu = v(gpu_run("imgui"), "real_time");
    if (!v.status()) {
        Section s = generic_section(program, f, set, title);
        s.body += "\n\nThe file lacks an entry the dedicated table needs (" + v.status().error().message +
                  "), so its medians are shown as they are.";
        return s;
    }
    const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
    Section s;
    s.document = Document::performance;
    s.title = title;
    s.body = command_line(program, set) + "\nMeasured: " + run_note(*f) +
             " The 1,000 widgets of bench_ui (`bench/ui_scene.hpp`) in Lucid and as 40 Dear ImGui 1.86 windows (Debian's "
             "`libimgui-dev`) with the same labels, buttons, checkboxes, sliders and text fields, strings, font file and "
             "sizes, placed and sized where Lucid's layout puts the panels; one process, repetitions interleaved at "
             "random, glyphs warm in both. CPU: Lucid's `Context::frame` against ImGui's NewFrame, widgets and Render. "
             "Bytes: what each uploads for such a frame (ImGui uploads its whole vertex and index buffers every "
             "frame). GPU: one animate_all frame drawn into a 1920x1080 target by each one's GL renderer (ImGui's "
             "OpenGL3 backend), from the draw to `glFinish`; on llvmpipe that is software rasterization on the CPU, "
             "which says little about a real GPU.";
    Table t;
    t.header = {"workload", "Lucid CPU", "ImGui CPU", "CPU ratio (target)", "Lucid bytes", "ImGui bytes",
                "bytes ratio (target)", "draws Lucid / ImGui"};
    Chart c;
    c.file = "vs_imgui.png";
    c.title = "Lucid / Dear ImGui, same UI, same run";
    c.x_label = "CPU time ratio (log; 1 = as fast)";
    c.y_label = "bytes uploaded ratio";
    c.log_x = true;
    std::string missed;
    for (const Row& r : rows) {
        const double cpu = ratio(r.lucid_ns, r.imgui_ns), by = ratio(r.lucid_bytes, r.imgui_bytes);
        const bool cpu_ok = cpu <= r.w->cpu_target, bytes_ok = by <= r.w->bytes_target;
        if (!cpu_ok || !bytes_ok) missed += std::string(missed.empty() ? "" : ", ") + r.w->name;
        const auto mark = [](bool ok, const std::string& x) { return ok ? x : "**" + x + "**"; };
        t.rows.push_back({std::string("`") + r.w->name + "`: " + r.w->what, duration(r.lucid_ns), duration(r.imgui_ns),
                          mark(cpu_ok, fixed(cpu, 4)) + " (<= " + fixed(r.w->cpu_target, 3) + ")", bytes(r.lucid_bytes),
                          bytes(r.imgui_bytes), mark(bytes_ok, fixed(by, 4)) + " (<= " + fixed(r.w->bytes_target, 2) + ")",
                          fixed(r.lucid_draws, 0) + " / " + fixed(r.imgui_draws, 0)});
        c.points.push_back({r.w->name, std::max(cpu, 1e-5), by, false});
    }
    const double gpu = ratio(lucid_gpu, imgui_gpu);
    if (gpu > 1.0) missed += std::string(missed.empty() ? "" : ", ") + "the GPU frame";
    t.rows.push_back({"GPU, one `animate_all` frame (llvmpipe)", duration(lucid_gpu), duration(imgui_gpu),
                      (gpu <= 1.0 ? fixed(gpu, 2) : "**" + fixed(gpu, 2) + "**") + " (<= 1)", "", "", "", ""});
    s.tables.push_back(std::move(t));
    s.charts.push_back(std::move(c));
    s.conclusion = (missed.empty() ? std::string("Every target of issue #13 holds in this run.")
                                   : "**Not yet met** (bold above): " + missed + ".") +
                   " What the comparison leaves out: ImGui's frame also handles its input and layout for the next "
                   "frame, which Lucid does in `Context::handle` and in the frame itself; ImGui culls what lies outside "
                   "its display, so its display here is as tall as Lucid's panels (both draw everything); ImGui's text "
                   "is grayscale and unkerned, Lucid's subpixel (LCD-filtered, blended per subpixel) and kerned.";
    return s;
}

// Programs this section has no dedicated table for (any later one, or a
// bench_ui file without the counters its table needs): every median, as the
// file has it.
Section generic_section(const std::string& program, const BenchFile* f, const BenchSet& set,
                        const std::string& title) {
    Section s;
    s.document = Document::performance;
    s.title = title;
    s.body = command_line(program, set) + "\n";
    if (!f) {
        s.body += missing(program, set);
        return s;
    }
    static const std::set<std::string> not_counters = {
        "name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
        "repetition_index", "threads", "aggregate_name", "aggregate_unit", "iterations", "real_time",
        "cpu_time", "time_unit", "label", "error_occurred", "error_message"};
    s.body += "Measured: " + run_note(*f);
    Table t;
    t.header = {"benchmark", "wall time", "CPU time", "counters"};
    for (const auto& [run, b] : f->medians()) {
        std::string counters;
        for (const auto& [key, value] : b.items()) {
            if (not_counters.count(key) || !value.is_number()) continue;
            const double x = value.get<double>();
            counters += (counters.empty() ? "" : ", ") + key + " " +
                        fixed(x, std::abs(x) >= 100 || x == std::floor(x) ? 0 : 3);
        }
        t.rows.push_back({"`" + run + "`", duration(*f->value(run, "real_time")), duration(*f->value(run, "cpu_time")),
                          counters});
    }
    s.tables.push_back(std::move(t));
    return s;
}

Result<std::vector<Section>> benchmarks_section(Context& ctx) {
    std::vector<Section> out;
    if (ctx.bench_json_dir.empty()) {
        Section s;
        s.document = Document::performance;
        s.title = "Benchmarks";
        s.body = "*Not measured in this run*: lucid-report was run without `--bench-json`. `tools/make_docs.sh` runs "
                 "the bench programs and passes their JSON files.";
        out.push_back(std::move(s));
        return out;
    }
    auto set = load_all(ctx.bench_json_dir, ctx.repetitions);
    if (!set) return set.error();
    for (auto make : {renderer_section, glyph_cache_section, layout_section, flatness_bench_section}) {
        auto s = make(*set);
        if (!s) return s.error();
        out.push_back(std::move(s).value());
    }
    out.push_back(ui_section(*set));
    out.push_back(vs_imgui_section(*set));
    static const std::set<std::string> shown = {"bench_renderer", "bench_glyph_cache", "bench_text_layout",
                                                "bench_kerning",  "bench_flatness",    "bench_ui",
                                                "bench_vs_imgui"};
    for (const auto& [program, file] : set->files) {
        if (!shown.count(program)) out.push_back(generic_section(program, &file, *set, "Other: " + program));
    }
    return out;
}

}  // namespace

LUCID_REPORT_SECTION(90, benchmarks, benchmarks_section);

}  // namespace lucid::report

// lucid-report: measures every speed/accuracy trade of Lucid and writes
// docs/ACCURACY.md, docs/PERFORMANCE.md and their charts (issue #6).
//
//   lucid-report [--out-dir DIR] [--quick] [--repetitions N] [--bench-json DIR] [--only NAMES]
//
// tools/make_docs.sh is the one documented command: it builds, runs the
// Google Benchmark programs into JSON and then runs this.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "tools/lucid_report/chart.hpp"
#include "tools/lucid_report/markdown.hpp"
#include "tools/lucid_report/report.hpp"

using namespace lucid;
using namespace lucid::report;
namespace fs = std::filesystem;

namespace {

constexpr const char* usage =
    "usage: lucid-report [--out-dir DIR] [--quick] [--repetitions N] [--bench-json DIR] [--only NAMES]\n"
    "  --out-dir DIR      where ACCURACY.md, PERFORMANCE.md and images/ go (default: docs)\n"
    "  --quick            small corpora and 3 repetitions (a smoke test, not figures to publish)\n"
    "  --repetitions N    timings are medians of N runs, 1..1000 (default 5)\n"
    "  --bench-json DIR   Google Benchmark JSON files (bench_<name>.json) for PERFORMANCE.md\n"
    "  --only NAMES       run only these sections (comma-separated), for working on one\n";

constexpr int max_repetitions = 1000;

struct Options {
    std::string out_dir = "docs";
    std::string bench_json_dir;
    std::set<std::string> only;  // empty: every section
    int repetitions = 5;
    bool repetitions_given = false;
    bool quick = false;
    std::string as_typed;  // for the documents' header
};

// Directories as the documents show them: relative ones as typed, absolute
// ones by their last part only (a document must not carry one machine's paths).
std::string display_path(const std::string& path) {
    if (path.empty() || path[0] != '/') return path;
    return ".../" + fs::path(path).filename().string();
}

int fail(const std::string& message) {
    std::fprintf(stderr, "lucid-report: %s\n", message.c_str());
    return 1;
}

Result<Options> parse_options(int argc, char** argv) {
    Options o;
    o.as_typed = "lucid-report";
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto value = [&](const char* what) -> Result<std::string> {
            if (i + 1 >= argc || std::string(argv[i + 1]).empty())
                return make_error(ErrorCode::invalid_argument, arg + " needs " + what);
            return std::string(argv[++i]);
        };
        if (arg == "--quick") {
            o.quick = true;
            o.as_typed += " --quick";
        } else if (arg == "--out-dir" || arg == "--bench-json") {
            auto dir = value("a directory");
            if (!dir) return dir.error();
            (arg == "--out-dir" ? o.out_dir : o.bench_json_dir) = *dir;
            o.as_typed += " " + arg + " " + display_path(*dir);
        } else if (arg == "--only") {
            auto names = value("section names");
            if (!names) return names.error();
            std::stringstream list(*names);
            for (std::string name; std::getline(list, name, ',');) {
                if (!name.empty()) o.only.insert(name);
            }
            o.as_typed += " --only " + *names;
        } else if (arg == "--repetitions") {
            auto text = value("a number");
            if (!text) return text.error();
            std::size_t used = 0;
            int n = 0;
            try {
                n = std::stoi(*text, &used);
            } catch (...) {
                used = 0;
            }
            if (used != text->size() || n < 1 || n > max_repetitions)
                return make_error(ErrorCode::invalid_argument, "--repetitions must be a whole number from 1 to " +
                                                                   std::to_string(max_repetitions) + ", not \"" +
                                                                   *text + "\"");
            o.repetitions = n;
            o.repetitions_given = true;
            o.as_typed += " --repetitions " + *text;
        } else {
            return make_error(ErrorCode::invalid_argument, "unknown argument \"" + arg + "\"");
        }
    }
    if (o.quick && !o.repetitions_given) o.repetitions = 3;
    return o;
}

// [SECTION] The machine

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The value of the first "key : value" line of a /proc file.
std::string proc_value(const std::string& text, const std::string& key) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        const auto colon = line.find(':');
        if (colon == std::string::npos) continue;
        std::string k = line.substr(0, colon);
        while (!k.empty() && (k.back() == ' ' || k.back() == '\t')) k.pop_back();
        if (k != key) continue;
        const auto start = line.find_first_not_of(" \t", colon + 1);
        return start == std::string::npos ? "" : line.substr(start);
    }
    return "";
}

std::string cpu_description() {
    const std::string info = read_text("/proc/cpuinfo");
    std::string model = proc_value(info, "model name");
    if (model.empty()) model = "CPU model not stated by /proc/cpuinfo";
    const std::string mhz = proc_value(info, "cpu MHz");
    try {
        if (!mhz.empty()) model += " at " + fixed(std::stod(mhz), 0) + " MHz";
    } catch (...) {
    }
    std::size_t count = 0;
    std::istringstream lines(info);
    for (std::string line; std::getline(lines, line);) count += line.rfind("processor", 0) == 0;
    if (count == 0) count = std::thread::hardware_concurrency();
    return model + ", " + std::to_string(count) + " logical CPUs";
}

std::string memory_description() {
    const std::string kb = proc_value(read_text("/proc/meminfo"), "MemTotal");
    try {
        return fixed(std::stod(kb) / (1024.0 * 1024.0), 1) + " GiB";
    } catch (...) {
        return "unknown (no MemTotal in /proc/meminfo)";
    }
}

std::string load_average() {
    std::istringstream in(read_text("/proc/loadavg"));
    std::string a, b, c;
    if (!(in >> a >> b >> c)) return "unknown";
    return a + ", " + b + ", " + c;
}

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
    return text;
}

// [SECTION] Output

Status write_file(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return make_error(ErrorCode::file_unwritable, "cannot create " + path.string());
    out << text;
    out.close();
    if (!out) return make_error(ErrorCode::file_unwritable, "cannot write " + path.string());
    return Ok{};
}

// A chart's file must be a plain PNG name, unique in the run.
Status check_chart_file(const std::string& file, std::set<std::string>& seen) {
    const bool plain = !file.empty() && file.find_first_of("/\\") == std::string::npos && file[0] != '.' &&
                       file.size() > 4 && file.compare(file.size() - 4, 4, ".png") == 0;
    if (!plain) return make_error(ErrorCode::invalid_argument, "chart file \"" + file + "\" is not a plain name.png");
    if (!seen.insert(file).second)
        return make_error(ErrorCode::invalid_argument, "two charts are both named \"" + file + "\"");
    return Ok{};
}

}  // namespace

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
            std::fputs(usage, stdout);
            return 0;
        }
    }
    auto options = parse_options(argc, argv);
    if (!options) {
        std::fputs(usage, stderr);
        return fail(options.error().message);
    }
    const std::vector<RegisteredSection> all_sections = registered_sections();
    for (const std::string& name : options->only) {
        bool known = false;
        std::string names;
        for (const RegisteredSection& r : all_sections) {
            known = known || r.name == name;
            names += (names.empty() ? "" : ", ") + r.name;
        }
        if (!known) return fail("--only: no section \"" + name + "\" (there are: " + names + ")");
    }
    if (!options->bench_json_dir.empty() && !fs::is_directory(options->bench_json_dir))
        return fail("--bench-json: \"" + options->bench_json_dir + "\" is not a directory");

    RunInfo run;
    run.command = "tools/make_docs.sh";
    run.report_command = options->as_typed;
    run.load_start = load_average();
    run.date = utc_now();
    run.cpu = cpu_description();
    run.memory = memory_description();
    run.build_type = LUCID_BUILD_TYPE[0] ? LUCID_BUILD_TYPE : "default (no CMAKE_BUILD_TYPE)";
    run.repetitions = options->repetitions;
    run.quick = options->quick;

    auto session = HeadlessSession::create();
    if (!session) return fail(session.error().message);
    run.gl_renderer = (*session)->context.capabilities().renderer;
    run.gl_version = (*session)->context.capabilities().version;
    auto painter = ChartPainter::create(LUCID_DEJAVU_DIR);
    if (!painter) return fail("chart fonts: " + painter.error().message);

    Context context{**session, LUCID_DEJAVU_DIR, LUCID_LIBERATION_DIR, options->repetitions, options->quick,
                    options->bench_json_dir};
    std::vector<Section> sections;
    for (const RegisteredSection& registered : all_sections) {
        if (!options->only.empty() && !options->only.count(registered.name)) continue;
        const auto start = std::chrono::steady_clock::now();
        auto produced = registered.fn(context);
        if (!produced) return fail("section " + registered.name + ": " + produced.error().message);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "lucid-report: %-14s %6.1f s\n", registered.name.c_str(), seconds);
        for (Section& s : *produced) sections.push_back(std::move(s));
    }

    const fs::path out_dir = options->out_dir, images = out_dir / "images";
    std::error_code error;
    fs::create_directories(images, error);
    if (error) return fail("cannot create " + images.string() + ": " + error.message());
    std::set<std::string> chart_files;
    for (const Section& s : sections) {
        for (const Chart& chart : s.charts) {
            if (auto ok = check_chart_file(chart.file, chart_files); !ok) return fail(ok.error().message);
            auto image = painter->draw(**session, chart);
            if (!image) return fail("chart " + chart.file + ": " + image.error().message);
            if (auto ok = write_png((images / chart.file).string(), *image); !ok) return fail(ok.error().message);
        }
    }

    run.load_end = load_average();
    for (const auto& [document, name] : {std::pair{Document::accuracy, "ACCURACY.md"},
                                         std::pair{Document::performance, "PERFORMANCE.md"}}) {
        if (auto ok = write_file(out_dir / name, markdown_document(document, run, sections)); !ok)
            return fail(ok.error().message);
    }
    std::fprintf(stderr, "lucid-report: wrote %s and %s with %zu charts\n", (out_dir / "ACCURACY.md").string().c_str(),
                 (out_dir / "PERFORMANCE.md").string().c_str(), chart_files.size());
    return 0;
}

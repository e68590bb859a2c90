// Runs the real lucid-report executable: a --quick run writes both documents
// and their charts, and every bad input ends with exit code 1 and a message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <lucid/gfx/png_io.hpp>
#include "support/run_process.hpp"

namespace fs = std::filesystem;
using lucid::test::ProcessResult;

namespace {

ProcessResult report(const std::vector<std::string>& args) { return lucid::test::run_process(LUCID_REPORT_EXE, args); }

std::string read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A fresh directory in the build tree for one test.
class LucidReportExe : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(LUCID_REPORT_SMOKE_DIR) / ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    fs::path dir_;
};

}  // namespace

TEST_F(LucidReportExe, QuickRunWritesBothDocumentsAndTheirCharts) {
    const ProcessResult r = report({"--quick", "--out-dir", (dir_ / "docs").string()});
    ASSERT_EQ(r.exit_code, 0) << r.output;

    const std::string accuracy = read_all(dir_ / "docs" / "ACCURACY.md");
    const std::string performance = read_all(dir_ / "docs" / "PERFORMANCE.md");
    EXPECT_EQ(accuracy.rfind("# Accuracy\n", 0), 0u);
    EXPECT_EQ(performance.rfind("# Performance\n", 0), 0u);
    for (const std::string* doc : {&accuracy, &performance}) {
        EXPECT_NE(doc->find("`tools/make_docs.sh`"), std::string::npos);  // how it was generated
        EXPECT_NE(doc->find("| OpenGL |"), std::string::npos);            // the machine
        EXPECT_NE(doc->find("Timings are medians of 3 repetitions"), std::string::npos);
    }
    EXPECT_NE(accuracy.find("## Lucid against the exact reference"), std::string::npos);
    EXPECT_NE(accuracy.find("![Curve flatness: error against cost](images/trade_flatness.png)"), std::string::npos);
    EXPECT_NE(performance.find("lucid-report was run without `--bench-json`"), std::string::npos);

    // Every chart a document links to exists and is a real PNG.
    int charts = 0;
    for (const std::string* doc : {&accuracy, &performance}) {
        for (std::size_t at = doc->find("](images/"); at != std::string::npos; at = doc->find("](images/", at + 1)) {
            const std::size_t start = at + 2, end = doc->find(')', start);
            auto png = lucid::read_png((dir_ / "docs" / doc->substr(start, end - start)).string());
            ASSERT_TRUE(png) << png.error().message;
            EXPECT_GT(png->width, 0);
            EXPECT_GT(png->height, 0);
            ++charts;
        }
    }
    EXPECT_GE(charts, 1);
}

TEST_F(LucidReportExe, ReadsBenchmarkJsonAndSaysWhichProgramsAreMissingOrFailed) {
    const fs::path json = dir_ / "bench-json";
    fs::create_directories(json);
    // The median aggregates of a bench_kerning run, as Google Benchmark writes
    // them: a statistic without a value is a bare NaN, which is not JSON.
    std::ofstream(json / "bench_kerning.json") << R"({"context": {"load_avg": [1.5, 1.0, 0.5]}, "benchmarks": [
      {"run_name": "BM_FontLoad", "run_type": "aggregate", "aggregate_name": "median", "repetitions": 5,
       "real_time": 2.0, "cpu_time": 1.9, "time_unit": "ms"},
      {"run_name": "BM_KerningTableBuild", "run_type": "aggregate", "aggregate_name": "median", "repetitions": 5,
       "real_time": 250, "cpu_time": 225, "time_unit": "us", "pairs": 2727, "bytes": 98304},
      {"run_name": "BM_LookupAsciiPairs", "run_type": "aggregate", "aggregate_name": "median", "repetitions": 5,
       "real_time": 22, "cpu_time": 22, "time_unit": "us", "items_per_second": 4.0e8},
      {"run_name": "BM_LayoutLine/0", "run_type": "aggregate", "aggregate_name": "median", "repetitions": 5,
       "real_time": 1130, "cpu_time": 1130, "time_unit": "ns"},
      {"run_name": "BM_LayoutLine/1", "run_type": "aggregate", "aggregate_name": "median", "repetitions": 5,
       "real_time": 1390, "cpu_time": 1390, "time_unit": "ns"},
      {"run_name": "BM_FontLoad", "run_type": "aggregate", "aggregate_name": "cv", "repetitions": 5,
       "real_time": 0.1, "cpu_time": 0.1, "time_unit": "ms", "pairs": NaN, "bytes": -Infinity}]})";
    std::ofstream(json / "bench_ui.failed") << "killed by signal SIGSEGV\n";  // as tools/make_docs.sh records it
    const ProcessResult r = report({"--quick", "--only", "benchmarks", "--bench-json", json.string(), "--out-dir",
                                    (dir_ / "docs").string()});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string performance = read_all(dir_ / "docs" / "PERFORMANCE.md");
    // 1 / 4e8 s per pair, the table's own numbers, and 96 KiB from 98304 bytes.
    EXPECT_NE(performance.find("| kerning lookup, all ASCII pairs of DejaVu Sans | 2.5 ns per pair (400 M/s) |"),
              std::string::npos)
        << performance;
    EXPECT_NE(performance.find("building DejaVu Sans's kerning table (2727 pairs, 96 KiB) | 225 us |"),
              std::string::npos);
    EXPECT_NE(performance.find("| loading DejaVu Sans (validation + kerning) | 1.9 ms |"), std::string::npos);
    EXPECT_NE(performance.find("no `bench_renderer.json`"), std::string::npos);
    EXPECT_NE(performance.find("no `bench_flatness.json`"), std::string::npos);
    EXPECT_NE(performance.find("`bench_ui` **failed in this run** (killed by signal SIGSEGV)"), std::string::npos);
}

TEST_F(LucidReportExe, HoldsTheUiBenchmarkAgainstItsTargets) {
    const fs::path json = dir_ / "bench-json";
    fs::create_directories(json);
    const auto run = [](const char* name, double cpu, const char* unit, int bytes, int layouts, int paints) {
        return std::string(R"({"run_type": "aggregate", "aggregate_name": "median", "repetitions": 5, "run_name": ")") +
               name + R"(", "real_time": )" + std::to_string(cpu * 2) + R"(, "cpu_time": )" + std::to_string(cpu) +
               R"(, "time_unit": ")" + unit + R"(", "bytes_uploaded": )" + std::to_string(bytes) +
               R"(, "layout_calls": )" + std::to_string(layouts) + R"(, "paint_calls": )" + std::to_string(paints) +
               R"(, "widgets": 1000, "nodes": 5001, "glyphs": 18511})";
    };
    std::ofstream(json / "bench_ui.json") << R"({"context": {}, "benchmarks": [)" +
                                                 run("BM_UiFullBuild", 10, "ms", 1064760, 5081, 4761) + "," +
                                                 run("BM_UiNothingChanged", 50, "ns", 0, 0, 0) + "," +
                                                 run("BM_UiOneLabelChanged", 100, "us", 1920, 4, 1) + "," +
                                                 run("BM_UiResize", 3, "ms", 1064760, 41, 4166) + "]}";
    const ProcessResult r =
        report({"--only", "benchmarks", "--bench-json", json.string(), "--out-dir", (dir_ / "docs").string()});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string performance = read_all(dir_ / "docs" / "PERFORMANCE.md");
    // CPU times; 100 us of 10 ms is 1.00 %; 1920 bytes are 40 instances of 48.
    EXPECT_NE(performance.find("| one label's text changed | **100 us (1.00 % of a full build)** | 1920 | 4 | 1 |"),
              std::string::npos)
        << performance;
    EXPECT_NE(performance.find("| nothing changed | **50.0 ns** | 0 | 0 | 0 |"), std::string::npos);
    EXPECT_NE(performance.find("Both targets of issue #5 hold"), std::string::npos);
    EXPECT_NE(performance.find("(1920 bytes, 40 instances of 48 bytes)"), std::string::npos);
}

TEST_F(LucidReportExe, RefusesBadArgumentsWithAMessage) {
    const struct {
        std::vector<std::string> args;
        const char* message;
    } cases[] = {
        {{"--frobnicate"}, "unknown argument \"--frobnicate\""},
        {{"--repetitions", "0"}, "--repetitions must be a whole number from 1 to 1000, not \"0\""},
        {{"--repetitions", "5x"}, "--repetitions must be a whole number from 1 to 1000, not \"5x\""},
        {{"--out-dir"}, "--out-dir needs a directory"},
        {{"--bench-json", "no-such-directory-here"}, "--bench-json: \"no-such-directory-here\" is not a directory"},
        {{"--only", "accuracy,nonsense"}, "--only: no section \"nonsense\" (there are: accuracy,"},
    };
    for (const auto& c : cases) {
        const ProcessResult r = report(c.args);
        EXPECT_EQ(r.exit_code, 1) << c.message;
        EXPECT_NE(r.output.find(std::string("lucid-report: ") + c.message), std::string::npos) << r.output;
    }
}

TEST_F(LucidReportExe, RefusesBenchmarkJsonItCannotUse) {
    const fs::path json = dir_ / "bench-json";
    fs::create_directories(json);
    std::ofstream(json / "bench_kerning.json") << R"({"context": {}, "benchmarks": [)";  // cut short
    const std::vector<std::string> args = {"--only", "benchmarks", "--bench-json", json.string(), "--out-dir",
                                           (dir_ / "docs").string()};
    ProcessResult r = report(args);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("bench_kerning.json is not Google Benchmark JSON"), std::string::npos) << r.output;

    // Runs without repetitions have no medians to quote.
    std::ofstream(json / "bench_kerning.json", std::ios::trunc)
        << R"({"context": {}, "benchmarks": [{"run_name": "BM_FontLoad", "run_type": "iteration",
              "real_time": 2.0, "cpu_time": 1.9, "time_unit": "ms"}]})";
    r = report(args);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("has no median aggregates: run the benchmark with --benchmark_repetitions"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "docs" / "PERFORMANCE.md"));  // nothing half-written
}

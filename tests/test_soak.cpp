// The soak runs of issue #17 in CI's size: the seeded random input
// (examples/common/random_input.hpp) is deterministic and covers every kind
// of event, and lucid-hud and lucid-inspector each run a few hundred frames
// of it headless (--soak SEED), exit 0, feed exactly that stream, keep their
// glyph atlas bounded and their resident memory flat after warm-up. The long
// runs and their figures are in docs/RELIABILITY.md ("Soak").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "examples/common/random_input.hpp"
#include "examples/common/soak_meter.hpp"
#include "examples/inspector/inspector_app.hpp"
#include "support/run_process.hpp"
#include <lucid/gfx/offscreen_render.hpp>

namespace lucid {
namespace {

namespace fs = std::filesystem;

// Frames per program run: a few seconds of CPU each in a RelWithDebInfo
// build on llvmpipe (a HUD frame costs more: its 3D scene is drawn every
// frame), well under a minute under AddressSanitizer.
constexpr int hud_frames = 150;
constexpr int inspector_frames = 200;
// Resident memory may grow this much from the end of warm-up (a tenth of
// the run) to its end: glyphs of new sizes, a first large frame's buffers.
// A leak of one small allocation per frame stays below it over a few
// hundred frames, so this bounds bursts; docs/RELIABILITY.md has the long
// runs' figures.
constexpr std::uint64_t rss_growth_bound_kib = 16 * 1024;
// The glyph atlas starts at 1024 x 256 texels (RGB) and doubles its height
// when full; a few hundred frames of UI text in two fonts fit in 1024 x 1024.
constexpr int atlas_side_bound = 1024;
// The inspector's atlas under pressure (--glyph-atlas-max): the smallest
// cap it takes, 256 x 256 texels. Seed 12 fills it near frame 450 (a large
// resize at content scale 2); by frame 600 it has evicted hundreds of glyphs.
constexpr int pressed_atlas_side = 256;
constexpr int pressed_frames = 600;

std::vector<std::string> stream(std::uint64_t seed, int frames, const examples::RandomInputDesc& desc) {
    examples::RandomInput input(seed, desc);
    examples::RandomFrame frame;
    std::vector<std::string> lines;
    for (int f = 0; f < frames; ++f) {
        input.next(frame);
        lines.push_back("frame " + std::to_string(f) + " theme " + std::to_string(frame.theme));
        for (const ui::Event& e : frame.events) lines.push_back(examples::describe(e));
    }
    return lines;
}

TEST(RandomInput, TheSameSeedGivesTheSameEventsAndAnotherSeedOthers) {
    const examples::RandomInputDesc desc{160, 120, 2, true};
    EXPECT_EQ(stream(7, 2000, desc), stream(7, 2000, desc));
    EXPECT_NE(stream(7, 2000, desc), stream(8, 2000, desc));
    examples::RandomInput a(7, desc), b(7, desc);
    examples::RandomFrame fa, fb;
    for (int f = 0; f < 2000; ++f) a.next(fa), b.next(fb);
    EXPECT_EQ(a.digest(), b.digest());
}

TEST(RandomInput, CoversEveryKindOfEventWithinTheWindowAndItsMargin) {
    const examples::RandomInputDesc desc{160, 120, 2, true};
    examples::RandomInput input(3, desc);
    examples::RandomFrame frame;
    bool multi_byte = false, four_byte = false, outside = false, double_click = false, drag = false, tiny = false,
         large = false;
    bool down = false;
    float width = desc.width, height = desc.height;
    for (int f = 0; f < 20'000; ++f) {
        input.next(frame);
        EXPECT_LT(frame.theme, 2);
        for (const ui::Event& e : frame.events) {
            if (const auto* m = std::get_if<ui::PointerMove>(&e)) {
                EXPECT_GE(m->x, -64.0f);
                EXPECT_LE(m->x, width + 64);
                EXPECT_LE(m->y, height + 64);
                outside |= m->x < 0 || m->y < 0 || m->x > width || m->y > height;
                drag |= down;
            } else if (const auto* b = std::get_if<ui::PointerButtonEvent>(&e)) {
                down = b->pressed;
                double_click |= b->clicks >= 2;
            } else if (const auto* t = std::get_if<ui::TextInput>(&e)) {
                multi_byte |= t->code_point >= 0x80;
                four_byte |= t->code_point >= 0x10000;
                EXPECT_FALSE(t->code_point >= 0xD800 && t->code_point < 0xE000);  // scalar values only
                EXPECT_LE(t->code_point, 0x10FFFFu);
            } else if (const auto* r = std::get_if<ui::Resize>(&e)) {
                width = r->width, height = r->height;
                EXPECT_GE(r->width, 1.0f);
                EXPECT_LE(r->width, 160.0f * 6);
                tiny |= r->width <= 16;
                large |= r->width >= 700;
            }
        }
    }
    const examples::RandomInputCounts& c = input.counts();
    for (std::uint64_t n : {c.moves, c.presses, c.releases, c.scrolls, c.keys, c.shortcuts, c.text, c.resizes, c.scales,
                            c.focus, c.gamepad, c.themes}) {
        EXPECT_GT(n, 0u);
    }
    EXPECT_TRUE(multi_byte && four_byte && outside && double_click && drag && tiny && large);
    // Without themes, no theme switches.
    examples::RandomInput plain(3, {160, 120, 0, true});
    for (int f = 0; f < 5000; ++f) {
        plain.next(frame);
        EXPECT_EQ(frame.theme, -1);
    }
}

// "soak program=hud frames=300 seed=1 ... atlas=1024x256 ..." -> its fields.
std::map<std::string, std::string> summary_fields(const std::string& output) {
    std::smatch m;
    std::map<std::string, std::string> fields;
    if (!std::regex_search(output, m, std::regex("(^|\n)soak program=[^\n]*"))) return fields;
    std::istringstream words(m[0].str());
    std::string word;
    while (words >> word) {
        const auto eq = word.find('=');
        if (eq != std::string::npos) fields[word.substr(0, eq)] = word.substr(eq + 1);
    }
    return fields;
}

std::uint64_t number(const std::map<std::string, std::string>& f, const std::string& key) {
    const auto it = f.find(key);
    EXPECT_NE(it, f.end()) << key;
    return it == f.end() ? 0 : std::stoull(it->second);
}

void expect_bounded_soak(const test::ProcessResult& r, const std::string& program, std::uint64_t seed, int frames,
                         const examples::RandomInputDesc& desc, int atlas_max_side = GlyphAtlas::default_max_side) {
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto f = summary_fields(r.output);
    ASSERT_FALSE(f.empty()) << r.output;
    EXPECT_EQ(f.at("program"), program);
    EXPECT_EQ(number(f, "frames"), static_cast<std::uint64_t>(frames)) << r.output;
    EXPECT_EQ(number(f, "seed"), seed);
    EXPECT_EQ(number(f, "interrupted"), 0u);
    // The program fed exactly the stream the seed makes.
    examples::RandomInput input(seed, desc);
    examples::RandomFrame frame;
    for (int i = 0; i < frames; ++i) input.next(frame);
    EXPECT_EQ(number(f, "input_digest"), input.digest()) << r.output;
    EXPECT_EQ(number(f, "events"), input.counts().events());
    // The atlas: bounded, and its bytes are its texels.
    std::smatch m;
    const std::string atlas = f.count("atlas") ? f.at("atlas") : "";
    ASSERT_TRUE(std::regex_match(atlas, m, std::regex("([0-9]+)x([0-9]+)"))) << r.output;
    const int w = std::stoi(m[1]), h = std::stoi(m[2]);
    EXPECT_LE(w, std::min(atlas_side_bound, atlas_max_side)) << r.output;
    EXPECT_LE(h, std::min(atlas_side_bound, atlas_max_side)) << r.output;
    EXPECT_EQ(number(f, "atlas_max_side"), static_cast<std::uint64_t>(atlas_max_side)) << r.output;
    EXPECT_EQ(number(f, "atlas_bytes"), static_cast<std::uint64_t>(w) * h * 3);
    EXPECT_GT(number(f, "glyphs"), 10u);
    // Memory: measured, and flat after warm-up within the bound. Under
    // AddressSanitizer resident memory says nothing about leaks (freed blocks
    // wait in its quarantine, up to 256 MB); LeakSanitizer checks the
    // program at its exit instead, and a leak fails its exit status above.
    const std::uint64_t warm = number(f, "rss_warm_kib"), end = number(f, "rss_end_kib");
    EXPECT_GT(warm, 0u) << r.output;
#ifndef __SANITIZE_ADDRESS__
    EXPECT_LE(end, warm + rss_growth_bound_kib) << r.output;
#endif
    EXPECT_GE(number(f, "rss_max_kib"), end) << r.output;  // the process's peak
    EXPECT_GT(number(f, "frame_us_median"), 0u) << r.output;
    // A progress line after each tenth, with the program's figures, so that
    // a step in memory can be matched to what grew.
    const std::regex progress("(^|\n)soak progress program=" + program + " frame=([0-9]+) rss_kib=[0-9]+ heap_kib=([0-9]+) heap_free_kib=[0-9]+ atlas=[0-9]+x[0-9]+ [^\n]*glyphs=[0-9]+");
    int lines = 0;
    for (auto it = std::sregex_iterator(r.output.begin(), r.output.end(), progress); it != std::sregex_iterator(); ++it) {
        ++lines;
        EXPECT_EQ(std::stoull((*it)[2]), static_cast<std::uint64_t>(lines * (frames / 10))) << r.output;
#ifndef __SANITIZE_ADDRESS__
        EXPECT_GT(std::stoull((*it)[3]), 0u) << "heap in use read as 0";
#endif
    }
    EXPECT_EQ(lines, 10) << r.output;
}

class SoakExe : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) /
               ("lucid_soak_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    fs::path dir_;
};

TEST_F(SoakExe, HudRunsSeededRandomInputWithTheAtlasAndMemoryBounded) {
    const auto r = test::run_process(LUCID_HUD_EXE, {"--soak", "11", "--frames", std::to_string(hud_frames), "--size", "48x32"},
                                     dir_.string());
    expect_bounded_soak(r, "hud", 11, hud_frames, {48, 32, 0, true});
    EXPECT_TRUE(fs::is_empty(dir_));  // it writes nothing
}

TEST_F(SoakExe, InspectorRunsSeededRandomInputWithTheAtlasAndMemoryBoundedAndWritesNothing) {
    const auto r = test::run_process(LUCID_INSPECTOR_EXE,
                                     {"--soak", "12", "--frames", std::to_string(inspector_frames), "--size", "160x120"},
                                     dir_.string());
    expect_bounded_soak(r, "inspector", 12, inspector_frames, {160, 120, 2, true});
    const auto f = summary_fields(r.output);
    EXPECT_LE(number(f, "log_lines"), inspector::InspectorUi::max_log_lines);
    EXPECT_TRUE(fs::is_empty(dir_)) << "Save As in a soak run must write no file";
}

// An atlas capped below what the run's text needs: the glyphs longest
// unused are evicted and drawn again when they come back, every frame is
// drawn, the atlas keeps its cap and memory its bound.
TEST_F(SoakExe, InspectorUnderAtlasPressureEvictsAndKeepsTheAtlasAtItsCap) {
    const auto r = test::run_process(LUCID_INSPECTOR_EXE,
                                     {"--soak", "12", "--frames", std::to_string(pressed_frames), "--size", "160x120",
                                      "--glyph-atlas-max", std::to_string(pressed_atlas_side)},
                                     dir_.string());
    expect_bounded_soak(r, "inspector", 12, pressed_frames, {160, 120, 2, true}, pressed_atlas_side);
    const auto f = summary_fields(r.output);
    EXPECT_GT(number(f, "evictions"), 0u) << r.output;
}

TEST_F(SoakExe, ABadSeedFailsWithOneLine) {
    const auto r = test::run_process(LUCID_HUD_EXE, {"--soak", "x"}, dir_.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--soak needs a seed"), std::string::npos) << r.output;
    const auto i = test::run_process(LUCID_INSPECTOR_EXE, {"--soak", "-1"}, dir_.string());
    EXPECT_EQ(i.exit_code, 1) << i.output;
    EXPECT_NE(i.output.find("--soak needs a seed"), std::string::npos) << i.output;
}

// Found by the inspector's soak: every click logged a line (Selected: ...,
// Nothing under the pointer) and the Log tab kept them all. It keeps the
// newest InspectorUi::max_log_lines.
TEST(InspectorLog, KeepsTheNewestLinesOnly) {
    auto session = HeadlessSession::create();
    ASSERT_TRUE(session) << session.error().message;
    inspector::InspectorOptions options;
    options.width = 320;
    options.height = 240;
    auto app = inspector::InspectorApp::create(options, nullptr);
    ASSERT_TRUE(app) << app.error().message;
    inspector::InspectorUi& ui = (*app)->ui();
    const std::size_t cap = inspector::InspectorUi::max_log_lines;
    for (std::size_t i = 0; i < cap + 500; ++i) ui.set_status("line " + std::to_string(i));
    ASSERT_EQ(ui.log_line_count(), cap);
    EXPECT_EQ(ui.log_line(0), "line 500");
    EXPECT_EQ(ui.log_line(cap - 1), "line " + std::to_string(cap + 499));
}

}  // namespace
}  // namespace lucid

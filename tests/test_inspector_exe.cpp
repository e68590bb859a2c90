// Runs the real lucid-inspector headlessly with scripted input, as a user
// (or CI) would, and checks its screenshots where the widgets are. Places
// come from the program's own --dump-layout (the boxes of its named widgets
// in the last frame), never from coordinates guessed here; colours come
// from the same themes the program uses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <unistd.h>

#include "examples/inspector/sample_content.hpp"
#include <lucid/gfx/png_io.hpp>
#include "support/run_process.hpp"
#include <lucid/ui/theme.hpp>

namespace fs = std::filesystem;
using lucid::Rgba8;
using lucid::ui::ColorRole;
using lucid::ui::Theme;

namespace {

using lucid::test::ProcessResult;

ProcessResult run(const std::vector<std::string>& args, const fs::path& cwd) {
    return lucid::test::run_process(LUCID_INSPECTOR_EXE, args, cwd.string());
}

struct Box {
    float x = 0, y = 0, width = 0, height = 0;
    std::string text;  // what it shows, when it shows text
};

// --dump-layout's file: "viewport W H scale S", "focus NAME", then
// "name x y width height ["text"]" per named box on screen.
struct Layout {
    float scale = 1;
    std::string focus;
    std::map<std::string, Box> boxes;
    bool has(const std::string& name) const { return boxes.count(name) > 0; }
    const Box& at(const std::string& name) const {
        static const Box none;
        const auto it = boxes.find(name);
        EXPECT_NE(it, boxes.end()) << "no box named " << name << " on screen";
        return it == boxes.end() ? none : it->second;
    }
};

Layout read_layout(const fs::path& path) {
    Layout layout;
    std::ifstream in(path);
    EXPECT_TRUE(in) << "no layout dump at " << path;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string name;
        words >> name;
        if (name == "viewport") {
            std::string w, h, scale_word;
            words >> w >> h >> scale_word >> layout.scale;
        } else if (name == "focus") {
            words >> layout.focus;
        } else {
            Box b;
            words >> b.x >> b.y >> b.width >> b.height;
            const std::size_t open = line.find('"');
            if (open != std::string::npos) {
                for (std::size_t i = open + 1; i + 1 < line.size(); ++i) {
                    if (line[i] == '\\' && i + 2 < line.size()) {
                        ++i;
                        b.text += line[i] == 'n' ? '\n' : line[i];
                    } else {
                        b.text += line[i];
                    }
                }
            }
            layout.boxes[name] = b;
        }
    }
    return layout;
}

struct Image {
    lucid::ImageRgba8 png;
    float scale = 1;
    Rgba8 at(float lx, float ly) const {  // logical coordinates
        const int x = static_cast<int>(lx * scale), y = static_cast<int>(ly * scale);
        if (x < 0 || y < 0 || x >= png.width || y >= png.height) return {0, 0, 0, 0};
        const std::size_t o = (static_cast<std::size_t>(y) * png.width + x) * 4;
        return {png.pixels[o], png.pixels[o + 1], png.pixels[o + 2], png.pixels[o + 3]};
    }
};

int distance(Rgba8 a, Rgba8 b) {
    return std::max({std::abs(int(a.r) - int(b.r)), std::abs(int(a.g) - int(b.g)), std::abs(int(a.b) - int(b.b))});
}

// The share of a box's pixels within `tolerance` levels of `color`.
double share_near(const Image& image, const Box& box, Rgba8 color, int tolerance) {
    const int x0 = static_cast<int>(std::ceil(box.x * image.scale)), y0 = static_cast<int>(std::ceil(box.y * image.scale));
    const int x1 = static_cast<int>((box.x + box.width) * image.scale), y1 = static_cast<int>((box.y + box.height) * image.scale);
    int near = 0, all = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x, ++all) {
            const std::size_t o = (static_cast<std::size_t>(y) * image.png.width + x) * 4;
            near += distance({image.png.pixels[o], image.png.pixels[o + 1], image.png.pixels[o + 2], 255}, color) <= tolerance;
        }
    }
    return all ? double(near) / all : 0;
}

// Pixels of a box that differ by more than 24 levels between two images.
int changed_pixels(const Image& a, const Image& b, const Box& box) {
    int changed = 0;
    for (float y = box.y; y < box.y + box.height; y += 1 / a.scale) {
        for (float x = box.x; x < box.x + box.width; x += 1 / a.scale) changed += distance(a.at(x, y), b.at(x, y)) > 24;
    }
    return changed;
}

class InspectorExe : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() / ("lucid-inspector-test-" + std::to_string(::getpid()) + "-" + info->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Runs the inspector headlessly with `script` (if any) and extra args;
    // the last frame goes to end.png and its layout to layout.txt.
    ProcessResult inspect(const std::string& script, std::vector<std::string> args = {}) {
        std::vector<std::string> all = {"--headless", "--screenshot", "end.png", "--dump-layout", "layout.txt"};
        if (!script.empty()) {
            std::ofstream(dir_ / "test.script") << script;
            all.push_back("--script");
            all.push_back("test.script");
        }
        all.insert(all.end(), args.begin(), args.end());
        ProcessResult r = run(all, dir_);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        layout_ = read_layout(dir_ / "layout.txt");
        return r;
    }
    Image image(const std::string& name) const {
        auto png = lucid::read_png((dir_ / name).string());
        EXPECT_TRUE(png) << png.error().message;
        return {png ? std::move(png).value() : lucid::ImageRgba8{}, layout_.scale};
    }
    static std::uint64_t drawn_frames(const std::string& output) {
        const std::size_t at = output.find("drawn: ");
        return at == std::string::npos ? 0 : std::stoull(output.substr(at + 7));
    }

    fs::path dir_;
    Layout layout_;
};

}  // namespace

TEST_F(InspectorExe, ShowsEveryPartAndDrawsOneFrameWhenNothingHappens) {
    const ProcessResult r = inspect("", {"--frames", "30"});
    EXPECT_NE(r.output.find("frames: 30, drawn: 1\n"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("1 draw call,"), std::string::npos) << r.output;
    for (const char* name : {"menu.file", "menu.view", "scene", "scene.row.0", "tabs.properties", "tabs.log", "tabs.code",
                             "props.name", "props.tag", "props.visible", "props.shadows", "props.baked",
                             "props.mobility.0", "props.layer", "props.position_x", "props.rotation", "props.opacity",
                             "props.bake", "props.bake_button", "props.kind_icon", "stats", "stats.title", "status"}) {
        EXPECT_TRUE(layout_.has(name)) << name;
    }
    // Hidden until asked for: the code and log tabs, popups, tooltips.
    for (const char* name : {"log", "code", "props.layer.popup", "menu.view.popup", "props.bake_button.tooltip"}) {
        EXPECT_FALSE(layout_.has(name)) << name;
    }
    EXPECT_EQ(layout_.at("props.name").text, "Lantern (warm)");
    // A tree row shows its disclosure triangle, then the item's name.
    EXPECT_EQ(layout_.at("scene.row.0").text, "\u25BE " + lucid::inspector::sample_scene()[0].name);
    const Image end = image("end.png");
    EXPECT_EQ(end.png.width, 1280);
    EXPECT_EQ(end.png.height, 800);
    // The visible box of a checked checkbox is the accent colour.
    EXPECT_GT(share_near(end, layout_.at("props.visible.box"), Theme::dark().color(ColorRole::accent), 2), 0.5);
}

TEST_F(InspectorExe, ClickingACheckboxFillsItsBoxWithTheAccent) {
    inspect("frame 0 screenshot before.png\nclick @props.shadows\n");
    const Rgba8 accent = Theme::dark().color(ColorRole::accent_hover);  // the pointer is still over it
    const Box& box = layout_.at("props.shadows.box");
    EXPECT_LT(share_near(image("before.png"), box, accent, 2), 0.05);
    // Inside the focus ring (the click focused it) and around the check mark.
    EXPECT_GT(share_near(image("end.png"), box, accent, 2), 0.25);
}

TEST_F(InspectorExe, TypingIntoAFieldShowsTheText) {
    inspect("frame 0 screenshot before.png\nclick @props.tag\ntype \"lamp-post\"\n");
    EXPECT_EQ(layout_.at("props.tag").text, "lamp-post");
    EXPECT_EQ(layout_.focus, "props.tag");
    // The placeholder gave way to the typed text: its pixels changed.
    EXPECT_GT(changed_pixels(image("before.png"), image("end.png"), layout_.at("props.tag")), 40);
}

TEST_F(InspectorExe, TabAndShiftTabMoveFocusThroughTheProperties) {
    inspect("frame 0 screenshot before.png\nclick @props.name\nkey tab\nkey tab\nkey tab\nkey tab\nkey shift+tab\n");
    EXPECT_EQ(layout_.focus, "props.shadows");  // name -> tag -> visible -> shadows -> baked -> back
    // The focus ring replaces the box's border: its left edge turns the ring's blue.
    const Box& box = layout_.at("props.shadows.box");
    const Rgba8 before = image("before.png").at(box.x + 0.5f, box.y + box.height / 2);
    const Rgba8 after = image("end.png").at(box.x + 0.5f, box.y + box.height / 2);
    EXPECT_LT(int(before.b) - int(before.r), 40) << int(before.r) << "," << int(before.g) << "," << int(before.b);
    EXPECT_GT(int(after.b) - int(after.r), 60) << int(after.r) << "," << int(after.g) << "," << int(after.b);
}

TEST_F(InspectorExe, TheComboOpensAListOverThePanel) {
    inspect("frame 0 screenshot before.png\nclick @props.layer\n");
    ASSERT_TRUE(layout_.has("props.layer.popup"));
    const Box& popup = layout_.at("props.layer.popup");
    EXPECT_GE(popup.y, layout_.at("props.layer").y + layout_.at("props.layer").height - 1);  // below the box
    EXPECT_EQ(layout_.at("props.layer.item.3").text, "Effects");
    const Rgba8 popup_fill = Theme::dark().color(ColorRole::popup);
    EXPECT_LT(share_near(image("before.png"), popup, popup_fill, 1), 0.1);
    EXPECT_GT(share_near(image("end.png"), popup, popup_fill, 1), 0.4);
}

TEST_F(InspectorExe, TheComboPicksByPointerAndByKeys) {
    inspect("click @props.layer\nclick @props.layer.item.3\n");
    EXPECT_EQ(layout_.at("props.layer").text, "Effects \u25BE");  // the item, then the combo's arrow
    EXPECT_FALSE(layout_.has("props.layer.popup"));
    inspect("click @props.layer\nkey down\nkey enter\n");
    EXPECT_EQ(layout_.at("props.layer").text, "Environment \u25BE");
    EXPECT_FALSE(layout_.has("props.layer.popup"));
}

TEST_F(InspectorExe, ScrollingTheLogShowsLaterLines) {
    inspect("click @tabs.log\nscreenshot top.png\nscroll @log -10\n");
    // Three rows a wheel step: row 30 is at the top.
    EXPECT_EQ(layout_.at("log.row.0").text, lucid::inspector::log_line(30));
    EXPECT_GT(changed_pixels(image("top.png"), image("end.png"), layout_.at("log.row.0")), 100);
    EXPECT_FALSE(layout_.has("props"));  // the properties page is hidden behind its tab
}

TEST_F(InspectorExe, TheViewMenuSwitchesTheTheme) {
    inspect("click @menu.view\nclick @menu.view.light\n");
    const Image end = image("end.png");
    // Left of the scene panel the window colour shows.
    const Box& scene = layout_.at("scene");
    EXPECT_LE(distance(end.at(2, scene.y + 40), Theme::light().color(ColorRole::window)), 1);
    EXPECT_FALSE(layout_.has("menu.view.popup"));  // the menu closed
}

TEST_F(InspectorExe, AfterTheScriptFurtherFramesDrawNothing) {
    const std::string script = "click @props.shadows\nclick @props.tag\ntype \"harbour\"\nkey tab\n";
    const ProcessResult short_run = inspect(script, {"--frames", "5"});
    const Image short_end = image("end.png");
    const ProcessResult long_run = inspect(script, {"--frames", "200"});
    EXPECT_NE(long_run.output.find("frames: 200,"), std::string::npos) << long_run.output;
    const std::uint64_t drawn = drawn_frames(short_run.output);
    EXPECT_GE(drawn, 2u);
    EXPECT_LE(drawn, 5u);  // the first frame and the frames with input, at most
    EXPECT_EQ(drawn_frames(long_run.output), drawn) << long_run.output;
    EXPECT_EQ(image("end.png").png.pixels, short_end.png.pixels);
}

// The File menu's labels are its shortcuts: Ctrl+Q quits at once, and F10
// opens the menu bar for the keyboard.
TEST_F(InspectorExe, CtrlQQuitsAndF10OpensTheFileMenu) {
    const ProcessResult quit = inspect("key ctrl+q\n", {"--frames", "100"});
    EXPECT_NE(quit.output.find("frames: 2,"), std::string::npos) << quit.output;  // frame 1 has the key
    inspect("key f10\n", {"--frames", "5"});
    EXPECT_TRUE(layout_.has("menu.file.quit"));
}

TEST_F(InspectorExe, ScaleAndSizeAreLogical) {
    inspect("click @props.shadows\n", {"--size", "1000x700", "--scale", "1.5"});
    const Image end = image("end.png");
    EXPECT_EQ(end.png.width, 1500);
    EXPECT_EQ(end.png.height, 1050);
    EXPECT_EQ(layout_.scale, 1.5f);
    EXPECT_GT(share_near(end, layout_.at("props.shadows.box"), Theme::dark().color(ColorRole::accent_hover), 2), 0.25);
}

// The tour that renders the README's picture stays runnable.
TEST_F(InspectorExe, TheTourScriptShowsATooltipAndTypedText) {
    inspect("", {"--script", LUCID_INSPECTOR_TOUR});
    EXPECT_EQ(layout_.at("props.tag").text, "brass, harbour");
    EXPECT_EQ(layout_.at("props.bake_button.tooltip").text, "Renders the lightmaps of every static object again");
    EXPECT_EQ(layout_.at("status.text").text, "Selected: Lantern (warm)");
}

TEST_F(InspectorExe, MalformedScriptsAndOptionsAreRefused) {
    std::ofstream(dir_ / "bad.script") << "click @props.shadows\nclik 3 4\n";
    ProcessResult r = run({"--headless", "--script", "bad.script", "--screenshot", "no.png"}, dir_);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("lucid-inspector: bad.script:2: unknown command 'clik'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "no.png"));

    std::ofstream(dir_ / "target.script") << "frame 2 click @no.such.widget\n";
    r = run({"--headless", "--script", "target.script", "--screenshot", "no.png"}, dir_);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("line 1: no target named 'no.such.widget'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "no.png"));

    r = run({"--headless", "--theme", "sepia"}, dir_);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("--theme is light, dark or overlay, not 'sepia'"), std::string::npos) << r.output;
    r = run({"--headless", "--size", "0x100"}, dir_);
    EXPECT_NE(r.output.find("--size"), std::string::npos) << r.output;
    r = run({"--headless", "--frames", "-3"}, dir_);
    EXPECT_NE(r.output.find("--frames"), std::string::npos) << r.output;
    r = run({"--headless", "--script", "missing.script"}, dir_);
    EXPECT_NE(r.output.find("script file 'missing.script' does not exist"), std::string::npos) << r.output;
    r = run({"--bogus"}, dir_);
    EXPECT_NE(r.output.find("unknown option '--bogus'"), std::string::npos) << r.output;
}

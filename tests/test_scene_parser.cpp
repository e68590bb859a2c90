// tools/lucid_render/scene_parser: scene files into scene_file::Description with no
// GL context. The golden scene's values, every kind of bad input with the
// error that names it, and mutated files through the fuzz entry point
// (tests/fuzz/fuzz_scene_file.cpp).
#include "tools/lucid_render/scene_parser.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_fonts.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;
using namespace lucid;

namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string scenes_dir() { return std::string(LUCID_TEST_DATA_DIR) + "/scenes"; }

// A scene of one item (JSON members, without braces) with the DejaVu font
// as "sans"; `top` is spliced into the top-level object.
std::string with_item(const std::string& item, const std::string& top = "") {
    return R"({"width": 100, "height": 50, )" + top + R"("fonts": {"sans": ")" + test::dejavu_sans() +
           R"("}, "items": [{)" + item + "}]}";
}

class SceneParser : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lucid-scene-parser-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Fails with exactly `message` (and `code`).
    void expect_error(const std::string& json, const std::string& message,
                      ErrorCode code = ErrorCode::invalid_argument) {
        auto scene = parse_scene(json, dir_.string());
        ASSERT_FALSE(scene) << json;
        EXPECT_EQ(scene.error().message, message) << json;
        EXPECT_EQ(scene.error().code, code) << json;
    }
    fs::path dir_;
};

}  // namespace

TEST_F(SceneParser, TheGoldenSceneBecomesItsDescription) {
    auto scene = parse_scene_file(scenes_dir() + "/panels.json");
    ASSERT_TRUE(scene) << scene.error().message;
    EXPECT_EQ(scene->width, 420);
    EXPECT_EQ(scene->height, 260);
    EXPECT_EQ(scene->scale, 1.0);
    EXPECT_EQ(scene->background, (Rgba8{0x2a, 0x2e, 0x36, 255}));
    EXPECT_EQ(scene->blend, BlendSpace::perceptual);
    ASSERT_EQ(scene->fonts.size(), 2u);
    EXPECT_EQ(scene->fonts.at("sans"), "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
    EXPECT_EQ(scene->images.at("icon"), (fs::path(scenes_dir()) / "icon.png").string());  // relative to the file
    ASSERT_EQ(scene->items.size(), 12u);

    const auto& shadow = std::get<scene_file::Shadow>(scene->items[0].what);
    EXPECT_EQ(shadow.box.w, 240);
    EXPECT_EQ(shadow.style.blur, 10);
    EXPECT_EQ(shadow.style.offset_y, 6);
    EXPECT_EQ(shadow.style.color, (Rgba8{0, 0, 0, 0x90}));
    const auto& panel = std::get<scene_file::Rect>(scene->items[1].what);
    EXPECT_EQ(panel.style.radii, CornerRadii::all(10));
    EXPECT_EQ(panel.style.border_width, 1);
    const auto& title = std::get<scene_file::Text>(scene->items[3].what);
    EXPECT_EQ(title.font, "bold");
    EXPECT_EQ(title.utf8, "Inspector");
    EXPECT_EQ(title.size_px, 15);

    const auto& clip = std::get<scene_file::Clip>(scene->items[5].what);
    EXPECT_EQ(scene->items[5].where, "items[5]");
    EXPECT_EQ(clip.radii, CornerRadii::all(6));
    ASSERT_EQ(clip.items.size(), 6u);
    EXPECT_EQ(clip.items[1].where, "items[5].items[1]");
    EXPECT_EQ(std::get<scene_file::Text>(clip.items[1].what).x, 42.3);

    const auto& hud = std::get<scene_file::Rect>(scene->items[6].what);
    EXPECT_EQ(hud.style.radii, (CornerRadii{14, 14, 4, 4}));
    EXPECT_EQ(std::get<scene_file::Text>(scene->items[8].what).style.coverage_adjust, 0.2f);
    EXPECT_EQ(scene->items[9].layer, Layer::popup);
    EXPECT_EQ(scene->items[0].layer, Layer::content);
}

TEST_F(SceneParser, JsonSyntaxErrorsNameTheLineAndColumn) {
    expect_error("", "scene file 'scene' is not a JSON object: line 1, column 1: syntax error while parsing value - "
                     "unexpected end of input; expected '[', '{', or a literal");
    expect_error("{\n  \"width\": 10,\n  \"height\": 1O\n}",
                 "scene file 'scene' is not a JSON object: line 3, column 14: syntax error while parsing object - "
                 "invalid literal; last read: '1O'; expected '}'");
    expect_error("[1, 2]", "scene file 'scene' is not a JSON object (it is array)");
    expect_error("\"text\"", "scene file 'scene' is not a JSON object (it is string)");
}

TEST_F(SceneParser, UnknownKeysAreErrorsNotIgnoredDefaults) {
    expect_error(R"({"width": 10, "height": 10, "colour": "ffffff"})",
                 "scene.colour: unknown key for a scene (known: width, height, scale, background, blend, fonts, "
                 "images, items)");
    expect_error(with_item(R"("type": "rect", "x": 0, "y": 0, "w": 1, "h": 1, "colour": "ff0000")"),
                 "items[0].colour: unknown key for a rect (known: type, layer, x, y, w, h, fill, radius, border, "
                 "border_color)");
    expect_error(with_item(R"("type": "text", "font": "sans", "size": 12, "x": 0, "y": 9, "text": "a", "weight": 7)"),
                 "items[0].weight: unknown key for a text (known: type, layer, font, size, x, y, text, color, mode, "
                 "curve, coverage_adjust, kerning, shift_variants, shift_spacing, quality, shift_kernel)");
    expect_error(with_item(R"("type": "blob")"), "items[0].type: must be one of rect, shadow, image, text, clip, not 'blob'");
    expect_error(with_item(R"("x": 0)"), "items[0].type: is required");
    expect_error(with_item(R"("type": "rect", "layer": "top", "x": 0, "y": 0, "w": 1, "h": 1)"),
                 "items[0].layer: must be one of content, overlay, popup, tooltip, not 'top'");
}

TEST_F(SceneParser, BadNumbersAreNamed) {
    const std::string rect = R"("type": "rect", "y": 0, "w": 1, "h": 1, )";
    expect_error(with_item(rect + R"("x": "3")"), "items[0].x: expected a number");
    expect_error(with_item(rect + R"("x": null)"), "items[0].x: expected a number");
    expect_error(with_item(R"("type": "rect", "y": 0, "w": 1, "h": 1)"), "items[0].x: is required");
    expect_error(R"({"width": 10.5, "height": 10})", "scene.width: must be a whole number, not 10.5");
    expect_error(R"({"width": true, "height": 10})", "scene.width: expected a number");
    expect_error(with_item(rect + R"("x": 0, "radius": "big")"),
                 "items[0].radius: expected a number or 4 numbers (top-left, top-right, bottom-right, bottom-left)");
    expect_error(with_item(rect + R"("x": 0, "radius": [1, 2, 3])"),
                 "items[0].radius: expected a number or 4 numbers (top-left, top-right, bottom-right, bottom-left)");
    expect_error(with_item(rect + R"("x": 0, "fill": "red")"),
                 "items[0].fill: colour 'red' is not RRGGBB or RRGGBBAA hex");
    expect_error(with_item(R"("type": "text", "font": "sans", "size": 12, "x": 0, "y": 9, "text": "a", "shift_variants": 2.5)"),
                 "items[0].shift_variants: must be a whole number, not 2.5");
}

// JSON has no NaN or Inf; a number too large for a double is an error of
// the JSON itself, named by its line and column.
TEST_F(SceneParser, InfiniteAndNegativeSizesAreRefused) {
    expect_error("{\"width\": 10, \"height\": 10,\n \"items\": [\n  {\"type\": \"rect\", \"w\": 1e999}]}",
                 "scene file 'scene' is not a JSON object: line 3, column 29: number overflow parsing '1e999'");
    expect_error(R"({"width": -1e999, "height": 10})",
                 "scene file 'scene' is not a JSON object: line 1, column 16: number overflow parsing '-1e999'");
    const std::string at = R"("type": "rect", "x": 0, "y": 0, )";
    expect_error(with_item(at + R"("w": -1, "h": 1)"), "items[0].w: -1 is outside [0, 1048576]");
    expect_error(with_item(at + R"("w": 1, "h": -0.5)"), "items[0].h: -0.5 is outside [0, 1048576]");
    expect_error(with_item(at + R"("w": 1, "h": 1, "radius": -2)"), "items[0].radius: radius -2 is outside [0, 4095]");
    expect_error(with_item(at + R"("w": 1, "h": 1, "border": -1)"), "items[0].border: -1 is outside [0, 1048576]");
    expect_error(with_item(R"("type": "shadow", "x": 0, "y": 0, "w": 1, "h": 1, "blur": -3)"),
                 "items[0].blur: -3 is outside [0, 256]");
    expect_error(with_item(R"("type": "text", "font": "sans", "size": -3, "x": 0, "y": 9, "text": "a")"),
                 "items[0].size: -3 is outside [0.25, 1024]");
    expect_error(R"({"width": 0, "height": 10})", "scene.width: 0 is outside [1, 16384]");
    expect_error(R"({"width": 10, "height": -10})", "scene.height: -10 is outside [1, 16384]");
}

TEST_F(SceneParser, HugeValuesAreRefused) {
    expect_error(with_item(R"("type": "rect", "x": 1e300, "y": 0, "w": 1, "h": 1)"),
                 "items[0].x: 1e+300 is outside [-1048576, 1048576]");
    expect_error(with_item(R"("type": "rect", "x": 0, "y": 0, "w": 2e6, "h": 1)"),
                 "items[0].w: 2000000 is outside [0, 1048576]");
    expect_error(R"({"width": 1e9, "height": 10})", "scene.width: 1000000000 is outside [1, 16384]");
    expect_error(R"({"width": 10, "height": 10, "scale": 100})", "scene.scale: 100 is outside [0.25, 8]");
    expect_error(R"({"width": 16384, "height": 20, "scale": 2})",
                 "scene.scale: makes the image 32768x40 px, more than 16384 a side");
    expect_error(with_item(R"("type": "text", "font": "sans", "size": 1000, "x": 0, "y": 9, "text": "a")",
                           R"("scale": 2, )"),
                 "items[0].size: at scale 2, font size 2000 px is outside the supported range [0.25, 1024] px");
    expect_error(with_item(R"("type": "text", "font": "sans", "size": 12, "x": 0, "y": 9, "text": "a", "shift_variants": 5)"),
                 "items[0].shift_variants: 5 is outside [1, 4]");
    expect_error(with_item(R"("type": "text", "font": "sans", "size": 12, "x": 0, "y": 9, "text": "a", "quality": "best")"),
                 "items[0].quality: must be one of standard, exact, not 'best'");
    expect_error(with_item(R"("type": "text", "font": "sans", "size": 12, "x": 0, "y": 9, "text": "a", "shift_kernel": "sinc")"),
                 "items[0].shift_kernel: must be one of cubic, linear, not 'sinc'");
    expect_error(with_item(R"("type": "text", "font": "sans", "size": 12, "x": 0, "y": 9, "text": "a", "coverage_adjust": 11)"),
                 "items[0].coverage_adjust: 11 is outside [-10, 10]");
    expect_error(with_item(R"("type": "shadow", "x": 0, "y": 0, "w": 1, "h": 1, "blur": 1e6)"),
                 "items[0].blur: 1000000 is outside [0, 256]");
}

TEST_F(SceneParser, MissingFilesAndNamesAreNamed) {
    expect_error(R"({"width": 10, "height": 10, "fonts": {"sans": "nope.ttf"}})",
                 "fonts.sans: font file '" + (dir_ / "nope.ttf").string() + "' does not exist",
                 ErrorCode::file_not_found);
    expect_error(R"({"width": 10, "height": 10, "images": {"icon": "/no/such/icon.png"}})",
                 "images.icon: image file '/no/such/icon.png' does not exist", ErrorCode::file_not_found);
    expect_error(R"({"width": 10, "height": 10, "fonts": {"sans": "."}})",
                 "fonts.sans: font file '" + (dir_ / ".").string() + "' is a directory");
    expect_error(R"({"width": 10, "height": 10, "fonts": {"sans": 3}})", "fonts.sans: expected a file name");
    expect_error(R"({"width": 10, "height": 10, "fonts": ["a.ttf"]})", "fonts: expected an object of name: font file");
    expect_error(with_item(R"("type": "text", "font": "nope", "size": 3, "x": 0, "y": 0, "text": "a")"),
                 "items[0].font: no font named 'nope' in \"fonts\"");
    expect_error(with_item(R"("type": "image", "image": "nope", "x": 0, "y": 0, "w": 1, "h": 1)"),
                 "items[0].image: no image named 'nope' in \"images\"");

    auto missing = parse_scene_file((dir_ / "missing.json").string());
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().code, ErrorCode::file_not_found);
    EXPECT_EQ(missing.error().message, "scene file '" + (dir_ / "missing.json").string() + "' cannot be opened");
    auto directory = parse_scene_file(dir_.string());
    ASSERT_FALSE(directory);
    EXPECT_EQ(directory.error().message, "scene file '" + dir_.string() + "' is a directory");
}

TEST_F(SceneParser, ClipsNestAtMostSixteenDeep) {
    auto nested = [](int depth) {
        std::string items = R"({"type": "rect", "x": 0, "y": 0, "w": 1, "h": 1})";
        for (int i = 0; i < depth; ++i)
            items = R"({"type": "clip", "x": 0, "y": 0, "w": 5, "h": 5, "items": [)" + items + "]}";
        return R"({"width": 10, "height": 10, "items": [)" + items + "]}";
    };
    auto sixteen = parse_scene(nested(16), "");
    ASSERT_TRUE(sixteen) << sixteen.error().message;
    const scene_file::Item* item = &sixteen->items[0];
    for (int i = 0; i < 16; ++i) item = &std::get<scene_file::Clip>(item->what).items[0];
    EXPECT_TRUE(std::holds_alternative<scene_file::Rect>(item->what));
    std::string where = "items[0]";
    for (int i = 0; i < 16; ++i) where += ".items[0]";
    expect_error(nested(17), where + ": clips nest deeper than 16");
    expect_error(nested(2000), where + ": clips nest deeper than 16");  // refused before going deeper
}

// The parser checks values only; a file it accepts is drawn (render_scene)
// or refused there for what only loading can tell, such as a corrupt font.
TEST_F(SceneParser, AFontThatExistsButIsCorruptIsLeftToTheRenderer) {
    const fs::path bad = dir_ / "bad.ttf";
    std::ofstream(bad) << "not a font";
    auto scene = parse_scene(R"({"width": 10, "height": 10, "fonts": {"x": "bad.ttf"}})", dir_.string());
    ASSERT_TRUE(scene) << scene.error().message;
    EXPECT_EQ(scene->fonts.at("x"), bad.string());
}

// Deterministic mutations of the golden scene (its image path made
// absolute, so that mutants get past it) through the fuzz entry point,
// which aborts when an accepted scene breaks an invariant.
TEST_F(SceneParser, MutatedScenesAreParsedOrRefusedThroughTheFuzzEntryPoint) {
    std::string base = read_text(scenes_dir() + "/panels.json");
    const std::string icon = "\"icon.png\"";
    base.replace(base.find(icon), icon.size(), "\"" + scenes_dir() + "/icon.png\"");
    auto feed = [](const std::string& s) {
        return LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
    };
    ASSERT_EQ(feed(base), 0);
    ASSERT_TRUE(parse_scene(base, ""));
    std::mt19937 rng(17);
    const std::string bytes = "{}[]\":,0123456789.-eE+ \ntruefalsnul\\\xff\x80";
    int parsed = 0, items = 0;
    for (int i = 0; i < 3000; ++i) {
        std::string m = base;
        const int edits = 1 + static_cast<int>(rng() % 3);
        for (int e = 0; e < edits; ++e) {
            const std::size_t at = rng() % m.size();
            switch (rng() % 8) {
                case 0: m.resize(at); break;
                case 1: m.erase(at, 1 + rng() % 8); break;
                case 2:
                case 3: m.insert(at, 1, bytes[rng() % bytes.size()]); break;
                default: m[at] = bytes[rng() % bytes.size()]; break;
            }
            if (m.empty()) m = "{";
        }
        ASSERT_EQ(feed(m), 0);
        auto scene = parse_scene(m, "");
        parsed += scene.ok();
        items += !scene && scene.error().message.starts_with("items[");
    }
    std::printf("%d of 3000 mutants parsed, %d refused for an item\n", parsed, items);
    EXPECT_GT(parsed, 100);  // mutants get past the header, into the items
    EXPECT_GT(items, 100);
}

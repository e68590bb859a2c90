// lucid-hud run as a player runs it, headless: the default harbour and a
// real test model with --stats and screenshots, the pause panel by Esc and by
// the gamepad's Start, and bad arguments or a broken scene failing with one
// line that names the problem and writing no screenshot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <lucid/gfx/instance.hpp>
#include <lucid/gfx/png_io.hpp>
#include "support/run_process.hpp"

namespace lucid {
namespace {

namespace fs = std::filesystem;

class HudExe : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) /
               ("lucid_hud_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    test::ProcessResult run(std::vector<std::string> args) {
        args.insert(args.begin(), "--headless");
        return test::run_process(LUCID_HUD_EXE, args, dir_.string());
    }
    std::string path(const char* name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

int stat_value(const std::string& output, const std::string& key) {
    std::smatch m;
    if (!std::regex_search(output, m, std::regex(key + ": ([0-9]+)"))) return -1;
    return std::stoi(m[1]);
}

// Mean of (r + g + b) / 3 over a box.
double mean_level(const ImageRgba8& image, int x0, int y0, int x1, int y1) {
    double sum = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
            sum += (image.pixels[i] + image.pixels[i + 1] + image.pixels[i + 2]) / 3.0;
        }
    }
    return sum / ((x1 - x0) * (y1 - y0));
}

TEST_F(HudExe, HarbourDrawsTheHudInOneCallOverTheSceneAndReportsWhatItLoaded) {
    const auto r = run({"--size", "960x540", "--frames", "4", "--time", "3", "--stats", "--screenshot", "hud.png"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(stat_value(r.output, "hud draw calls"), 1) << r.output;
    EXPECT_GT(stat_value(r.output, "scene draw calls"), 5) << r.output;
    EXPECT_GT(stat_value(r.output, "nameplates"), 3) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(loaded: (\d+) of \1 meshes)"))) << r.output;
    auto image = read_png(path("hud.png"));
    ASSERT_TRUE(image) << image.error().message;
    EXPECT_EQ(image->width, 960);
    EXPECT_EQ(image->height, 540);
}

// A file with a mesh that no node of its scene reaches: --stats counts it
// in the file and not in what was loaded.
TEST_F(HudExe, StatsCountOnlyTheMeshesTheSceneReaches) {
    const float triangles[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1};
    std::ofstream(path("two.bin"), std::ios::binary).write(reinterpret_cast<const char*>(triangles), sizeof triangles);
    std::ofstream(path("two.gltf")) << R"({
      "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"name": "Used", "mesh": 0}, {"name": "Unused", "mesh": 1}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}, {"primitives": [{"attributes": {"POSITION": 1}}]}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 1], "max": [1, 1, 1]}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
      "buffers": [{"byteLength": 72, "uri": "two.bin"}]
    })";
    const auto r = run({"--scene", path("two.gltf"), "--size", "320x180", "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("loaded: 1 of 2 meshes, 0 of 0 textures"), std::string::npos) << r.output;
    EXPECT_EQ(stat_value(r.output, "scene draw calls"), 1) << r.output;
    EXPECT_EQ(stat_value(r.output, "hud draw calls"), 1) << r.output;
}

TEST_F(HudExe, AnimatedFramesUploadOnlyWhatChanged) {
    const auto r = run({"--size", "640x360", "--frames", "30", "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // The counters and anchors move every frame; the rest stays uploaded.
    const int instances = stat_value(r.output, "hud instances");
    const int bytes = stat_value(r.output, "hud bytes uploaded");
    ASSERT_GT(instances, 100) << r.output;
    EXPECT_GT(bytes, 0) << r.output;
    EXPECT_LT(bytes, instances * static_cast<int>(sizeof(Instance))) << r.output;
}

TEST_F(HudExe, EscapeAndTheGamepadStartOpenThePausePanel) {
    std::ofstream(path("pause.script")) << "frame 1 screenshot running.png\n"
                                           "frame 2 key escape\n"
                                           "frame 4 screenshot paused.png\n"
                                           "frame 5 key escape\n"
                                           "frame 7 screenshot resumed.png\n"
                                           "frame 8 gamepad start\n"
                                           "frame 10 screenshot start.png\n";
    const auto r = run({"--size", "800x450", "--script", "pause.script"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto running = read_png(path("running.png")), paused = read_png(path("paused.png"));
    auto resumed = read_png(path("resumed.png")), start = read_png(path("start.png"));
    ASSERT_TRUE(running && paused && resumed && start);
    // The translucent dark panel darkens the centre of the screen; the
    // flight moves the scene a little between frames, so levels, not pixels.
    const auto centre = [](const ImageRgba8& image) { return mean_level(image, 320, 160, 480, 290); };
    EXPECT_LT(centre(*paused), centre(*running) - 25);
    EXPECT_NEAR(centre(*resumed), centre(*running), 12);
    EXPECT_LT(centre(*start), centre(*resumed) - 25);
}

TEST_F(HudExe, ARealTestModelRendersWithItsStats) {
    const std::string engine = std::string(LUCID_ASSIMP_GLTF2_DIR) + "/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    ASSERT_TRUE(fs::exists(engine)) << engine << " is missing: install assimp-testmodels (tools/dev.sh does)";
    const auto r = run({"--scene", engine, "--size", "640x360", "--stats", "--screenshot", "engine.png"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(stat_value(r.output, "hud draw calls"), 1) << r.output;
    EXPECT_GT(stat_value(r.output, "scene draw calls"), 10) << r.output;
    EXPECT_TRUE(fs::exists(path("engine.png")));
}

TEST_F(HudExe, BadArgumentsAndBrokenScenesFailWithOneLineAndNoScreenshot) {
    const std::string broken = std::string(LUCID_ASSIMP_GLTF2_DIR) + "/IndexOutOfRange/IndexOutOfRange.gltf";
    const struct {
        std::vector<std::string> args;
        std::string names;
    } cases[] = {
        {{"--size", "0x10"}, "--size"},
        {{"--frames", "-3"}, "--frames"},
        {{"--time", "nan"}, "--time"},
        {{"--bogus"}, "--bogus"},
        {{"--scene", "no_such_scene.glb"}, "no_such_scene.glb"},
        {{"--scene", broken}, "index"},
    };
    for (const auto& c : cases) {
        std::vector<std::string> args = c.args;
        args.insert(args.end(), {"--screenshot", "never.png"});
        const auto r = run(args);
        EXPECT_NE(r.exit_code, 0) << r.output;
        EXPECT_EQ(r.output.rfind("lucid-hud: ", 0), 0u) << r.output;
        EXPECT_NE(r.output.find(c.names), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(path("never.png"))) << c.names;
    }
}

}  // namespace
}  // namespace lucid

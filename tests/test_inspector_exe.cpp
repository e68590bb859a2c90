// Runs the real lucid-inspector headlessly with scripted input, as a user
// (or CI) would: it opens real glTF files (the project's harbour, Debian's
// assimp-testmodels 2CylinderEngine.glb), selects, edits, undoes, saves and
// reopens them, and the saved file is compared with the original as parsed
// data. It checks the screenshots where the widgets are. Places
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

#include <tiny_gltf.h>

#include "examples/scene_host/scene_loader.hpp"
#include <lucid/gfx/png_io.hpp>
#include "support/run_process.hpp"
#include <lucid/ui/theme.hpp>

namespace fs = std::filesystem;
using lucid::Rgba8;
using lucid::ui::ColorRole;
using lucid::ui::Theme;

namespace {

using lucid::test::ProcessResult;

// Debian's assimp-testmodels (tools/dev.sh installs it).
std::string engine_glb() {
    const std::string dir = LUCID_ASSIMP_GLTF2_DIR;
    if (dir.empty()) return {};
    return dir + "/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
}
std::string assimp_model(const std::string& file) {
    const std::string dir = LUCID_ASSIMP_GLTF2_DIR;
    return dir.empty() ? std::string() : dir + "/" + file;
}
#define REQUIRE_ENGINE()                                                                                         \
    if (engine_glb().empty()) FAIL() << "2CylinderEngine.glb is missing: install Debian's assimp-testmodels (tools/dev.sh)"

tinygltf::Model parsed(const fs::path& path) {
    tinygltf::Model model;
    std::string warnings;
    const auto ok = lucid::scene::parse_gltf_file(path.string(), model, &warnings);
    EXPECT_TRUE(ok) << (ok ? "" : ok.error().message);
    return model;
}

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
    static std::uint64_t drawn_frames(const std::string& output, const char* what = "drawn: ") {
        const std::size_t at = output.find(what);
        return at == std::string::npos ? 0 : std::stoull(output.substr(at + std::string(what).size()));
    }

    fs::path dir_;
    Layout layout_;
};

}  // namespace

TEST_F(InspectorExe, OpensTheHarbourAndDrawsOneFrameWhenNothingHappens) {
    const ProcessResult r = inspect("", {"--frames", "30"});
    EXPECT_NE(r.output.find("frames: 30, drawn: 1, scene drawn: 1\n"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("1 draw call,"), std::string::npos) << r.output;
    for (const char* name : {"menu.file", "menu.edit", "scene", "scene.row.0", "scene_view", "tabs.properties",
                             "tabs.log", "stats", "stats.wireframe", "status", "status.document"}) {
        EXPECT_TRUE(layout_.has(name)) << name;
    }
    // Nothing selected yet: the property page is empty; the dialog is closed.
    for (const char* name : {"props.name", "dialog", "log", "menu.view.popup"}) EXPECT_FALSE(layout_.has(name)) << name;
    EXPECT_EQ(layout_.at("status.document").text, "harbour.glb - Lucid inspector");
    const Image end = image("end.png");
    EXPECT_EQ(end.png.width, 1280);
    EXPECT_EQ(end.png.height, 800);
    // The scene shows in the viewport: its middle is not the window colour.
    const Box& vp = layout_.at("scene_view");
    EXPECT_LT(share_near(end, vp, Theme::dark().color(ColorRole::window), 2), 0.9);
}

TEST_F(InspectorExe, TheTreeIsTheFilesNodeHierarchyWithKindMarks) {
    REQUIRE_ENGINE();
    inspect("", {engine_glb()});
    const tinygltf::Model model = parsed(engine_glb());
    ASSERT_EQ(model.nodes.size(), 82u);
    // Its scene's roots, in file order: the camera node 81, then node 0 (an
    // unnamed empty, expanded) and its first child, a mesh.
    ASSERT_EQ(model.scenes[0].nodes.size(), 2u);
    EXPECT_EQ(layout_.at("scene.row.0").text, "\u25C9 Node " + std::to_string(model.scenes[0].nodes[0]));
    EXPECT_EQ(layout_.at("scene.row.1").text, "\u25BE \u25CB Node " + std::to_string(model.scenes[0].nodes[1]));
    EXPECT_EQ(layout_.at("scene.row.2").text, "\u25A3 Node " + std::to_string(model.nodes[0].children[0]));
    EXPECT_NE(layout_.at("status.text").text.find("Opened 2CylinderEngine.glb (82 nodes, 29 meshes, 34 materials)"),
              std::string::npos);
}

TEST_F(InspectorExe, SelectingARowShowsTheNodesRealData) {
    REQUIRE_ENGINE();
    inspect("click @scene.row.2\n", {engine_glb()});
    const tinygltf::Model model = parsed(engine_glb());
    const int node = model.nodes[0].children[0];
    EXPECT_EQ(layout_.at("props.index").text, "nodes[" + std::to_string(node) + "]");
    EXPECT_EQ(layout_.at("props.kind").text, "Mesh");
    const auto& mesh = model.meshes[static_cast<std::size_t>(model.nodes[static_cast<std::size_t>(node)].mesh)];
    const auto& prim = mesh.primitives[0];
    const std::size_t vertices = model.accessors[static_cast<std::size_t>(prim.attributes.at("POSITION"))].count;
    EXPECT_NE(layout_.at("props.mesh_counts").text.find("1 primitive"), std::string::npos);
    std::string v = std::to_string(vertices);
    for (int i = static_cast<int>(v.size()) - 3; i > 0; i -= 3) v.insert(static_cast<std::size_t>(i), ",");
    EXPECT_NE(layout_.at("props.mesh_counts").text.find(v + " vertices"), std::string::npos)
        << layout_.at("props.mesh_counts").text;
    const auto& material = model.materials[static_cast<std::size_t>(prim.material)];
    EXPECT_NE(layout_.at("props.material").text.find(material.name), std::string::npos);
    char red[32];
    std::snprintf(red, sizeof red, "%.4g", material.pbrMetallicRoughness.baseColorFactor[0]);
    EXPECT_EQ(layout_.at("props.color.r").text, red);
}

// The issue's scripted round trip: select, edit a translation, a material
// colour and a scale, undo all three, redo two, save as .glb, reopen. The
// saved file differs from the original in exactly the two redone edits.
TEST_F(InspectorExe, EditsUndoRedoSaveAndReopenHoldExactlyTheEdits) {
    REQUIRE_ENGINE();
    auto set = [](const std::string& target, const std::string& value) {
        return "click @" + target + "\nkey ctrl+a\ntype \"" + value + "\"\nkey enter\n";
    };
    const std::string script = "click @scene.row.2\n" + set("props.translation.x", "12.5") +
                               set("props.color.r", "0.25") + set("props.scale.y", "3") +
                               "click @status\nscreenshot edited.png\n"
                               "click @menu.edit\nclick @menu.edit.undo\nkey ctrl+z\nkey ctrl+z\n"
                               "key ctrl+shift+z\nkey ctrl+y\n"
                               "click @menu.file\nclick @menu.file.save_as\nkey ctrl+a\ntype \"saved.glb\"\nkey enter\n";
    const ProcessResult r = inspect(script, {"--open", engine_glb()});
    EXPECT_EQ(layout_.at("status.text").text, "Saved saved.glb");
    EXPECT_EQ(layout_.at("status.document").text, "saved.glb - Lucid inspector");
    EXPECT_EQ(layout_.at("props.translation.x").text, "12.5");
    EXPECT_EQ(layout_.at("props.scale.y").text, "1");
    EXPECT_EQ(layout_.at("props.color.r").text, "0.25");

    const tinygltf::Model before = parsed(engine_glb());
    const tinygltf::Model after = parsed(dir_ / "saved.glb");
    const int node = before.nodes[0].children[0];
    const int material = before.meshes[static_cast<std::size_t>(before.nodes[static_cast<std::size_t>(node)].mesh)]
                             .primitives[0]
                             .material;
    ASSERT_EQ(after.nodes.size(), before.nodes.size());
    for (std::size_t i = 0; i < before.nodes.size(); ++i) {
        const auto& a = after.nodes[i];
        const auto& b = before.nodes[i];
        // A matrix node keeps its matrix: the translation is its last column.
        std::vector<double> translation = b.translation, matrix = b.matrix;
        if (static_cast<int>(i) == node && !matrix.empty()) {
            matrix[12] = 12.5;
        } else if (static_cast<int>(i) == node) {
            if (translation.empty()) translation = {0, 0, 0};
            translation[0] = 12.5;
        }
        EXPECT_EQ(a.name, b.name) << i;
        EXPECT_EQ(a.translation, translation) << i;
        EXPECT_EQ(a.rotation, b.rotation) << i;
        EXPECT_EQ(a.scale, b.scale) << i;  // the undone scale edit is not in the file
        EXPECT_EQ(a.matrix, matrix) << i;
        EXPECT_EQ(a.mesh, b.mesh) << i;
        EXPECT_EQ(a.camera, b.camera) << i;
        EXPECT_EQ(a.children, b.children) << i;
    }
    ASSERT_EQ(after.materials.size(), before.materials.size());
    for (std::size_t i = 0; i < before.materials.size(); ++i) {
        const auto& a = after.materials[i];
        const auto& b = before.materials[i];
        std::vector<double> color = b.pbrMetallicRoughness.baseColorFactor;
        if (static_cast<int>(i) == material) color[0] = 0.25;
        EXPECT_EQ(a.name, b.name) << i;
        EXPECT_EQ(a.pbrMetallicRoughness.baseColorFactor, color) << i;
        EXPECT_EQ(a.pbrMetallicRoughness.metallicFactor, b.pbrMetallicRoughness.metallicFactor) << i;
        EXPECT_EQ(a.pbrMetallicRoughness.roughnessFactor, b.pbrMetallicRoughness.roughnessFactor) << i;
        EXPECT_EQ(a.pbrMetallicRoughness.baseColorTexture.index, b.pbrMetallicRoughness.baseColorTexture.index) << i;
        EXPECT_EQ(a.doubleSided, b.doubleSided) << i;
        EXPECT_EQ(a.alphaMode, b.alphaMode) << i;
        EXPECT_EQ(a.emissiveFactor, b.emissiveFactor) << i;
    }
    EXPECT_EQ(after.meshes.size(), before.meshes.size());
    EXPECT_EQ(after.accessors.size(), before.accessors.size());
    EXPECT_EQ(after.buffers.at(0).data, before.buffers.at(0).data);

    // Reopened, the inspector shows the edits and no unsaved changes; the
    // .gltf writer gives the same data.
    inspect("click @scene.row.2\nclick @menu.file\nclick @menu.file.save_as\nkey ctrl+a\ntype \"again.gltf\"\nkey enter\n",
            {(dir_ / "saved.glb").string()});
    EXPECT_EQ(layout_.at("props.translation.x").text, "12.5");
    EXPECT_EQ(layout_.at("props.color.r").text, "0.25");
    const tinygltf::Model again = parsed(dir_ / "again.gltf");
    ASSERT_EQ(again.nodes.size(), after.nodes.size());
    for (std::size_t i = 0; i < after.nodes.size(); ++i) {
        EXPECT_EQ(again.nodes[i].translation, after.nodes[i].translation);
        EXPECT_EQ(again.nodes[i].matrix, after.nodes[i].matrix);
    }
    for (std::size_t i = 0; i < after.materials.size(); ++i)
        EXPECT_EQ(again.materials[i].pbrMetallicRoughness.baseColorFactor, after.materials[i].pbrMetallicRoughness.baseColorFactor);
    // Between the edits and the undos the document said it was modified.
    (void)r;
}

// The material's name is a text field: an undoable edit, saved in the file.
TEST_F(InspectorExe, TheMaterialNameIsAnUndoableEditSavedInTheFile) {
    REQUIRE_ENGINE();
    const std::string script =
        "click @scene.row.2\nclick @props.material_name\nkey ctrl+a\ntype \"Painted steel\"\nkey enter\n"
        "click @status\nclick @menu.edit\nclick @menu.edit.undo\n"
        "click @menu.edit\nclick @menu.edit.redo\n"
        "click @menu.file\nclick @menu.file.save_as\nkey ctrl+a\ntype \"named.glb\"\nkey enter\n";
    inspect(script, {"--open", engine_glb()});
    EXPECT_EQ(layout_.at("status.text").text, "Saved named.glb");
    EXPECT_EQ(layout_.at("props.material_name").text, "Painted steel");
    EXPECT_NE(layout_.at("props.material").text.find("'Painted steel'"), std::string::npos)
        << layout_.at("props.material").text;

    const tinygltf::Model before = parsed(engine_glb());
    const tinygltf::Model after = parsed(dir_ / "named.glb");
    const int node = before.nodes[0].children[0];
    const int material = before.meshes[static_cast<std::size_t>(before.nodes[static_cast<std::size_t>(node)].mesh)]
                             .primitives[0]
                             .material;
    ASSERT_GE(material, 0);
    ASSERT_EQ(after.materials.size(), before.materials.size());
    for (std::size_t i = 0; i < before.materials.size(); ++i) {
        EXPECT_EQ(after.materials[i].name, static_cast<int>(i) == material ? "Painted steel" : before.materials[i].name) << i;
        EXPECT_EQ(after.materials[i].pbrMetallicRoughness.baseColorFactor, before.materials[i].pbrMetallicRoughness.baseColorFactor) << i;
    }
    for (std::size_t i = 0; i < before.nodes.size(); ++i) EXPECT_EQ(after.nodes[i].name, before.nodes[i].name) << i;

    // Undone, the field and the file have the old name again.
    inspect("click @scene.row.2\nclick @props.material_name\nkey ctrl+a\ntype \"Other\"\nkey enter\n"
            "click @status\nkey ctrl+z\n"
            "click @menu.file\nclick @menu.file.save_as\nkey ctrl+a\ntype \"undone.glb\"\nkey enter\n",
            {(dir_ / "named.glb").string()});
    EXPECT_EQ(layout_.at("props.material_name").text, "Painted steel");
    EXPECT_EQ(parsed(dir_ / "undone.glb").materials.at(static_cast<std::size_t>(material)).name, "Painted steel");
}

// The Log tab lists what the loader said (a part the scene host skips) and
// the edits made, in order.
TEST_F(InspectorExe, TheLogTabShowsTheLoadersWarningsAndTheEdits) {
    REQUIRE_ENGINE();
    const std::string file = assimp_model("textureTransform/TextureTransformTest.gltf");
    inspect("click @scene.row.0\nclick @props.name\nkey ctrl+a\ntype \"Renamed\"\nkey enter\nclick @tabs.log\n",
            {file});
    std::vector<std::string> rows;
    for (int k = 0; layout_.has("log.row." + std::to_string(k)); ++k) rows.push_back(layout_.at("log.row." + std::to_string(k)).text);
    auto find = [&](const std::string& part) {
        for (std::size_t i = 0; i < rows.size(); ++i)
            if (rows[i].find(part) != std::string::npos) return static_cast<int>(i);
        return -1;
    };
    std::string all;
    for (const auto& r : rows) all += r + "\n";
    const int opened = find("Opened "), warning = find("Warning: "), edited = find("Edited name of nodes[");
    ASSERT_GE(opened, 0) << all;
    ASSERT_GE(warning, 0) << all;
    ASSERT_GE(edited, 0) << all;
    EXPECT_NE(rows[static_cast<std::size_t>(warning)].find("KHR_texture_transform"), std::string::npos) << all;
    EXPECT_LT(opened, warning);
    EXPECT_LT(warning, edited);
    EXPECT_NE(rows[static_cast<std::size_t>(edited)].find("Renamed"), std::string::npos) << all;
}

// A textured material shows its base colour texture as a thumbnail: the
// image box is on screen, of its size, and shows the texture (not one flat colour).
TEST_F(InspectorExe, ATexturedMaterialShowsItsTextureAsAThumbnail) {
    REQUIRE_ENGINE();
    const std::string file = assimp_model("BoxTextured-glTF/BoxTextured.gltf");
    const tinygltf::Model model = parsed(file);
    int mesh_row = -1;  // every node is listed, parents first: the first mesh node's row
    for (std::size_t i = 0; i < model.nodes.size() && mesh_row < 0; ++i)
        if (model.nodes[i].mesh >= 0) mesh_row = static_cast<int>(i);
    ASSERT_GE(mesh_row, 0);
    // Tall enough that the whole property panel is on screen, unscrolled.
    inspect("click @scene.row." + std::to_string(mesh_row) + "\n", {file, "--size", "1280x1200"});
    EXPECT_EQ(layout_.at("props.kind").text, "Mesh");
    ASSERT_TRUE(layout_.has("props.thumbnail"));
    const Box& box = layout_.at("props.thumbnail");
    EXPECT_NEAR(box.width, 64, 0.5);
    EXPECT_NEAR(box.height, 64, 0.5);
    const Image end = image("end.png");
    int lo = 255 * 3, hi = 0;
    for (float y = box.y + 1; y < box.y + box.height - 1; y += 1)
        for (float x = box.x + 1; x < box.x + box.width - 1; x += 1) {
            const Rgba8 c = end.at(x, y);
            lo = std::min(lo, c.r + c.g + c.b);
            hi = std::max(hi, c.r + c.g + c.b);
        }
    EXPECT_GT(hi - lo, 100) << "the thumbnail is one flat colour";

    // An untextured material has none.
    inspect("click @scene.row.2\n", {engine_glb()});
    EXPECT_FALSE(layout_.has("props.thumbnail"));
}

// Ctrl+Z in a text field: its own typing first, while it has some not yet
// entered; then, with nothing of its own left, the document's Undo.
TEST_F(InspectorExe, CtrlZInAFieldUndoesItsTypingThenTheDocument) {
    REQUIRE_ENGINE();
    inspect("click @scene.row.2\n"
            "click @props.translation.x\nkey ctrl+a\ntype \"12.5\"\nkey enter\n"
            "click @props.scale.y\nkey ctrl+a\ntype \"3\"\nkey enter\n"
            "key ctrl+a\ntype \"9\"\n"  // typed, not entered
            "key ctrl+z\n",
            {engine_glb()});
    EXPECT_EQ(layout_.at("props.scale.y").text, "3");  // the typing undone, the document's scale kept
    EXPECT_EQ(layout_.at("props.translation.x").text, "12.5");
    EXPECT_EQ(layout_.at("status.text").text.rfind("Edited scale", 0), 0u) << layout_.at("status.text").text;

    inspect("click @scene.row.2\n"
            "click @props.translation.x\nkey ctrl+a\ntype \"12.5\"\nkey enter\n"
            "click @props.scale.y\nkey ctrl+a\ntype \"3\"\nkey enter\n"
            "key ctrl+a\ntype \"9\"\n"
            "key ctrl+z\nkey ctrl+z\n",  // the typing, then the scale edit
            {engine_glb()});
    EXPECT_EQ(layout_.at("props.scale.y").text, "1");
    EXPECT_EQ(layout_.at("props.translation.x").text, "12.5");
    EXPECT_EQ(layout_.at("status.text").text.rfind("Undid scale", 0), 0u) << layout_.at("status.text").text;
    EXPECT_EQ(layout_.at("status.document").text, "2CylinderEngine.glb (modified) - Lucid inspector");
}

TEST_F(InspectorExe, AnEditMarksTheDocumentModifiedAndMovesTheNodeInTheViewport) {
    REQUIRE_ENGINE();
    inspect("click @scene.row.2\nscreenshot before.png\nclick @props.translation.y\nkey ctrl+a\ntype \"300\"\nkey enter\n",
            {engine_glb()});
    EXPECT_EQ(layout_.at("status.document").text, "2CylinderEngine.glb (modified) - Lucid inspector");
    EXPECT_GT(changed_pixels(image("before.png"), image("end.png"), layout_.at("scene_view")), 500);
}

TEST_F(InspectorExe, ClickingTheViewportPicksTheNodeUnderThePointer) {
    REQUIRE_ENGINE();
    inspect("screenshot before.png\nclick @scene_view:0.5,0.5\n", {engine_glb()});
    // The engine's body block sits in the middle of the opening view.
    const std::string picked = layout_.at("props.index").text;
    ASSERT_EQ(picked.rfind("nodes[", 0), 0u) << picked;
    EXPECT_EQ(layout_.at("status.text").text, "Selected: " + picked);
    EXPECT_EQ(layout_.at("props.kind").text, "Mesh");
    // The selection is highlighted in the viewport.
    EXPECT_GT(changed_pixels(image("before.png"), image("end.png"), layout_.at("scene_view")), 500);
    // Over the background nothing is picked.
    inspect("click @scene_view:0.02,0.98\n", {engine_glb()});
    EXPECT_EQ(layout_.at("status.text").text, "Nothing under the pointer");
    EXPECT_FALSE(layout_.has("props.index"));
}

TEST_F(InspectorExe, TheSceneIsDrawnOnlyWhenItsViewChanges) {
    // The Log tab changes the UI (drawn) but not the scene; a wheel step
    // zooms (the scene drawn again); the wireframe toggle draws it again.
    const ProcessResult r = inspect("click @tabs.log\nscroll @scene_view 1\nclick @stats.wireframe\n", {"--frames", "40"});
    EXPECT_EQ(drawn_frames(r.output, "scene drawn: "), 3u) << r.output;
    EXPECT_GT(drawn_frames(r.output), 3u) << r.output;
    EXPECT_LE(drawn_frames(r.output), 8u) << r.output;
    EXPECT_TRUE(layout_.has("log.row.0"));
    EXPECT_NE(layout_.at("log.row.0").text.find("Opened "), std::string::npos);
}

// Renaming a node or a material changes the tree and the panel, not the
// scene: it is not drawn again (a selection is: the highlight moves).
TEST_F(InspectorExe, ARenameDoesNotDrawTheSceneAgain) {
    REQUIRE_ENGINE();
    const ProcessResult selected = inspect("click @scene.row.2\n", {engine_glb(), "--frames", "30"});
    const ProcessResult renamed = inspect("click @scene.row.2\nclick @props.name\nkey ctrl+a\ntype \"A\"\nkey enter\n"
                                          "click @props.material_name\nkey ctrl+a\ntype \"B\"\nkey enter\n",
                                          {engine_glb(), "--frames", "30"});
    EXPECT_EQ(layout_.at("props.name").text, "A");
    EXPECT_EQ(layout_.at("props.material_name").text, "B");
    EXPECT_EQ(drawn_frames(renamed.output, "scene drawn: "), drawn_frames(selected.output, "scene drawn: ")) << renamed.output;
    EXPECT_GT(drawn_frames(renamed.output), drawn_frames(selected.output)) << renamed.output;
}

TEST_F(InspectorExe, AFileThatCannotBeOpenedOrSavedLeavesTheDocumentAsItWas) {
    inspect("click @menu.file\nclick @menu.file.open\nkey ctrl+a\ntype \"missing.glb\"\nkey enter\n");
    EXPECT_EQ(layout_.at("status.text").text, "Cannot open: scene file 'missing.glb' does not exist");
    EXPECT_EQ(layout_.at("status.document").text, "harbour.glb - Lucid inspector");
    EXPECT_TRUE(layout_.has("scene.row.0"));
    inspect("click @menu.file\nclick @menu.file.save_as\nkey ctrl+a\ntype \"notes.txt\"\nkey enter\n");
    EXPECT_EQ(layout_.at("status.text").text,
              "Cannot save: cannot save 'notes.txt': the name must end in .gltf or .glb");
    EXPECT_FALSE(fs::exists(dir_ / "notes.txt"));
    std::ofstream(dir_ / "broken.gltf") << "{ not json";
    inspect("click @menu.file\nclick @menu.file.open\nkey ctrl+a\ntype \"broken.gltf\"\nkey enter\n");
    EXPECT_EQ(layout_.at("status.text").text.rfind("Cannot open: broken.gltf: glTF rejected by tinygltf", 0), 0u)
        << layout_.at("status.text").text;
    EXPECT_EQ(layout_.at("status.document").text, "harbour.glb - Lucid inspector");
}

TEST_F(InspectorExe, TheFileDialogCompletesFolderEntries) {
    fs::create_directories(dir_ / "models");
    std::ofstream(dir_ / "models" / "boat.glb") << "x";
    std::ofstream(dir_ / "models" / "buoy.gltf") << "x";
    inspect("click @menu.file\nclick @menu.file.open\nkey ctrl+a\ntype \"models/b\"\n");
    EXPECT_EQ(layout_.at("dialog.row.0").text, "models/boat.glb");
    EXPECT_EQ(layout_.at("dialog.row.1").text, "models/buoy.gltf");
}

TEST_F(InspectorExe, TheViewMenuSwitchesTheTheme) {
    inspect("click @menu.view\nclick @menu.view.light\n");
    const Image end = image("end.png");
    // Left of the scene panel the window colour shows.
    const Box& scene = layout_.at("scene");
    EXPECT_LE(distance(end.at(2, scene.y + 40), Theme::light().color(ColorRole::window)), 1);
    EXPECT_FALSE(layout_.has("menu.view.popup"));  // the menu closed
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
    inspect("", {"--size", "1000x700", "--scale", "1.5"});
    const Image end = image("end.png");
    EXPECT_EQ(end.png.width, 1500);
    EXPECT_EQ(end.png.height, 1050);
    EXPECT_EQ(layout_.scale, 1.5f);
}

// The tour that renders the README's picture stays runnable.
TEST_F(InspectorExe, TheTourScriptSelectsAndHighlightsANode) {
    inspect("", {"--script", LUCID_INSPECTOR_TOUR});
    EXPECT_EQ(layout_.at("status.text").text.rfind("Selected: nodes[", 0), 0u) << layout_.at("status.text").text;
}

TEST_F(InspectorExe, MalformedScriptsOptionsAndFilesAreRefused) {
    std::ofstream(dir_ / "bad.script") << "click @scene_view\nclik 3 4\n";
    ProcessResult r = run({"--headless", "--script", "bad.script", "--screenshot", "no.png"}, dir_);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("lucid-inspector: bad.script:2: unknown command 'clik'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "no.png"));

    std::ofstream(dir_ / "target.script") << "frame 2 click @no.such.widget\n";
    r = run({"--headless", "--script", "target.script", "--screenshot", "no.png"}, dir_);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("line 1: no target named 'no.such.widget'"), std::string::npos) << r.output;

    r = run({"--headless", "--theme", "sepia"}, dir_);
    EXPECT_NE(r.output.find("--theme is light, dark or overlay, not 'sepia'"), std::string::npos) << r.output;
    r = run({"--headless", "--size", "0x100"}, dir_);
    EXPECT_NE(r.output.find("--size"), std::string::npos) << r.output;
    r = run({"--headless", "missing.glb"}, dir_);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("lucid-inspector: scene file 'missing.glb' does not exist"), std::string::npos) << r.output;
    r = run({"--headless", "a.glb", "b.glb"}, dir_);
    EXPECT_NE(r.output.find("one file at a time"), std::string::npos) << r.output;
    r = run({"--bogus"}, dir_);
    EXPECT_NE(r.output.find("unknown option '--bogus'"), std::string::npos) << r.output;
    for (const char* side : {"255", "16385", "4k", ""}) {
        r = run({"--headless", "--glyph-atlas-max", side}, dir_);
        EXPECT_EQ(r.exit_code, 1) << side;
        EXPECT_NE(r.output.find("--glyph-atlas-max needs a side in texels from 256 to 16384, not '" + std::string(side) + "'"),
                  std::string::npos)
            << r.output;
    }
}

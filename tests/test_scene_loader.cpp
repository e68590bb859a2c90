// The glTF scene loader (examples/scene_host) on every glTF 2.0 file of
// Debian's assimp-testmodels, on the generated harbour, on scenes built here
// with tinygltf's writer, and on a few hundred mutated files.
#include "examples/scene_host/scene_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "examples/scene_host/image_decode.hpp"
#include "examples/scene_host/node_walk.hpp"
#include "examples/scene_host/orbit_camera.hpp"
#include "tools/make_harbour/gltf_builder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

using namespace lucid;
using namespace lucid::scene;

namespace {

std::string model_path(const std::string& relative) {
    return std::string(LUCID_ASSIMP_GLTF2_DIR) + "/" + relative;
}

// The assimp models are test data that tools/dev.sh installs: their absence
// is a failure, never a skip.
void require_models() {
    ASSERT_FALSE(std::string(LUCID_ASSIMP_GLTF2_DIR).empty())
        << "the glTF 2.0 test models were not found at configure time: install them with "
           "'apt-get install assimp-testmodels' (bash tools/dev.sh deps) and re-run cmake";
}

struct Expected {
    const char* file;
    std::size_t draw_items;
    int textures_loaded;
    const char* warning;  // a part the one warning line must contain; "" means no warning at all
};

// Counts read from the files themselves (node and texture lists).
const Expected valid_files[] = {
    {"2CylinderEngine-glTF-Binary/2CylinderEngine.glb", 115, 0, ""},
    {"BoxTexcoords-glTF/boxTexcoords.gltf", 1, 1, ""},
    {"BoxTextured-glTF/BoxTextured.gltf", 1, 1, ""},
    {"BoxTextured-glTF-Binary/BoxTextured.glb", 1, 1, ""},
    {"BoxTextured-glTF-Embedded/BoxTextured.gltf", 1, 1, ""},
    {"BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf", 1, 1, "KHR_materials_pbrSpecularGlossiness"},
    // Its material is a KHR_techniques_webgl technique: the texture is not reached through baseColorTexture.
    {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", 1, 0, "KHR_technique_webgl"},
    {"cameras/Cameras.gltf", 1, 0, ""},
    {"ClearCoat-glTF/ClearCoatTest.gltf", 27, 1, "KHR_materials_clearcoat"},
    {"glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf", 1, 0, "morph targets"},
    {"simple_skin/simple_skin.gltf", 1, 0, "skins"},
    {"textureTransform/TextureTransformTest.gltf", 12, 5, "KHR_texture_transform"},
    {"issue_3269/texcoord_crash.gltf", 5, 1, ""},
    // Invalid normals (zero length) are replaced by flat ones, and said so.
    {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb", 1, 0, "invalid normals"},
    // Wrong JSON types that tinygltf reads as "absent": the file is still usable.
    {"wrongTypes/badString.gltf", 1, 1, ""},
    {"wrongTypes/badNumber.gltf", 1, 1, ""},
    {"wrongTypes/badExtension.gltf", 1, 1, "KHR_texture_transform"},
    {"wrongTypes/badObject.gltf", 1, 0, ""},  // pbrMetallicRoughness is an array: default material
    {"wrongTypes/badUint.gltf", 1, 0, ""},    // baseColorTexture index -1: no texture
};

struct Broken {
    const char* file;
    ErrorCode code;
    const char* message_part;
};

const Broken broken_files[] = {
    {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", ErrorCode::invalid_argument,
     "meshes[0].primitives[0].attributes.POSITION: vertex 0 is not finite"},
    {"IndexOutOfRange/IndexOutOfRange.gltf", ErrorCode::invalid_argument,
     "meshes[0].primitives[0].indices: index 255 is beyond the 24 vertices of POSITION"},
    {"IndexOutOfRange/AllIndicesOutOfRange.gltf", ErrorCode::invalid_argument,
     "meshes[0].primitives[0].indices: index 65535 is beyond the 24 vertices of POSITION"},
    {"IncorrectVertexArrays/Cube.gltf", ErrorCode::invalid_argument,
     "meshes[1].primitives[0]: 35 vertices drawn as TRIANGLES, not a multiple of 3"},
    {"RecursiveNodes/RecursiveNodes.gltf", ErrorCode::invalid_argument,
     "nodes[0] is its own ancestor (reached again from nodes[1]): the node hierarchy has a cycle"},
    {"MissingBin/BoxTextured.gltf", ErrorCode::invalid_argument, "File not found : BoxTextured0.bin"},
    // The wrong-typed "scene" is ignored by tinygltf; its buffer is missing too, and that is what fails.
    {"SchemaFailures/sceneWrongType.gltf", ErrorCode::invalid_argument, "File not found : BoxTextured0.bin"},
    {"TestNoRootNode/NoScene.gltf", ErrorCode::invalid_argument,
     "scene 0 (the file's default) does not exist (the file has 0 scenes)"},
    {"wrongTypes/badArray.gltf", ErrorCode::invalid_argument,
     "meshes[0] ('Mesh') has no primitives"},
    {"draco/2CylinderEngine.gltf", ErrorCode::invalid_argument, "KHR_draco_mesh_compression"},
};

std::vector<std::uint8_t> read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::uint8_t> to_glb(const tinygltf::Model& model) {
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    EXPECT_TRUE(writer.WriteGltfSceneToStream(&model, out, false, true));
    const std::string s = out.str();
    return {s.begin(), s.end()};
}

Result<SceneDescription> load_model(tinygltf::Model model) {
    // tinygltf refuses a .glb whose BIN chunk is empty: give node-only models a few bytes.
    if (model.buffers[0].data.empty()) model.buffers[0].data.assign(4, 0);
    const auto bytes = to_glb(model);
    return load_scene_memory(bytes.data(), bytes.size(), "");
}

}  // namespace

TEST(SceneLoader, EveryValidAssimpModelLoadsWithItsDrawItemsTexturesAndWarning) {
    require_models();
    for (const auto& e : valid_files) {
        SCOPED_TRACE(e.file);
        auto scene = load_scene_file(model_path(e.file));
        ASSERT_TRUE(scene) << scene.error().message;
        EXPECT_EQ(scene->draw_items.size(), e.draw_items);
        EXPECT_EQ(scene->stats.textures_loaded, e.textures_loaded);
        if (std::string(e.warning).empty())
            EXPECT_EQ(scene->warning, "");
        else
            EXPECT_NE(scene->warning.find(e.warning), std::string::npos) << scene->warning;
        EXPECT_EQ(scene->warning.find('\n'), std::string::npos) << "the warning is one line";
        EXPECT_FALSE(scene->bounds.empty);
        for (const auto& item : scene->draw_items) {
            const auto& p = scene->primitives.at(static_cast<std::size_t>(item.primitive));
            EXPECT_EQ(p.normals.size(), p.positions.size());
            EXPECT_EQ(p.indices.size() % 3, 0u);
            for (std::uint32_t i : p.indices) ASSERT_LT(i, p.positions.size());
        }
    }
}

TEST(SceneLoader, EveryBrokenAssimpModelFailsWithOneLineNamingThePart) {
    require_models();
    for (const auto& b : broken_files) {
        SCOPED_TRACE(b.file);
        auto scene = load_scene_file(model_path(b.file));
        ASSERT_FALSE(scene) << "loaded, but should fail";
        EXPECT_EQ(scene.error().code, b.code);
        EXPECT_NE(scene.error().message.find(b.message_part), std::string::npos) << scene.error().message;
        EXPECT_EQ(scene.error().message.find('\n'), std::string::npos) << scene.error().message;
    }
}

TEST(SceneLoader, EveryGltf2FileOfThePackageHasAnExpectedOutcome) {
    require_models();
    std::size_t listed = std::size(valid_files) + std::size(broken_files) + 16 + 1;  // + Mesh_PrimitiveMode_00..15, SceneWithoutNodes
    std::size_t found = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(LUCID_ASSIMP_GLTF2_DIR)) {
        const auto ext = entry.path().extension();
        if (ext == ".gltf" || ext == ".glb") ++found;
    }
    EXPECT_EQ(found, listed) << "a glTF file of the package has no expectation in this test";
}

TEST(SceneLoader, PrimitiveModesTrianglesStripsAndFansDrawAndPointsAndLinesAreNamedAndSkipped) {
    require_models();
    // glTF-Asset-Generator order: 0-6 without indices, 7-15 with.
    const char* modes[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", nullptr, nullptr, nullptr, "POINTS",
                           "LINES",  "LINE_LOOP", "LINE_STRIP", nullptr, nullptr, nullptr, nullptr, nullptr};
    for (int i = 0; i < 16; ++i) {
        char name[96];
        std::snprintf(name, sizeof name, "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_%02d.gltf", i);
        SCOPED_TRACE(name);
        auto scene = load_scene_file(model_path(name));
        ASSERT_TRUE(scene) << scene.error().message;
        if (modes[i]) {
            EXPECT_TRUE(scene->draw_items.empty());
            EXPECT_EQ(scene->stats.primitives_skipped, 1);
            EXPECT_EQ(scene->warning, std::string("skipped what the scene host does not model: primitive mode ") + modes[i]);
        } else {
            ASSERT_EQ(scene->draw_items.size(), 1u);
            // Each file draws the same unit square: 2 triangles, whatever the mode.
            EXPECT_EQ(scene->primitives[0].indices.size(), 6u);
            EXPECT_EQ(scene->bounds.min, glm::dvec3(-0.5, -0.5, 0.0));
            EXPECT_EQ(scene->bounds.max, glm::dvec3(0.5, 0.5, 0.0));
            EXPECT_EQ(scene->warning, "");
        }
    }
}

// Found by fuzz_scene_loader: tinygltf handed the host an image's
// bufferView bytes without checking the view against its buffer, and the
// host copied them (a heap overflow under ASan). Its input, rewritten as a
// four-line file of our own, is kept with the fuzz target's regressions.
TEST(SceneLoader, AnImageWhoseBufferViewPassesItsBufferIsRefused) {
    const std::string path = std::string(LUCID_TEST_DATA_DIR) +
                             "/../fuzz/regressions/fuzz_scene_loader/image-bufferview-past-its-buffer.gltf";
    const auto bytes = read_bytes(path);
    ASSERT_FALSE(bytes.empty()) << path;
    auto scene = load_scene_memory(bytes.data(), bytes.size(), "");
    ASSERT_FALSE(scene);
    EXPECT_NE(scene.error().message.find("image[0]'s bufferView reaches past the end of its buffer"), std::string::npos)
        << scene.error().message;
}

// Found by fuzz_scene_loader under UBSan: an embedded PNG with an empty
// IDAT chunk (legal) made stb_image pass memcpy a null pointer. PNGs now go
// through Lucid's own reader, which drops empty IDAT chunks and refuses one
// that claims more bytes than follow it.
TEST(SceneLoader, EmbeddedPngsWithEmptyOrOverlongIdatChunksDecodeSafely) {
    SceneImage image;
    image.width = 3;
    image.height = 2;
    for (int i = 0; i < 6; ++i) image.rgba.insert(image.rgba.end(), {std::uint8_t(40 * i), 200, 7, 255});
    const std::vector<std::uint8_t> png = encode_png_rgba8(image);
    // The first IDAT: after the signature, the IHDR chunk and any other.
    std::size_t idat = 8;
    while (idat + 8 <= png.size() && std::memcmp(png.data() + idat + 4, "IDAT", 4) != 0) {
        const std::uint32_t length = (png[idat] << 24) | (png[idat + 1] << 16) | (png[idat + 2] << 8) | png[idat + 3];
        idat += 12 + length;
    }
    ASSERT_LT(idat + 8, png.size());
    std::vector<std::uint8_t> with_empty(png.begin(), png.begin() + static_cast<std::ptrdiff_t>(idat));
    const std::uint8_t empty_idat[12] = {0, 0, 0, 0, 'I', 'D', 'A', 'T', 0x35, 0xAF, 0x06, 0x1E};  // CRC of "IDAT"
    with_empty.insert(with_empty.end(), std::begin(empty_idat), std::end(empty_idat));
    with_empty.insert(with_empty.end(), png.begin() + static_cast<std::ptrdiff_t>(idat), png.end());
    auto decoded = decode_image_rgba8(with_empty, "images[0]");
    ASSERT_TRUE(decoded) << decoded.error().message;
    EXPECT_EQ(decoded->width, 3);
    EXPECT_EQ(decoded->height, 2);
    EXPECT_EQ(decoded->rgba, image.rgba);

    std::vector<std::uint8_t> overlong = png;
    overlong[idat] = 0x7f;  // the IDAT now claims about 2 GB
    auto refused = decode_image_rgba8(overlong, "images[1]");
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("images[1]"), std::string::npos) << refused.error().message;
}

TEST(SceneLoader, SceneWithoutNodesLoadsEmpty) {
    require_models();
    auto scene = load_scene_file(model_path("TestNoRootNode/SceneWithoutNodes.gltf"));
    ASSERT_TRUE(scene) << scene.error().message;
    EXPECT_TRUE(scene->draw_items.empty());
    EXPECT_TRUE(scene->bounds.empty);
}

TEST(SceneLoader, CamerasFileGivesBothCamerasWithTheirNodeTransforms) {
    require_models();
    auto scene = load_scene_file(model_path("cameras/Cameras.gltf"));
    ASSERT_TRUE(scene) << scene.error().message;
    ASSERT_EQ(scene->cameras.size(), 2u);
    EXPECT_EQ(scene->cameras[0].kind, SceneCamera::Kind::perspective);
    EXPECT_EQ(scene->cameras[1].kind, SceneCamera::Kind::orthographic);
    // Both camera nodes are translated to z = 3 in the file.
    EXPECT_NEAR(scene->cameras[0].world[3].z, 3.0, 1e-9);
}

TEST(SceneLoader, MissingFileIsFileNotFound) {
    auto scene = load_scene_file("no-such-dir/no-such.glb");
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().code, ErrorCode::file_not_found);
    EXPECT_NE(scene.error().message.find("no-such.glb"), std::string::npos);
}

TEST(SceneLoader, HarbourHasItsNamedNodesTexturesAndCamera) {
    auto scene = load_scene_file(LUCID_HARBOUR_GLB);
    ASSERT_TRUE(scene) << scene.error().message;
    EXPECT_EQ(scene->scene_name, "Harbour");
    EXPECT_EQ(scene->warning, "");
    auto has = [&](const std::string& name) {
        for (const auto& n : scene->nodes)
            if (n.name == name) return true;
        return false;
    };
    for (const char* name : {"Water", "Quay", "Boat A", "Boat B", "Lighthouse", "Lantern 1", "Lantern 4"})
        EXPECT_TRUE(has(name)) << name;
    EXPECT_EQ(scene->stats.textures_loaded, 2);
    EXPECT_EQ(scene->stats.meshes_loaded, scene->stats.meshes_in_file);
    ASSERT_EQ(scene->cameras.size(), 1u);
    EXPECT_EQ(scene->cameras[0].name, "Harbour Camera");
    EXPECT_LT(std::filesystem::file_size(LUCID_HARBOUR_GLB), 300u * 1024u);
    // The lanterns share one post mesh: instanced, decoded once.
    int posts = 0;
    for (const auto& item : scene->draw_items) posts += item.node_name.rfind("Lantern ", 0) == 0 && item.node_name.size() == 9;
    EXPECT_EQ(posts, 4);
}

TEST(SceneLoader, OnlyWhatTheSceneReachesIsLoadedAndCounted) {
    harbour::GltfBuilder b;
    scene::SceneImage img{"px", 2, 2, std::vector<std::uint8_t>(16, 200)};
    const int tex_used = b.add_texture("used", img);
    const int tex_unused = b.add_texture("unused", img);
    const int mat_used = b.add_material("used", glm::vec4(1), tex_used);
    const int mat_unused = b.add_material("unused", glm::vec4(1), tex_unused);
    const int mesh_used = b.add_mesh("used", harbour::box({1, 1, 1}), mat_used);
    const int mesh_unused = b.add_mesh("unused", harbour::box({2, 2, 2}), mat_unused);
    const int reached = b.add_node("reached", mesh_used, {0, 0, 0});
    b.add_node("not in the scene", mesh_unused, {5, 0, 0});
    b.set_scene("one of two", {reached});
    auto scene = load_model(b.model());
    ASSERT_TRUE(scene) << scene.error().message;
    const auto& s = scene->stats;
    EXPECT_EQ(s.meshes_loaded, 1);
    EXPECT_EQ(s.meshes_in_file, 2);
    EXPECT_EQ(s.materials_loaded, 1);
    EXPECT_EQ(s.materials_in_file, 2);
    EXPECT_EQ(s.textures_loaded, 1);
    EXPECT_EQ(s.textures_in_file, 2);
    EXPECT_EQ(s.images_loaded, 1);
    EXPECT_EQ(s.nodes_reached, 1);
    EXPECT_EQ(s.nodes_in_file, 2);
    // One box: 24 vertices of 32 bytes, 36 indices of 4.
    EXPECT_EQ(s.vertex_bytes, 24u * 32u);
    EXPECT_EQ(s.index_bytes, 36u * 4u);
    EXPECT_EQ(scene->bounds.max, glm::dvec3(0.5));
}

TEST(SceneLoader, FileWithoutScenesDrawsEveryRootNode) {
    harbour::GltfBuilder b;
    const int mesh = b.add_mesh("box", harbour::box({1, 1, 1}), -1);
    const int child = b.add_node("child", mesh, {0, 2, 0});
    b.add_node("root A", mesh, {10, 0, 0}, 0.0f, {child});
    b.add_node("root B", mesh, {-10, 0, 0});
    auto scene = load_model(b.model());
    ASSERT_TRUE(scene) << scene.error().message;
    EXPECT_EQ(scene->draw_items.size(), 3u);
    // The child inherits root A's translation.
    EXPECT_EQ(scene->draw_items[1].node_name, "child");
    EXPECT_EQ(glm::dvec3(scene->draw_items[1].world[3]), glm::dvec3(10, 2, 0));
}

TEST(SceneLoader, NodeThatIsItsOwnChildIsACycle) {
    harbour::GltfBuilder b;
    const int n = b.add_node("loop", -1, {0, 0, 0});
    auto model = b.model();
    model.nodes[static_cast<std::size_t>(n)].children = {n};
    model.scenes.push_back({});
    model.scenes[0].nodes = {n};
    auto scene = load_model(model);
    ASSERT_FALSE(scene);
    EXPECT_NE(scene.error().message.find("nodes[0] ('loop') is its own ancestor"), std::string::npos)
        << scene.error().message;
}

TEST(SceneLoader, NodeWithTwoParentsIsNamed) {
    harbour::GltfBuilder b;
    const int shared = b.add_node("shared", -1, {0, 0, 0});
    const int a = b.add_node("A", -1, {0, 0, 0}, 0.0f, {shared});
    const int c = b.add_node("B", -1, {0, 0, 0}, 0.0f, {shared});
    b.set_scene("s", {a, c});
    auto scene = load_model(b.model());
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().message, "nodes[0] ('shared') has two parents (nodes[1] ('A') and nodes[2] ('B'))");
}

TEST(SceneLoader, NanInANodeMatrixIsAnErrorNamingTheNode) {
    harbour::GltfBuilder b;
    const int n = b.add_node("bad matrix", b.add_mesh("box", harbour::box({1, 1, 1}), -1), {0, 0, 0});
    b.set_scene("s", {n});
    auto model = b.model();
    auto& node = model.nodes[static_cast<std::size_t>(n)];
    node.translation.clear();
    node.matrix = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 1};
    // A model in memory can hold a real NaN: the walk refuses it.
    auto walked = walk_nodes(model, {n}, "scenes[0]");
    ASSERT_FALSE(walked);
    EXPECT_EQ(walked.error().message, "nodes[0] ('bad matrix'): matrix holds NaN or infinity");
    // JSON has no NaN or infinity; the nearest a file gets is a number that
    // overflows a double, and that fails naming the number.
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    ASSERT_TRUE(writer.WriteGltfSceneToStream(&model, out, false, false));
    auto json = out.str();
    const auto pos = json.find("null");  // nlohmann writes the NaN as null
    ASSERT_NE(pos, std::string::npos);
    json.replace(pos, 4, "1e999");
    auto scene = load_scene_memory(reinterpret_cast<const std::uint8_t*>(json.data()), json.size(), "");
    ASSERT_FALSE(scene);
    EXPECT_NE(scene.error().message.find("number overflow parsing '1e999'"), std::string::npos)
        << scene.error().message;
}

TEST(SceneLoader, ZeroSizeSceneHasPointBoundsAndAUsableOrbitCamera) {
    harbour::GltfBuilder b;
    harbour::MeshData point;
    point.positions.assign(3, glm::vec3(2, 3, 4));
    point.normals.assign(3, glm::vec3(0, 1, 0));
    point.texcoords.assign(3, glm::vec2(0));
    point.indices = {0, 1, 2};
    const int n = b.add_node("point", b.add_mesh("point", point, -1), {0, 0, 0});
    b.set_scene("s", {n});
    auto scene = load_model(b.model());
    ASSERT_TRUE(scene) << scene.error().message;
    ASSERT_FALSE(scene->bounds.empty);
    EXPECT_EQ(scene->bounds.min, glm::dvec3(2, 3, 4));
    EXPECT_EQ(scene->bounds.max, glm::dvec3(2, 3, 4));
    const auto camera = OrbitCamera::framing(scene->bounds, 0.3, 0.2);
    const auto range = fit_clip_range(scene->bounds, camera.eye());
    EXPECT_TRUE(std::isfinite(camera.distance) && camera.distance > 0.0);
    EXPECT_GT(range.near_plane, 0.0);
    EXPECT_GT(range.far_plane, range.near_plane);
    EXPECT_EQ(camera.target, glm::dvec3(2, 3, 4));
}

TEST(SceneLoader, ClipRangeInsideTheGeometryKeepsAPositiveNearPlane) {
    SceneBounds bounds;
    bounds.empty = false;
    bounds.min = glm::dvec3(-10);
    bounds.max = glm::dvec3(10);
    const auto range = fit_clip_range(bounds, glm::dvec3(0));  // the eye at the centre
    EXPECT_GT(range.near_plane, 0.0);
    EXPECT_NEAR(range.far_plane, std::sqrt(300.0) * 1.01, 1e-9);
    EXPECT_NEAR(range.near_plane, range.far_plane * 1e-4, 1e-12);
}

TEST(SceneLoader, AccessorBeyondItsBufferViewIsNamed) {
    harbour::GltfBuilder b;
    const int n = b.add_node("box", b.add_mesh("box", harbour::box({1, 1, 1}), -1), {0, 0, 0});
    b.set_scene("s", {n});
    auto model = b.model();
    model.accessors[0].count = 25;  // POSITION: one more than its view holds
    auto scene = load_model(model);
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().message,
              "meshes[0].primitives[0].attributes.POSITION: accessors[0]: 25 elements of 12 bytes (stride 12) at "
              "byteOffset 0 do not fit the 288 bytes of bufferViews[0]");
}

TEST(SceneLoader, WrongAccessorTypeForAnAttributeIsNamed) {
    harbour::GltfBuilder b;
    const int n = b.add_node("box", b.add_mesh("box", harbour::box({1, 1, 1}), -1), {0, 0, 0});
    b.set_scene("s", {n});
    auto model = b.model();
    model.meshes[0].primitives[0].attributes["NORMAL"] = 2;  // the TEXCOORD_0 accessor, a VEC2
    auto scene = load_model(model);
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().message,
              "meshes[0].primitives[0].attributes.NORMAL: accessors[2] is VEC2, but must be VEC3");
}

TEST(SceneLoader, SparseAccessorValuesReplaceTheirElements) {
    harbour::GltfBuilder b;
    const int n = b.add_node("box", b.add_mesh("box", harbour::box({1, 1, 1}), -1), {0, 0, 0});
    b.set_scene("s", {n});
    auto model = b.model();
    // Move vertex 5 of POSITION to (7, 8, 9) through a sparse substitution.
    auto& buffer = model.buffers[0].data;
    while (buffer.size() % 4) buffer.push_back(0);
    const std::size_t at = buffer.size();
    const std::uint32_t index = 5;
    const float value[3] = {7, 8, 9};
    buffer.resize(at + 16);
    std::memcpy(buffer.data() + at, &index, 4);
    std::memcpy(buffer.data() + at + 4, value, 12);
    tinygltf::BufferView iv, vv;
    iv.buffer = vv.buffer = 0;
    iv.byteOffset = at, iv.byteLength = 4;
    vv.byteOffset = at + 4, vv.byteLength = 12;
    model.bufferViews.push_back(iv);
    model.bufferViews.push_back(vv);
    auto& acc = model.accessors[0];
    acc.sparse.isSparse = true;
    acc.sparse.count = 1;
    acc.sparse.indices.bufferView = static_cast<int>(model.bufferViews.size()) - 2;
    acc.sparse.indices.byteOffset = 0;
    acc.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    acc.sparse.values.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
    acc.sparse.values.byteOffset = 0;
    auto scene = load_model(model);
    ASSERT_TRUE(scene) << scene.error().message;
    EXPECT_EQ(scene->primitives[0].positions[5], glm::vec3(7, 8, 9));
    EXPECT_EQ(scene->bounds.max, glm::dvec3(7, 8, 9));
}

// Truncations and byte flips of real files, through the fuzz entry point:
// none may crash (the sanitize build runs this under ASan + UBSan), and every
// failure must still be one line naming something.
TEST(SceneLoader, MutatedFilesNeverCrashAndFailWithOneLine) {
    require_models();
    const std::string sources[] = {LUCID_HARBOUR_GLB, model_path("BoxTextured-glTF-Binary/BoxTextured.glb"),
                                   model_path("BoxTextured-glTF-Embedded/BoxTextured.gltf"),
                                   model_path("BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb")};
    std::uint32_t state = 12345;  // xorshift: the same mutations on every run
    auto next = [&] {
        state ^= state << 13, state ^= state >> 17, state ^= state << 5;
        return state;
    };
    int runs = 0, failures = 0;
    for (const auto& path : sources) {
        const auto original = read_bytes(path);
        ASSERT_GT(original.size(), 100u) << path;
        for (int m = 0; m < 100; ++m) {
            std::vector<std::uint8_t> bytes = original;
            if (m % 4 == 0) {
                bytes.resize(next() % bytes.size());  // truncated
            } else {
                const int flips = 1 + static_cast<int>(next() % 8);
                for (int f = 0; f < flips; ++f) bytes[next() % bytes.size()] = static_cast<std::uint8_t>(next());
            }
            LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
            auto scene = load_scene_memory(bytes.data(), bytes.size(), "");
            ++runs;
            if (!scene) {
                ++failures;
                EXPECT_FALSE(scene.error().message.empty());
                EXPECT_EQ(scene.error().message.find('\n'), std::string::npos) << scene.error().message;
            }
        }
    }
    EXPECT_EQ(runs, 400);
    EXPECT_GT(failures, 100);  // most mutations break something, and say so
}

// The scene renderer (examples/scene_host) on a real GL 4.5 context
// (llvmpipe, headless): pixels read back and held against the CPU shading
// formula (scene_shading.hpp), depth order, textures, far-from-origin
// scenes, and the harbour and BoxTextured files rendered to PNGs.
#include "examples/scene_host/scene_renderer.hpp"

#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <filesystem>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/png_io.hpp>

#include "examples/scene_host/orbit_camera.hpp"
#include "examples/scene_host/scene_loader.hpp"
#include "examples/scene_host/scene_target.hpp"

using namespace lucid;
using namespace lucid::scene;

namespace {

constexpr int size = 96;
constexpr std::uint8_t background[4] = {20, 30, 40, 255};

// A colour + depth framebuffer the renderer draws into, read back top row first.
class SceneGlTest : public ::testing::Test {
protected:
    void SetUp() override {
        auto ctx = HeadlessGlContext::create();
        ASSERT_TRUE(ctx) << ctx.error().message;
        context_.emplace(std::move(ctx).value());
        auto target = SceneTarget::create(size, size);
        ASSERT_TRUE(target) << target.error().message;
        target_.emplace(std::move(target).value());
    }
    void TearDown() override {
        target_.reset();
        context_.reset();
    }

    std::vector<std::uint8_t> render(const SceneDescription& scene, const glm::dmat4& view, const glm::mat4& proj,
                                     int* draw_calls = nullptr) {
        auto renderer = SceneRenderer::create(scene);
        EXPECT_TRUE(renderer) << renderer.error().message;
        if (!renderer) return {};
        target_->bind();
        glClearColor(background[0] / 255.0f, background[1] / 255.0f, background[2] / 255.0f, 1.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        SceneFrame frame;
        frame.view = view;
        frame.projection = proj;
        frame.width = frame.height = size;
        auto ok = renderer->draw(frame);
        EXPECT_TRUE(ok) << ok.error().message;
        if (draw_calls) *draw_calls = renderer->last_draw_calls();
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        return target_->read_rgba();
    }

    static void save(const std::vector<std::uint8_t>& pixels, const std::string& name) {
        std::filesystem::create_directories(LUCID_SCENE_TEST_OUT);
        ImageRgba8 image{size, size, pixels};
        auto ok = write_png(std::string(LUCID_SCENE_TEST_OUT) + "/" + name, image);
        EXPECT_TRUE(ok) << ok.error().message;
    }

    std::optional<HeadlessGlContext> context_;
    std::optional<SceneTarget> target_;
};

glm::ivec4 pixel(const std::vector<std::uint8_t>& p, int x, int y) {
    const std::size_t i = (static_cast<std::size_t>(y) * size + static_cast<std::size_t>(x)) * 4;
    return {p[i], p[i + 1], p[i + 2], p[i + 3]};
}

int max_difference(glm::ivec4 a, glm::ivec3 b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

glm::ivec3 expected(glm::vec3 base_linear, glm::vec3 normal) {
    const glm::vec3 c = shade_linear(base_linear, normal, SceneLight{});
    return {encoded_level(c.r), encoded_level(c.g), encoded_level(c.b)};
}

// A square of side `side` in the plane z = `z`, facing +Z, around (cx, cy).
int add_quad(SceneDescription& s, glm::vec3 center, float side, glm::vec4 color, int texture = -1,
             glm::dvec3 offset = glm::dvec3(0.0)) {
    ScenePrimitive p;
    p.label = "quad";
    const float h = side * 0.5f;
    p.positions = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
    p.normals.assign(4, glm::vec3(0, 0, 1));
    p.texcoords = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    p.indices = {0, 1, 2, 0, 2, 3};
    p.material = static_cast<int>(s.materials.size());
    s.materials.push_back({"m", color, texture, false});
    s.primitives.push_back(p);
    DrawItem item;
    item.primitive = static_cast<int>(s.primitives.size()) - 1;
    item.world = glm::translate(glm::dmat4(1.0), glm::dvec3(center) + offset);
    s.draw_items.push_back(item);
    return item.primitive;
}

const glm::mat4 projection = glm::perspective(0.8f, 1.0f, 0.1f, 100.0f);
glm::dmat4 looking_at_origin(glm::dvec3 offset = glm::dvec3(0.0)) {
    return glm::lookAt(glm::dvec3(0, 0, 5) + offset, offset, glm::dvec3(0, 1, 0));
}

}  // namespace

TEST_F(SceneGlTest, LitFaceMatchesTheCpuShadingAndEmptyPixelsKeepTheBackground) {
    SceneDescription s;
    const glm::vec4 color(0.8f, 0.4f, 0.2f, 1.0f);
    add_quad(s, {0, 0, 0}, 2.0f, color);
    int calls = 0;
    const auto pixels = render(s, looking_at_origin(), projection, &calls);
    save(pixels, "lit_quad.png");
    EXPECT_EQ(calls, 1);
    EXPECT_LE(max_difference(pixel(pixels, size / 2, size / 2), expected(glm::vec3(color), {0, 0, 1})), 2);
    // Nothing is drawn in the corner: exactly the clear colour.
    EXPECT_EQ(pixel(pixels, 1, 1), glm::ivec4(background[0], background[1], background[2], 255));
}

TEST_F(SceneGlTest, NearObjectHidesAFarOneWhateverTheDrawOrder) {
    for (bool near_first : {true, false}) {
        SCOPED_TRACE(near_first ? "near drawn first" : "far drawn first");
        SceneDescription s;
        const glm::vec4 red(0.9f, 0.1f, 0.1f, 1), green(0.1f, 0.9f, 0.1f, 1);
        if (near_first) add_quad(s, {0, 0, 1}, 1.0f, red);
        add_quad(s, {0, 0, -2}, 4.0f, green);
        if (!near_first) add_quad(s, {0, 0, 1}, 1.0f, red);
        const auto pixels = render(s, looking_at_origin(), projection);
        if (!near_first) save(pixels, "depth_order.png");
        EXPECT_LE(max_difference(pixel(pixels, size / 2, size / 2), expected({0.9f, 0.1f, 0.1f}, {0, 0, 1})), 2);
        EXPECT_LE(max_difference(pixel(pixels, size / 2 + 25, size / 2), expected({0.1f, 0.9f, 0.1f}, {0, 0, 1})), 2);
    }
}

TEST_F(SceneGlTest, TextureTexelsAreDecodedFromSrgbAndMultipliedByTheFactor) {
    SceneDescription s;
    // Two texels side by side, nearest filtering: left sRGB 200/100/50, right 40/160/240.
    s.images.push_back({"two", 2, 1, {200, 100, 50, 255, 40, 160, 240, 255}});
    SceneTexture t;
    t.image = 0;
    t.sampler.mag_filter = GL_NEAREST;
    t.sampler.min_filter = GL_NEAREST;
    t.sampler.wrap_s = t.sampler.wrap_t = GL_CLAMP_TO_EDGE;
    s.textures.push_back(t);
    const glm::vec4 factor(1.0f, 0.5f, 1.0f, 1.0f);
    add_quad(s, {0, 0, 0}, 3.0f, factor, 0);
    const auto pixels = render(s, looking_at_origin(), projection);
    save(pixels, "texture.png");
    auto texel = [&](int r, int g, int b) {
        return glm::vec3(srgb_decode(r / 255.0f), srgb_decode(g / 255.0f), srgb_decode(b / 255.0f)) * glm::vec3(factor);
    };
    EXPECT_LE(max_difference(pixel(pixels, size / 2 - 15, size / 2), expected(texel(200, 100, 50), {0, 0, 1})), 2);
    EXPECT_LE(max_difference(pixel(pixels, size / 2 + 15, size / 2), expected(texel(40, 160, 240), {0, 0, 1})), 2);
}

// 1e6 units from the origin a float has steps of 1/16: multiplied as floats
// the quads would jitter by pixels. With view * model in double, the image
// is the one at the origin within one level (rasterization is the same).
TEST_F(SceneGlTest, SceneAMillionUnitsAwayRendersTheSamePixelsAsAtTheOrigin) {
    const glm::dvec3 far_away(1.0e6 + 0.3, -2.0e6 + 0.7, 1.0e6 + 0.1);
    auto scene_at = [&](glm::dvec3 offset) {
        SceneDescription s;
        add_quad(s, {-0.6f, 0.2f, 0.0f}, 1.0f, {0.9f, 0.6f, 0.2f, 1}, -1, offset);
        add_quad(s, {0.7f, -0.4f, -1.0f}, 1.3f, {0.2f, 0.5f, 0.9f, 1}, -1, offset);
        return s;
    };
    const auto at_origin = render(scene_at(glm::dvec3(0.0)), looking_at_origin(), projection);
    const auto far = render(scene_at(far_away), looking_at_origin(far_away), projection);
    save(far, "far_from_origin.png");
    int worst = 0;
    for (std::size_t i = 0; i < at_origin.size(); ++i) worst = std::max(worst, std::abs(at_origin[i] - far[i]));
    EXPECT_LE(worst, 1);
}

TEST_F(SceneGlTest, CameraInsideADoubleSidedBoxSeesItsWalls) {
    SceneDescription s;
    for (int axis = 0; axis < 3; ++axis)
        for (int sign = -1; sign <= 1; sign += 2) {
            add_quad(s, {0, 0, 0}, 4.0f, {0.5f, 0.5f, 0.5f, 1});
            s.materials.back().double_sided = true;
            glm::dmat4 rot(1.0);
            if (axis == 0) rot = glm::rotate(glm::dmat4(1.0), glm::radians(90.0 * sign), glm::dvec3(0, 1, 0));
            if (axis == 1) rot = glm::rotate(glm::dmat4(1.0), glm::radians(90.0 * sign), glm::dvec3(1, 0, 0));
            if (axis == 2 && sign < 0) rot = glm::rotate(glm::dmat4(1.0), glm::radians(180.0), glm::dvec3(0, 1, 0));
            s.draw_items.back().world = rot * glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 2));
        }
    SceneBounds bounds;
    bounds.empty = false;
    bounds.min = glm::dvec3(-2);
    bounds.max = glm::dvec3(2);
    OrbitCamera camera;
    camera.target = glm::dvec3(0);
    camera.distance = 0.5;  // inside the box
    const auto range = fit_clip_range(bounds, camera.eye());
    const auto pixels = render(s, camera.view(), glm::mat4(perspective(0.8, 1.0, range)));
    save(pixels, "inside_box.png");
    // Every pixel is a wall (no background shows through a clipped near plane).
    for (int y = 0; y < size; y += 7)
        for (int x = 0; x < size; x += 7)
            EXPECT_NE(pixel(pixels, x, y), glm::ivec4(background[0], background[1], background[2], 255)) << x << "," << y;
}

TEST_F(SceneGlTest, ZeroSizeSceneDrawsNothingWithoutError) {
    SceneDescription s;
    ScenePrimitive p;
    p.positions.assign(3, glm::vec3(1, 1, 1));
    p.normals.assign(3, glm::vec3(0, 0, 1));
    p.indices = {0, 1, 2};
    s.primitives.push_back(p);
    s.draw_items.push_back({"point", 0, 0, glm::dmat4(1.0)});
    const auto pixels = render(s, looking_at_origin(), projection);
    for (int i = 0; i < size * size; ++i)
        ASSERT_EQ(pixel(pixels, i % size, i / size), glm::ivec4(background[0], background[1], background[2], 255));
}

TEST_F(SceneGlTest, EmptyViewportIsAnError) {
    SceneDescription s;
    auto renderer = SceneRenderer::create(s);
    ASSERT_TRUE(renderer) << renderer.error().message;
    SceneFrame frame;
    auto ok = renderer->draw(frame);
    ASSERT_FALSE(ok);
    EXPECT_EQ(ok.error().message, "scene viewport 0x0 is empty");
}

TEST_F(SceneGlTest, BoxTexturedShowsItsTextureOnLitFaces) {
    ASSERT_FALSE(std::string(LUCID_ASSIMP_GLTF2_DIR).empty()) << "install assimp-testmodels (tools/dev.sh deps)";
    auto scene = load_scene_file(std::string(LUCID_ASSIMP_GLTF2_DIR) + "/BoxTextured-glTF-Binary/BoxTextured.glb");
    ASSERT_TRUE(scene) << scene.error().message;
    const auto camera = OrbitCamera::framing(scene->bounds, 0.6, 0.5);
    const auto range = fit_clip_range(scene->bounds, camera.eye());
    int calls = 0;
    const auto pixels = render(*scene, camera.view(), glm::mat4(perspective(camera.fov_y, 1.0, range)), &calls);
    save(pixels, "box_textured.png");
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(pixel(pixels, 0, 0), glm::ivec4(background[0], background[1], background[2], 255));
    // The Cesium logo texture: many distinct colours over the box, where a
    // flat-coloured box would show at most three (one per visible face).
    std::vector<std::uint32_t> colours;
    for (int y = size / 4; y < 3 * size / 4; ++y)
        for (int x = size / 4; x < 3 * size / 4; ++x) {
            const auto p = pixel(pixels, x, y);
            colours.push_back(static_cast<std::uint32_t>(p.r << 16 | p.g << 8 | p.b));
        }
    std::sort(colours.begin(), colours.end());
    colours.erase(std::unique(colours.begin(), colours.end()), colours.end());
    EXPECT_GT(colours.size(), 30u);
}

TEST_F(SceneGlTest, HarbourThroughItsOwnCameraShowsTheLighthouseOverTheWater) {
    auto scene = load_scene_file(LUCID_HARBOUR_GLB);
    ASSERT_TRUE(scene) << scene.error().message;
    ASSERT_EQ(scene->cameras.size(), 1u);
    const auto& cam = scene->cameras[0];
    const glm::dmat4 view = camera_view(cam);
    const glm::dmat4 proj = camera_projection(cam, 1.0);
    int calls = 0;
    const auto pixels = render(*scene, view, glm::mat4(proj), &calls);
    save(pixels, "harbour.png");
    EXPECT_EQ(calls, static_cast<int>(scene->draw_items.size()));
    // Top-left: above the horizon, the sky (background).
    EXPECT_EQ(pixel(pixels, 0, 0), glm::ivec4(background[0], background[1], background[2], 255));
    // Bottom middle: the water, bluish.
    const auto water = pixel(pixels, size / 2, size - 2);
    EXPECT_GT(water.b, water.r + 20);
    // The lighthouse tower's middle, projected from its node: the white paint, lit.
    glm::dvec3 tower(0.0);
    for (const auto& n : scene->nodes)
        if (n.name == "Lighthouse") tower = glm::dvec3(n.world[3]) + glm::dvec3(0, 8.5, 1.5);
    const glm::dvec4 clip = proj * view * glm::dvec4(tower, 1.0);
    const int px = static_cast<int>((clip.x / clip.w * 0.5 + 0.5) * size);
    const int py = static_cast<int>((0.5 - clip.y / clip.w * 0.5) * size);
    ASSERT_TRUE(px >= 0 && px < size && py >= 0 && py < size) << px << "," << py;
    const auto white = pixel(pixels, px, py);
    // The side faces the camera (+Z), so its shade is the CPU formula's for a +Z normal, within 12 levels
    // (the sampled pixel's normal is within one segment, 15 degrees, of +Z).
    EXPECT_LE(max_difference(white, expected({0.90f, 0.90f, 0.86f}, {0, 0, 1})), 12);
}

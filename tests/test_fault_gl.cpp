// Issue #17's GL faults during a frame: an atlas grown beyond the context's
// GL_MAX_TEXTURE_SIZE, a texture the driver gives no storage, a shader that
// fails to compile or link, a context missing a capability. Each is an
// error naming the problem, draws nothing, and leaves the previous frame's
// state: the target's pixels, the renderer's buffers (the next valid frame
// renders exactly what a fresh renderer does), no GL objects left behind.
// (The host's whole GL state under failing frames: test_gl_guest_state.)
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <string>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/render_target.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/utf8.hpp>

#include "gfx/atlas_texture.hpp"
#include "gfx/gl_program.hpp"
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"

namespace lucid {
namespace {

constexpr int width = 160, height = 40;

class FaultGl : public test::GlTest {
protected:
    const Font font = test::load_font(test::dejavu_sans());

    void build(DrawList& list, GlyphCache& cache, const char* text) {
        ASSERT_TRUE(list.add_rect(2, 2, 60, 12, Rgba8{40, 120, 220, 255}));
        auto line = layout_line(font, 14, decode_utf8(text));
        ASSERT_TRUE(line);
        TextStyle style;
        style.color = {240, 240, 240, 255};
        ASSERT_TRUE(list.add_text(cache, font, 14, *line, 4, 30, style));
    }
    // Draws into `target` (bound, not cleared) and reads it back.
    Status draw(Renderer& r, RenderTarget& target, DrawList& list, GlyphAtlas& atlas) {
        target.bind();
        return r.render(list, atlas, {width, height});
    }
    static RenderTarget cleared_target() {
        auto target = RenderTarget::create(width, height, BlendSpace::perceptual);
        EXPECT_TRUE(target) << target.error().message;
        target->bind();
        target->clear({10, 10, 10, 255});
        return std::move(target).value();
    }
    int max_texture_size() const { return renderer_->capabilities().max_texture_size; }
};

// Live shader and program objects among the first names (Mesa hands out small names).
std::pair<int, int> live_shaders_and_programs() {
    int shaders = 0, programs = 0;
    for (GLuint name = 1; name < 4096; ++name) {
        shaders += glIsShader(name) ? 1 : 0;
        programs += glIsProgram(name) ? 1 : 0;
    }
    return {shaders, programs};
}

TEST_F(FaultGl, AnAtlasGrownBeyondTheMaxTextureSizeFailsTheFrameAndKeepsThePreviousOne) {
    GlyphAtlas atlas(256, 64, 65535);  // allowed to grow past what this context can hold
    GlyphCache cache(atlas);
    DrawList list;
    build(list, cache, "Previous frame");
    RenderTarget target = cleared_target();
    ASSERT_TRUE(draw(*renderer_, target, list, atlas));
    const std::vector<std::uint8_t> previous = target.read_rgba();
    const std::size_t previous_instances = renderer_->last_frame().instances;

    // An entry wider than the context's largest texture: the atlas doubles
    // its width past GL_MAX_TEXTURE_SIZE (on the CPU that is fine).
    const int wide = max_texture_size() + 1;
    std::vector<std::uint8_t> row(static_cast<std::size_t>(wide) * 3, 200);
    ASSERT_TRUE(atlas.insert(wide, 1, row));
    ASSERT_GT(atlas.width(), max_texture_size());
    ASSERT_TRUE(list.add_rect(100, 2, 20, 20, Rgba8{255, 0, 0, 255}));  // new content, not yet uploaded

    auto failed = draw(*renderer_, target, list, atlas);
    ASSERT_FALSE(failed);
    EXPECT_EQ(failed.error().code, ErrorCode::gl_texture);
    const std::string& message = failed.error().message;
    EXPECT_NE(message.find("the glyph atlas of " + std::to_string(atlas.width()) + "x64 texels exceeds the "
                           "context's GL_MAX_TEXTURE_SIZE of " + std::to_string(max_texture_size())),
              std::string::npos) << message;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));  // checked before GL was asked
    EXPECT_EQ(renderer_->last_frame().instances, previous_instances);  // still the previous frame's figures
    EXPECT_EQ(target.read_rgba(), previous);  // nothing drawn: the target holds the previous frame
    EXPECT_FALSE(list.dirty_ranges(Layer::content).empty());  // the list still has its changes to upload
    ASSERT_TRUE(atlas.take_dirty());  // and the atlas its own: a later renderer could still upload them

    // The next valid frame (a new atlas of a size the context holds) draws
    // exactly what a renderer that never failed draws.
    GlyphAtlas fitting(256, 64, max_texture_size());
    GlyphCache fitting_cache(fitting);
    DrawList next;
    build(next, fitting_cache, "Next frame");
    RenderTarget after = cleared_target();
    ASSERT_TRUE(draw(*renderer_, after, next, fitting));
    EXPECT_EQ(renderer_->last_frame().draw_calls, 1u);
    auto fresh = Renderer::create();
    ASSERT_TRUE(fresh) << fresh.error().message;
    GlyphAtlas fresh_atlas(256, 64, max_texture_size());
    GlyphCache fresh_cache(fresh_atlas);
    DrawList same;
    build(same, fresh_cache, "Next frame");
    RenderTarget reference = cleared_target();
    ASSERT_TRUE(draw(*fresh, reference, same, fresh_atlas));
    EXPECT_EQ(after.read_rgba(), reference.read_rgba());
    EXPECT_NE(after.read_rgba(), previous);
}

TEST_F(FaultGl, ATextureTheDriverGivesNoStorageKeepsTheOldTexture) {
    AtlasTexture texture(3, false);
    std::vector<std::uint8_t> small(8 * 8 * 3, 90);
    auto first = texture.update(GlyphAtlas::Dirty{{0, 0, 8, 8}, true}, small, 8, 8);
    ASSERT_TRUE(first) << first.error().message;
    const std::uint32_t id = texture.id();
    ASSERT_NE(id, 0u);

    // Past GL_MAX_TEXTURE_SIZE, as a driver out of memory would refuse it.
    const int wide = max_texture_size() + 1;
    std::vector<std::uint8_t> big(static_cast<std::size_t>(wide) * 3, 0);
    auto refused = texture.update(GlyphAtlas::Dirty{{0, 0, 0, 1}, true}, big, wide, 1);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, ErrorCode::gl_texture);
    EXPECT_NE(refused.error().message.find("no storage for a " + std::to_string(wide) + "x1 RGB8 atlas texture"),
              std::string::npos) << refused.error().message;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));  // the driver's own flag, cleared here
    EXPECT_EQ(texture.id(), id);  // the old texture stays, with its storage
    GLint w = 0;
    glGetTextureLevelParameteriv(id, 0, GL_TEXTURE_WIDTH, &w);
    EXPECT_EQ(w, 8);
    GLuint probe = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &probe);
    EXPECT_LE(probe, id + 2);  // the refused texture's name was freed and is handed out again
    glDeleteTextures(1, &probe);

    // Without new dirt but a size that differs from the texture's, the next
    // call re-creates and uploads it whole.
    auto again = texture.update(std::nullopt, small, 8, 8);
    ASSERT_TRUE(again);
    EXPECT_EQ(*again, 0u);  // same size as the texture: nothing to do
    std::vector<std::uint8_t> grown(16 * 8 * 3, 50);
    auto retried = texture.update(std::nullopt, grown, 16, 8);
    ASSERT_TRUE(retried) << retried.error().message;
    EXPECT_EQ(*retried, 16u * 8 * 3);
}

TEST_F(FaultGl, AShaderThatFailsToCompileOrLinkIsAClearErrorAndLeavesNothingBehind) {
    GlyphAtlas atlas(256, 64);
    GlyphCache cache(atlas);
    DrawList list;
    build(list, cache, "Still drawn");
    RenderTarget before = cleared_target();
    ASSERT_TRUE(draw(*renderer_, before, list, atlas));
    const std::vector<std::uint8_t> previous = before.read_rgba();
    const auto objects = live_shaders_and_programs();
    GLint program = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);

    {
        ScopedUiShaderSources broken("#version 450 core\nvoid main() { gl_Position = undeclared; }\n", nullptr);
        auto r = Renderer::create();
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().code, ErrorCode::gl_shader);
        EXPECT_EQ(r.error().message.find("shader ui.vert failed to compile: "), 0u) << r.error().message;
        EXPECT_NE(r.error().message.find("undeclared"), std::string::npos) << r.error().message;  // the driver's log
    }
    {
        // Compiles, but a program needs a main in each stage.
        ScopedUiShaderSources unlinkable(nullptr, "#version 450 core\nvoid not_main() {}\n");
        auto r = Renderer::create();
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().code, ErrorCode::gl_shader);
        EXPECT_EQ(r.error().message.find("shader program failed to link: "), 0u) << r.error().message;
        EXPECT_GT(r.error().message.size(), std::string("shader program failed to link: ").size() + 1);
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(live_shaders_and_programs(), objects);  // no shader or program left behind
    GLint program_after = -1;
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_after);
    EXPECT_EQ(program_after, program);

    // The embedded sources again (the scope ended): a renderer builds, and
    // the existing one draws the same frame exactly as before.
    EXPECT_TRUE(Renderer::create());
    RenderTarget again = cleared_target();
    list.mark_uploaded();
    ASSERT_TRUE(draw(*renderer_, again, list, atlas));
    EXPECT_EQ(again.read_rgba(), previous);
}

TEST(FaultGlCapabilities, AMissingCapabilityNamesEachThingMissing) {
    GlCapabilities caps;
    caps.major = 4;
    caps.minor = 3;
    caps.dual_source_blending = false;
    caps.renderer = "some driver";
    auto r = require_gl_capabilities(caps);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::gl_missing_capability);
    EXPECT_EQ(r.error().message,
              "Lucid needs OpenGL 4.5 with dual-source blending; the context (some driver) is missing OpenGL 4.5 "
              "(it provides 4.3), dual-source blending (GL_ARB_blend_func_extended)");
    caps.minor = 5;
    caps.dual_source_blending = true;
    EXPECT_TRUE(require_gl_capabilities(caps));
    // A real context without the extension is refused before any frame:
    // ctest's gl_capabilities.rejects_missing_dual_source (Mesa's
    // MESA_EXTENSION_OVERRIDE) and gl_capabilities.rejects_gl_3_3.
}

}  // namespace
}  // namespace lucid

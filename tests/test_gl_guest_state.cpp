// Lucid as a guest in a game's GL frame: every piece of state the host set
// survives a Lucid frame (uploads, images, the timer query included), and a
// host state that would ruin Lucid's draw (wireframe, culling, a rejecting
// depth or stencil buffer, a scissor elsewhere, masks, ...) leaves its
// pixels exactly as on a default context.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <map>
#include <string>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/gfx/image_atlas.hpp>
#include <lucid/gfx/renderer.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/text/line_layout.hpp>
#include <lucid/text/utf8.hpp>

#include "gfx/gl_program.hpp"
#include "support/gl_fixture.hpp"
#include "support/test_fonts.hpp"

using namespace lucid;

namespace {

constexpr int width = 96, height = 48;
constexpr GLuint units_checked = 5;  // Lucid samples units 0, 1 and 2; 3 and 4 prove it touches no other

// Every state the host sets, read back by name. Values are doubles so that
// integers, enums, floats and booleans share one table.
using Snapshot = std::map<std::string, std::vector<double>>;

Snapshot snapshot() {
    Snapshot s;
    auto ints = [&](const std::string& name, GLenum pname, int count = 1) {
        std::vector<GLint64> v(static_cast<std::size_t>(count), -1);
        glGetInteger64v(pname, v.data());
        s[name] = {v.begin(), v.end()};
    };
    auto floats = [&](const std::string& name, GLenum pname, int count = 1) {
        std::vector<GLfloat> v(static_cast<std::size_t>(count), -1);
        glGetFloatv(pname, v.data());
        s[name] = {v.begin(), v.end()};
    };
    auto indexed = [&](const std::string& name, GLenum pname, GLuint index, int count = 1) {
        std::vector<GLint64> v(static_cast<std::size_t>(count), -1);
        glGetInteger64i_v(pname, index, v.data());
        s[name + "[" + std::to_string(index) + "]"] = {v.begin(), v.end()};
    };
    auto enabled = [&](const std::string& name, GLenum cap) { s[name] = {double(glIsEnabled(cap))}; };
    auto enabled_i = [&](const std::string& name, GLenum cap, GLuint index) {
        s[name + "[" + std::to_string(index) + "]"] = {double(glIsEnabledi(cap, index))};
    };

    ints("program", GL_CURRENT_PROGRAM);
    ints("vertex array", GL_VERTEX_ARRAY_BINDING);
    ints("element array buffer (the VAO's)", GL_ELEMENT_ARRAY_BUFFER_BINDING);
    ints("array buffer", GL_ARRAY_BUFFER_BINDING);
    ints("uniform buffer", GL_UNIFORM_BUFFER_BINDING);
    ints("shader storage buffer", GL_SHADER_STORAGE_BUFFER_BINDING);
    ints("pixel unpack buffer", GL_PIXEL_UNPACK_BUFFER_BINDING);
    ints("pixel pack buffer", GL_PIXEL_PACK_BUFFER_BINDING);
    ints("query buffer", GL_QUERY_BUFFER_BINDING);
    ints("draw indirect buffer", GL_DRAW_INDIRECT_BUFFER_BINDING);
    ints("copy read buffer", GL_COPY_READ_BUFFER_BINDING);
    ints("copy write buffer", GL_COPY_WRITE_BUFFER_BINDING);
    for (GLuint i = 0; i < 2; ++i) {
        for (auto [name, binding, start, size] :
             {std::tuple{"uniform buffer", GL_UNIFORM_BUFFER_BINDING, GL_UNIFORM_BUFFER_START, GL_UNIFORM_BUFFER_SIZE},
              std::tuple{"shader storage buffer", GL_SHADER_STORAGE_BUFFER_BINDING, GL_SHADER_STORAGE_BUFFER_START,
                         GL_SHADER_STORAGE_BUFFER_SIZE}}) {
            indexed(std::string(name) + " binding", binding, i);
            indexed(std::string(name) + " start", start, i);
            indexed(std::string(name) + " size", size, i);
        }
    }
    ints("active texture", GL_ACTIVE_TEXTURE);
    GLint active = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (GLuint unit = 0; unit < units_checked; ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        const std::string u = " on unit " + std::to_string(unit);
        ints("texture 2D" + u, GL_TEXTURE_BINDING_2D);
        ints("texture 2D array" + u, GL_TEXTURE_BINDING_2D_ARRAY);
        ints("texture cube map" + u, GL_TEXTURE_BINDING_CUBE_MAP);
        ints("sampler" + u, GL_SAMPLER_BINDING);
    }
    glActiveTexture(static_cast<GLenum>(active));
    ints("draw framebuffer", GL_DRAW_FRAMEBUFFER_BINDING);
    ints("read framebuffer", GL_READ_FRAMEBUFFER_BINDING);
    ints("renderbuffer", GL_RENDERBUFFER_BINDING);
    ints("transform feedback", GL_TRANSFORM_FEEDBACK_BINDING);
    ints("draw buffer 0", GL_DRAW_BUFFER0);
    ints("read buffer", GL_READ_BUFFER);

    for (GLuint i = 0; i < 2; ++i) {
        std::vector<GLfloat> v(4);
        glGetFloati_v(GL_VIEWPORT, i, v.data());
        s["viewport[" + std::to_string(i) + "]"] = {v.begin(), v.end()};
        indexed("scissor box", GL_SCISSOR_BOX, i, 4);
        enabled_i("scissor test", GL_SCISSOR_TEST, i);
        enabled_i("blend", GL_BLEND, i);
        indexed("blend src rgb", GL_BLEND_SRC_RGB, i);
        indexed("blend dst rgb", GL_BLEND_DST_RGB, i);
        indexed("blend src alpha", GL_BLEND_SRC_ALPHA, i);
        indexed("blend dst alpha", GL_BLEND_DST_ALPHA, i);
        indexed("blend equation rgb", GL_BLEND_EQUATION_RGB, i);
        indexed("blend equation alpha", GL_BLEND_EQUATION_ALPHA, i);
        GLboolean mask[4] = {};
        glGetBooleani_v(GL_COLOR_WRITEMASK, i, mask);
        s["colour mask[" + std::to_string(i) + "]"] = {double(mask[0]), double(mask[1]), double(mask[2]), double(mask[3])};
    }
    floats("blend colour", GL_BLEND_COLOR, 4);
    floats("clear colour", GL_COLOR_CLEAR_VALUE, 4);
    floats("clear depth", GL_DEPTH_CLEAR_VALUE);
    ints("clear stencil", GL_STENCIL_CLEAR_VALUE);

    enabled("depth test", GL_DEPTH_TEST);
    ints("depth mask", GL_DEPTH_WRITEMASK);
    ints("depth func", GL_DEPTH_FUNC);
    floats("depth range", GL_DEPTH_RANGE, 2);
    enabled("stencil test", GL_STENCIL_TEST);
    ints("stencil func", GL_STENCIL_FUNC);
    ints("stencil ref", GL_STENCIL_REF);
    ints("stencil value mask", GL_STENCIL_VALUE_MASK);
    ints("stencil write mask", GL_STENCIL_WRITEMASK);
    ints("stencil fail", GL_STENCIL_FAIL);
    ints("stencil depth fail", GL_STENCIL_PASS_DEPTH_FAIL);
    ints("stencil depth pass", GL_STENCIL_PASS_DEPTH_PASS);
    ints("stencil back func", GL_STENCIL_BACK_FUNC);
    ints("stencil back ref", GL_STENCIL_BACK_REF);
    ints("stencil back value mask", GL_STENCIL_BACK_VALUE_MASK);
    ints("stencil back write mask", GL_STENCIL_BACK_WRITEMASK);
    ints("stencil back fail", GL_STENCIL_BACK_FAIL);
    ints("stencil back depth fail", GL_STENCIL_BACK_PASS_DEPTH_FAIL);
    ints("stencil back depth pass", GL_STENCIL_BACK_PASS_DEPTH_PASS);
    enabled("cull face", GL_CULL_FACE);
    ints("cull face mode", GL_CULL_FACE_MODE);
    ints("front face", GL_FRONT_FACE);
    ints("polygon mode", GL_POLYGON_MODE, 2);
    enabled("polygon offset fill", GL_POLYGON_OFFSET_FILL);
    enabled("polygon offset line", GL_POLYGON_OFFSET_LINE);
    floats("polygon offset factor", GL_POLYGON_OFFSET_FACTOR);
    floats("polygon offset units", GL_POLYGON_OFFSET_UNITS);
    floats("line width", GL_LINE_WIDTH);
    floats("point size", GL_POINT_SIZE);
    enabled("program point size", GL_PROGRAM_POINT_SIZE);
    enabled("framebuffer sRGB", GL_FRAMEBUFFER_SRGB);
    enabled("primitive restart", GL_PRIMITIVE_RESTART);
    enabled("primitive restart fixed index", GL_PRIMITIVE_RESTART_FIXED_INDEX);
    ints("primitive restart index", GL_PRIMITIVE_RESTART_INDEX);
    for (GLenum i = 0; i < 8; ++i) enabled("clip distance " + std::to_string(i), GL_CLIP_DISTANCE0 + i);
    ints("clip origin", GL_CLIP_ORIGIN);
    ints("clip depth mode", GL_CLIP_DEPTH_MODE);
    ints("provoking vertex", GL_PROVOKING_VERTEX);
    ints("patch vertices", GL_PATCH_VERTICES);
    for (auto [name, pname] : {std::pair{"unpack alignment", GL_UNPACK_ALIGNMENT},
                               {"unpack row length", GL_UNPACK_ROW_LENGTH},
                               {"unpack skip pixels", GL_UNPACK_SKIP_PIXELS},
                               {"unpack skip rows", GL_UNPACK_SKIP_ROWS},
                               {"unpack image height", GL_UNPACK_IMAGE_HEIGHT},
                               {"unpack skip images", GL_UNPACK_SKIP_IMAGES},
                               {"unpack swap bytes", GL_UNPACK_SWAP_BYTES},
                               {"pack alignment", GL_PACK_ALIGNMENT},
                               {"pack row length", GL_PACK_ROW_LENGTH},
                               {"pack skip pixels", GL_PACK_SKIP_PIXELS},
                               {"pack skip rows", GL_PACK_SKIP_ROWS},
                               {"pack image height", GL_PACK_IMAGE_HEIGHT},
                               {"pack skip images", GL_PACK_SKIP_IMAGES},
                               {"pack swap bytes", GL_PACK_SWAP_BYTES}}) {
        ints(name, pname);
    }
    enabled("dither", GL_DITHER);
    enabled("multisample", GL_MULTISAMPLE);
    enabled("sample alpha to coverage", GL_SAMPLE_ALPHA_TO_COVERAGE);
    enabled("sample alpha to one", GL_SAMPLE_ALPHA_TO_ONE);
    enabled("sample coverage", GL_SAMPLE_COVERAGE);
    floats("sample coverage value", GL_SAMPLE_COVERAGE_VALUE);
    ints("sample coverage invert", GL_SAMPLE_COVERAGE_INVERT);
    enabled("sample mask", GL_SAMPLE_MASK);
    indexed("sample mask value", GL_SAMPLE_MASK_VALUE, 0);
    enabled("sample shading", GL_SAMPLE_SHADING);
    floats("min sample shading", GL_MIN_SAMPLE_SHADING_VALUE);
    enabled("rasterizer discard", GL_RASTERIZER_DISCARD);
    enabled("depth clamp", GL_DEPTH_CLAMP);
    enabled("colour logic op", GL_COLOR_LOGIC_OP);
    ints("logic op mode", GL_LOGIC_OP_MODE);
    enabled("polygon smooth", GL_POLYGON_SMOOTH);
    enabled("line smooth", GL_LINE_SMOOTH);
    enabled("seamless cube maps", GL_TEXTURE_CUBE_MAP_SEAMLESS);
    GLint timer = -1;
    glGetQueryiv(GL_TIME_ELAPSED, GL_CURRENT_QUERY, &timer);
    s["running GL_TIME_ELAPSED query"] = {double(timer)};
    return s;
}

// Names every state whose value differs, with both values.
std::string differences(const Snapshot& expected, const Snapshot& actual) {
    std::string out;
    auto print = [](const std::vector<double>& v) {
        std::string t;
        for (double d : v) t += (t.empty() ? "" : " ") + std::to_string(d);
        return t;
    };
    for (const auto& [name, value] : expected) {
        const auto it = actual.find(name);
        if (it == actual.end() || it->second != value) {
            out += "  " + name + ": set " + print(value) + ", now " + (it == actual.end() ? "?" : print(it->second)) + "\n";
        }
    }
    return out;
}

GLuint compile(GLenum stage, const char* source) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    return shader;
}

// The host's objects: a program, a VAO with its element buffer, buffers,
// textures of three targets per unit, samplers, framebuffers with depth and
// stencil, a transform feedback object and a running timer query.
struct Host {
    GLuint program = 0, vao = 0, tfo = 0, timer = 0, draw_fbo = 0, read_fbo = 0;
    GLuint color = 0, read_color = 0, depth_stencil = 0;
    std::vector<GLuint> buffers, textures, samplers;
    GLint ubo_align = 256, ssbo_align = 256;

    Host() {
        const GLuint vs = compile(GL_VERTEX_SHADER, "#version 450 core\nvoid main() { gl_Position = vec4(0, 0, 0, 1); }\n");
        const GLuint fs = compile(GL_FRAGMENT_SHADER, "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1, 0, 1, 1); }\n");
        program = glCreateProgram();
        glAttachShader(program, vs);
        glAttachShader(program, fs);
        glLinkProgram(program);
        glDeleteShader(vs);
        glDeleteShader(fs);
        glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &ubo_align);
        glGetIntegerv(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, &ssbo_align);
        buffers.resize(14);
        glCreateBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
        std::vector<std::uint8_t> junk(4096, 0xA5);  // what a stray upload would read
        for (GLuint b : buffers) glNamedBufferData(b, static_cast<GLsizeiptr>(junk.size()), junk.data(), GL_STATIC_DRAW);
        glCreateVertexArrays(1, &vao);
        glVertexArrayElementBuffer(vao, buffers[0]);
        for (GLuint unit = 0; unit < units_checked; ++unit) {
            GLuint t[3];
            glCreateTextures(GL_TEXTURE_2D, 1, &t[0]);
            glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &t[1]);
            glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &t[2]);
            glTextureStorage2D(t[0], 1, GL_RGBA8, 4, 4);
            glTextureStorage3D(t[1], 1, GL_RGBA8, 4, 4, 2);
            glTextureStorage2D(t[2], 1, GL_RGBA8, 4, 4);
            textures.insert(textures.end(), t, t + 3);
        }
        samplers.resize(units_checked);
        glCreateSamplers(units_checked, samplers.data());
        for (GLuint s : samplers) {
            // What would blur Lucid's atlases if it sampled through them.
            glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_REPEAT);
        }
        glCreateTextures(GL_TEXTURE_2D, 1, &color);
        glTextureStorage2D(color, 1, GL_RGBA8, width, height);
        glCreateRenderbuffers(1, &depth_stencil);
        glNamedRenderbufferStorage(depth_stencil, GL_DEPTH24_STENCIL8, width, height);
        glCreateFramebuffers(1, &draw_fbo);
        glNamedFramebufferTexture(draw_fbo, GL_COLOR_ATTACHMENT0, color, 0);
        glNamedFramebufferRenderbuffer(draw_fbo, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_stencil);
        glCreateTextures(GL_TEXTURE_2D, 1, &read_color);
        glTextureStorage2D(read_color, 1, GL_RGBA8, 8, 8);
        glCreateFramebuffers(1, &read_fbo);
        glNamedFramebufferTexture(read_fbo, GL_COLOR_ATTACHMENT0, read_color, 0);
        glCreateTransformFeedbacks(1, &tfo);
        glCreateQueries(GL_TIME_ELAPSED, 1, &timer);
    }
    ~Host() {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &draw_fbo);
        glDeleteFramebuffers(1, &read_fbo);
        glDeleteTextures(1, &color);
        glDeleteTextures(1, &read_color);
        glDeleteRenderbuffers(1, &depth_stencil);
        glDeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
        glDeleteSamplers(static_cast<GLsizei>(samplers.size()), samplers.data());
        glDeleteBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
        glDeleteVertexArrays(1, &vao);
        glDeleteTransformFeedbacks(1, &tfo);
        glDeleteQueries(1, &timer);
        glDeleteProgram(program);
    }

    void clear_target(float depth, int stencil) {
        glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo);
        const float bg[4] = {0.96f, 0.95f, 0.90f, 1.0f};
        glClearNamedFramebufferfv(draw_fbo, GL_COLOR, 0, bg);
        glClearNamedFramebufferfi(draw_fbo, GL_DEPTH_STENCIL, 0, depth, stencil);
    }

    // A non-default value for every state in snapshot(), each one that
    // could spoil Lucid's draw set to do so.
    void set_hostile_state(bool start_timer) {
        glUseProgram(program);
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
        glBindBufferRange(GL_UNIFORM_BUFFER, 0, buffers[2], ubo_align, 64);
        glBindBufferRange(GL_UNIFORM_BUFFER, 1, buffers[3], 2 * ubo_align, 32);
        glBindBuffer(GL_UNIFORM_BUFFER, buffers[4]);
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, 0, buffers[5], ssbo_align, 128);
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, 1, buffers[6], 2 * ssbo_align, 32);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[7]);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[8]);  // an upload from client memory would read this
        glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers[9]);
        glBindBuffer(GL_QUERY_BUFFER, buffers[10]);        // a query read would write into this
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, buffers[11]);
        glBindBuffer(GL_COPY_READ_BUFFER, buffers[12]);
        glBindBuffer(GL_COPY_WRITE_BUFFER, buffers[13]);
        for (GLuint unit = 0; unit < units_checked; ++unit) {
            glActiveTexture(GL_TEXTURE0 + unit);
            glBindTexture(GL_TEXTURE_2D, textures[unit * 3]);
            glBindTexture(GL_TEXTURE_2D_ARRAY, textures[unit * 3 + 1]);
            glBindTexture(GL_TEXTURE_CUBE_MAP, textures[unit * 3 + 2]);
            glBindSampler(unit, samplers[unit]);
        }
        glActiveTexture(GL_TEXTURE3);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw_fbo);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_stencil);
        glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, tfo);

        glViewportIndexedf(0, 5, 6, 7, 8);
        glViewportIndexedf(1, 1, 2, 30, 40);
        glScissorIndexed(0, 1, 1, 2, 2);  // far from Lucid's pixels
        glScissorIndexed(1, 3, 4, 5, 6);
        glEnablei(GL_SCISSOR_TEST, 0);
        glEnablei(GL_SCISSOR_TEST, 1);
        glEnable(GL_BLEND);
        glBlendFuncSeparatei(0, GL_SRC_ALPHA, GL_DST_COLOR, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR);
        glBlendFuncSeparatei(1, GL_DST_ALPHA, GL_SRC_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glBlendEquationSeparatei(0, GL_FUNC_SUBTRACT, GL_MAX);
        glBlendEquationSeparatei(1, GL_MIN, GL_FUNC_REVERSE_SUBTRACT);
        glColorMaski(0, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glColorMaski(1, GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
        glBlendColor(0.1f, 0.2f, 0.3f, 0.4f);
        glClearColor(0.5f, 0.25f, 0.125f, 0.75f);
        glClearDepthf(0.25f);
        glClearStencil(7);

        glEnable(GL_DEPTH_TEST);  // with the target's depth cleared near, rejects everything
        glDepthMask(GL_FALSE);
        glDepthFunc(GL_NEVER);
        glDepthRangef(0.2f, 0.7f);
        glEnable(GL_STENCIL_TEST);  // the target's stencil is 0: rejects everything
        glStencilFuncSeparate(GL_FRONT, GL_EQUAL, 5, 0x0F);
        glStencilFuncSeparate(GL_BACK, GL_NOTEQUAL, 9, 0xF0);
        glStencilOpSeparate(GL_FRONT, GL_INCR, GL_DECR, GL_INVERT);
        glStencilOpSeparate(GL_BACK, GL_REPLACE, GL_INCR_WRAP, GL_DECR_WRAP);
        glStencilMaskSeparate(GL_FRONT, 0x3C);
        glStencilMaskSeparate(GL_BACK, 0xC3);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT_AND_BACK);  // culls every triangle
        glFrontFace(GL_CW);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);  // the host draws wireframe
        glEnable(GL_POLYGON_OFFSET_FILL);
        glEnable(GL_POLYGON_OFFSET_LINE);
        glPolygonOffset(2, 3);
        glLineWidth(3);
        glPointSize(4);
        glEnable(GL_PROGRAM_POINT_SIZE);
        glEnable(GL_FRAMEBUFFER_SRGB);
        glEnable(GL_PRIMITIVE_RESTART);
        glPrimitiveRestartIndex(2);
        glEnable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
        for (GLenum i = 0; i < 8; ++i) glEnable(GL_CLIP_DISTANCE0 + i);
        glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE);  // a D3D-style engine: flips y
        glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
        glPatchParameteri(GL_PATCH_VERTICES, 5);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 5);
        glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 9);
        glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
        glPixelStorei(GL_PACK_ALIGNMENT, 2);
        glPixelStorei(GL_PACK_ROW_LENGTH, 11);
        glPixelStorei(GL_PACK_SKIP_PIXELS, 4);
        glPixelStorei(GL_PACK_SKIP_ROWS, 6);
        glPixelStorei(GL_PACK_IMAGE_HEIGHT, 10);
        glPixelStorei(GL_PACK_SKIP_IMAGES, 2);
        glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
        glDisable(GL_DITHER);
        glDisable(GL_MULTISAMPLE);
        glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
        glEnable(GL_SAMPLE_ALPHA_TO_ONE);
        glEnable(GL_SAMPLE_COVERAGE);
        glSampleCoverage(0.5f, GL_TRUE);
        glEnable(GL_SAMPLE_MASK);
        glSampleMaski(0, 0x5);
        glEnable(GL_SAMPLE_SHADING);
        glMinSampleShading(0.5f);
        glEnable(GL_RASTERIZER_DISCARD);  // drops every primitive
        glEnable(GL_DEPTH_CLAMP);
        glEnable(GL_COLOR_LOGIC_OP);  // replaces blending
        glLogicOp(GL_XOR);
        glEnable(GL_POLYGON_SMOOTH);
        glEnable(GL_LINE_SMOOTH);
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        if (start_timer) glBeginQuery(GL_TIME_ELAPSED, timer);  // the host times its own frame
    }

    // What glReadPixels itself depends on, for reading the target back.
    std::vector<std::uint8_t> read_target() {
        glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glPixelStorei(GL_PACK_ROW_LENGTH, 0);
        glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_PACK_SKIP_ROWS, 0);
        glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo);
        std::vector<std::uint8_t> rgba(std::size_t{width} * height * 4);
        glReadnPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(rgba.size()), rgba.data());
        return rgba;
    }
};

// One frame's content: text, rects (plain, rounded with a border), a shadow,
// a rounded clip and, with an image atlas, an image.
void build_scene(DrawList& list, GlyphCache& cache, const Font& font, const char* text, ImageAtlas* images) {
    ASSERT_TRUE(list.add_shadow(6, 30, 30, 10, ShadowStyle{{0, 0, 0, 120}, 2, 0, 1, 1, CornerRadii::all(3)}));
    ASSERT_TRUE(list.add_rect(4.5, 2.25, 40.5, 12.5, Rgba8{40, 120, 220, 160}));
    RectStyle rounded;
    rounded.fill = {250, 200, 60, 255};
    rounded.radii = CornerRadii::all(4);
    rounded.border_width = 1.5f;
    rounded.border = {20, 20, 30, 255};
    ASSERT_TRUE(list.add_rect(50, 28, 40, 16, rounded));
    ASSERT_TRUE(list.push_clip(0, 0, 90, 40, CornerRadii::all(6)));
    auto line = layout_line(font, 13.5, decode_utf8(text));
    ASSERT_TRUE(line);
    TextStyle style;
    style.color = {20, 20, 30, 255};
    ASSERT_TRUE(list.add_text(cache, font, 13.5, *line, 2.3, 22, style));
    list.pop_clip();
    if (images) {
        std::vector<std::uint8_t> checker(8 * 8 * 4);
        for (std::size_t i = 0; i < 64; ++i) {
            const bool on = ((i % 8) / 2 + (i / 8) / 2) % 2 == 0;
            checker[i * 4 + 0] = on ? 230 : 10;
            checker[i * 4 + 1] = on ? 30 : 200;
            checker[i * 4 + 2] = 90;
            checker[i * 4 + 3] = on ? 255 : 128;
        }
        auto entry = images->insert(8, 8, checker);
        ASSERT_TRUE(entry) << entry.error().message;
        ASSERT_TRUE(list.add_image(70, 4, 16, 16, *entry));
    }
}

class GlGuestState : public test::GlTest {
protected:
    void expect_state_kept(const Snapshot& expected, const char* after) {
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "after " << after;
        const std::string diff = differences(expected, snapshot());
        EXPECT_TRUE(diff.empty()) << "after " << after << ", the host's state changed:\n" << diff;
    }
    const FrameDesc frame{width, height, BlendSpace::perceptual};
};

}  // namespace

TEST_F(GlGuestState, EveryHostStateSurvivesLucidFrames) {
    const Font font = test::load_font(test::dejavu_sans());
    Host host;
    const Snapshot defaults = snapshot();
    host.set_hostile_state(true);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "setting the host's state";
    const Snapshot hostile = snapshot();
    // Each state really was moved off its default, or the test would prove nothing about it.
    for (const auto& [name, value] : hostile) EXPECT_NE(value, defaults.at(name)) << name << " was left at its default";

    GlyphAtlas atlas(256, 64);
    GlyphCache cache(atlas);
    ImageAtlas images(64, 64);
    DrawList list;
    build_scene(list, cache, font, "Hostile host", nullptr);
    ASSERT_TRUE(renderer_->render(list, atlas, frame));
    EXPECT_EQ(renderer_->last_frame().atlas_bytes_uploaded, 256u * 64 * 3);  // the whole atlas went up
    expect_state_kept(hostile, "the first frame (whole atlas upload)");

    auto more = layout_line(font, 13.5, decode_utf8("QZ?"));  // glyphs not in the atlas yet
    ASSERT_TRUE(more);
    ASSERT_TRUE(list.add_text(cache, font, 13.5, *more, 60, 40, {}));
    ASSERT_TRUE(renderer_->render(list, atlas, frame));
    EXPECT_GT(renderer_->last_frame().atlas_bytes_uploaded, 0u);
    EXPECT_LT(renderer_->last_frame().atlas_bytes_uploaded, 256u * 64 * 3);  // only the new glyphs
    expect_state_kept(hostile, "a frame that uploads new glyphs");

    DrawList with_image;
    build_scene(with_image, cache, font, "Images too", &images);
    ASSERT_TRUE(renderer_->render(with_image, atlas, frame, &images));
    EXPECT_GT(renderer_->last_frame().atlas_bytes_uploaded, 0u);
    expect_state_kept(hostile, "a frame with an image atlas");

    const auto raw = list.flattened();
    ASSERT_TRUE(renderer_->render(raw, atlas, frame, list.clips()));
    expect_state_kept(hostile, "a frame of raw instances");

    ASSERT_TRUE(renderer_->render(with_image, atlas, {width, height, BlendSpace::linear_light}, &images));
    expect_state_kept(hostile, "a linear-light frame");

    // Occluded by a scene depth texture: unit 2, read through Lucid's own sampler.
    GLuint depth = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &depth);
    glTextureStorage2D(depth, 1, GL_DEPTH_COMPONENT24, width, height);
    std::vector<Instance> occluded = list.flattened();
    for (Instance& in : occluded) in.occlusion = pack_occlusion(0.5, 0.25f);
    ASSERT_TRUE(renderer_->render(occluded, atlas, {width, height, BlendSpace::perceptual, {depth, 0, 0}}, list.clips()));
    expect_state_kept(hostile, "a frame occluded by a scene depth texture");
    glDeleteTextures(1, &depth);

    DrawList empty;
    ASSERT_TRUE(renderer_->render(empty, atlas, frame));
    expect_state_kept(hostile, "an empty frame");

    {
        auto second = Renderer::create();  // uploads its empty image under the host's state
        ASSERT_TRUE(second) << second.error().message;
        expect_state_kept(hostile, "creating a renderer");
    }
    expect_state_kept(hostile, "destroying a renderer");

    // The host's timer was running throughout and still works.
    glEndQuery(GL_TIME_ELAPSED);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "ending the host's timer query";
}

TEST_F(GlGuestState, HostileStateGivesTheSamePixelsAsDefaultState) {
    const Font font = test::load_font(test::dejavu_sans());
    Host host;
    auto draw = [&](bool hostile) {
        // Fresh atlases each time: both frames upload every glyph and the image.
        GlyphAtlas atlas(256, 64);
        GlyphCache cache(atlas);
        ImageAtlas images(64, 64);
        DrawList list;
        build_scene(list, cache, font, "Wavy AV, 0.37", &images);
        host.clear_target(0.0f, 0);  // depth nearest, stencil 0: a hostile test rejects everything
        if (hostile) host.set_hostile_state(false);
        EXPECT_TRUE(renderer_->render(list, atlas, frame, &images));
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        return host.read_target();
    };
    const auto plain = draw(false);
    const auto guest = draw(true);
    EXPECT_EQ(test::max_channel_difference(plain, guest), 0);
    int drawn = 0;  // the scene really covers pixels
    for (std::size_t i = 0; i < plain.size(); i += 4) drawn += plain[i] != 245 || plain[i + 1] != 242;
    EXPECT_GT(drawn, 400);
}

TEST_F(GlGuestState, TimerReadsLeaveTheHostsQueryBufferAlone) {
    // Lucid times its frames (no host timer runs) and reads the result
    // into its own memory, never into the host's bound query buffer.
    Host host;
    const Font font = test::load_font(test::dejavu_sans());
    GlyphAtlas atlas(256, 64);
    GlyphCache cache(atlas);
    DrawList list;
    build_scene(list, cache, font, "timer", nullptr);
    host.clear_target(1.0f, 0);
    glBindBuffer(GL_QUERY_BUFFER, host.buffers[10]);
    ASSERT_TRUE(renderer_->render(list, atlas, frame));
    ASSERT_TRUE(renderer_->render(list, atlas, frame));  // reads the first frame's query if ready
    const std::uint64_t ns = renderer_->wait_for_gpu_time_ns();
    EXPECT_GT(ns, 0u);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    GLint bound = 0;
    glGetIntegerv(GL_QUERY_BUFFER_BINDING, &bound);
    EXPECT_EQ(static_cast<GLuint>(bound), host.buffers[10]);
    std::vector<std::uint8_t> contents(4096);
    glGetNamedBufferSubData(host.buffers[10], 0, static_cast<GLsizeiptr>(contents.size()), contents.data());
    for (std::size_t i = 0; i < contents.size(); ++i) ASSERT_EQ(contents[i], 0xA5) << "query buffer byte " << i;
}

// Issue #17's GL faults (tests/test_fault_gl.cpp has their errors and
// pixels): a frame refused for an atlas beyond GL_MAX_TEXTURE_SIZE and a
// renderer whose shaders do not build leave every host state as it was,
// raise no GL error, and the host's target keeps what was drawn before.
TEST_F(GlGuestState, FailingFramesAndShadersLeaveEveryHostStateAlone) {
    const Font font = test::load_font(test::dejavu_sans());
    Host host;
    host.clear_target(1.0f, 0);
    host.set_hostile_state(true);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "setting the host's state";
    const Snapshot hostile = snapshot();
    GlyphAtlas atlas(256, 64, 65535);
    GlyphCache cache(atlas);
    DrawList list;
    build_scene(list, cache, font, "Before the fault", nullptr);
    ASSERT_TRUE(renderer_->render(list, atlas, frame));
    expect_state_kept(hostile, "a frame before the fault");
    const auto before = host.read_target();
    host.set_hostile_state(false);  // reading the target moved the host's pack state: set it again

    const int wide = renderer_->capabilities().max_texture_size + 1;
    ASSERT_TRUE(atlas.insert(wide, 1, std::vector<std::uint8_t>(static_cast<std::size_t>(wide) * 3, 255)));
    auto refused = renderer_->render(list, atlas, frame);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, ErrorCode::gl_texture);
    expect_state_kept(hostile, "a frame refused for an atlas beyond GL_MAX_TEXTURE_SIZE");
    {
        ScopedUiShaderSources broken(nullptr, "#version 450 core\nvoid main() { broken }\n");
        auto r = Renderer::create();
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().code, ErrorCode::gl_shader);
    }
    expect_state_kept(hostile, "a renderer whose shader does not compile");
    EXPECT_EQ(host.read_target(), before);
    glEndQuery(GL_TIME_ELAPSED);  // the host's timer ran throughout
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

#include "examples/scene_host/scene_renderer.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/gtc/type_ptr.hpp>

namespace lucid::scene {
namespace {

constexpr const char* vertex_source = R"(#version 450 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_model_view;   // formed in double on the CPU
uniform mat3 u_normal;       // inverse transpose of u_model_view's 3x3
uniform mat4 u_projection;
out vec3 v_normal;
out vec2 v_uv;
void main() {
    v_normal = u_normal * a_normal;
    v_uv = a_uv;
    gl_Position = u_projection * (u_model_view * vec4(a_position, 1.0));
}
)";

// Mirrors scene_shading.hpp: keep the two in step.
constexpr const char* fragment_source = R"(#version 450 core
in vec3 v_normal;
in vec2 v_uv;
layout(binding = 0) uniform sampler2D u_base_color;  // SRGB8_ALPHA8: the GL decodes
uniform vec4 u_factor;
uniform vec3 u_light_dir;   // view space, the way the light travels
uniform vec3 u_light_color;
uniform vec3 u_ambient;
uniform vec4 u_highlight;   // rgb mixed over the lit colour by a; a = 1: a flat colour (edges)
layout(location = 0) out vec4 o_color;
float encode(float c) {
    c = clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? c * 12.92 : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}
void main() {
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;  // the back of a double-sided surface
    vec4 base = u_factor * texture(u_base_color, v_uv);
    float diffuse = max(dot(n, -normalize(u_light_dir)), 0.0);
    vec3 linear = base.rgb * (u_ambient + u_light_color * diffuse);
    linear = mix(linear, u_highlight.rgb, u_highlight.a);
    o_color = vec4(encode(linear.r), encode(linear.g), encode(linear.b), 1.0);
}
)";

// Picking: the node index + 1 of whatever covers the pixel.
constexpr const char* id_vertex_source = R"(#version 450 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model_view;
uniform mat4 u_projection;
void main() { gl_Position = u_projection * (u_model_view * vec4(a_position, 1.0)); }
)";
constexpr const char* id_fragment_source = R"(#version 450 core
uniform uint u_id;
layout(location = 0) out uint o_id;
void main() { o_id = u_id; }
)";

Error gl_error(const std::string& what) { return make_error(ErrorCode::gl_shader, what); }

Result<GLuint> compile(GLenum type, const char* source) {
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        return gl_error(std::string("scene shader failed to compile: ") + log);
    }
    return shader;
}

Result<GLuint> link(const char* vertex, const char* fragment) {
    auto vs = compile(GL_VERTEX_SHADER, vertex);
    if (!vs) return vs.error();
    auto fs = compile(GL_FRAGMENT_SHADER, fragment);
    if (!fs) {
        glDeleteShader(*vs);
        return fs.error();
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, *vs);
    glAttachShader(program, *fs);
    glLinkProgram(program);
    glDeleteShader(*vs);
    glDeleteShader(*fs);
    GLint linked = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    if (!linked) {
        glDeleteProgram(program);
        return gl_error("scene shader program failed to link");
    }
    return program;
}

int valid_or(int value, std::initializer_list<int> allowed, int fallback) {
    for (int a : allowed)
        if (value == a) return value;
    return fallback;
}

struct SavedState {
    GLint program, vao, viewport[4], front_face, depth_func, active_texture, texture0;
    GLboolean depth_test, cull_face, depth_mask, framebuffer_srgb;
    SavedState() {
        glGetIntegerv(GL_CURRENT_PROGRAM, &program);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
        glGetIntegerv(GL_VIEWPORT, viewport);
        glGetIntegerv(GL_FRONT_FACE, &front_face);
        glGetIntegerv(GL_DEPTH_FUNC, &depth_func);
        glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture);
        glActiveTexture(GL_TEXTURE0);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture0);
        depth_test = glIsEnabled(GL_DEPTH_TEST);
        cull_face = glIsEnabled(GL_CULL_FACE);
        framebuffer_srgb = glIsEnabled(GL_FRAMEBUFFER_SRGB);
        glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
    }
    ~SavedState() {
        glUseProgram(static_cast<GLuint>(program));
        glBindVertexArray(static_cast<GLuint>(vao));
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        glFrontFace(static_cast<GLenum>(front_face));
        glDepthFunc(static_cast<GLenum>(depth_func));
        glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture0));
        glActiveTexture(static_cast<GLenum>(active_texture));
        depth_test ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
        cull_face ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE);
        framebuffer_srgb ? glEnable(GL_FRAMEBUFFER_SRGB) : glDisable(GL_FRAMEBUFFER_SRGB);
        glDepthMask(depth_mask);
    }
};

bool finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// Both passes (colour and IDs) take the same frame and depth state.
Status check_frame(const SceneFrame& frame) {
    if (frame.width < 1 || frame.height < 1)
        return make_error(ErrorCode::invalid_argument, "scene viewport " + std::to_string(frame.width) + "x" +
                                                           std::to_string(frame.height) + " is empty");
    if (!finite(frame.view) || !finite(glm::dmat4(frame.projection)))
        return make_error(ErrorCode::invalid_argument, "scene view or projection holds NaN or infinity");
    return Ok{};
}

void begin_depth_pass(const SceneFrame& frame) {
    glViewport(frame.x, frame.y, frame.width, frame.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
}

}  // namespace

Result<SceneRenderer> SceneRenderer::create(const SceneDescription& scene) {
    SceneRenderer r;
    auto program = link(vertex_source, fragment_source);
    if (!program) return program.error();
    r.program_ = *program;
    auto id_program = link(id_vertex_source, id_fragment_source);
    if (!id_program) return id_program.error();
    r.id_program_ = *id_program;
    r.u_id_model_view_ = glGetUniformLocation(r.id_program_, "u_model_view");
    r.u_id_projection_ = glGetUniformLocation(r.id_program_, "u_projection");
    r.u_id_ = glGetUniformLocation(r.id_program_, "u_id");
    r.u_model_view_ = glGetUniformLocation(r.program_, "u_model_view");
    r.u_normal_ = glGetUniformLocation(r.program_, "u_normal");
    r.u_projection_ = glGetUniformLocation(r.program_, "u_projection");
    r.u_factor_ = glGetUniformLocation(r.program_, "u_factor");
    r.u_light_dir_ = glGetUniformLocation(r.program_, "u_light_dir");
    r.u_light_color_ = glGetUniformLocation(r.program_, "u_light_color");
    r.u_ambient_ = glGetUniformLocation(r.program_, "u_ambient");
    r.u_highlight_ = glGetUniformLocation(r.program_, "u_highlight");

    // Textures: sRGB storage with a full mip chain, the glTF sampler's state.
    for (const auto& t : scene.textures) {
        if (t.image < 0 || static_cast<std::size_t>(t.image) >= scene.images.size())
            return make_error(ErrorCode::invalid_argument,
                              "a texture refers to image " + std::to_string(t.image) + ", which does not exist");
        const auto& img = scene.images[static_cast<std::size_t>(t.image)];
        if (img.width < 1 || img.height < 1 ||
            img.rgba.size() != static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4)
            return make_error(ErrorCode::invalid_argument, "image '" + img.name + "' has an inconsistent size");
        GLuint tex = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &tex);
        r.textures_.push_back(tex);
        const int levels = 1 + static_cast<int>(std::floor(std::log2(std::max(img.width, img.height))));
        glTextureStorage2D(tex, levels, GL_SRGB8_ALPHA8, img.width, img.height);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage2D(tex, 0, 0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glGenerateTextureMipmap(tex);
        const int min_filter = valid_or(t.sampler.min_filter,
                                        {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                         GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR},
                                        GL_LINEAR_MIPMAP_LINEAR);
        const int wraps[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT};
        glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, min_filter);
        glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, valid_or(t.sampler.mag_filter, {GL_NEAREST, GL_LINEAR}, GL_LINEAR));
        glTextureParameteri(tex, GL_TEXTURE_WRAP_S, valid_or(t.sampler.wrap_s, {wraps[0], wraps[1], wraps[2]}, GL_REPEAT));
        glTextureParameteri(tex, GL_TEXTURE_WRAP_T, valid_or(t.sampler.wrap_t, {wraps[0], wraps[1], wraps[2]}, GL_REPEAT));
        r.uploaded_bytes_ += img.rgba.size();
    }
    const std::uint8_t white[4] = {255, 255, 255, 255};
    glCreateTextures(GL_TEXTURE_2D, 1, &r.white_);
    glTextureStorage2D(r.white_, 1, GL_SRGB8_ALPHA8, 1, 1);
    glTextureSubImage2D(r.white_, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);

    for (const auto& m : scene.materials) {
        GLuint tex = r.white_;
        if (m.base_color_texture >= 0) {
            if (static_cast<std::size_t>(m.base_color_texture) >= r.textures_.size())
                return make_error(ErrorCode::invalid_argument,
                                  "material '" + m.name + "' refers to a texture that does not exist");
            tex = r.textures_[static_cast<std::size_t>(m.base_color_texture)];
        }
        r.materials_.push_back({m.base_color_factor, tex, m.double_sided});
    }
    r.materials_.push_back({glm::vec4(1.0f), r.white_, false});  // glTF's default material

    // One interleaved vertex buffer (position, normal, uv) and one index buffer for all primitives.
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<std::pair<std::int32_t, std::uint32_t>> offsets;  // base vertex, first index
    for (const auto& p : scene.primitives) {
        if (p.normals.size() != p.positions.size() || (!p.texcoords.empty() && p.texcoords.size() != p.positions.size()))
            return make_error(ErrorCode::invalid_argument, p.label + ": attribute counts differ");
        for (std::uint32_t i : p.indices)
            if (i >= p.positions.size())
                return make_error(ErrorCode::invalid_argument, p.label + ": an index is beyond its vertices");
        if (vertices.size() / 8 + p.positions.size() > static_cast<std::size_t>(INT32_MAX))
            return make_error(ErrorCode::invalid_argument, "the scene has more vertices than one buffer can hold");
        offsets.emplace_back(static_cast<std::int32_t>(vertices.size() / 8), static_cast<std::uint32_t>(indices.size()));
        for (std::size_t v = 0; v < p.positions.size(); ++v) {
            const glm::vec2 uv = p.texcoords.empty() ? glm::vec2(0.0f) : p.texcoords[v];
            vertices.insert(vertices.end(), {p.positions[v].x, p.positions[v].y, p.positions[v].z, p.normals[v].x,
                                             p.normals[v].y, p.normals[v].z, uv.x, uv.y});
        }
        indices.insert(indices.end(), p.indices.begin(), p.indices.end());
    }
    glCreateVertexArrays(1, &r.vao_);
    if (!vertices.empty() && !indices.empty()) {
        glCreateBuffers(1, &r.vertex_buffer_);
        glNamedBufferStorage(r.vertex_buffer_, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                             vertices.data(), 0);
        glCreateBuffers(1, &r.index_buffer_);
        glNamedBufferStorage(r.index_buffer_, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                             indices.data(), 0);
        r.uploaded_bytes_ += vertices.size() * sizeof(float) + indices.size() * sizeof(std::uint32_t);
        glVertexArrayVertexBuffer(r.vao_, 0, r.vertex_buffer_, 0, 8 * sizeof(float));
        glVertexArrayElementBuffer(r.vao_, r.index_buffer_);
        for (GLuint a = 0; a < 3; ++a) {
            glEnableVertexArrayAttrib(r.vao_, a);
            glVertexArrayAttribFormat(r.vao_, a, a == 2 ? 2 : 3, GL_FLOAT, GL_FALSE, a * 3 * sizeof(float));
            glVertexArrayAttribBinding(r.vao_, a, 0);
        }
    }

    for (const auto& item : scene.draw_items) {
        if (item.primitive < 0 || static_cast<std::size_t>(item.primitive) >= scene.primitives.size())
            return make_error(ErrorCode::invalid_argument, "a draw item refers to a primitive that does not exist");
        if (!finite(item.world))
            return make_error(ErrorCode::invalid_argument, "node '" + item.node_name + "' has a non-finite transform");
        const auto& p = scene.primitives[static_cast<std::size_t>(item.primitive)];
        r.item_of_draw_.push_back(p.indices.empty() ? -1 : static_cast<int>(r.items_.size()));
        if (p.indices.empty()) continue;
        const int material = p.material >= 0 && static_cast<std::size_t>(p.material) < scene.materials.size()
                                 ? p.material
                                 : static_cast<int>(r.materials_.size()) - 1;
        const auto [base, first] = offsets[static_cast<std::size_t>(item.primitive)];
        r.items_.push_back({item.world, glm::determinant(glm::dmat3(item.world)) < 0.0, base, first,
                            static_cast<std::uint32_t>(p.indices.size()), material, item.node});
    }
    if (GLenum e = glGetError(); e != GL_NO_ERROR)
        return make_error(ErrorCode::gl_shader, "uploading the scene raised GL error " + std::to_string(e));
    return r;
}

Status SceneRenderer::draw(const SceneFrame& frame) {
    if (auto ok = check_frame(frame); !ok) return ok;
    SavedState saved;
    begin_depth_pass(frame);
    glDisable(GL_FRAMEBUFFER_SRGB);  // the shader encodes
    glUseProgram(program_);
    glBindVertexArray(vao_);
    glUniformMatrix4fv(u_projection_, 1, GL_FALSE, glm::value_ptr(frame.projection));
    const glm::vec3 light_dir(glm::dmat3(frame.view) * glm::dvec3(frame.light.direction));
    glUniform3fv(u_light_dir_, 1, glm::value_ptr(light_dir));
    glUniform3fv(u_light_color_, 1, glm::value_ptr(frame.light.color));
    glUniform3fv(u_ambient_, 1, glm::value_ptr(frame.light.ambient));
    glActiveTexture(GL_TEXTURE0);
    draw_calls_ = 0;
    draw_items(frame, false);
    if (frame.wireframe) {
        // The edges over the faces: lines pulled towards the eye a little.
        GLint polygon_mode[2] = {GL_FILL, GL_FILL};
        glGetIntegerv(GL_POLYGON_MODE, polygon_mode);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glEnable(GL_POLYGON_OFFSET_LINE);
        glPolygonOffset(-1.0f, -1.0f);
        glDepthFunc(GL_LEQUAL);
        draw_items(frame, true);
        glDisable(GL_POLYGON_OFFSET_LINE);
        glPolygonMode(GL_FRONT_AND_BACK, static_cast<GLenum>(polygon_mode[0]));
    }
    return Ok{};
}

void SceneRenderer::draw_items(const SceneFrame& frame, bool wire_pass) {
    const glm::vec4 none(0.0f), wire(frame.wire_color, 1.0f);
    for (const auto& item : items_) {
        const Material& m = materials_[static_cast<std::size_t>(item.material)];
        const glm::dmat4 model_view = frame.view * item.world;  // in double: see SceneFrame::view
        const glm::mat3 normal(glm::transpose(glm::inverse(glm::dmat3(model_view))));
        const glm::mat4 mv(model_view);
        glUniformMatrix4fv(u_model_view_, 1, GL_FALSE, glm::value_ptr(mv));
        glUniformMatrix3fv(u_normal_, 1, GL_FALSE, glm::value_ptr(normal));
        glUniform4fv(u_factor_, 1, glm::value_ptr(m.factor));
        const glm::vec4 tint = wire_pass ? wire : item.node == frame.highlight_node && item.node >= 0 ? frame.highlight : none;
        glUniform4fv(u_highlight_, 1, glm::value_ptr(tint));
        glBindTexture(GL_TEXTURE_2D, m.texture);
        if (m.double_sided) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        }
        glFrontFace(item.mirrored ? GL_CW : GL_CCW);
        glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(item.index_count), GL_UNSIGNED_INT,
                                 reinterpret_cast<const void*>(static_cast<std::uintptr_t>(item.first_index) * 4),
                                 item.base_vertex);
        ++draw_calls_;
    }
}

Status SceneRenderer::draw_ids(const SceneFrame& frame) {
    if (auto ok = check_frame(frame); !ok) return ok;
    SavedState saved;
    begin_depth_pass(frame);
    glDisable(GL_CULL_FACE);  // a pick hits what shows, from either side
    glUseProgram(id_program_);
    glBindVertexArray(vao_);
    glUniformMatrix4fv(u_id_projection_, 1, GL_FALSE, glm::value_ptr(frame.projection));
    for (const auto& item : items_) {
        const glm::mat4 mv(frame.view * item.world);
        glUniformMatrix4fv(u_id_model_view_, 1, GL_FALSE, glm::value_ptr(mv));
        glUniform1ui(u_id_, static_cast<GLuint>(item.node + 1));
        glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(item.index_count), GL_UNSIGNED_INT,
                                 reinterpret_cast<const void*>(static_cast<std::uintptr_t>(item.first_index) * 4),
                                 item.base_vertex);
    }
    return Ok{};
}

Status SceneRenderer::set_world(std::size_t item, const glm::dmat4& world) {
    if (item >= item_of_draw_.size())
        return make_error(ErrorCode::invalid_argument, "draw item " + std::to_string(item) + " does not exist");
    if (!finite(world)) return make_error(ErrorCode::invalid_argument, "a world transform holds NaN or infinity");
    if (const int i = item_of_draw_[item]; i >= 0) {
        items_[static_cast<std::size_t>(i)].world = world;
        items_[static_cast<std::size_t>(i)].mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
    }
    return Ok{};
}

Status SceneRenderer::set_material_factor(std::size_t material, const glm::vec4& factor) {
    if (material + 1 >= materials_.size())  // the last is glTF's default material
        return make_error(ErrorCode::invalid_argument, "material " + std::to_string(material) + " does not exist");
    materials_[material].factor = factor;
    return Ok{};
}

SceneRenderer::SceneRenderer(SceneRenderer&& o) noexcept
    : program_(o.program_), vao_(o.vao_), vertex_buffer_(o.vertex_buffer_), index_buffer_(o.index_buffer_),
      white_(o.white_), textures_(std::move(o.textures_)), materials_(std::move(o.materials_)),
      items_(std::move(o.items_)), item_of_draw_(std::move(o.item_of_draw_)), draw_calls_(o.draw_calls_), uploaded_bytes_(o.uploaded_bytes_),
      u_model_view_(o.u_model_view_), u_normal_(o.u_normal_), u_projection_(o.u_projection_),
      u_factor_(o.u_factor_), u_light_dir_(o.u_light_dir_), u_light_color_(o.u_light_color_),
      u_ambient_(o.u_ambient_) {
    id_program_ = o.id_program_;
    u_id_model_view_ = o.u_id_model_view_;
    u_id_projection_ = o.u_id_projection_;
    u_id_ = o.u_id_;
    u_highlight_ = o.u_highlight_;
    o.id_program_ = 0;
    o.program_ = o.vao_ = o.vertex_buffer_ = o.index_buffer_ = o.white_ = 0;
    o.textures_.clear();
}

SceneRenderer::~SceneRenderer() { release(); }

void SceneRenderer::release() {
    if (program_) glDeleteProgram(program_);
    if (id_program_) glDeleteProgram(id_program_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (vertex_buffer_) glDeleteBuffers(1, &vertex_buffer_);
    if (index_buffer_) glDeleteBuffers(1, &index_buffer_);
    if (white_) glDeleteTextures(1, &white_);
    if (!textures_.empty()) glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    id_program_ = program_ = vao_ = vertex_buffer_ = index_buffer_ = white_ = 0;
    textures_.clear();
}

}  // namespace lucid::scene

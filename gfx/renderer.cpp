#include <lucid/gfx/renderer.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <epoxy/gl.h>

#include "gfx/atlas_texture.hpp"
#include "gfx/gl_program.hpp"
#include "gfx/gl_state_guard.hpp"
#include "gfx/instance_buffer.hpp"

namespace lucid {

namespace {

// The attribute layout of lucid::Instance (see the static_asserts there).
void describe_instance_layout(GLuint vao, GLuint buffer) {
    glVertexArrayVertexBuffer(vao, 0, buffer, 0, sizeof(Instance));
    glVertexArrayBindingDivisor(vao, 0, 1);
    struct Attribute { GLuint location; GLint size; GLenum type; bool integer; bool normalized; GLuint offset; };
    const Attribute attributes[] = {
        {0, 4, GL_FLOAT, false, false, offsetof(Instance, x)},
        {1, 4, GL_UNSIGNED_SHORT, true, false, offsetof(Instance, atlas_x)},
        {2, 4, GL_UNSIGNED_BYTE, false, true, offsetof(Instance, color)},
        {3, 4, GL_UNSIGNED_BYTE, false, true, offsetof(Instance, color2)},
        {4, 2, GL_FLOAT, false, false, offsetof(Instance, param0)},
        {5, 1, GL_UNSIGNED_SHORT, true, false, offsetof(Instance, clip)},
        {6, 2, GL_UNSIGNED_BYTE, true, false, offsetof(Instance, kind)},
        {7, 1, GL_UNSIGNED_INT, true, false, offsetof(Instance, occlusion)},
    };
    for (const Attribute& a : attributes) {
        glEnableVertexArrayAttrib(vao, a.location);
        if (a.integer) glVertexArrayAttribIFormat(vao, a.location, a.size, a.type, a.offset);
        else glVertexArrayAttribFormat(vao, a.location, a.size, a.type, a.normalized ? GL_TRUE : GL_FALSE, a.offset);
        glVertexArrayAttribBinding(vao, a.location, 0);
    }
}

// ui.vert's and ui.frag's LUCID_DECODE: which program draws a blend space.
int decode_uniform(BlendSpace space) {
    switch (space) {
        case BlendSpace::linear_light: return 1;
        case BlendSpace::gamma22: return 2;
        case BlendSpace::perceptual: break;
    }
    return 0;
}

void GLAPIENTRY forward_debug_message(GLenum, GLenum, GLuint, GLenum severity, GLsizei length,
                                      const GLchar* message, const void* user) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    const auto* log = static_cast<const std::function<void(std::string_view)>*>(user);
    (*log)(std::string_view(message, length > 0 ? static_cast<std::size_t>(length) : std::strlen(message)));
}

}  // namespace

struct Renderer::Impl {
    explicit Impl(const RendererDesc& d) : desc(d), instances(d.upload) {}
    ~Impl() {
        for (const Program& p : programs)
            if (p.id) glDeleteProgram(p.id);
        if (vao) glDeleteVertexArrays(1, &vao);
        if (clip_buffer) glDeleteBuffers(1, &clip_buffer);
        if (depth_sampler) glDeleteSamplers(1, &depth_sampler);
        if (queries[0]) glDeleteQueries(2, queries.data());
        if (desc.debug_log && debug_installed) glDebugMessageCallback(nullptr, nullptr);
    }

    // Uploads the clip table; entry 0 ("no clip") always exists.
    std::size_t upload_clips(std::span<const ClipRect> clips) {
        static const ClipRect none{};
        if (clips.empty()) clips = std::span<const ClipRect>(&none, 1);
        const std::size_t bytes = clips.size_bytes();
        if (bytes > clip_capacity) {
            clip_capacity = bytes * 2;
            glNamedBufferData(clip_buffer, static_cast<GLsizeiptr>(clip_capacity), nullptr, GL_DYNAMIC_DRAW);
        }
        glNamedBufferSubData(clip_buffer, 0, static_cast<GLsizeiptr>(bytes), clips.data());
        return bytes;
    }

    // One program per colour decode (decode_uniform) and per scene depth
    // bound or not, each built on the first frame that needs it (the
    // perceptual one without depth by create()): both are constants of it.
    struct Program {
        GLuint id = 0;
        GLint u_target_size = -1;
        GLint u_scene_depth_origin = -1, u_scene_depth_size = -1;  // -1 without scene depth
    };
    std::array<Program, 6> programs{};
    static std::size_t program_index(UiProgramVariant v) { return static_cast<std::size_t>(v.decode * 2 + v.scene_depth); }
    Status ensure_program(UiProgramVariant variant) {
        Program& p = programs[program_index(variant)];
        if (p.id) return Ok{};
        auto built = build_ui_program(variant);
        if (!built) return built.error();
        p.id = *built;
        p.u_target_size = glGetUniformLocation(p.id, "u_target_size");
        p.u_scene_depth_origin = glGetUniformLocation(p.id, "u_scene_depth_origin");
        p.u_scene_depth_size = glGetUniformLocation(p.id, "u_scene_depth_size");
        return Ok{};
    }

    RendererDesc desc;
    GLuint vao = 0, clip_buffer = 0;
    GLuint depth_sampler = 0;  // texelFetch of the scene depth, whatever the texture's own compare mode
    std::size_t clip_capacity = 0;
    InstanceBuffer instances;
    AtlasTexture glyph_texture{3, false};
    AtlasTexture image_texture{4, true};
    AtlasTexture empty_image{4, false};
    // Where each layer of the last uploaded DrawList starts and how long it is.
    std::array<std::size_t, layer_count> layer_offset{}, layer_size{};
    bool layers_valid = false;
    std::uint64_t last_list = 0;  // DrawList::id() of the last list uploaded
    std::array<GLuint, 2> queries{};
    int query_frame = 0;        // frames issued
    bool debug_installed = false;
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&& o) noexcept : impl_(std::move(o.impl_)), caps_(std::move(o.caps_)), stats_(o.stats_) {}
Renderer::~Renderer() = default;

Result<Renderer> Renderer::create(RendererDesc desc) {
    GlCapabilities caps = query_gl_capabilities();
    if (auto ok = require_gl_capabilities(caps); !ok) return ok.error();
    auto impl = std::make_unique<Impl>(desc);
    Impl& r = *impl;
    if (auto ok = r.ensure_program({decode_uniform(BlendSpace::perceptual), false}); !ok) return ok.error();
    glCreateSamplers(1, &r.depth_sampler);
    glSamplerParameteri(r.depth_sampler, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glSamplerParameteri(r.depth_sampler, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(r.depth_sampler, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCreateVertexArrays(1, &r.vao);
    describe_instance_layout(r.vao, 0);  // the buffer is attached per frame
    glCreateBuffers(1, &r.clip_buffer);
    glCreateQueries(GL_TIME_ELAPSED, 2, r.queries.data());
    {
        GlStateGuard guard;  // the upload's unpack state is the application's
        guard.prepare_upload();
        const std::uint8_t transparent[4] = {0, 0, 0, 0};
        auto uploaded = r.empty_image.update(GlyphAtlas::Dirty{{0, 0, 1, 1}, true}, transparent, 1, 1);
        if (!uploaded) return uploaded.error();
    }
    if (r.desc.debug_log) {
        glEnable(GL_DEBUG_OUTPUT);
        glDebugMessageCallback(forward_debug_message, &r.desc.debug_log);
        r.debug_installed = true;
    }
    Renderer renderer(std::move(impl));
    renderer.caps_ = std::move(caps);
    return renderer;
}

std::uint64_t Renderer::wait_for_gpu_time_ns() {
    if (!impl_ || impl_->query_frame == 0) return 0;
    GLuint64 ns = 0;
    // A bound query buffer would receive the result instead of `ns`.
    GLint query_buffer = 0;
    glGetIntegerv(GL_QUERY_BUFFER_BINDING, &query_buffer);
    if (query_buffer) glBindBuffer(GL_QUERY_BUFFER, 0);
    glGetQueryObjectui64v(impl_->queries[(impl_->query_frame - 1) % 2], GL_QUERY_RESULT, &ns);
    if (query_buffer) glBindBuffer(GL_QUERY_BUFFER, static_cast<GLuint>(query_buffer));
    return ns;
}

namespace {

// An atlas the context cannot hold as one texture fails the frame before
// its dirty rectangles are taken, so a later frame still uploads them.
Status check_atlas_size(const char* what, int width, int height, int max_side) {
    if (width <= max_side && height <= max_side) return Ok{};
    return make_error(ErrorCode::gl_texture, std::string(what) + " of " + std::to_string(width) + "x" +
                                                 std::to_string(height) +
                                                 " texels exceeds the context's GL_MAX_TEXTURE_SIZE of " +
                                                 std::to_string(max_side) +
                                                 " (give the atlas a max_side of at most that); nothing was drawn");
}

Status check_atlases(const GlyphAtlas& glyphs, const ImageAtlas* images, int max_side) {
    if (auto ok = check_atlas_size("the glyph atlas", glyphs.width(), glyphs.height(), max_side); !ok) return ok;
    if (images) return check_atlas_size("the image atlas", images->width(), images->height(), max_side);
    return Ok{};
}

Status check_frame(const FrameDesc& frame) {
    if (frame.width < 1 || frame.height < 1) {
        return make_error(ErrorCode::invalid_argument, "frame size must be at least 1x1 px");
    }
    if (frame.blend != BlendSpace::perceptual && frame.blend != BlendSpace::linear_light &&
        frame.blend != BlendSpace::gamma22) {
        return make_error(ErrorCode::invalid_argument, "frame blend space " +
                                                           std::to_string(static_cast<int>(frame.blend)) +
                                                           " is not perceptual, linear_light or gamma22");
    }
    return Ok{};
}

// The scene depth as ui.frag reads it: the texture, its size, and its
// texel (0, 0) on the framebuffer in GL's y-up pixels.
struct DepthBinding {
    GLuint texture = 0;
    GLint origin_x = 0, origin_y = 0, width = 0, height = 0;
};

bool is_depth_format(GLint format) {
    switch (format) {
        case GL_DEPTH_COMPONENT: case GL_DEPTH_COMPONENT16: case GL_DEPTH_COMPONENT24: case GL_DEPTH_COMPONENT32:
        case GL_DEPTH_COMPONENT32F: case GL_DEPTH_STENCIL: case GL_DEPTH24_STENCIL8: case GL_DEPTH32F_STENCIL8:
            return true;
        default:
            return false;
    }
}

bool attached_to_draw_framebuffer(GLuint texture) {
    GLint fbo = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
    if (fbo == 0) return false;  // the default framebuffer has no texture attachments
    for (GLenum attachment : {GL_DEPTH_ATTACHMENT, GL_STENCIL_ATTACHMENT}) {
        GLint type = GL_NONE, name = 0;
        glGetNamedFramebufferAttachmentParameteriv(static_cast<GLuint>(fbo), attachment,
                                                   GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
        if (type != GL_TEXTURE) continue;
        glGetNamedFramebufferAttachmentParameteriv(static_cast<GLuint>(fbo), attachment,
                                                   GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
        if (static_cast<GLuint>(name) == texture) return true;
    }
    return false;
}

Result<DepthBinding> resolve_scene_depth(const FrameDesc& frame) {
    const SceneDepth& d = frame.scene_depth;
    if (d.texture == 0) return DepthBinding{};
    const std::string what = "frame scene depth: texture " + std::to_string(d.texture);
    auto bad = [&](const std::string& why) { return make_error(ErrorCode::invalid_argument, what + why); };
    if (!glIsTexture(d.texture)) return bad(" is not a texture");
    GLint target = 0, format = 0, width = 0, height = 0;
    glGetTextureParameteriv(d.texture, GL_TEXTURE_TARGET, &target);
    if (target != GL_TEXTURE_2D) return bad(" is not a GL_TEXTURE_2D");
    glGetTextureLevelParameteriv(d.texture, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    glGetTextureLevelParameteriv(d.texture, 0, GL_TEXTURE_WIDTH, &width);
    glGetTextureLevelParameteriv(d.texture, 0, GL_TEXTURE_HEIGHT, &height);
    if (width < 1 || height < 1) return bad(" has no level 0");
    if (!is_depth_format(format)) return bad(" does not have a depth format");
    if (format == GL_DEPTH_STENCIL || format == GL_DEPTH24_STENCIL8 || format == GL_DEPTH32F_STENCIL8) {
        GLint mode = GL_DEPTH_COMPONENT;
        glGetTextureParameteriv(d.texture, GL_DEPTH_STENCIL_TEXTURE_MODE, &mode);
        if (mode != GL_DEPTH_COMPONENT) return bad(" reads stencil (GL_DEPTH_STENCIL_TEXTURE_MODE), not depth");
    }
    if (attached_to_draw_framebuffer(d.texture)) {
        return bad(" is attached to the bound draw framebuffer; reading it while drawing there is undefined in GL");
    }
    // y down on the target to GL's y up: the texture's bottom row is its texel row 0.
    const double origin_y = static_cast<double>(frame.height) - d.y - height;
    if (std::abs(static_cast<double>(d.x)) > 1 << 24 || std::abs(origin_y) > 1 << 24) {
        return bad(" is placed beyond 2^24 px");
    }
    return DepthBinding{d.texture, d.x, static_cast<GLint>(origin_y), width, height};
}


}  // namespace

// Everything but the instance upload, shared by both entry points.
class FrameScope {
public:
    FrameScope(Renderer::Impl& r, FrameStats& stats) : r_(r), stats_(stats) {}

    // Before anything else of the frame: an error leaves the renderer's
    // buffers, the list, the target and last_frame() as the previous frame
    // left them (an atlas texture refused storage is tried again next frame).
    Status upload_atlases(GlyphAtlas& glyphs, ImageAtlas* images) {
        guard_.prepare_upload();
        auto glyph_bytes = r_.glyph_texture.update(glyphs.take_dirty(), glyphs.pixels(), glyphs.width(), glyphs.height());
        if (!glyph_bytes) return glyph_bytes.error();
        std::size_t bytes = *glyph_bytes;
        if (images) {
            auto image_bytes =
                r_.image_texture.update(images->take_dirty(), images->pixels(), images->width(), images->height());
            if (!image_bytes) return image_bytes.error();
            bytes += *image_bytes;
        }
        stats_ = FrameStats{};
        stats_.atlas_bytes_uploaded = bytes;
        image_texture_ = images ? r_.image_texture.id() : r_.empty_image.id();
        stats_.atlas_occupancy = glyphs.occupancy();
        r_.instances.begin_writes();
        return Ok{};
    }

    void draw(std::size_t count, const FrameDesc& frame, const DepthBinding& depth) {
        stats_.instances = count;
        // The previous frame's GPU time, if the driver has it: never stall.
        if (r_.query_frame > 0) {
            const GLuint last = r_.queries[(r_.query_frame - 1) % 2];
            GLint ready = 0;
            glGetQueryObjectiv(last, GL_QUERY_RESULT_AVAILABLE, &ready);
            GLuint64 ns = 0;
            if (ready) glGetQueryObjectui64v(last, GL_QUERY_RESULT, &ns);
            stats_.gpu_time_ns = ns;
        }
        if (count == 0) return;
        guard_.draw_state(frame.width, frame.height, blends_in_linear_light(frame.blend));

        const Renderer::Impl::Program& program =
            r_.programs[Renderer::Impl::program_index({decode_uniform(frame.blend), depth.texture != 0})];
        glUseProgram(program.id);
        glProgramUniform2f(program.id, program.u_target_size, static_cast<float>(frame.width),
                           static_cast<float>(frame.height));
        glBindTextureUnit(0, r_.glyph_texture.id());
        glBindTextureUnit(1, image_texture_);
        // Without a depth texture unit 2 keeps the application's (never
        // read: that program has no occlusion test); glBindTextureUnit(2, 0) would
        // unbind every target of the unit.
        if (depth.texture) glBindTextureUnit(2, depth.texture);
        glBindSampler(0, 0);
        glBindSampler(1, 0);
        glBindSampler(2, r_.depth_sampler);
        glProgramUniform2i(program.id, program.u_scene_depth_origin, depth.origin_x, depth.origin_y);
        glProgramUniform2i(program.id, program.u_scene_depth_size, depth.width, depth.height);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, r_.clip_buffer);
        glVertexArrayVertexBuffer(r_.vao, 0, r_.instances.id(), 0, sizeof(Instance));
        glBindVertexArray(r_.vao);
        // GL runs one GL_TIME_ELAPSED query at a time: while the
        // application's runs, this frame goes untimed (ending ours would end its).
        const bool timed = !guard_.application_timer_running();
        if (timed) glBeginQuery(GL_TIME_ELAPSED, r_.queries[r_.query_frame % 2]);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(count));
        if (timed) {
            glEndQuery(GL_TIME_ELAPSED);
            ++r_.query_frame;
        }
        ++stats_.draw_calls;
        r_.instances.end_frame();
    }

private:
    Renderer::Impl& r_;
    FrameStats& stats_;
    GLuint image_texture_ = 0;
    GlStateGuard guard_;  // restores the application's state last
};

Status Renderer::render(std::span<const Instance> instances, GlyphAtlas& glyphs, const FrameDesc& frame,
                        std::span<const ClipRect> clips, ImageAtlas* images) {
    if (auto ok = check_frame(frame); !ok) return ok;
    auto depth = resolve_scene_depth(frame);
    if (!depth) return depth.error();
    Impl& r = *impl_;
    if (auto ok = check_atlases(glyphs, images, caps_.max_texture_size); !ok) return ok;
    if (auto ok = r.ensure_program({decode_uniform(frame.blend), depth->texture != 0}); !ok) return ok;
    FrameScope scope(r, stats_);
    if (auto ok = scope.upload_atlases(glyphs, images); !ok) return ok;
    r.instances.reserve(instances.size_bytes());
    r.instances.write(0, instances.data(), instances.size_bytes());
    r.layers_valid = false;  // the buffer no longer holds a DrawList's layers
    stats_.instance_bytes_uploaded = instances.size_bytes();
    stats_.clip_bytes_uploaded = r.upload_clips(clips);
    scope.draw(instances.size(), frame, *depth);
    return Ok{};
}

Status Renderer::render(DrawList& list, GlyphAtlas& glyphs, const FrameDesc& frame, ImageAtlas* images) {
    if (auto ok = check_frame(frame); !ok) return ok;
    auto depth = resolve_scene_depth(frame);
    if (!depth) return depth.error();
    Impl& r = *impl_;
    if (auto ok = check_atlases(glyphs, images, caps_.max_texture_size); !ok) return ok;
    if (auto ok = r.ensure_program({decode_uniform(frame.blend), depth->texture != 0}); !ok) return ok;
    FrameScope scope(r, stats_);
    if (auto ok = scope.upload_atlases(glyphs, images); !ok) return ok;
    // Another list than last time: nothing on the GPU belongs to it yet.
    const bool recreated = r.instances.reserve(list.size() * sizeof(Instance)) || r.last_list != list.id();
    r.last_list = list.id();
    std::size_t offset = 0;
    for (std::size_t i = 0; i < layer_count; ++i) {
        const Layer layer = static_cast<Layer>(i);
        const auto items = list.layer_instances(layer);
        // A layer that moved in the buffer (or a new buffer) goes up whole;
        // otherwise only its dirty ranges do.
        const bool whole = recreated || !r.layers_valid || r.layer_offset[i] != offset || r.layer_size[i] != items.size();
        if (whole) {
            r.instances.write(offset * sizeof(Instance), items.data(), items.size_bytes());
            stats_.instance_bytes_uploaded += items.size_bytes();
        } else {
            for (const InstanceRange& d : list.dirty_ranges(layer)) {
                const std::size_t count = std::min(d.count, items.size() - std::min(d.first, items.size()));
                r.instances.write((offset + d.first) * sizeof(Instance), items.data() + d.first, count * sizeof(Instance));
                stats_.instance_bytes_uploaded += count * sizeof(Instance);
            }
        }
        r.layer_offset[i] = offset;
        r.layer_size[i] = items.size();
        offset += items.size();
    }
    r.layers_valid = true;
    if (list.clips_dirty() || recreated) stats_.clip_bytes_uploaded = r.upload_clips(list.clips());
    list.mark_uploaded();
    scope.draw(offset, frame, *depth);
    return Ok{};
}

}  // namespace lucid

#include "gfx/gl_program.hpp"

#include <algorithm>
#include <string>

#include <epoxy/gl.h>

#include "gfx/shader_sources.hpp"

namespace lucid {

namespace {

thread_local const char* vert_override = nullptr;
thread_local const char* frag_override = nullptr;

std::string info_log(GLuint object, bool is_program) {
    GLint length = 0;
    is_program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    is_program ? glGetProgramInfoLog(object, length, nullptr, log.data())
               : glGetShaderInfoLog(object, length, nullptr, log.data());
    return log;
}

// `define` goes right after the source's first line (its #version).
Result<GLuint> compile_shader(GLenum stage, const char* source, const char* name, const std::string& define) {
    const std::string text = source;
    const std::size_t version_end = std::min(text.find('\n'), text.size());
    // #line 2 numbers the source's second line 2 again: the driver's log
    // keeps the source's own line numbers.
    const std::string head = text.substr(0, version_end) + "\n" + define + "\n#line 2\n";
    const char* parts[2] = {head.c_str(), source + std::min(version_end + 1, text.size())};
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 2, parts, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = info_log(shader, false);
        glDeleteShader(shader);
        return make_error(ErrorCode::gl_shader, std::string("shader ") + name + " failed to compile: " + log);
    }
    return shader;
}

}  // namespace

Result<std::uint32_t> build_ui_program(UiProgramVariant variant) {
    const std::string define = "#define LUCID_DECODE " + std::to_string(variant.decode) +
                               "\n#define LUCID_SCENE_DEPTH " + (variant.scene_depth ? "1" : "0");
    auto vs = compile_shader(GL_VERTEX_SHADER, vert_override ? vert_override : shaders::ui_vert, "ui.vert", define);
    if (!vs) return vs.error();
    auto fs = compile_shader(GL_FRAGMENT_SHADER, frag_override ? frag_override : shaders::ui_frag, "ui.frag", define);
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
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        const std::string log = info_log(program, true);
        glDeleteProgram(program);
        return make_error(ErrorCode::gl_shader, "shader program failed to link: " + log);
    }
    return program;
}

ScopedUiShaderSources::ScopedUiShaderSources(const char* vert, const char* frag)
    : previous_vert_(vert_override), previous_frag_(frag_override) {
    vert_override = vert;
    frag_override = frag;
}

ScopedUiShaderSources::~ScopedUiShaderSources() {
    vert_override = previous_vert_;
    frag_override = previous_frag_;
}

}  // namespace lucid

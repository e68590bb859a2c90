#include <lucid/text/error.hpp>

namespace lucid {

const char* error_code_name(ErrorCode code) {
    switch (code) {
        case ErrorCode::invalid_argument: return "invalid_argument";
        case ErrorCode::invalid_utf8: return "invalid_utf8";
        case ErrorCode::file_not_found: return "file_not_found";
        case ErrorCode::file_unreadable: return "file_unreadable";
        case ErrorCode::file_unwritable: return "file_unwritable";
        case ErrorCode::corrupt_font: return "corrupt_font";
        case ErrorCode::glyph_too_large: return "glyph_too_large";
        case ErrorCode::atlas_full: return "atlas_full";
        case ErrorCode::gl_context: return "gl_context";
        case ErrorCode::gl_missing_capability: return "gl_missing_capability";
        case ErrorCode::gl_shader: return "gl_shader";
        case ErrorCode::gl_framebuffer: return "gl_framebuffer";
        case ErrorCode::gl_texture: return "gl_texture";
    }
    return "unknown";
}

}  // namespace lucid

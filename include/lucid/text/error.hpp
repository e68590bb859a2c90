// Errors as values: every fallible Lucid call returns Result<T>, whose error
// carries a code (for tests and programs) and a sentence (for people).
#pragma once

#include <lucid/export.hpp>

#include <string>
#include <utility>
#include <variant>

namespace lucid {

enum class ErrorCode {
    invalid_argument,     // a NaN/Inf/negative/absurd number, an empty name, ...
    invalid_utf8,         // malformed UTF-8 where valid text is required
    file_not_found,       // a path that does not exist
    file_unreadable,      // exists, but could not be read
    file_unwritable,      // could not be created or written
    corrupt_font,         // a font file that fails validation
    glyph_too_large,      // a glyph bitmap larger than any atlas page
    atlas_full,           // no room left in the atlas
    gl_context,           // no OpenGL context could be created
    gl_missing_capability,// GL 4.5 or dual-source blending is missing
    gl_shader,            // an embedded shader failed to compile or link
    gl_framebuffer,       // a framebuffer could not be completed
    gl_texture,           // a texture larger than GL_MAX_TEXTURE_SIZE, or one the driver could not allocate
};

// Stable short name of a code, for messages and logs.
LUCID_API const char* error_code_name(ErrorCode code);

struct Error {
    ErrorCode code;
    std::string message;  // one sentence naming what is wrong
};

// A value or an Error; a minimal std::expected for C++20.
template <typename T>
class [[nodiscard]] Result {
public:
    Result(T value) : state_(std::move(value)) {}
    Result(Error error) : state_(std::move(error)) {}

    bool ok() const { return state_.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { return std::get<0>(state_); }
    const T& value() const& { return std::get<0>(state_); }
    T&& value() && { return std::get<0>(std::move(state_)); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    const Error& error() const { return std::get<1>(state_); }

private:
    std::variant<T, Error> state_;
};

// Result for calls that return nothing on success.
struct Ok {};
using Status = Result<Ok>;

inline Error make_error(ErrorCode code, std::string message) {
    return Error{code, std::move(message)};
}

}  // namespace lucid

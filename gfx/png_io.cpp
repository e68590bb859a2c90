#include <lucid/gfx/png_io.hpp>

#include <cstdio>
#include <filesystem>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#endif
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace lucid {

Status write_png(const std::string& path, const ImageRgba8& image) {
    if (image.width < 1 || image.height < 1 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
        return make_error(ErrorCode::invalid_argument, "image to write has an inconsistent size");
    }
    int length = 0;
    unsigned char* png = stbi_write_png_to_mem(image.pixels.data(), image.width * 4, image.width,
                                               image.height, 4, &length);
    if (!png) return make_error(ErrorCode::file_unwritable, "PNG encoding failed for '" + path + "'");
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) {
        STBIW_FREE(png);
        return make_error(ErrorCode::file_unwritable, "cannot create '" + path + "'");
    }
    const bool written = std::fwrite(png, 1, static_cast<std::size_t>(length), f) == static_cast<std::size_t>(length);
    const bool closed = std::fclose(f) == 0;
    STBIW_FREE(png);
    if (!written || !closed) {
        std::error_code ec;
        std::filesystem::remove(path, ec);
        return make_error(ErrorCode::file_unwritable, "writing '" + path + "' failed");
    }
    return Ok{};
}

Result<ImageRgba8> read_png(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return make_error(ErrorCode::file_not_found, "cannot open '" + path + "'");
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load_from_file(f, &w, &h, &channels, 4);
    std::fclose(f);
    if (!data) {
        return make_error(ErrorCode::file_unreadable,
                          "'" + path + "' is not a readable PNG (" + stbi_failure_reason() + ")");
    }
    ImageRgba8 image{w, h, std::vector<std::uint8_t>(data, data + static_cast<std::size_t>(w) * h * 4)};
    stbi_image_free(data);
    return image;
}

}  // namespace lucid

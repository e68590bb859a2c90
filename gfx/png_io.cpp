#include <lucid/gfx/png_io.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <algorithm>
#include <utility>
#include <string_view>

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
namespace {

// Every chunk's length within the bytes after it, up to IEND (or the end of
// the file, which stb then reports): stb_image grows its buffer to an IDAT
// chunk's stated length before it finds out the data is not there. Empty
// IDAT chunks (legal) are dropped into `copy`, since stb copies nothing into
// a buffer it has not allocated yet from them, passing memcpy a null pointer
// (undefined behaviour, found by fuzz_png under UBSan).
Status check_chunks(std::span<const std::uint8_t>& png, std::vector<std::uint8_t>& copy, const std::string& name) {
    constexpr std::size_t signature = 8, header = 8, crc = 4;
    std::vector<std::pair<std::size_t, std::size_t>> empty_idat;  // [at, at + 12)
    for (std::size_t at = signature; at + header <= png.size();) {
        const std::uint32_t length = (std::uint32_t{png[at]} << 24) | (std::uint32_t{png[at + 1]} << 16) |
                                     (std::uint32_t{png[at + 2]} << 8) | png[at + 3];
        const std::size_t left = png.size() - at - header;
        if (length > left) {
            return make_error(ErrorCode::file_unreadable,
                              "'" + name + "' is not a readable PNG (a chunk at byte " + std::to_string(at) +
                                  " claims " + std::to_string(length) + " bytes, and " + std::to_string(left) +
                                  " follow it)");
        }
        const std::string_view type(reinterpret_cast<const char*>(png.data() + at + 4), 4);
        if (type == "IEND") break;
        if (type == "IDAT" && length == 0) empty_idat.emplace_back(at, at + header + crc);
        at += header + length + crc;
    }
    if (empty_idat.empty()) return Ok{};
    copy.clear();
    std::size_t from = 0;
    for (const auto& [begin, end] : empty_idat) {
        copy.insert(copy.end(), png.begin() + static_cast<std::ptrdiff_t>(from), png.begin() + static_cast<std::ptrdiff_t>(begin));
        from = std::min(end, png.size());
    }
    copy.insert(copy.end(), png.begin() + static_cast<std::ptrdiff_t>(from), png.end());
    png = copy;
    return Ok{};
}

}  // namespace

Result<std::vector<std::uint8_t>> encode_png(const ImageRgba8& image) {
    if (image.width < 1 || image.height < 1 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
        return make_error(ErrorCode::invalid_argument, "image to write has an inconsistent size");
    }
    int length = 0;
    unsigned char* png = stbi_write_png_to_mem(image.pixels.data(), image.width * 4, image.width,
                                               image.height, 4, &length);
    if (!png) return make_error(ErrorCode::file_unwritable, "PNG encoding failed");
    std::vector<std::uint8_t> out(png, png + length);
    STBIW_FREE(png);
    return out;
}

Status write_png(const std::string& path, const ImageRgba8& image) {
    auto png = encode_png(image);
    if (!png && png.error().code == ErrorCode::file_unwritable) {
        return make_error(ErrorCode::file_unwritable, "PNG encoding failed for '" + path + "'");
    }
    if (!png) return png.error();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return make_error(ErrorCode::file_unwritable, "cannot create '" + path + "'");
    const bool written = std::fwrite(png->data(), 1, png->size(), f) == png->size();
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) {
        std::error_code ec;
        std::filesystem::remove(path, ec);
        return make_error(ErrorCode::file_unwritable, "writing '" + path + "' failed");
    }
    return Ok{};
}

Result<ImageRgba8> decode_png(std::span<const std::uint8_t> png, const std::string& name) {
    if (png.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        return make_error(ErrorCode::file_unreadable, "'" + name + "' is too large to be a PNG Lucid reads");
    }
    std::vector<std::uint8_t> copy;
    if (auto chunks = check_chunks(png, copy, name); !chunks) return chunks.error();
    const auto size = static_cast<int>(png.size());
    int w = 0, h = 0, channels = 0;
    // The header's size first: stb would allocate whatever it declares.
    if (!stbi_info_from_memory(png.data(), size, &w, &h, &channels)) {
        return make_error(ErrorCode::file_unreadable,
                          "'" + name + "' is not a readable PNG (" + stbi_failure_reason() + ")");
    }
    if (w < 1 || h < 1 || w > max_png_side_px || h > max_png_side_px ||
        static_cast<std::int64_t>(w) * h > max_png_pixels) {
        return make_error(ErrorCode::file_unreadable,
                          "'" + name + "' is " + std::to_string(w) + "x" + std::to_string(h) +
                              " px, larger than Lucid reads (" + std::to_string(max_png_side_px) + " px a side, " +
                              std::to_string(max_png_pixels) + " px in all)");
    }
    unsigned char* data = stbi_load_from_memory(png.data(), size, &w, &h, &channels, 4);
    if (!data) {
        return make_error(ErrorCode::file_unreadable,
                          "'" + name + "' is not a readable PNG (" + stbi_failure_reason() + ")");
    }
    ImageRgba8 image{w, h, std::vector<std::uint8_t>(data, data + static_cast<std::size_t>(w) * h * 4)};
    stbi_image_free(data);
    return image;
}

Result<ImageRgba8> read_png(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return make_error(ErrorCode::file_not_found, "cannot open '" + path + "'");
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) return make_error(ErrorCode::file_unreadable, "reading '" + path + "' failed");
    return decode_png(bytes, path);
}

}  // namespace lucid

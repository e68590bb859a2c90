// PNG files in and out (stb_image / stb_image_write, compiled here).
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <lucid/text/error.hpp>

namespace lucid {

struct ImageRgba8 {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels;  // RGBA, top row first
};

// Largest image read: a side of max_png_side_px and max_png_pixels in all
// (64 MiB of RGBA; a 4096 x 4096 texture). A PNG's header may declare any
// size up to 2^31 a side; one that declares more than this is refused before
// anything is allocated for its pixels, and so is a file whose chunks claim
// more bytes than it has (stb_image allocates what an IDAT chunk's length
// says before reading it), so a 150-byte file cannot ask for gigabytes.
inline constexpr int max_png_side_px = 16384;
inline constexpr std::int64_t max_png_pixels = std::int64_t{1} << 24;

// A PNG file's bytes to RGBA (any bit depth, palette, grey or alpha is
// expanded); `name` is used in messages. Errors: file_unreadable.
LUCID_API Result<ImageRgba8> decode_png(std::span<const std::uint8_t> png, const std::string& name = "PNG in memory");
// RGBA to a PNG file's bytes; invalid_argument for an inconsistent image,
// file_unwritable when encoding fails.
LUCID_API Result<std::vector<std::uint8_t>> encode_png(const ImageRgba8& image);

// Encodes in memory first and writes the file only when that succeeded;
// a failed write removes the partial file, so no garbage is left behind.
LUCID_API Status write_png(const std::string& path, const ImageRgba8& image);
LUCID_API Result<ImageRgba8> read_png(const std::string& path);

}  // namespace lucid

// PNG files in and out (stb_image / stb_image_write, compiled here).
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include <lucid/text/error.hpp>

namespace lucid {

struct ImageRgba8 {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels;  // RGBA, top row first
};

// Encodes in memory first and writes the file only when that succeeded;
// a failed write removes the partial file, so no garbage is left behind.
LUCID_API Status write_png(const std::string& path, const ImageRgba8& image);
LUCID_API Result<ImageRgba8> read_png(const std::string& path);

}  // namespace lucid

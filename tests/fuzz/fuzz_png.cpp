// The PNG reader's fuzz entry point (lucid/gfx/png_io.hpp): any bytes either
// decode into an image within Lucid's limits, or give a file_unreadable
// error with a message; never a crash, and never an allocation the header
// alone asked for beyond those limits.
//
// Checked: width, height and the pixel count agree, the size is within
// max_png_side_px and max_png_pixels; a decoded image written back out
// (encode_png) decodes to exactly the same pixels, and encoding that again
// gives the same bytes.
#include <cstddef>
#include <cstdint>
#include <span>

#include <lucid/gfx/png_io.hpp>

#include "tests/fuzz/fuzz_check.hpp"

namespace {

constexpr std::size_t max_input_bytes = 1 << 16;
// Round trips re-encode every pixel: only for images up to this many.
constexpr std::int64_t max_round_trip_pixels = 1 << 16;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace lucid;
    if (size > max_input_bytes) return 0;
    auto image = decode_png(std::span(data, size), "fuzzed PNG");
    if (!image) {
        LUCID_REQUIRE(image.error().code == ErrorCode::file_unreadable);
        LUCID_REQUIRE(!image.error().message.empty());
        return 0;
    }
    LUCID_REQUIRE(image->width >= 1 && image->height >= 1);
    LUCID_REQUIRE(image->width <= max_png_side_px && image->height <= max_png_side_px);
    LUCID_REQUIRE(static_cast<std::int64_t>(image->width) * image->height <= max_png_pixels);
    LUCID_REQUIRE(image->pixels.size() == static_cast<std::size_t>(image->width) * image->height * 4);
    if (static_cast<std::int64_t>(image->width) * image->height > max_round_trip_pixels) return 0;

    auto png = encode_png(*image);
    LUCID_REQUIRE(png.ok());
    auto again = decode_png(*png);
    LUCID_REQUIRE(again.ok());
    LUCID_REQUIRE(again->width == image->width && again->height == image->height);
    LUCID_REQUIRE(again->pixels == image->pixels);
    auto png2 = encode_png(*again);
    LUCID_REQUIRE(png2.ok() && *png2 == *png);
    return 0;
}

// The one translation unit that compiles tinygltf and the stb image codecs
// it uses. stb is compiled static (private to this file) because Lucid's gfx
// library compiles its own PNG-only stb_image, and the two must not collide
// at link time. Image decoding lives here for the same reason.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wtype-limits"
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
// Debian installs stb under stb/, where tiny_gltf.h's own includes would not
// find it: the headers are included above and tinygltf told not to.
#define TINYGLTF_NO_INCLUDE_STB_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include "examples/scene_host/image_decode.hpp"

#include <algorithm>

#include <lucid/gfx/png_io.hpp>

namespace lucid::scene {

Result<SceneImage> decode_image_rgba8(const std::vector<std::uint8_t>& encoded, const std::string& label) {
    if (encoded.empty() || encoded.size() > static_cast<std::size_t>(INT32_MAX))
        return make_error(ErrorCode::invalid_argument, label + ": no image data");
    // PNGs go through Lucid's reader, which checks every chunk before stb
    // sees it: stb alone passes memcpy a null pointer for an empty IDAT
    // chunk (found by fuzz_scene_loader under UBSan) and allocates what an
    // IDAT claims before finding the bytes are not there.
    constexpr std::uint8_t png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (encoded.size() >= 8 && std::equal(std::begin(png_signature), std::end(png_signature), encoded.begin())) {
        auto png = decode_png(encoded, label);
        if (!png) return make_error(ErrorCode::invalid_argument, png.error().message);
        SceneImage out;
        out.width = png->width;
        out.height = png->height;
        out.rgba = std::move(png->pixels);
        return out;
    }
    const int size = static_cast<int>(encoded.size());
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(encoded.data(), size, &w, &h, &channels))
        return make_error(ErrorCode::invalid_argument,
                          label + ": not a decodable image (" + stbi_failure_reason() + ")");
    constexpr int max_side = 16384;
    if (w < 1 || h < 1 || w > max_side || h > max_side)
        return make_error(ErrorCode::invalid_argument, label + ": size " + std::to_string(w) + "x" +
                                                           std::to_string(h) + " is outside 1.." +
                                                           std::to_string(max_side));
    stbi_uc* pixels = stbi_load_from_memory(encoded.data(), size, &w, &h, &channels, 4);
    if (!pixels)
        return make_error(ErrorCode::invalid_argument,
                          label + ": image data is corrupt (" + stbi_failure_reason() + ")");
    SceneImage out;
    out.width = w;
    out.height = h;
    out.rgba.assign(pixels, pixels + static_cast<std::size_t>(w) * h * 4);
    stbi_image_free(pixels);
    return out;
}

std::vector<std::uint8_t> encode_png_rgba8(const SceneImage& image) {
    std::vector<std::uint8_t> out;
    stbi_write_png_to_func(
        [](void* context, void* data, int size) {
            auto* bytes = static_cast<std::vector<std::uint8_t>*>(context);
            bytes->insert(bytes->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
        },
        &out, image.width, image.height, 4, image.rgba.data(), image.width * 4);
    return out;
}

}  // namespace lucid::scene

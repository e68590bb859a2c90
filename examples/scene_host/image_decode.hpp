// Encoded image bytes (PNG, JPEG) to straight RGBA8, with size limits checked
// before decoding: PNGs by Lucid's own reader (lucid/gfx/png_io.hpp: its
// limits, every chunk checked first), other formats by stb_image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lucid/text/error.hpp>

#include "examples/scene_host/scene.hpp"

namespace lucid::scene {

// `label` names the image ("images[0] ('checker')") in errors.
Result<SceneImage> decode_image_rgba8(const std::vector<std::uint8_t>& encoded, const std::string& label);

// PNG bytes of an RGBA8 image (the harbour generator embeds its textures so).
std::vector<std::uint8_t> encode_png_rgba8(const SceneImage& image);

}  // namespace lucid::scene

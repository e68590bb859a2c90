// lucid-render's scene files (docs/SCENE_FORMAT.md): JSON text in, a checked
// scene_file::Description out, with no GL and nothing loaded, so that it can be
// unit-tested and fuzzed (tests/test_scene_parser.cpp,
// tests/fuzz/fuzz_scene_file.cpp). Every error names where it is: the line
// and column of a JSON syntax error, the JSON path of a value otherwise,
// e.g. "items[2].radius: expected a number or 4 numbers (...)".
#pragma once

#include <string>
#include <string_view>

#include <lucid/text/error.hpp>

#include "tools/lucid_render/scene_description.hpp"

namespace lucid {

// Bounds beyond DrawList's own: coordinates and lengths within +-2^20
// logical px, so that at the largest scale they stay inside DrawList's
// +-2^24; the scale within [0.25, 8].
inline constexpr double max_scene_coordinate = 1 << 20;
inline constexpr double min_scene_scale = 0.25;
inline constexpr double max_scene_scale = 8;

// `json`: a scene file's text, named `name` in syntax errors. Relative font
// and image paths resolve against `base_dir` ("": the working directory),
// and the files must exist. Errors are invalid_argument, and
// file_not_found for a font or image file that does not exist.
Result<scene_file::Description> parse_scene(std::string_view json, const std::string& base_dir,
                                     const std::string& name = "scene");

// Reads the file (file_not_found / file_unreadable) and parses it, paths
// relative to its folder.
Result<scene_file::Description> parse_scene_file(const std::string& path);

}  // namespace lucid

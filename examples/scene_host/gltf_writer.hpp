// A tinygltf model back to a file: `.glb` as one binary file (buffer 0 in
// its BIN chunk), `.gltf` as one JSON file with every buffer and image
// embedded as a data URI, so that the file stands alone wherever it is
// saved. Images are written as the encoded bytes the loader kept
// (parse_gltf_file), never re-encoded. Any other extension, a missing
// folder or a failed write is an error naming the path.
#pragma once

#include <string>

#include <lucid/text/error.hpp>

namespace tinygltf {
class Model;
}

namespace lucid::scene {

Status write_gltf_file(const tinygltf::Model& model, const std::string& path);

}  // namespace lucid::scene

// glTF 2.0 (.gltf with external or data-URI buffers, and .glb) into a
// SceneDescription. Only what the active scene's nodes reach is decoded:
// meshes, accessors, materials, textures and images nobody draws are left
// alone and counted in SceneStats.
//
// Active scene: LoadOptions::scene, else the file's default scene, else
// scenes[0]. A file with nodes but no scenes draws every root node (a node
// no other node lists as a child). A broken file is an error naming the
// part (ErrorCode::invalid_argument); a missing or unreadable file is
// file_not_found / file_unreadable.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lucid/text/error.hpp>

#include "examples/scene_host/scene.hpp"

namespace tinygltf {
class Model;
}

namespace lucid::scene {

struct LoadOptions {
    int scene = -1;  // -1: the file's default scene
};

Result<SceneDescription> load_scene_file(const std::string& path, const LoadOptions& options = {});

// `base_dir` resolves external buffers and images ("" for none). Bytes that
// start with "glTF" are read as .glb, anything else as .gltf JSON.
Result<SceneDescription> load_scene_memory(const std::uint8_t* bytes, std::size_t size,
                                           const std::string& base_dir, const LoadOptions& options = {});

// The two halves of the above, for programs that keep the file's model to
// edit it (lucid-inspector): tinygltf's parse, images kept encoded
// (Image::image holds the file's PNG/JPEG bytes, width and height 0), and
// the description of a parsed model. `warnings`: tinygltf's, on one line.
Status parse_gltf_file(const std::string& path, tinygltf::Model& model, std::string* warnings);
Status parse_gltf_memory(const std::uint8_t* bytes, std::size_t size, const std::string& base_dir,
                         tinygltf::Model& model, std::string* warnings);
Result<SceneDescription> describe_scene(const tinygltf::Model& model, const LoadOptions& options = {});
// The root nodes describe_scene walks.
Result<std::vector<int>> scene_roots(const tinygltf::Model& model, const LoadOptions& options = {});

}  // namespace lucid::scene

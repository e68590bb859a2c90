// Checked reads of glTF accessors: every index, type, stride, offset and
// byte range is verified against the file before a byte is read, so a
// broken file yields one error naming the part instead of a bad read.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <lucid/text/error.hpp>

namespace tinygltf {
class Model;
}

namespace lucid::scene {

// `label` names the use ("meshes[0].primitives[1].attributes.POSITION") and
// starts every error message.
Result<std::vector<glm::vec3>> read_vec3_float(const tinygltf::Model& model, int accessor,
                                               const std::string& label);
// FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT, as the spec allows for TEXCOORD_n.
Result<std::vector<glm::vec2>> read_texcoords(const tinygltf::Model& model, int accessor,
                                              const std::string& label);
// SCALAR UNSIGNED_BYTE / UNSIGNED_SHORT / UNSIGNED_INT, not normalized.
Result<std::vector<std::uint32_t>> read_indices(const tinygltf::Model& model, int accessor,
                                                const std::string& label);

}  // namespace lucid::scene

// One glTF mesh primitive into a plain indexed triangle list: attributes
// read through the checked accessors, strips and fans converted, indices
// checked against the vertex count, flat normals where NORMAL is missing.
#pragma once

#include <optional>
#include <string>

#include <lucid/text/error.hpp>

#include "examples/scene_host/scene.hpp"

namespace tinygltf {
class Model;
}

namespace lucid::scene {

struct BuiltPrimitive {
    // Empty when the primitive uses something the host does not model;
    // `unmodelled` then names it ("primitive mode LINES").
    std::optional<ScenePrimitive> primitive;
    std::string unmodelled;
    // Something modelled only in part, the primitive still drawn ("morph targets").
    std::string partly_modelled;
};

Result<BuiltPrimitive> build_primitive(const tinygltf::Model& model, int mesh, int primitive);

}  // namespace lucid::scene

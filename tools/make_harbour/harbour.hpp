// The default scene: a small harbour (water, quay, two boats, a lighthouse,
// lanterns and a camera), built deterministically.
#pragma once

#include <tiny_gltf.h>

namespace lucid::harbour {

tinygltf::Model make_harbour();

}  // namespace lucid::harbour

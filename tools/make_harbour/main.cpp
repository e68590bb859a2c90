// lucid-make-harbour OUT.glb: writes the default scene the scene host draws.
#include <cstdio>

#include "tools/make_harbour/harbour.hpp"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: lucid-make-harbour OUT.glb\n");
        return 2;
    }
    const tinygltf::Model model = lucid::harbour::make_harbour();
    tinygltf::TinyGLTF writer;
    // .glb: the images already live in the binary buffer, nothing else is embedded.
    if (!writer.WriteGltfSceneToFile(&model, argv[1], true, true, false, true)) {
        std::fprintf(stderr, "lucid-make-harbour: could not write '%s'\n", argv[1]);
        return 1;
    }
    return 0;
}

// The scene loader's fuzz entry point. Built as a libFuzzer target with
// clang (tests/CMakeLists.txt); test_scene_loader drives the same function
// over deterministic mutations of real files, under ASan in sanitize builds.
#include <cstddef>
#include <cstdint>

#include "examples/scene_host/scene_loader.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // No base directory: external URIs resolve against the working directory only.
    auto scene = lucid::scene::load_scene_memory(data, size, "");
    if (scene) {
        // Touch what a renderer would read, so a bad index in the output shows up.
        std::size_t sum = 0;
        for (const auto& item : scene->draw_items) {
            const auto& p = scene->primitives.at(static_cast<std::size_t>(item.primitive));
            for (std::uint32_t i : p.indices) sum += static_cast<std::size_t>(p.positions.at(i).x != 0.0f);
        }
        (void)sum;
    } else {
        LUCID_REQUIRE(!scene.error().message.empty());
    }
    return 0;
}

#include "tools/make_harbour/harbour.hpp"

#include <cstdint>

#include "tools/make_harbour/gltf_builder.hpp"

namespace lucid::harbour {
namespace {

// A fixed integer hash, so the textures are the same on every machine.
std::uint32_t hash(std::uint32_t x, std::uint32_t y) {
    std::uint32_t h = x * 374761393u + y * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return h ^ (h >> 16);
}

scene::SceneImage water_texture() {
    scene::SceneImage img{"water", 64, 64, {}};
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            // Soft horizontal ripples with a little noise.
            const int ripple = ((x + 2 * (y / 8)) % 16) < 2 ? 28 : 0;
            const int noise = static_cast<int>(hash(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y)) % 12);
            img.rgba.insert(img.rgba.end(), {static_cast<std::uint8_t>(150 + ripple + noise),
                                             static_cast<std::uint8_t>(200 + ripple / 2 + noise),
                                             static_cast<std::uint8_t>(235), 255});
        }
    return img;
}

scene::SceneImage stone_texture() {
    scene::SceneImage img{"stone", 64, 64, {}};
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            // Blocks of 32 x 16 texels, every other row offset by half a block, dark mortar lines.
            const int row = y / 16;
            const int bx = (x + (row % 2) * 16) % 32;
            const bool mortar = (y % 16) < 2 || bx < 2;
            const int shade = static_cast<int>(hash(static_cast<std::uint32_t>((x + (row % 2) * 16) / 32),
                                                    static_cast<std::uint32_t>(row)) % 40);
            const auto v = static_cast<std::uint8_t>(mortar ? 90 : 190 + shade);
            img.rgba.insert(img.rgba.end(), {v, v, static_cast<std::uint8_t>(mortar ? 90 : 180 + shade), 255});
        }
    return img;
}

}  // namespace

tinygltf::Model make_harbour() {
    GltfBuilder b;
    const int water_tex = b.add_texture("water", water_texture());
    const int stone_tex = b.add_texture("stone", stone_texture());
    const int water_mat = b.add_material("Water", {0.25f, 0.45f, 0.65f, 1.0f}, water_tex);
    const int stone_mat = b.add_material("Stone", {1.0f, 1.0f, 1.0f, 1.0f}, stone_tex);
    const int red = b.add_material("Red paint", {0.70f, 0.08f, 0.06f, 1.0f});
    const int white = b.add_material("White paint", {0.90f, 0.90f, 0.86f, 1.0f});
    const int wood = b.add_material("Wood", {0.45f, 0.28f, 0.14f, 1.0f});
    const int lamp = b.add_material("Lamp glass", {1.0f, 0.85f, 0.35f, 1.0f});
    const int navy = b.add_material("Navy paint", {0.08f, 0.12f, 0.35f, 1.0f});

    const int water = b.add_mesh("Water", plane(80.0f, 80.0f, 0.125f), water_mat);
    const int quay = b.add_mesh("Quay", box({40.0f, 2.0f, 8.0f}, 0.25f), stone_mat);
    const int hull_red = b.add_mesh("Hull red", box({6.0f, 1.2f, 2.2f}), red);
    const int hull_navy = b.add_mesh("Hull navy", box({5.0f, 1.0f, 2.0f}), navy);
    const int cabin = b.add_mesh("Cabin", box({2.0f, 1.2f, 1.6f}), white);
    const int tower = b.add_mesh("Lighthouse tower", cylinder(1.5f, 12.0f, 24), white);
    const int band = b.add_mesh("Lighthouse band", cylinder(1.55f, 1.5f, 24), red);
    const int lamp_room = b.add_mesh("Lamp room", box({2.0f, 1.6f, 2.0f}), lamp);
    const int post = b.add_mesh("Lantern post", box({0.2f, 2.4f, 0.2f}), wood);
    const int lantern = b.add_mesh("Lantern lamp", box({0.5f, 0.6f, 0.5f}), lamp);

    std::vector<int> roots;
    roots.push_back(b.add_node("Water", water, {0, 0, 0}));
    roots.push_back(b.add_node("Quay", quay, {0, 0.5f, -10.0f}));
    const int cabin_a = b.add_node("Boat A Cabin", cabin, {-0.8f, 1.2f, 0});
    roots.push_back(b.add_node("Boat A", hull_red, {-7.0f, 0.3f, 1.0f}, 0.3f, {cabin_a}));
    const int cabin_b = b.add_node("Boat B Cabin", cabin, {0.6f, 1.1f, 0});
    roots.push_back(b.add_node("Boat B", hull_navy, {6.0f, 0.25f, 4.0f}, -0.5f, {cabin_b}));
    const int band_low = b.add_node("Lighthouse Band", band, {0, 5.0f, 0});
    const int lamp_node = b.add_node("Lighthouse Lamp", lamp_room, {0, 12.8f, 0});
    roots.push_back(b.add_node("Lighthouse", tower, {14.0f, 1.5f, -10.0f}, 0.0f, {band_low, lamp_node}));
    for (int i = 0; i < 4; ++i) {
        const std::string name = "Lantern " + std::to_string(i + 1);
        const int light = b.add_node(name + " Lamp", lantern, {0, 1.5f, 0});
        roots.push_back(b.add_node(name, post, {-12.0f + 7.0f * static_cast<float>(i), 2.7f, -6.6f}, 0.0f, {light}));
    }
    roots.push_back(b.add_camera_node("Harbour Camera", {2.0f, 9.0f, 26.0f}, {4.0f, 3.0f, -6.0f}, 0.8));
    b.set_scene("Harbour", roots);
    return b.model();
}

}  // namespace lucid::harbour

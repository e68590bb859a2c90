// What the inspector shows: a scene hierarchy, a long log, a source file
// and a few icons. Generated, deterministic (the screenshot tests rely on
// it), and independent of the widgets that display it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lucid/gfx/image_atlas.hpp>
#include <lucid/text/error.hpp>

namespace lucid::inspector {

enum class SceneKind : std::uint8_t { group, mesh, light, camera };

struct SceneItem {
    int depth = 0;           // 0: a top-level item; children follow their parent
    std::string name;
    SceneKind kind = SceneKind::group;
};

std::vector<SceneItem> sample_scene();
std::string log_line(std::size_t index);   // line `index` of an endless, repeatable log
inline constexpr std::size_t sample_log_lines = 5000;
const char* sample_code();                 // a GLSL fragment shader

// White-on-transparent icons (tinted by whoever draws them), one per
// SceneKind, in the image atlas; side x side pixels.
struct Icons {
    ImageEntry by_kind[4];
    ImageEntry info;
};
Result<Icons> make_icons(ImageAtlas& atlas, int side);

// A painted 3D-scene stand-in (sky, hills, a sun) for the overlay theme to
// show its translucency over.
Result<ImageEntry> make_backdrop(ImageAtlas& atlas, int width, int height);

}  // namespace lucid::inspector

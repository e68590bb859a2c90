// The scene-file parser's fuzz entry point (tools/lucid_render/scene_parser.hpp):
// any bytes either parse into a description that holds everything
// render_scene relies on, or give an error that says what is wrong; never a
// crash. With clang it is also built as a libFuzzer target (tests/CMakeLists.txt);
// test_scene_parser drives the same function over deterministic mutations
// of a real scene file. Relative font and image paths resolve against the
// working directory.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <variant>

#include <lucid/text/utf8.hpp>

#include "tools/lucid_render/scene_parser.hpp"
#include "tools/lucid_render/text_render_job.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace lucid;

bool coordinate(double v) { return std::isfinite(v) && std::fabs(v) <= max_scene_coordinate; }

void check_box(const scene_file::Box& b) {
    LUCID_REQUIRE(coordinate(b.x) && coordinate(b.y) && coordinate(b.w) && coordinate(b.h));
    LUCID_REQUIRE(b.w >= 0 && b.h >= 0);
}

void check_radii(const CornerRadii& r) {
    for (float v : {r.top_left, r.top_right, r.bottom_right, r.bottom_left})
        LUCID_REQUIRE(v >= 0 && v <= max_corner_radius_px);
}

struct ItemCheck {
    const scene_file::Description& scene;
    int depth;

    void operator()(const scene_file::Rect& r) const {
        check_box(r.box);
        check_radii(r.style.radii);
        LUCID_REQUIRE(std::isfinite(r.style.border_width) && r.style.border_width >= 0);
    }
    void operator()(const scene_file::Shadow& s) const {
        check_box(s.box);
        check_radii(s.style.radii);
        LUCID_REQUIRE(s.style.blur >= 0 && s.style.blur <= max_shadow_blur_px);
        LUCID_REQUIRE(coordinate(s.style.spread) && coordinate(s.style.offset_x) && coordinate(s.style.offset_y));
    }
    void operator()(const scene_file::Image& i) const {
        check_box(i.box);
        LUCID_REQUIRE(scene.images.contains(i.image));
    }
    void operator()(const scene_file::Text& t) const {
        LUCID_REQUIRE(scene.fonts.contains(t.font));
        LUCID_REQUIRE(check_font_size(t.size_px).ok() && check_font_size(t.size_px * scene.scale).ok());
        LUCID_REQUIRE(coordinate(t.x) && coordinate(t.y));
        LUCID_REQUIRE(!find_invalid_utf8(t.utf8));
        LUCID_REQUIRE(check_text_style(t.style).ok());
    }
    void operator()(const scene_file::Clip& c) const;
};

void check_items(const scene_file::Description& scene, const std::vector<scene_file::Item>& items, int depth) {
    LUCID_REQUIRE(depth <= max_clip_depth);
    for (const scene_file::Item& item : items) {
        LUCID_REQUIRE(!item.where.empty());
        std::visit(ItemCheck{scene, depth}, item.what);
    }
}

void ItemCheck::operator()(const scene_file::Clip& c) const {
    check_box(c.box);
    check_radii(c.radii);
    check_items(scene, c.items, depth + 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto scene = parse_scene(std::string_view(reinterpret_cast<const char*>(data), size), "");
    if (!scene) {
        LUCID_REQUIRE(!scene.error().message.empty());
        return 0;
    }
    const scene_file::Description& s = *scene;
    LUCID_REQUIRE(s.width >= 1 && s.width <= max_render_side_px && s.height >= 1 && s.height <= max_render_side_px);
    LUCID_REQUIRE(s.scale >= min_scene_scale && s.scale <= max_scene_scale);
    const long w = std::lround(s.width * s.scale), h = std::lround(s.height * s.scale);
    LUCID_REQUIRE(w >= 1 && w <= max_render_side_px && h >= 1 && h <= max_render_side_px);
    for (const auto& [name, path] : s.fonts) LUCID_REQUIRE(!path.empty());
    for (const auto& [name, path] : s.images) LUCID_REQUIRE(!path.empty());
    check_items(s, s.items, 0);
    return 0;
}

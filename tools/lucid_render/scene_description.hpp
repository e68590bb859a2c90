// A lucid-render scene file as plain values: what it says, checked, before
// anything is loaded or drawn. tools/lucid_render/scene_parser.hpp makes one
// from JSON without GL; tools/lucid_render/scene_file.hpp draws it. (Not the
// glTF scene host's lucid::scene, in examples/scene_host.)
#pragma once

#include <map>
#include <string>
#include <variant>
#include <vector>

#include <lucid/gfx/color.hpp>
#include <lucid/gfx/draw_list.hpp>

namespace lucid::scene_file {

// Logical pixels; x, y may be negative, w, h may not.
struct Box {
    double x = 0, y = 0, w = 0, h = 0;
};

struct Rect {
    Box box;
    RectStyle style;
};

struct Shadow {
    Box box;  // the caster
    ShadowStyle style;
};

struct Image {
    Box box;
    std::string image;  // a name in Description::images
    Rgba8 tint{255, 255, 255, 255};
};

struct Text {
    std::string font;      // a name in Description::fonts
    double size_px = 16;   // passes check_font_size, and so does size_px * scale
    double x = 0, y = 0;   // the first glyph's pen and the baseline
    std::string utf8;      // valid UTF-8
    bool kerning = true;
    TextStyle style;       // passes check_text_style
};

struct Item;

struct Clip {
    Box box;
    CornerRadii radii;
    std::vector<Item> items;  // drawn clipped; clips nest at most max_clip_depth deep
};

struct Item {
    std::string where;  // its place in the file, e.g. "items[0].items[2]", for errors found while drawing it
    Layer layer = Layer::content;
    std::variant<Rect, Shadow, Image, Text, Clip> what;
};

struct Description {
    int width = 0, height = 0;  // logical pixels; times scale, 1..max_render_side_px
    double scale = 1;
    Rgba8 background{255, 255, 255, 255};
    BlendSpace blend = BlendSpace::perceptual;
    // Name -> file, resolved against the scene file's folder; the files existed when parsed.
    std::map<std::string, std::string> fonts;
    std::map<std::string, std::string> images;  // RGBA PNGs
    std::vector<Item> items;                    // drawn in order, per layer
};

}  // namespace lucid::scene_file

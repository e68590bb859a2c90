#include "tools/lucid_render/scene_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/text/utf8.hpp>

namespace lucid {

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

Error bad(const std::string& where, const std::string& what) {
    return make_error(ErrorCode::invalid_argument, where + ": " + what);
}

// Typed, located reads of a JSON object's members.
class Fields {
public:
    Fields(const Json& object, std::string where) : j_(object), where_(std::move(where)) {}
    const std::string& where() const { return where_; }
    std::string at(const char* key) const { return where_ + "." + key; }
    bool has(const char* key) const { return j_.contains(key); }

    Result<double> number(const char* key, std::optional<double> fallback = std::nullopt) const {
        if (!j_.contains(key)) {
            if (fallback) return *fallback;
            return bad(at(key), "is required");
        }
        const Json& v = j_[key];
        if (!v.is_number()) return bad(at(key), "expected a number");
        const double d = v.get<double>();
        if (!std::isfinite(d)) return bad(at(key), "must be finite");
        return d;
    }
    Result<std::string> text(const char* key, std::optional<std::string> fallback = std::nullopt) const {
        if (!j_.contains(key)) {
            if (fallback) return *fallback;
            return bad(at(key), "is required");
        }
        if (!j_[key].is_string()) return bad(at(key), "expected a string");
        return j_[key].get<std::string>();
    }
    Result<Rgba8> color(const char* key, Rgba8 fallback) const {
        if (!j_.contains(key)) return fallback;
        auto s = text(key);
        if (!s) return s.error();
        auto c = parse_hex_color(*s);
        if (!c) return bad(at(key), c.error().message);
        return *c;
    }
    Result<bool> flag(const char* key, bool fallback) const {
        if (!j_.contains(key)) return fallback;
        if (!j_[key].is_boolean()) return bad(at(key), "expected true or false");
        return j_[key].get<bool>();
    }
    Result<CornerRadii> radii(const char* key) const {
        if (!j_.contains(key)) return CornerRadii{};
        const Json& v = j_[key];
        if (v.is_number()) return CornerRadii::all(v.get<float>());
        if (v.is_array() && v.size() == 4 && std::all_of(v.begin(), v.end(), [](const Json& e) { return e.is_number(); })) {
            return CornerRadii{v[0].get<float>(), v[1].get<float>(), v[2].get<float>(), v[3].get<float>()};
        }
        return bad(at(key), "expected a number or 4 numbers (top-left, top-right, bottom-right, bottom-left)");
    }

private:
    const Json& j_;
    std::string where_;
};

#define LUCID_TRY_ASSIGN(var, expr) \
    auto var##_result = (expr);     \
    if (!var##_result) return var##_result.error(); \
    auto var = *var##_result

struct SceneBuilder {
    fs::path base_dir;
    DrawList& list;
    GlyphCache& cache;
    ImageAtlas& images;
    std::map<std::string, std::unique_ptr<Font>> fonts;
    std::map<std::string, ImageEntry> image_entries;

    std::string resolve(const std::string& p) const {
        const fs::path path(p);
        return (path.is_absolute() ? path : base_dir / path).string();
    }

    Status load_fonts(const Json& j) {
        if (!j.contains("fonts")) return Ok{};
        if (!j["fonts"].is_object()) return bad("fonts", "expected an object of name: file");
        for (auto& [name, file] : j["fonts"].items()) {
            if (!file.is_string()) return bad("fonts." + name, "expected a file name");
            auto font = Font::load_file(resolve(file.get<std::string>()));
            if (!font) return bad("fonts." + name, font.error().message);
            fonts[name] = std::make_unique<Font>(std::move(font).value());
        }
        return Ok{};
    }

    Status load_images(const Json& j) {
        if (!j.contains("images")) return Ok{};
        if (!j["images"].is_object()) return bad("images", "expected an object of name: file.png");
        for (auto& [name, file] : j["images"].items()) {
            if (!file.is_string()) return bad("images." + name, "expected a file name");
            auto png = read_png(resolve(file.get<std::string>()));
            if (!png) return bad("images." + name, png.error().message);
            auto entry = images.insert(png->width, png->height, png->pixels);
            if (!entry) return bad("images." + name, entry.error().message);
            image_entries[name] = *entry;
        }
        return Ok{};
    }

    Status set_layer(const Fields& f) {
        LUCID_TRY_ASSIGN(name, f.text("layer", "content"));
        static const std::map<std::string, Layer> layers{
            {"content", Layer::content}, {"overlay", Layer::overlay}, {"popup", Layer::popup}, {"tooltip", Layer::tooltip}};
        auto it = layers.find(name);
        if (it == layers.end()) return bad(f.at("layer"), "must be content, overlay, popup or tooltip");
        list.set_layer(it->second);
        return Ok{};
    }

    Status item(const Json& j, const std::string& where) {
        if (!j.is_object()) return bad(where, "expected an object");
        const Fields f(j, where);
        LUCID_TRY_ASSIGN(type, f.text("type"));
        if (auto ok = set_layer(f); !ok) return ok;
        if (type == "text") return text(f);
        if (type == "clip") return clip(j, f);
        if (type != "rect" && type != "shadow" && type != "image") {
            return bad(f.at("type"), "unknown type '" + type + "' (rect, shadow, image, text, clip)");
        }
        LUCID_TRY_ASSIGN(x, f.number("x"));
        LUCID_TRY_ASSIGN(y, f.number("y"));
        LUCID_TRY_ASSIGN(w, f.number("w"));
        LUCID_TRY_ASSIGN(h, f.number("h"));
        Status placed = Ok{};
        if (type == "rect") {
            RectStyle s;
            LUCID_TRY_ASSIGN(fill, f.color("fill", {0, 0, 0, 255}));
            LUCID_TRY_ASSIGN(radii, f.radii("radius"));
            LUCID_TRY_ASSIGN(border, f.number("border", 0.0));
            LUCID_TRY_ASSIGN(border_color, f.color("border_color", {0, 0, 0, 255}));
            s.fill = fill;
            s.radii = radii;
            s.border_width = static_cast<float>(border);
            s.border = border_color;
            placed = list.add_rect(x, y, w, h, s);
        } else if (type == "shadow") {
            ShadowStyle s;
            LUCID_TRY_ASSIGN(color, f.color("color", s.color));
            LUCID_TRY_ASSIGN(blur, f.number("blur", s.blur));
            LUCID_TRY_ASSIGN(spread, f.number("spread", s.spread));
            LUCID_TRY_ASSIGN(dx, f.number("dx", s.offset_x));
            LUCID_TRY_ASSIGN(dy, f.number("dy", s.offset_y));
            LUCID_TRY_ASSIGN(radii, f.radii("radius"));
            s = {color, static_cast<float>(blur), static_cast<float>(spread), static_cast<float>(dx), static_cast<float>(dy), radii};
            placed = list.add_shadow(x, y, w, h, s);
        } else {  // image
            LUCID_TRY_ASSIGN(name, f.text("image"));
            auto it = image_entries.find(name);
            if (it == image_entries.end()) return bad(f.at("image"), "no image named '" + name + "' in \"images\"");
            LUCID_TRY_ASSIGN(tint, f.color("tint", {255, 255, 255, 255}));
            placed = list.add_image(x, y, w, h, it->second, tint);
        }
        if (!placed) return bad(where, placed.error().message);
        return Ok{};
    }

    Status text(const Fields& f) {
        LUCID_TRY_ASSIGN(font_name, f.text("font"));
        auto it = fonts.find(font_name);
        if (it == fonts.end()) return bad(f.at("font"), "no font named '" + font_name + "' in \"fonts\"");
        LUCID_TRY_ASSIGN(size, f.number("size"));
        LUCID_TRY_ASSIGN(x, f.number("x"));
        LUCID_TRY_ASSIGN(y, f.number("y"));
        LUCID_TRY_ASSIGN(utf8, f.text("text"));
        if (auto at = find_invalid_utf8(utf8)) return bad(f.at("text"), "is not valid UTF-8 at byte " + std::to_string(*at));
        LUCID_TRY_ASSIGN(kerning, f.flag("kerning", true));
        TextStyle style;
        LUCID_TRY_ASSIGN(color, f.color("color", {0, 0, 0, 255}));
        style.color = color;
        LUCID_TRY_ASSIGN(mode, f.text("mode", "subpixel"));
        if (mode == "grayscale") style.render = TextRender::grayscale;
        else if (mode != "subpixel") return bad(f.at("mode"), "must be subpixel or grayscale");
        LUCID_TRY_ASSIGN(curve, f.text("curve", "linear"));
        if (curve == "pow") style.curve = CoverageCurve::pow;
        else if (curve != "linear") return bad(f.at("curve"), "must be linear or pow");
        LUCID_TRY_ASSIGN(adjust, f.number("coverage_adjust", style.curve == CoverageCurve::pow ? 1.0 : 0.0));
        style.coverage_adjust = static_cast<float>(adjust);
        LUCID_TRY_ASSIGN(variants, f.number("shift_variants", 1.0));
        if (variants != std::floor(variants) || variants < 1 || variants > max_shift_variants) {
            return bad(f.at("shift_variants"), "must be a whole number in 1.." + std::to_string(max_shift_variants));
        }
        style.shift_variants = static_cast<int>(variants);
        LUCID_TRY_ASSIGN(spacing, f.text("shift_spacing", "subpixel"));
        if (spacing == "pixel") style.shift_spacing = ShiftSpacing::pixel;
        else if (spacing != "subpixel") return bad(f.at("shift_spacing"), "must be subpixel or pixel");
        auto line = layout_line(*it->second, size, decode_utf8(utf8), {kerning});
        if (!line) return bad(f.where(), line.error().message);
        if (auto ok = list.add_text(cache, *it->second, size, *line, x, y, style); !ok) return bad(f.where(), ok.error().message);
        return Ok{};
    }

    Status clip(const Json& j, const Fields& f) {
        LUCID_TRY_ASSIGN(x, f.number("x"));
        LUCID_TRY_ASSIGN(y, f.number("y"));
        LUCID_TRY_ASSIGN(w, f.number("w"));
        LUCID_TRY_ASSIGN(h, f.number("h"));
        LUCID_TRY_ASSIGN(radii, f.radii("radius"));
        if (auto ok = list.push_clip(x, y, w, h, radii); !ok) return bad(f.where(), ok.error().message);
        auto ok = items(j, f.where());
        list.pop_clip();
        return ok;
    }

    Status items(const Json& j, const std::string& where) {
        if (!j.contains("items")) return Ok{};
        const Json& arr = j["items"];
        const std::string at = (where.empty() ? "" : where + ".") + "items";
        if (!arr.is_array()) return bad(at, "expected an array");
        for (std::size_t i = 0; i < arr.size(); ++i) {
            if (auto ok = item(arr[i], at + "[" + std::to_string(i) + "]"); !ok) return ok;
        }
        return Ok{};
    }
};

#undef LUCID_TRY_ASSIGN

}  // namespace

Result<TextRenderOutput> render_scene_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return make_error(ErrorCode::file_not_found, "scene file '" + path + "' cannot be opened");
    std::stringstream text;
    text << in.rdbuf();
    const Json j = Json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object()) {
        return make_error(ErrorCode::invalid_argument, "scene file '" + path + "' is not a JSON object");
    }
    const Fields top(j, "scene");
    auto width = top.number("width");
    auto height = top.number("height");
    if (!width) return width.error();
    if (!height) return height.error();
    if (*width < 1 || *width > max_render_side_px || *height < 1 || *height > max_render_side_px ||
        *width != std::floor(*width) || *height != std::floor(*height)) {
        return bad("scene.width/height", "must be whole numbers in 1.." + std::to_string(max_render_side_px));
    }
    auto background = top.color("background", {255, 255, 255, 255});
    if (!background) return background.error();
    auto scale = top.number("scale", 1.0);
    if (!scale) return scale.error();
    if (*scale < 0.25 || *scale > 8) return bad("scene.scale", "must be within [0.25, 8]");
    auto blend_name = top.text("blend", "perceptual");
    if (!blend_name) return blend_name.error();
    BlendSpace blend = BlendSpace::perceptual;
    if (*blend_name == "linear") blend = BlendSpace::linear_light;
    else if (*blend_name == "gamma22") blend = BlendSpace::gamma22;
    else if (*blend_name != "perceptual") return bad("scene.blend", "must be perceptual, linear or gamma22");

    auto session = HeadlessSession::create();
    if (!session) return session.error();
    Renderer& renderer = (*session)->renderer;
    GlyphAtlas& glyphs = (*session)->glyphs;
    GlyphCache& cache = (*session)->cache;
    ImageAtlas images(512, 512, (*session)->context.capabilities().max_texture_size);
    DrawList list;
    list.set_scale(static_cast<float>(*scale), true);
    SceneBuilder builder{fs::path(path).parent_path(), list, cache, images, {}, {}};
    if (auto ok = builder.load_fonts(j); !ok) return ok.error();
    if (auto ok = builder.load_images(j); !ok) return ok.error();
    if (auto ok = builder.items(j, ""); !ok) return ok.error();

    const int w = static_cast<int>(std::lround(*width * *scale)), h = static_cast<int>(std::lround(*height * *scale));
    auto image = render_offscreen(renderer, list, glyphs, w, h, *background, blend, &images);
    if (!image) return image.error();
    TextRenderOutput out;
    out.image = std::move(image).value();
    out.stats = renderer.last_frame();
    out.atlas_width = glyphs.width();
    out.atlas_height = glyphs.height();
    out.glyphs_cached = glyphs.entry_count();
    for (const auto& [name, font] : builder.fonts)
        for (std::string& warning : font->warnings()) out.warnings.push_back(std::move(warning));
    return out;
}

}  // namespace lucid

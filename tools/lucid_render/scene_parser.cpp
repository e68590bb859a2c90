#include "tools/lucid_render/scene_parser.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include <lucid/text/font.hpp>
#include <lucid/text/utf8.hpp>

#include "tools/lucid_render/text_render_job.hpp"

namespace lucid {

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

Error bad(const std::string& where, const std::string& what) {
    return make_error(ErrorCode::invalid_argument, where + ": " + what);
}

// Whole numbers in full (the coordinate bound is 1048576, not 1.04858e+06).
std::string number_text(double v) {
    char text[32];
    std::snprintf(text, sizeof text, v == std::floor(v) && std::fabs(v) < 1e15 ? "%.0f" : "%g", v);
    return text;
}

// Text from the file quoted in a message, cut short: it may be anything, of any length.
std::string shown(const std::string& text) {
    return text.size() <= 40 ? text : text.substr(0, 40) + "...";
}

std::string joined(std::initializer_list<const char*> names) {
    std::string out;
    for (const char* n : names) out += (out.empty() ? "" : ", ") + std::string(n);
    return out;
}

struct Range {
    double lo, hi;
};
constexpr Range coordinate{-max_scene_coordinate, max_scene_coordinate};
constexpr Range length{0, max_scene_coordinate};

#define LUCID_TRY_ASSIGN(var, expr)                 \
    auto var##_result = (expr);                     \
    if (!var##_result) return var##_result.error(); \
    auto var = *var##_result

// Typed, located, range-checked reads of one JSON object's members.
class Fields {
public:
    Fields(const Json& object, std::string where) : j_(object), where_(std::move(where)) {}
    const std::string& where() const { return where_; }
    std::string at(const std::string& key) const { return where_ + "." + key; }

    // A misspelt key would otherwise be a default silently taken.
    Status only(std::initializer_list<const char*> known, const std::string& what) const {
        for (const auto& item : j_.items()) {
            // Not a structured binding: clang 14 cannot capture one in a lambda.
            const std::string& key = item.key();
            if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; }))
                return bad(where_ + "." + shown(key), "unknown key for " + what + " (known: " + joined(known) + ")");
        }
        return Ok{};
    }

    Result<double> number(const char* key, std::optional<double> fallback, Range range) const {
        if (!j_.contains(key)) {
            if (fallback) return *fallback;
            return bad(at(key), "is required");
        }
        const Json& v = j_[key];
        if (!v.is_number()) return bad(at(key), "expected a number");
        const double d = v.get<double>();
        if (!std::isfinite(d)) return bad(at(key), "must be finite");
        if (d < range.lo || d > range.hi)
            return bad(at(key), number_text(d) + " is outside [" + number_text(range.lo) + ", " +
                                    number_text(range.hi) + "]");
        return d;
    }
    Result<int> whole(const char* key, std::optional<int> fallback, int lo, int hi) const {
        LUCID_TRY_ASSIGN(d, number(key, fallback, {static_cast<double>(lo), static_cast<double>(hi)}));
        if (d != std::floor(d)) return bad(at(key), "must be a whole number, not " + number_text(d));
        return static_cast<int>(d);
    }
    Result<std::string> text(const char* key, std::optional<std::string> fallback = std::nullopt) const {
        if (!j_.contains(key)) {
            if (fallback) return *fallback;
            return bad(at(key), "is required");
        }
        if (!j_[key].is_string()) return bad(at(key), "expected a string");
        return j_[key].get<std::string>();
    }
    // One of `choices`, as its index.
    Result<int> choice(const char* key, const char* fallback, std::initializer_list<const char*> choices) const {
        LUCID_TRY_ASSIGN(name, text(key, fallback ? std::optional<std::string>(fallback) : std::nullopt));
        int i = 0;
        for (const char* c : choices) {
            if (name == c) return i;
            ++i;
        }
        return bad(at(key), "must be one of " + joined(choices) + ", not '" + shown(name) + "'");
    }
    Result<Rgba8> color(const char* key, Rgba8 fallback) const {
        if (!j_.contains(key)) return fallback;
        LUCID_TRY_ASSIGN(s, text(key));
        auto c = parse_hex_color(s);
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
        const bool one = v.is_number();
        if (!one && !(v.is_array() && v.size() == 4 &&
                      std::all_of(v.begin(), v.end(), [](const Json& e) { return e.is_number(); }))) {
            return bad(at(key), "expected a number or 4 numbers (top-left, top-right, bottom-right, bottom-left)");
        }
        float r[4];
        for (int i = 0; i < 4; ++i) {
            const double d = (one ? v : v[static_cast<std::size_t>(i)]).get<double>();
            if (!(d >= 0 && d <= max_corner_radius_px))  // NaN fails too
                return bad(at(key), "radius " + number_text(d) + " is outside [0, " +
                                        number_text(max_corner_radius_px) + "]");
            r[i] = static_cast<float>(d);
        }
        return CornerRadii{r[0], r[1], r[2], r[3]};
    }
    Result<scene_file::Box> box() const {
        LUCID_TRY_ASSIGN(x, number("x", std::nullopt, coordinate));
        LUCID_TRY_ASSIGN(y, number("y", std::nullopt, coordinate));
        LUCID_TRY_ASSIGN(w, number("w", std::nullopt, length));
        LUCID_TRY_ASSIGN(h, number("h", std::nullopt, length));
        return scene_file::Box{x, y, w, h};
    }

private:
    const Json& j_;
    std::string where_;
};

// The files of "fonts" or "images": name -> existing file, resolved.
Result<std::map<std::string, std::string>> files(const Json& top, const char* key, const fs::path& base_dir,
                                                 const char* what) {
    std::map<std::string, std::string> out;
    if (!top.contains(key)) return out;
    const Json& j = top[key];
    if (!j.is_object()) return bad(key, std::string("expected an object of name: ") + what + " file");
    for (const auto& [name, file] : j.items()) {
        const std::string where = std::string(key) + "." + name;
        if (!file.is_string() || file.get<std::string>().empty()) return bad(where, "expected a file name");
        const fs::path p(file.get<std::string>());
        const std::string resolved = (p.is_absolute() ? p : base_dir / p).string();
        std::error_code ec;
        if (!fs::exists(resolved, ec))
            return make_error(ErrorCode::file_not_found,
                              where + ": " + what + " file '" + resolved + "' does not exist");
        if (fs::is_directory(resolved, ec))
            return bad(where, std::string(what) + " file '" + resolved + "' is a directory");
        out[name] = resolved;
    }
    return out;
}

class Parser {
public:
    explicit Parser(scene_file::Description& scene) : scene_(scene) {}

    Result<std::vector<scene_file::Item>> items(const Json& parent, const std::string& where, int clip_depth) {
        std::vector<scene_file::Item> out;
        if (!parent.contains("items")) return out;
        const Json& arr = parent["items"];
        const std::string at = (where.empty() ? "" : where + ".") + "items";
        if (!arr.is_array()) return bad(at, "expected an array");
        out.reserve(arr.size());
        for (std::size_t i = 0; i < arr.size(); ++i) {
            LUCID_TRY_ASSIGN(one, item(arr[i], at + "[" + std::to_string(i) + "]", clip_depth));
            out.push_back(std::move(one));
        }
        return out;
    }

private:
    Result<scene_file::Item> item(const Json& j, const std::string& where, int clip_depth) {
        if (!j.is_object()) return bad(where, "expected an object");
        const Fields f(j, where);
        scene_file::Item out;
        out.where = where;
        LUCID_TRY_ASSIGN(type, f.choice("type", nullptr, {"rect", "shadow", "image", "text", "clip"}));
        LUCID_TRY_ASSIGN(layer, f.choice("layer", "content", {"content", "overlay", "popup", "tooltip"}));
        static constexpr Layer layers[] = {Layer::content, Layer::overlay, Layer::popup, Layer::tooltip};
        out.layer = layers[layer];
        Status parsed = Ok{};
        switch (type) {
            case 0: parsed = into(rect(f), out); break;
            case 1: parsed = into(shadow(f), out); break;
            case 2: parsed = into(image(f), out); break;
            case 3: parsed = into(text(f), out); break;
            default: parsed = into(clip(j, f, clip_depth), out); break;
        }
        if (!parsed) return parsed.error();
        return out;
    }

    template <typename T>
    static Status into(Result<T> what, scene_file::Item& item) {
        if (!what) return what.error();
        item.what = std::move(what).value();
        return Ok{};
    }

    Result<scene_file::Clip> clip(const Json& j, const Fields& f, int clip_depth) {
        if (auto ok = f.only({"type", "layer", "x", "y", "w", "h", "radius", "items"}, "a clip"); !ok)
            return ok.error();
        // Checked before going deeper, so that a hostile file cannot recurse far.
        if (clip_depth >= max_clip_depth)
            return bad(f.where(), "clips nest deeper than " + std::to_string(max_clip_depth));
        LUCID_TRY_ASSIGN(box, f.box());
        LUCID_TRY_ASSIGN(radii, f.radii("radius"));
        LUCID_TRY_ASSIGN(inner, items(j, f.where(), clip_depth + 1));
        return scene_file::Clip{box, radii, std::move(inner)};
    }

    Result<scene_file::Rect> rect(const Fields& f) {
        if (auto ok = f.only({"type", "layer", "x", "y", "w", "h", "fill", "radius", "border", "border_color"},
                             "a rect");
            !ok)
            return ok.error();
        scene_file::Rect r;
        LUCID_TRY_ASSIGN(box, f.box());
        LUCID_TRY_ASSIGN(fill, f.color("fill", {0, 0, 0, 255}));
        LUCID_TRY_ASSIGN(radii, f.radii("radius"));
        LUCID_TRY_ASSIGN(border, f.number("border", 0.0, length));
        LUCID_TRY_ASSIGN(border_color, f.color("border_color", {0, 0, 0, 255}));
        r.box = box;
        r.style = {fill, radii, static_cast<float>(border), border_color};
        return r;
    }

    Result<scene_file::Shadow> shadow(const Fields& f) {
        if (auto ok = f.only({"type", "layer", "x", "y", "w", "h", "blur", "spread", "dx", "dy", "color", "radius"},
                             "a shadow");
            !ok)
            return ok.error();
        const ShadowStyle d;
        LUCID_TRY_ASSIGN(box, f.box());
        LUCID_TRY_ASSIGN(color, f.color("color", d.color));
        LUCID_TRY_ASSIGN(blur, f.number("blur", d.blur, {0, max_shadow_blur_px}));
        LUCID_TRY_ASSIGN(spread, f.number("spread", d.spread, coordinate));
        LUCID_TRY_ASSIGN(dx, f.number("dx", d.offset_x, coordinate));
        LUCID_TRY_ASSIGN(dy, f.number("dy", d.offset_y, coordinate));
        LUCID_TRY_ASSIGN(radii, f.radii("radius"));
        const ShadowStyle style{color, static_cast<float>(blur), static_cast<float>(spread), static_cast<float>(dx),
                                static_cast<float>(dy), radii};
        return scene_file::Shadow{box, style};
    }

    Result<scene_file::Image> image(const Fields& f) {
        if (auto ok = f.only({"type", "layer", "x", "y", "w", "h", "image", "tint"}, "an image"); !ok)
            return ok.error();
        LUCID_TRY_ASSIGN(box, f.box());
        LUCID_TRY_ASSIGN(name, f.text("image"));
        if (!scene_.images.contains(name))
            return bad(f.at("image"), "no image named '" + shown(name) + "' in \"images\"");
        LUCID_TRY_ASSIGN(tint, f.color("tint", {255, 255, 255, 255}));
        return scene_file::Image{box, name, tint};
    }

    Result<scene_file::Text> text(const Fields& f) {
        if (auto ok = f.only({"type", "layer", "font", "size", "x", "y", "text", "color", "mode", "curve",
                              "coverage_adjust", "kerning", "shift_variants", "shift_spacing", "quality", "shift_kernel"},
                             "a text");
            !ok)
            return ok.error();
        scene_file::Text t;
        LUCID_TRY_ASSIGN(font, f.text("font"));
        if (!scene_.fonts.contains(font))
            return bad(f.at("font"), "no font named '" + shown(font) + "' in \"fonts\"");
        t.font = font;
        LUCID_TRY_ASSIGN(size, f.number("size", std::nullopt, {min_font_size_px, max_font_size_px}));
        if (auto ok = check_font_size(size * scene_.scale); !ok)
            return bad(f.at("size"), "at scale " + number_text(scene_.scale) + ", " + ok.error().message);
        t.size_px = size;
        LUCID_TRY_ASSIGN(x, f.number("x", std::nullopt, coordinate));
        LUCID_TRY_ASSIGN(y, f.number("y", std::nullopt, coordinate));
        t.x = x, t.y = y;
        LUCID_TRY_ASSIGN(utf8, f.text("text"));
        if (auto at = find_invalid_utf8(utf8))
            return bad(f.at("text"), "is not valid UTF-8 at byte " + std::to_string(*at));
        t.utf8 = std::move(utf8);
        LUCID_TRY_ASSIGN(kerning, f.flag("kerning", true));
        t.kerning = kerning;
        LUCID_TRY_ASSIGN(color, f.color("color", {0, 0, 0, 255}));
        t.style.color = color;
        LUCID_TRY_ASSIGN(mode, f.choice("mode", "subpixel", {"subpixel", "grayscale"}));
        t.style.render = mode == 0 ? TextRender::subpixel : TextRender::grayscale;
        LUCID_TRY_ASSIGN(curve, f.choice("curve", "linear", {"linear", "pow"}));
        t.style.curve = curve == 0 ? CoverageCurve::linear : CoverageCurve::pow;
        const bool pow = t.style.curve == CoverageCurve::pow;
        LUCID_TRY_ASSIGN(adjust, f.number("coverage_adjust", pow ? 1.0 : 0.0,
                                          pow ? Range{min_pow_coverage_exponent, max_pow_coverage_exponent}
                                              : Range{-max_linear_coverage_adjust, max_linear_coverage_adjust}));
        t.style.coverage_adjust = static_cast<float>(adjust);
        LUCID_TRY_ASSIGN(variants, f.whole("shift_variants", 1, 1, max_shift_variants));
        t.style.shift_variants = variants;
        LUCID_TRY_ASSIGN(spacing, f.choice("shift_spacing", "subpixel", {"subpixel", "pixel"}));
        t.style.shift_spacing = spacing == 0 ? ShiftSpacing::subpixel : ShiftSpacing::pixel;
        LUCID_TRY_ASSIGN(quality, f.choice("quality", "standard", {"standard", "exact"}));
        t.style.quality = quality == 0 ? TextQuality::standard : TextQuality::exact;
        LUCID_TRY_ASSIGN(kernel, f.choice("shift_kernel", "cubic", {"cubic", "linear"}));
        t.style.shift_kernel = kernel == 0 ? ShiftKernel::cubic : ShiftKernel::linear;
        if (auto ok = check_text_style(t.style); !ok) return bad(f.where(), ok.error().message);
        return t;
    }

    scene_file::Description& scene_;
};

// Where a JSON text stops being valid, and why: a second, SAX pass over a
// text the DOM parser refused (nlohmann then reports the byte position,
// for syntax errors and number overflows alike, without exceptions).
class JsonErrorLocator : public nlohmann::json_sax<Json> {
public:
    std::size_t position = 0;
    std::string message;

    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t&) override { return true; }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override { return true; }
    bool key(string_t&) override { return true; }
    bool end_object() override { return true; }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    bool parse_error(std::size_t at, const std::string&, const nlohmann::json::exception& e) override {
        position = at;
        message = e.what();
        return false;
    }
};

// "line 3, column 14: syntax error while parsing object - ...": the line and
// column counted here, nlohmann's "[json.exception...] parse error at ..." cut off.
std::string json_error(std::string_view json) {
    JsonErrorLocator locator;
    Json::sax_parse(json.begin(), json.end(), &locator);
    std::string why = locator.message;
    for (const char* lead : {"] ", "parse error at "}) {
        if (const std::size_t at = why.find(lead); at != std::string::npos) why = why.substr(at + std::strlen(lead));
    }
    if (why.starts_with("line ")) why = why.substr(why.find(": ") + 2);  // counted again below
    const std::size_t end = std::min(locator.position, json.size() + 1);  // bytes read, the offending one included
    std::size_t line = 1, line_start = 0;
    for (std::size_t i = 0; i + 1 < end && i < json.size(); ++i) {
        if (json[i] == '\n') ++line, line_start = i + 1;
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(end - line_start) + ": " + why;
}

}  // namespace

Result<scene_file::Description> parse_scene(std::string_view json, const std::string& base_dir,
                                            const std::string& name) {
    const Json j = Json::parse(json.begin(), json.end(), nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded())
        return make_error(ErrorCode::invalid_argument,
                          "scene file '" + name + "' is not a JSON object: " + json_error(json));
    if (!j.is_object()) {
        return make_error(ErrorCode::invalid_argument,
                          "scene file '" + name + "' is not a JSON object (it is " + std::string(j.type_name()) + ")");
    }
    const Fields top(j, "scene");
    if (auto ok = top.only({"width", "height", "scale", "background", "blend", "fonts", "images", "items"}, "a scene");
        !ok)
        return ok.error();
    scene_file::Description scene;
    LUCID_TRY_ASSIGN(width, top.whole("width", std::nullopt, 1, max_render_side_px));
    LUCID_TRY_ASSIGN(height, top.whole("height", std::nullopt, 1, max_render_side_px));
    LUCID_TRY_ASSIGN(scale, top.number("scale", 1.0, {min_scene_scale, max_scene_scale}));
    // What is rendered: the PNG's size.
    if (std::lround(width * scale) > max_render_side_px || std::lround(height * scale) > max_render_side_px)
        return bad("scene.scale", "makes the image " + std::to_string(std::lround(width * scale)) + "x" +
                                      std::to_string(std::lround(height * scale)) + " px, more than " +
                                      std::to_string(max_render_side_px) + " a side");
    if (std::lround(width * scale) < 1 || std::lround(height * scale) < 1)
        return bad("scene.scale", "makes the image smaller than 1 px");
    scene.width = width, scene.height = height, scene.scale = scale;
    LUCID_TRY_ASSIGN(background, top.color("background", {255, 255, 255, 255}));
    scene.background = background;
    LUCID_TRY_ASSIGN(blend, top.choice("blend", "perceptual", {"perceptual", "linear", "gamma22"}));
    static constexpr BlendSpace blends[] = {BlendSpace::perceptual, BlendSpace::linear_light, BlendSpace::gamma22};
    scene.blend = blends[blend];
    LUCID_TRY_ASSIGN(fonts, files(j, "fonts", base_dir, "font"));
    scene.fonts = std::move(fonts);
    LUCID_TRY_ASSIGN(images, files(j, "images", base_dir, "image"));
    scene.images = std::move(images);
    Parser parser(scene);
    LUCID_TRY_ASSIGN(items, parser.items(j, "", 0));
    scene.items = std::move(items);
    return scene;
}

Result<scene_file::Description> parse_scene_file(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec))
        return make_error(ErrorCode::file_unreadable, "scene file '" + path + "' is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) return make_error(ErrorCode::file_not_found, "scene file '" + path + "' cannot be opened");
    std::stringstream text;
    text << in.rdbuf();
    if (in.bad()) return make_error(ErrorCode::file_unreadable, "scene file '" + path + "' could not be read");
    return parse_scene(text.str(), fs::path(path).parent_path().string(), path);
}

#undef LUCID_TRY_ASSIGN

}  // namespace lucid

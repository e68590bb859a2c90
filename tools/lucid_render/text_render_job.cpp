#include "tools/lucid_render/text_render_job.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <filesystem>
#include <optional>

#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/text/font_collection.hpp>
#include <lucid/text/utf8.hpp>

namespace lucid {

namespace {

Status check_side(const char* what, int value) {
    if (value < 1 || value > max_render_side_px) {
        return make_error(ErrorCode::invalid_argument, std::string(what) + " " + std::to_string(value) +
                                                           " px is outside 1.." + std::to_string(max_render_side_px));
    }
    return Ok{};
}

// A --font is a file when it has a folder or a font file's extension, or
// exists; anything else is a family name (families have neither).
bool names_a_file(const std::string& name) {
    if (name.find('/') != std::string::npos) return true;
    std::string extension = std::filesystem::path(name).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".ttf" || extension == ".otf" || extension == ".ttc" || extension == ".otc") return true;
    std::error_code ec;
    return std::filesystem::exists(name, ec);
}

// One --font: a file loaded into `files`, or a family found in `installed`
// (made for the first family named).
Result<const Font*> open_font(const std::string& name, int face_index, std::deque<Font>& files,
                              std::optional<FontCollection>& installed) {
    if (names_a_file(name)) {
        auto font = Font::load_file(name, face_index);
        if (!font) return font.error();
        return &files.emplace_back(std::move(font).value());
    }
    if (!installed) {
        auto collection = FontCollection::create();
        if (!collection) return collection.error();
        installed.emplace(std::move(collection).value());
    }
    return installed->find({name});
}

}  // namespace

TextTarget target_over(TextTarget target, Rgba8 background) {
    if (background.a < 255) target.opaque_background = false;
    return target;
}

Result<TextRenderOutput> render_text_job(const TextRenderJob& job) {
    if (auto bad = find_invalid_utf8(job.text)) {
        return make_error(ErrorCode::invalid_utf8, "text is not valid UTF-8 (bad byte at offset " +
                                                       std::to_string(*bad) + ")");
    }
    if (auto ok = check_font_size(job.size_px); !ok) return ok.error();
    if (!std::isfinite(job.x) || (job.y && !std::isfinite(*job.y))) {
        return make_error(ErrorCode::invalid_argument, "pen position must be finite");
    }
    if (std::fabs(job.x) > max_render_side_px * 4.0 || (job.y && std::fabs(*job.y) > max_render_side_px * 4.0)) {
        return make_error(ErrorCode::invalid_argument, "pen position is far outside any image");
    }
    TextStyle style = job.style;
    style.color = job.foreground;
    if (auto ok = check_text_style(style); !ok) return ok.error();

    if (job.font_paths.empty()) return make_error(ErrorCode::invalid_argument, "no font given");
    std::deque<Font> files;                   // a deque: the chain points into it
    std::optional<FontCollection> installed;  // only when a family is named
    std::vector<const Font*> chain;
    for (const std::string& name : job.font_paths) {
        auto font = open_font(name, job.face_index, files, installed);
        if (!font) return font.error();
        chain.push_back(*font);
    }
    // Files alone draw exactly those fonts (the golden images rely on it);
    // a family brings the installed fonts for characters none of them has.
    auto fallback = FontFallback::create(chain, installed ? &installed->fallback_source() : nullptr);
    if (!fallback) return fallback.error();
    TextLayoutOptions options;
    options.max_width = job.wrap;
    options.align = job.align;
    options.kerning = job.kerning;
    options.shaping = job.shaping;
    auto layout = layout_text(*fallback, job.text, job.size_px, options);
    if (!layout) return layout.error();

    // --y is the first baseline; the layout's origin is its first line's top.
    const TextLine& first = layout->lines.front();
    const double baseline = job.y.value_or(render_margin_px + std::ceil(first.baseline - first.top));
    const double origin_y = baseline - first.baseline;
    const double box_width = job.wrap ? std::max(*job.wrap, layout->width) : layout->width;
    const int width = job.width.value_or(static_cast<int>(std::ceil(job.x + box_width)) + render_margin_px);
    const int height = job.height.value_or(static_cast<int>(std::ceil(origin_y + layout->height)) + render_margin_px);
    if (auto ok = check_side("width", width); !ok) return ok.error();
    if (auto ok = check_side("height", height); !ok) return ok.error();

    auto session = HeadlessSession::create();
    if (!session) return session.error();
    Renderer& renderer = (*session)->renderer;
    GlyphAtlas& atlas = (*session)->glyphs;
    GlyphCache& cache = (*session)->cache;
    DrawList list;
    list.set_text_target(target_over(job.target, job.background));
    if (auto ok = list.add_text_layout(cache, *fallback, job.size_px, *layout, job.x, origin_y, style); !ok) {
        return ok.error();
    }

    auto image = render_offscreen(renderer, list, atlas, width, height, job.background, job.blend);
    if (!image) return image.error();
    TextRenderOutput out;
    out.image = std::move(image).value();
    out.stats = renderer.last_frame();
    out.atlas_width = atlas.width();
    out.atlas_height = atlas.height();
    out.glyphs_cached = atlas.entry_count();
    for (std::size_t i = 0; i < fallback->size(); ++i)
        for (std::string& w : fallback->font(i).warnings()) out.warnings.push_back(std::move(w));
    return out;
}

}  // namespace lucid

#include "tools/lucid_render/scene_file.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <variant>

#include <lucid/gfx/gl_context.hpp>
#include <lucid/gfx/offscreen_render.hpp>
#include <lucid/text/utf8.hpp>

#include "tools/lucid_render/scene_parser.hpp"

namespace lucid {

namespace {

Error bad(const std::string& where, const std::string& what) {
    return make_error(ErrorCode::invalid_argument, where + ": " + what);
}

// The description's items into a DrawList, with the fonts and images they name.
class SceneDrawer {
public:
    SceneDrawer(DrawList& list, GlyphCache& cache, ImageAtlas& images) : list_(list), cache_(cache), images_(images) {}

    Status load(const scene_file::Description& scene) {
        for (const auto& [name, path] : scene.fonts) {
            auto font = Font::load_file(path);
            if (!font) return bad("fonts." + name, font.error().message);
            fonts_[name] = std::make_unique<Font>(std::move(font).value());
        }
        for (const auto& [name, path] : scene.images) {
            auto png = read_png(path);
            if (!png) return bad("images." + name, png.error().message);
            auto entry = images_.insert(png->width, png->height, png->pixels);
            if (!entry) return bad("images." + name, entry.error().message);
            image_entries_[name] = *entry;
        }
        return Ok{};
    }

    // Errors name the item: "items[5].items[2]: glyph atlas is full: ...".
    Status draw(const std::vector<scene_file::Item>& items) {
        for (const scene_file::Item& item : items) {
            list_.set_layer(item.layer);
            if (auto ok = std::visit([&](const auto& what) { return draw(what, item.where); }, item.what); !ok)
                return ok;
        }
        return Ok{};
    }

    std::vector<std::string> warnings() const {
        std::vector<std::string> out;
        for (const auto& [name, font] : fonts_)
            for (std::string& warning : font->warnings()) out.push_back(std::move(warning));
        return out;
    }

private:
    static Status located(const std::string& where, Status status) {
        if (!status) return bad(where, status.error().message);
        return status;
    }
    Status draw(const scene_file::Rect& r, const std::string& where) {
        return located(where, list_.add_rect(r.box.x, r.box.y, r.box.w, r.box.h, r.style));
    }
    Status draw(const scene_file::Shadow& s, const std::string& where) {
        return located(where, list_.add_shadow(s.box.x, s.box.y, s.box.w, s.box.h, s.style));
    }
    Status draw(const scene_file::Image& i, const std::string& where) {
        return located(where, list_.add_image(i.box.x, i.box.y, i.box.w, i.box.h, image_entries_.at(i.image), i.tint));
    }
    Status draw(const scene_file::Text& t, const std::string& where) {
        const Font& font = *fonts_.at(t.font);
        auto line = layout_line(font, t.size_px, decode_utf8(t.utf8), {t.kerning});
        if (!line) return bad(where, line.error().message);
        return located(where, list_.add_text(cache_, font, t.size_px, *line, t.x, t.y, t.style));
    }
    Status draw(const scene_file::Clip& c, const std::string& where) {
        const scene_file::Box& b = c.box;
        if (auto ok = list_.push_clip(b.x, b.y, b.w, b.h, c.radii); !ok) return bad(where, ok.error().message);
        auto ok = draw(c.items);  // its items name themselves
        list_.pop_clip();
        return ok;
    }

    DrawList& list_;
    GlyphCache& cache_;
    ImageAtlas& images_;
    std::map<std::string, std::unique_ptr<Font>> fonts_;  // by name
    std::map<std::string, ImageEntry> image_entries_;
};

}  // namespace

Result<TextRenderOutput> render_scene(const scene_file::Description& scene, const TextTarget& target) {
    auto session = HeadlessSession::create();
    if (!session) return session.error();
    Renderer& renderer = (*session)->renderer;
    GlyphAtlas& glyphs = (*session)->glyphs;
    ImageAtlas images(512, 512, (*session)->context.capabilities().max_texture_size);
    DrawList list;
    list.set_text_target(target_over(target, scene.background));
    list.set_scale(static_cast<float>(scene.scale), true);
    SceneDrawer drawer(list, (*session)->cache, images);
    if (auto ok = drawer.load(scene); !ok) return ok.error();
    if (auto ok = drawer.draw(scene.items); !ok) return ok.error();

    const int w = static_cast<int>(std::lround(scene.width * scene.scale));
    const int h = static_cast<int>(std::lround(scene.height * scene.scale));
    auto image = render_offscreen(renderer, list, glyphs, w, h, scene.background, scene.blend, &images);
    if (!image) return image.error();
    TextRenderOutput out;
    out.image = std::move(image).value();
    out.stats = renderer.last_frame();
    out.atlas_width = glyphs.width();
    out.atlas_height = glyphs.height();
    out.glyphs_cached = glyphs.entry_count();
    out.warnings = drawer.warnings();
    return out;
}

Result<TextRenderOutput> render_scene_file(const std::string& path, const TextTarget& target) {
    auto scene = parse_scene_file(path);
    if (!scene) return scene.error();
    return render_scene(*scene, target);
}

}  // namespace lucid

#include "text/glyph_atlas.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace lucid {

namespace {
constexpr int entry_gap = 1;  // texels between entries
}

GlyphAtlas::GlyphAtlas(int width, int initial_height, int max_height)
    : width_(std::clamp(width, 16, 65535)),
      height_(std::clamp(initial_height, 16, 65535)),
      max_height_(std::clamp(max_height, height_, 65535)),
      pixels_(static_cast<std::size_t>(width_) * height_ * 3, 0) {}

Result<AtlasRect> GlyphAtlas::insert(int w, int h, std::span<const std::uint8_t> rgb) {
    if (w <= 0 || h <= 0 || rgb.size() != static_cast<std::size_t>(w) * h * 3) {
        return make_error(ErrorCode::invalid_argument, "atlas entry has an invalid size");
    }
    if (w + entry_gap > width_ || h + entry_gap > max_height_) {
        return make_error(ErrorCode::glyph_too_large,
                          "glyph bitmap of " + std::to_string(w) + "x" + std::to_string(h) +
                              " texels does not fit an atlas of " + std::to_string(width_) + "x" +
                              std::to_string(max_height_));
    }
    // Best-fitting shelf: the lowest one tall enough, to waste little height.
    Shelf* best = nullptr;
    for (Shelf& s : shelves_) {
        if (s.height >= h + entry_gap && s.used_width + w + entry_gap <= width_ &&
            (!best || s.height < best->height)) {
            best = &s;
        }
    }
    if (!best) {
        const int shelf_h = h + entry_gap;
        while (next_shelf_y_ + shelf_h > height_) {
            if (!grow()) {
                return make_error(ErrorCode::atlas_full,
                                  "glyph atlas is full (" + std::to_string(width_) + "x" +
                                      std::to_string(height_) + " texels, " +
                                      std::to_string(entries_) + " glyphs)");
            }
        }
        shelves_.push_back({next_shelf_y_, shelf_h, 0});
        next_shelf_y_ += shelf_h;
        best = &shelves_.back();
    }
    const AtlasRect rect{static_cast<std::uint16_t>(best->used_width), static_cast<std::uint16_t>(best->y),
                         static_cast<std::uint16_t>(w), static_cast<std::uint16_t>(h)};
    best->used_width += w + entry_gap;
    for (int row = 0; row < h; ++row) {
        std::memcpy(&pixels_[(static_cast<std::size_t>(rect.y + row) * width_ + rect.x) * 3],
                    &rgb[static_cast<std::size_t>(row) * w * 3], static_cast<std::size_t>(w) * 3);
    }
    ++entries_;
    used_texels_ += static_cast<std::uint64_t>(w) * h;
    mark_dirty(rect.x, rect.y, w, h);
    return rect;
}

bool GlyphAtlas::grow() {
    if (height_ >= max_height_) return false;
    height_ = std::min(height_ * 2, max_height_);
    pixels_.resize(static_cast<std::size_t>(width_) * height_ * 3, 0);  // rows append at the end
    resized_ = true;
    return true;
}

void GlyphAtlas::mark_dirty(int x, int y, int w, int h) {
    if (!dirty_) {
        dirty_x0_ = x; dirty_y0_ = y; dirty_x1_ = x + w; dirty_y1_ = y + h;
        dirty_ = true;
        return;
    }
    dirty_x0_ = std::min(dirty_x0_, x); dirty_y0_ = std::min(dirty_y0_, y);
    dirty_x1_ = std::max(dirty_x1_, x + w); dirty_y1_ = std::max(dirty_y1_, y + h);
}

std::optional<GlyphAtlas::Dirty> GlyphAtlas::take_dirty() {
    if (resized_) {
        resized_ = dirty_ = false;
        return Dirty{{0, 0, static_cast<std::uint16_t>(width_), static_cast<std::uint16_t>(height_)}, true};
    }
    if (!dirty_) return std::nullopt;
    dirty_ = false;
    return Dirty{{static_cast<std::uint16_t>(dirty_x0_), static_cast<std::uint16_t>(dirty_y0_),
                  static_cast<std::uint16_t>(dirty_x1_ - dirty_x0_), static_cast<std::uint16_t>(dirty_y1_ - dirty_y0_)},
                 false};
}

double GlyphAtlas::occupancy() const {
    return static_cast<double>(used_texels_) / (static_cast<double>(width_) * height_);
}

}  // namespace lucid

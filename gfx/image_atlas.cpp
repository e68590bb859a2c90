#include "gfx/image_atlas.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace lucid {

namespace {
constexpr int entry_gap = 1;  // texels between entries: bilinear taps never reach a neighbour
}

ImageAtlas::ImageAtlas(int width, int height, int max_side)
    : width_(std::clamp(width, 16, 16384)), height_(std::clamp(height, 16, 16384)),
      max_side_(std::clamp(max_side, height_, 16384)), pixels_(static_cast<std::size_t>(width_) * height_ * 4, 0) {}

Result<ImageEntry> ImageAtlas::insert(int w, int h, std::span<const std::uint8_t> rgba) {
    if (w <= 0 || h <= 0 || rgba.size() != static_cast<std::size_t>(w) * h * 4) {
        return make_error(ErrorCode::invalid_argument, "image has an invalid size or pixel count");
    }
    if (w + entry_gap > width_ || h + entry_gap > max_side_) {
        return make_error(ErrorCode::glyph_too_large, "image of " + std::to_string(w) + "x" + std::to_string(h) +
                                                          " does not fit an atlas of " + std::to_string(width_) + "x" +
                                                          std::to_string(max_side_));
    }
    Shelf* shelf = nullptr;
    for (Shelf& s : shelves_) {
        if (s.height >= h + entry_gap && s.used + w + entry_gap <= width_ && (!shelf || s.height < shelf->height)) shelf = &s;
    }
    if (!shelf) {
        while (next_y_ + h + entry_gap > height_) {
            if (height_ >= max_side_) return make_error(ErrorCode::atlas_full, "image atlas is full");
            height_ = std::min(height_ * 2, max_side_);
            pixels_.resize(static_cast<std::size_t>(width_) * height_ * 4, 0);
            resized_ = true;
        }
        shelves_.push_back({next_y_, h + entry_gap, 0});
        next_y_ += h + entry_gap;
        shelf = &shelves_.back();
    }
    const AtlasRect rect{static_cast<std::uint16_t>(shelf->used), static_cast<std::uint16_t>(shelf->y),
                         static_cast<std::uint16_t>(w), static_cast<std::uint16_t>(h)};
    shelf->used += w + entry_gap;
    for (int row = 0; row < h; ++row) {
        std::memcpy(&pixels_[(static_cast<std::size_t>(rect.y + row) * width_ + rect.x) * 4],
                    &rgba[static_cast<std::size_t>(row) * w * 4], static_cast<std::size_t>(w) * 4);
    }
    if (!dirty_) {
        dirty_ = rect;
    } else {
        const int x0 = std::min(dirty_->x, rect.x), y0 = std::min(dirty_->y, rect.y);
        const int x1 = std::max(dirty_->x + dirty_->width, rect.x + rect.width);
        const int y1 = std::max(dirty_->y + dirty_->height, rect.y + rect.height);
        dirty_ = AtlasRect{static_cast<std::uint16_t>(x0), static_cast<std::uint16_t>(y0),
                           static_cast<std::uint16_t>(x1 - x0), static_cast<std::uint16_t>(y1 - y0)};
    }
    return ImageEntry{rect};
}

std::optional<GlyphAtlas::Dirty> ImageAtlas::take_dirty() {
    if (resized_) {
        resized_ = false;
        dirty_.reset();
        return GlyphAtlas::Dirty{{0, 0, static_cast<std::uint16_t>(width_), static_cast<std::uint16_t>(height_)}, true};
    }
    if (!dirty_) return std::nullopt;
    const AtlasRect r = *dirty_;
    dirty_.reset();
    return GlyphAtlas::Dirty{r, false};
}

}  // namespace lucid

#include <lucid/gfx/image_atlas.hpp>

#include <algorithm>
#include <cstring>
#include <string>

namespace lucid {

ImageAtlas::ImageAtlas(int width, int height, int max_side)
    : width_(std::clamp(width, 16, 16384)), height_(std::clamp(height, 16, 16384)),
      max_side_(std::clamp(max_side, height_, 16384)), pixels_(static_cast<std::size_t>(width_) * height_ * 4, 0),
      // One texel of gap: bilinear taps at an entry's edge never reach a neighbour.
      allocator_(width_, height_, 1) {}

Result<ImageEntry> ImageAtlas::insert(int w, int h, std::span<const std::uint8_t> rgba) {
    if (w <= 0 || h <= 0 || rgba.size() != static_cast<std::size_t>(w) * h * 4) {
        return make_error(ErrorCode::invalid_argument, "image has an invalid size or pixel count");
    }
    if (w + allocator_.gap() > max_side_ || h + allocator_.gap() > max_side_) {
        return make_error(ErrorCode::glyph_too_large, "image of " + std::to_string(w) + "x" + std::to_string(h) +
                                                          " does not fit an atlas of " + std::to_string(width_) + "x" +
                                                          std::to_string(max_side_));
    }
    auto slot = allocator_.allocate(w, h);
    // Grow (entries stay where they are): wider when no column can ever
    // hold the image, otherwise taller.
    while (!slot && (height_ < max_side_ || width_ < max_side_)) {
        const bool wider = (!allocator_.has_column_for(w) || height_ >= max_side_) && width_ < max_side_;
        const int new_width = wider ? std::min(width_ * 2, max_side_) : width_;
        const int new_height = wider ? height_ : std::min(height_ * 2, max_side_);
        std::vector<std::uint8_t> grown(static_cast<std::size_t>(new_width) * new_height * 4, 0);
        for (int row = 0; row < height_; ++row) {
            std::memcpy(&grown[static_cast<std::size_t>(row) * new_width * 4],
                        &pixels_[static_cast<std::size_t>(row) * width_ * 4], static_cast<std::size_t>(width_) * 4);
        }
        pixels_ = std::move(grown);
        width_ = new_width;
        height_ = new_height;
        allocator_.grow(width_, height_);
        resized_ = true;
        slot = allocator_.allocate(w, h);
    }
    if (!slot) return make_error(ErrorCode::atlas_full, "image atlas is full (" + std::to_string(width_) + "x" +
                                                            std::to_string(height_) + ")");
    const AtlasRect rect = slot->rect;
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
    return ImageEntry{rect, slot->id};
}

bool ImageAtlas::remove(const ImageEntry& entry) { return allocator_.deallocate(entry.id); }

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

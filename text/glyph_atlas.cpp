#include <lucid/text/glyph_atlas.hpp>

#include <algorithm>
#include <cstring>
#include <string>

namespace lucid {

namespace {

constexpr int entry_gap = 1;               // texels between entries
constexpr int max_atlas_side = 65535;      // AtlasRect holds 16-bit coordinates
// Upload bytes per frame by the limit (BM_DirtyUploadBytes: a first screen,
// then 300 frames of 0-12 new glyphs and a new style every 50th; the new
// entries themselves are 8.2 KB a frame): 1 (a single union) 484 KB,
// 4: 81 KB, 16: 9.5 KB in 5.2 uploads, 64: 8.7 KB in 5.4 uploads. Entries
// land on shelves far apart, so a union spans most of the page; past 16
// there is little left to save.
constexpr int default_max_dirty_rects = 16;

std::uint64_t area(const AtlasRect& r) { return std::uint64_t{r.width} * r.height; }

AtlasRect bounding_box(const AtlasRect& a, const AtlasRect& b) {
    const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
    const int x1 = std::max(a.x + a.width, b.x + b.width), y1 = std::max(a.y + a.height, b.y + b.height);
    return {static_cast<std::uint16_t>(x0), static_cast<std::uint16_t>(y0), static_cast<std::uint16_t>(x1 - x0),
            static_cast<std::uint16_t>(y1 - y0)};
}

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

}  // namespace

GlyphAtlas::GlyphAtlas(int width, int initial_height, int max_side)
    : width_(std::clamp(width, 16, max_atlas_side)),
      height_(std::clamp(initial_height, 16, max_atlas_side)),
      max_side_(std::clamp(max_side, std::max(width_, height_), max_atlas_side)),
      pixels_(static_cast<std::size_t>(width_) * height_ * 3, 0),
      allocator_(width_, height_, entry_gap) {
    set_max_dirty_rects(default_max_dirty_rects);
}

GlyphAtlas GlyphAtlas::bounded(int max_side) {
    return GlyphAtlas(std::min(default_width, max_side), std::min(default_initial_height, max_side), max_side);
}

Result<AtlasAllocation> GlyphAtlas::insert(int w, int h, std::span<const std::uint8_t> rgb) {
    if (w <= 0 || h <= 0 || rgb.size() != static_cast<std::size_t>(w) * h * 3) {
        return make_error(ErrorCode::invalid_argument, "atlas entry has an invalid size");
    }
    if (w + entry_gap > max_side_ || h + entry_gap > max_side_) {
        return make_error(ErrorCode::glyph_too_large,
                          "glyph bitmap of " + size_text(w, h) + " texels does not fit the largest atlas page of " +
                              size_text(max_side_, max_side_) + " texels (with its 1-texel gap)");
    }
    auto placed = allocator_.allocate(w, h);
    while (!placed) {
        if (!grow_for(w)) {
            return make_error(ErrorCode::atlas_full,
                              "glyph atlas is full: no room for a " + size_text(w, h) + " glyph in " +
                                  size_text(width_, height_) + " texels holding " + std::to_string(entry_count()) +
                                  " glyphs, and it cannot grow (largest side " + std::to_string(max_side_) + ")");
        }
        placed = allocator_.allocate(w, h);
    }
    const AtlasRect& r = placed->rect;
    for (int row = 0; row < h; ++row) {
        std::memcpy(&pixels_[(static_cast<std::size_t>(r.y + row) * width_ + r.x) * 3],
                    &rgb[static_cast<std::size_t>(row) * w * 3], static_cast<std::size_t>(w) * 3);
    }
    mark_dirty(r);
    return *placed;
}

bool GlyphAtlas::remove(AtlasAllocId id) { return allocator_.deallocate(id); }

// Height doubles (rows append, nothing moves); width doubles only when no
// column could ever be wide enough for the entry, because a wider page
// re-lays every row of the image.
bool GlyphAtlas::grow_for(int w) {
    int new_width = width_, new_height = height_;
    if (!allocator_.has_column_for(w)) {
        if (width_ >= max_side_) return false;
        new_width = std::min(width_ * 2, max_side_);
    } else if (height_ < max_side_) {
        new_height = std::min(height_ * 2, max_side_);
    } else {
        return false;
    }
    if (new_width != width_) {
        std::vector<std::uint8_t> wider(static_cast<std::size_t>(new_width) * new_height * 3, 0);
        for (int row = 0; row < height_; ++row) {
            std::memcpy(&wider[static_cast<std::size_t>(row) * new_width * 3],
                        &pixels_[static_cast<std::size_t>(row) * width_ * 3], static_cast<std::size_t>(width_) * 3);
        }
        pixels_.swap(wider);
    } else {
        pixels_.resize(static_cast<std::size_t>(new_width) * new_height * 3, 0);
    }
    width_ = new_width;
    height_ = new_height;
    allocator_.grow(width_, height_);
    resized_ = true;
    dirty_.clear();
    return true;
}

void GlyphAtlas::set_max_dirty_rects(int count) {
    max_dirty_rects_ = static_cast<std::size_t>(std::clamp(count, 1, 256));
    dirty_.reserve(max_dirty_rects_);
    taken_.reserve(max_dirty_rects_);
    while (dirty_.size() > max_dirty_rects_) {
        dirty_[dirty_.size() - 2] = bounding_box(dirty_[dirty_.size() - 2], dirty_.back());
        dirty_.pop_back();
    }
}

// Joins the new rectangle to the one whose bounding box grows least, when
// that costs few extra texels (the next entry on the same shelf) or when the
// list is full; otherwise it starts a rectangle of its own.
void GlyphAtlas::mark_dirty(AtlasRect rect) {
    if (resized_) return;  // everything goes up anyway
    std::size_t best = dirty_.size();
    std::uint64_t best_extra = UINT64_MAX;
    for (std::size_t i = 0; i < dirty_.size(); ++i) {
        const std::uint64_t joined = area(bounding_box(dirty_[i], rect));
        const std::uint64_t separate = area(dirty_[i]) + area(rect);
        const std::uint64_t extra = joined > separate ? joined - separate : 0;
        if (extra < best_extra) {
            best = i;
            best_extra = extra;
        }
    }
    const bool cheap = best < dirty_.size() && best_extra * 4 <= area(dirty_[best]) + area(rect);
    if (cheap || dirty_.size() >= max_dirty_rects_) {
        dirty_[best] = bounding_box(dirty_[best], rect);
    } else {
        dirty_.push_back(rect);
    }
}

std::optional<GlyphAtlas::Dirty> GlyphAtlas::take_dirty() {
    const AtlasRect whole{0, 0, static_cast<std::uint16_t>(width_), static_cast<std::uint16_t>(height_)};
    if (resized_) {
        resized_ = false;
        dirty_.clear();
        taken_.assign(1, whole);
        return Dirty{whole, true, taken_};
    }
    if (dirty_.empty()) return std::nullopt;
    taken_.swap(dirty_);
    dirty_.clear();
    AtlasRect box = taken_.front();
    for (const AtlasRect& r : taken_) box = bounding_box(box, r);
    return Dirty{box, false, taken_};
}

double GlyphAtlas::occupancy() const {
    return static_cast<double>(allocator_.allocated_texels()) / (static_cast<double>(width_) * height_);
}

std::vector<std::uint8_t> GlyphAtlas::copy_rect(AtlasRect rect) const {
    const std::size_t row = static_cast<std::size_t>(rect.width) * 3;
    std::vector<std::uint8_t> rgb(row * static_cast<std::size_t>(rect.height));
    for (int y = 0; y < rect.height; ++y) {
        const std::size_t at = (static_cast<std::size_t>(rect.y + y) * width_ + rect.x) * 3;
        std::memcpy(rgb.data() + row * y, pixels_.data() + at, row);
    }
    return rgb;
}

}  // namespace lucid

// The glyph atlas: one RGB8 image holding every rasterized glyph, with a
// shelf allocator and a dirty rectangle so that only what changed is
// uploaded. (A simple allocator: packing and eviction are issue #3's.)
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "text/error.hpp"

namespace lucid {

struct AtlasRect {
    std::uint16_t x = 0, y = 0, width = 0, height = 0;
};

class GlyphAtlas {
public:
    // Starts at width x initial_height texels and doubles its height on
    // demand up to max_height (the renderer passes GL_MAX_TEXTURE_SIZE).
    explicit GlyphAtlas(int width = 1024, int initial_height = 256, int max_height = 4096);

    // Copies a width x height RGB bitmap in. Entries are separated by a
    // one-texel gap so that no filter or fetch can reach a neighbour.
    Result<AtlasRect> insert(int width, int height, std::span<const std::uint8_t> rgb);

    int width() const { return width_; }
    int height() const { return height_; }
    std::span<const std::uint8_t> pixels() const { return pixels_; }  // RGB, row-major

    // The region changed since the last call (nullopt: nothing changed).
    // `resized` is true when the image grew: it must be re-created, whole.
    struct Dirty {
        AtlasRect rect;
        bool resized = false;
    };
    std::optional<Dirty> take_dirty();

    double occupancy() const;  // texels used by entries / texels of the image
    std::size_t entry_count() const { return entries_; }

private:
    struct Shelf {
        int y, height, used_width;
    };
    bool grow();
    void mark_dirty(int x, int y, int w, int h);

    int width_, height_, max_height_;
    std::vector<std::uint8_t> pixels_;
    std::vector<Shelf> shelves_;
    int next_shelf_y_ = 0;
    std::size_t entries_ = 0;
    std::uint64_t used_texels_ = 0;
    bool dirty_ = false, resized_ = true;
    int dirty_x0_ = 0, dirty_y0_ = 0, dirty_x1_ = 0, dirty_y1_ = 0;
};

}  // namespace lucid

// The glyph atlas: one RGB8 image holding rasterized glyphs, packed by an
// AtlasAllocator with a one-texel gap between entries. It grows in place
// (entries never move), frees entries for the cache's eviction, and keeps a
// short list of dirty rectangles so that only what changed is uploaded.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <lucid/text/atlas_allocator.hpp>
#include <lucid/text/error.hpp>

namespace lucid {

class LUCID_API GlyphAtlas {
public:
    // Starts at width x initial_height texels. When full, the height doubles
    // up to max_side (at most GL_MAX_TEXTURE_SIZE, which the renderer checks); the width
    // doubles, up to max_side too, only for an entry wider than any column
    // can become (a glyph of several hundred pixels).
    explicit GlyphAtlas(int width = default_width, int initial_height = default_initial_height,
                        int max_side = default_max_side);
    // The default start, cut down to a max_side below it: an atlas that
    // never grows past max_side x max_side texels.
    static GlyphAtlas bounded(int max_side);

    static constexpr int default_width = 1024, default_initial_height = 256;
    // The largest side of an atlas made without one: 4096 texels, 48 MiB of
    // RGB, which holds tens of thousands of UI glyphs before any eviction.
    static constexpr int default_max_side = 4096;

    // Copies a width x height RGB bitmap in, growing the page if needed.
    // Errors: invalid_argument, glyph_too_large (wider or taller than
    // max_side can ever hold), atlas_full (no room at the maximum size).
    Result<AtlasAllocation> insert(int width, int height, std::span<const std::uint8_t> rgb);
    // Frees an entry's texels for later inserts (their pixels stay: every
    // fetch is bounded to its own entry). false for a handle not live.
    bool remove(AtlasAllocId id);

    int width() const { return width_; }
    int height() const { return height_; }
    int max_side() const { return max_side_; }
    std::span<const std::uint8_t> pixels() const { return pixels_; }  // RGB, row-major
    // A copy of the texels of `rect` (inside the image), rows packed.
    std::vector<std::uint8_t> copy_rect(AtlasRect rect) const;

    // What changed since the last call (nullopt: nothing). `rects` cover
    // every changed texel, at most max_dirty_rects of them (they may
    // overlap); `rect` is their bounding box. `resized`: the image grew, so
    // re-create the texture and upload it whole (rects is then that one
    // rectangle). The span stays valid until the next take_dirty().
    struct Dirty {
        AtlasRect rect;
        bool resized = false;
        std::span<const AtlasRect> rects;
    };
    std::optional<Dirty> take_dirty();
    // Dirty rectangles kept before neighbours merge (1: a single union).
    void set_max_dirty_rects(int count);

    double occupancy() const;  // texels of entries / texels of the image
    std::size_t entry_count() const { return allocator_.allocation_count(); }

private:
    bool grow_for(int width);
    void mark_dirty(AtlasRect rect);

    int width_, height_, max_side_;
    std::vector<std::uint8_t> pixels_;
    AtlasAllocator allocator_;
    std::vector<AtlasRect> dirty_, taken_;  // taken_ backs the span take_dirty() returns
    std::size_t max_dirty_rects_;
    bool resized_ = true;
};

}  // namespace lucid

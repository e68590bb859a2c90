// The image atlas: RGBA8 (straight alpha, sRGB) icons and images, packed
// into one texture that is bound beside the glyph atlas for the single draw
// call. Shaders premultiply after sampling.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <lucid/text/atlas_allocator.hpp>
#include <lucid/text/glyph_atlas.hpp>

namespace lucid {

struct ImageEntry {
    AtlasRect rect;
    AtlasAllocId id{};  // for ImageAtlas::remove
};

class LUCID_API ImageAtlas {
public:
    explicit ImageAtlas(int width = 512, int height = 512, int max_side = 4096);

    // Copies a width x height straight-alpha RGBA8 image in.
    Result<ImageEntry> insert(int width, int height, std::span<const std::uint8_t> rgba);
    // Frees an entry's space for later inserts (its texels stay until they
    // are overwritten; nothing should draw the entry any more). false, and
    // nothing changes, for an entry that is not live in this atlas (freed
    // already, or never inserted). The atlas never shrinks.
    bool remove(const ImageEntry& entry);
    std::size_t entry_count() const { return allocator_.allocation_count(); }

    int width() const { return width_; }
    int height() const { return height_; }
    std::span<const std::uint8_t> pixels() const { return pixels_; }  // RGBA, row-major

    // As GlyphAtlas::take_dirty: the region to upload, or nullopt.
    std::optional<GlyphAtlas::Dirty> take_dirty();

private:
    int width_, height_, max_side_;
    std::vector<std::uint8_t> pixels_;
    AtlasAllocator allocator_;
    bool resized_ = true;
    std::optional<AtlasRect> dirty_;
};

}  // namespace lucid

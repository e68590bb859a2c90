// Rectangle allocation for atlases, with deallocation. Three levels, each a
// list of intervals that splits on allocation and merges when freed:
//   columns  across the page (256 texels, or as wide as a wider item),
//   shelves  down each column, of quantized heights,
//   slots    along each shelf, one per allocation.
// A freed slot merges with free neighbours; a shelf with no allocation left
// merges with the empty shelves above and below (its rows can be re-cut at
// another height); a column with none left merges with free neighbouring
// columns. The area grows (taller or wider) without moving anything. No
// pixels here: the atlases own those.
//
// Why shelves, and why columns: glyph heights cluster (a font size gives a
// few), so one height class per shelf wastes little above each entry, and a
// freed slot is an interval, trivial to merge; a skyline only tracks the
// outline above what it placed, so freed space below needs a second
// structure before it can be reused. Columns keep shelves short: a rarely
// used height class wastes at most the rest of a 256-texel shelf, not of a
// page-wide one. A 1024x1024 page filled with a shuffled mix (5 fonts x 18
// sizes from 8 to 48 px x Latin, Greek, Cyrillic; bench_glyph_cache) holds
// 85.6 % entry texels when the first entry fails (the 1-texel gaps take
// another 9 %); page-wide shelves: 79.2 %. More figures in the .cpp.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace lucid {

struct AtlasRect {
    std::uint16_t x = 0, y = 0, width = 0, height = 0;
};

// A handle to one allocation. The generation makes a handle that was freed
// (and its slot reused) fail instead of freeing someone else's rectangle.
struct AtlasAllocId {
    std::uint32_t index = UINT32_MAX;
    std::uint32_t generation = 0;
    bool operator==(const AtlasAllocId&) const = default;
};

struct AtlasAllocation {
    AtlasAllocId id;
    AtlasRect rect;  // the size asked for; the gap lies right of it and below
};

class LUCID_API AtlasAllocator {
public:
    static constexpr int default_column_width = 256;

    // `gap` texels are kept free right of and below every allocation, so no
    // two allocations ever touch.
    AtlasAllocator(int width, int height, int gap = 1, int column_width = default_column_width);

    // nullopt when no free space holds width x height plus the gap (the
    // caller grows the area, evicts, or reports the atlas full).
    std::optional<AtlasAllocation> allocate(int width, int height);
    // false (and nothing changes) for a handle that is not live.
    bool deallocate(AtlasAllocId id);
    // Enlarges the area to at least width x height; allocations stay put.
    void grow(int width, int height);
    // Whether some column is, or could become, wide enough for `width` texels
    // (plus the gap); when not, only a wider area helps.
    bool has_column_for(int width) const;

    int width() const { return width_; }
    int height() const { return height_; }
    int gap() const { return gap_; }
    std::size_t allocation_count() const { return allocations_; }
    std::uint64_t allocated_texels() const { return allocated_texels_; }  // without the gap
    std::size_t shelf_count() const;   // shelves holding at least one allocation
    std::size_t column_count() const;  // columns holding at least one allocation

    // Height of a new shelf for an item `height` texels tall (gap included).
    static int shelf_height_for(int height);

private:
    static constexpr std::uint32_t none = UINT32_MAX;
    struct Slot {                       // an interval of one shelf
        int x = 0, width = 0;           // texels, gap included
        AtlasRect rect;                 // when allocated: what was asked for
        std::uint32_t shelf = none, prev = none, next = none;  // left, right neighbours
        std::uint32_t generation = 0;
        bool allocated = false;
    };
    struct Shelf {                      // an interval of one column
        int y = 0, height = 0;
        std::uint32_t column = none, above = none, below = none;
        std::uint32_t first_slot = none, last_slot = none;
        int allocations = 0;            // 0: one free slot spans the column
        int widest_free = 0;            // widest free slot, to skip full shelves
    };
    struct Column {                     // an interval of the page's width
        int x = 0, width = 0;
        std::uint32_t left = none, right = none;
        std::uint32_t top = none, bottom = none;
        int allocations = 0;            // 0: one empty shelf spans the height
    };

    std::uint32_t choose_shelf(int padded_width, int padded_height) const;
    std::uint32_t new_slot(std::uint32_t shelf, int x, int width);
    std::uint32_t new_shelf(std::uint32_t column, int y, int height);
    std::uint32_t new_column(int x, int width);
    void release_shelf(std::uint32_t shelf);
    void set_column_width(std::uint32_t column, int width);
    void split_free_column(std::uint32_t column, int width);
    void split_empty_shelf(std::uint32_t shelf, int height);
    void merge_empty_shelf(std::uint32_t shelf);
    void merge_free_column(std::uint32_t column);
    void refresh_widest_free(Shelf& shelf) const;

    int width_, height_, gap_, column_width_;
    std::vector<Slot> slots_;
    std::vector<Shelf> shelves_;
    std::vector<Column> columns_;
    std::vector<std::uint32_t> free_slots_, free_shelves_, free_columns_;  // pool entries to reuse
    std::uint32_t leftmost_ = none, rightmost_ = none;
    std::size_t allocations_ = 0;
    std::uint64_t allocated_texels_ = 0;
};

}  // namespace lucid

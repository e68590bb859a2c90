#include <lucid/text/atlas_allocator.hpp>

#include <algorithm>

namespace lucid {

namespace {

// An index into `pool`, reusing a released one first.
template <typename T>
std::uint32_t take(std::vector<T>& pool, std::vector<std::uint32_t>& released) {
    if (!released.empty()) {
        const std::uint32_t i = released.back();
        released.pop_back();
        return i;
    }
    pool.emplace_back();
    return static_cast<std::uint32_t>(pool.size() - 1);
}

}  // namespace

// Heights up to 15 are exact; above, a step of 1/8 of the power of two at
// or below the height (16-31: 2, 32-63: 4, 64-127: 8, ...), so an entry of
// the shelf's class leaves under 1/8 of it empty above. First-failure
// occupancy of the 1024x1024 mix (5 shuffles) per quantization, 256-texel
// columns:
//   exact 75.8-86.1 %, multiples of 2: 83.7-85.0 %, of 4: 81.4-82.2 %,
//   1/4 octave: 81.9-82.6 %, 1/8: 85.3-86.2 %, 1/16: 85.6-86.8 % (but
//   more shelves to search);
// and per column width, 1/8 octave: page-wide 79.2 %, 512: 83.8 %, 256:
// 85.6 %, 128: 84.9 % (one shuffle). Exact heights on page-wide shelves, the
// first version: 26.9 %.
int AtlasAllocator::shelf_height_for(int height) {
    int octave = 1;
    while (octave * 2 <= height) octave *= 2;
    const int step = std::max(1, octave / 8);
    return (height + step - 1) / step * step;
}

AtlasAllocator::AtlasAllocator(int width, int height, int gap, int column_width)
    : width_(std::max(width, 1)), height_(std::max(height, 1)), gap_(std::max(gap, 0)),
      column_width_(std::max(column_width, 1)) {
    leftmost_ = rightmost_ = new_column(0, width_);
}

std::size_t AtlasAllocator::shelf_count() const {
    std::size_t n = 0;
    for (std::uint32_t c = leftmost_; c != none; c = columns_[c].right)
        for (std::uint32_t s = columns_[c].top; s != none; s = shelves_[s].below) n += shelves_[s].allocations > 0;
    return n;
}

std::size_t AtlasAllocator::column_count() const {
    std::size_t n = 0;
    for (std::uint32_t c = leftmost_; c != none; c = columns_[c].right) n += columns_[c].allocations > 0;
    return n;
}

bool AtlasAllocator::has_column_for(int width) const {
    for (std::uint32_t c = leftmost_; c != none; c = columns_[c].right) {
        if (columns_[c].width >= width + gap_) return true;
    }
    return false;
}

std::uint32_t AtlasAllocator::new_slot(std::uint32_t shelf, int x, int width) {
    const std::uint32_t index = take(slots_, free_slots_);
    Slot& s = slots_[index];
    const std::uint32_t generation = s.generation;  // survives reuse: old handles stay dead
    s = Slot{};
    s.generation = generation;
    s.shelf = shelf;
    s.x = x;
    s.width = width;
    return index;
}

std::uint32_t AtlasAllocator::new_shelf(std::uint32_t column, int y, int height) {
    const std::uint32_t index = take(shelves_, free_shelves_);
    const std::uint32_t slot = new_slot(index, columns_[column].x, columns_[column].width);
    Shelf& s = shelves_[index];
    s = Shelf{};
    s.y = y;
    s.height = height;
    s.column = column;
    s.first_slot = s.last_slot = slot;
    s.widest_free = columns_[column].width;
    return index;
}

std::uint32_t AtlasAllocator::new_column(int x, int width) {
    const std::uint32_t index = take(columns_, free_columns_);
    columns_[index] = Column{};
    columns_[index].x = x;
    columns_[index].width = width;
    const std::uint32_t shelf = new_shelf(index, 0, height_);
    columns_[index].top = columns_[index].bottom = shelf;
    return index;
}

void AtlasAllocator::release_shelf(std::uint32_t shelf) {
    for (std::uint32_t i = shelves_[shelf].first_slot; i != none; i = slots_[i].next) {
        slots_[i].shelf = none;
        free_slots_.push_back(i);
    }
    free_shelves_.push_back(shelf);
}

void AtlasAllocator::refresh_widest_free(Shelf& shelf) const {
    shelf.widest_free = 0;
    for (std::uint32_t i = shelf.first_slot; i != none; i = slots_[i].next) {
        if (!slots_[i].allocated) shelf.widest_free = std::max(shelf.widest_free, slots_[i].width);
    }
}

// Only for a free column: its one shelf has one slot, as wide as the column.
void AtlasAllocator::set_column_width(std::uint32_t column, int width) {
    columns_[column].width = width;
    Shelf& s = shelves_[columns_[column].top];
    slots_[s.first_slot].width = width;
    s.widest_free = width;
}

// Candidates, best first: a shelf of the item's height class with room; an
// empty shelf in a column already in use; a free column (the narrowest, to
// keep wide ones for wide items); an empty shelf shorter than the class but
// tall enough; a taller shelf with room.
std::uint32_t AtlasAllocator::choose_shelf(int padded_width, int padded_height) const {
    const int wanted = shelf_height_for(padded_height);
    std::uint32_t empty = none, free_column = none, short_empty = none, taller = none;
    for (std::uint32_t c = leftmost_; c != none; c = columns_[c].right) {
        const Column& col = columns_[c];
        if (col.width < padded_width) continue;
        if (col.allocations == 0) {
            if (free_column == none || col.width < columns_[shelves_[free_column].column].width) free_column = col.top;
            continue;
        }
        for (std::uint32_t i = col.top; i != none; i = shelves_[i].below) {
            const Shelf& s = shelves_[i];
            if (s.height < padded_height || s.widest_free < padded_width) continue;
            if (s.allocations > 0) {
                if (s.height == wanted) return i;
                if (taller == none || s.height < shelves_[taller].height) taller = i;
            } else if (s.height >= wanted) {
                if (empty == none || s.height < shelves_[empty].height) empty = i;
            } else if (short_empty == none || s.height > shelves_[short_empty].height) {
                short_empty = i;
            }
        }
    }
    if (empty != none) return empty;
    if (free_column != none) return free_column;
    if (short_empty != none) return short_empty;
    return taller;
}

void AtlasAllocator::split_free_column(std::uint32_t column, int width) {
    if (columns_[column].width <= width) return;
    const std::uint32_t rest = new_column(columns_[column].x + width, columns_[column].width - width);
    Column& c = columns_[column];
    columns_[rest].left = column;
    columns_[rest].right = c.right;
    if (c.right != none) columns_[c.right].left = rest;
    else rightmost_ = rest;
    c.right = rest;
    set_column_width(column, width);
}

void AtlasAllocator::split_empty_shelf(std::uint32_t shelf, int height) {
    if (shelves_[shelf].height <= height) return;
    const std::uint32_t column = shelves_[shelf].column;
    const std::uint32_t rest = new_shelf(column, shelves_[shelf].y + height, shelves_[shelf].height - height);
    Shelf& s = shelves_[shelf];
    shelves_[rest].above = shelf;
    shelves_[rest].below = s.below;
    if (s.below != none) shelves_[s.below].above = rest;
    else columns_[column].bottom = rest;
    s.below = rest;
    s.height = height;
}

std::optional<AtlasAllocation> AtlasAllocator::allocate(int width, int height) {
    if (width <= 0 || height <= 0) return std::nullopt;
    const int padded_width = width + gap_, padded_height = height + gap_;
    if (padded_width > width_ || padded_height > height_) return std::nullopt;
    const std::uint32_t shelf = choose_shelf(padded_width, padded_height);
    if (shelf == none) return std::nullopt;
    const std::uint32_t column = shelves_[shelf].column;
    if (columns_[column].allocations == 0) {
        // A column of the usual width (or the item's), or all that is left
        // when the rest would be narrower than a column.
        const int wanted = std::max(column_width_, padded_width);
        split_free_column(column, columns_[column].width - wanted < column_width_ ? columns_[column].width : wanted);
    }
    if (shelves_[shelf].allocations == 0) {
        split_empty_shelf(shelf, std::min(shelf_height_for(padded_height), shelves_[shelf].height));
    }
    // Best fit within the shelf: the narrowest free slot that holds it.
    std::uint32_t best = none;
    for (std::uint32_t i = shelves_[shelf].first_slot; i != none; i = slots_[i].next) {
        const Slot& s = slots_[i];
        if (!s.allocated && s.width >= padded_width && (best == none || s.width < slots_[best].width)) best = i;
    }
    if (slots_[best].width > padded_width) {
        const std::uint32_t rest = new_slot(shelf, slots_[best].x + padded_width, slots_[best].width - padded_width);
        slots_[rest].prev = best;
        slots_[rest].next = slots_[best].next;
        if (slots_[best].next != none) slots_[slots_[best].next].prev = rest;
        else shelves_[shelf].last_slot = rest;
        slots_[best].next = rest;
    }
    Slot& s = slots_[best];
    Shelf& sh = shelves_[shelf];
    s.width = padded_width;
    s.allocated = true;
    s.rect = {static_cast<std::uint16_t>(s.x), static_cast<std::uint16_t>(sh.y), static_cast<std::uint16_t>(width),
              static_cast<std::uint16_t>(height)};
    ++sh.allocations;
    refresh_widest_free(sh);
    ++columns_[column].allocations;
    ++allocations_;
    allocated_texels_ += static_cast<std::uint64_t>(width) * height;
    return AtlasAllocation{{best, s.generation}, s.rect};
}

bool AtlasAllocator::deallocate(AtlasAllocId id) {
    if (id.index >= slots_.size()) return false;
    Slot& freed = slots_[id.index];
    if (!freed.allocated || freed.generation != id.generation) return false;
    freed.allocated = false;
    ++freed.generation;  // the handle is dead even if this slot is allocated again
    --allocations_;
    allocated_texels_ -= static_cast<std::uint64_t>(freed.rect.width) * freed.rect.height;
    const std::uint32_t shelf = freed.shelf;
    const std::uint32_t column = shelves_[shelf].column;
    // Join free neighbours: the left one absorbs the right one.
    auto absorb = [&](std::uint32_t left, std::uint32_t right) {
        slots_[left].width += slots_[right].width;
        slots_[left].next = slots_[right].next;
        if (slots_[right].next != none) slots_[slots_[right].next].prev = left;
        else shelves_[shelf].last_slot = left;
        slots_[right].shelf = none;
        free_slots_.push_back(right);
    };
    const std::uint32_t slot = id.index;
    if (const std::uint32_t next = slots_[slot].next; next != none && !slots_[next].allocated) absorb(slot, next);
    if (const std::uint32_t prev = slots_[slot].prev; prev != none && !slots_[prev].allocated) absorb(prev, slot);
    --shelves_[shelf].allocations;
    refresh_widest_free(shelves_[shelf]);
    if (shelves_[shelf].allocations == 0) merge_empty_shelf(shelf);
    if (--columns_[column].allocations == 0) merge_free_column(column);
    return true;
}

void AtlasAllocator::merge_empty_shelf(std::uint32_t shelf) {
    // The upper shelf absorbs the lower one; both are one free slot.
    auto absorb = [&](std::uint32_t upper, std::uint32_t lower) {
        shelves_[upper].height += shelves_[lower].height;
        shelves_[upper].below = shelves_[lower].below;
        if (shelves_[lower].below != none) shelves_[shelves_[lower].below].above = upper;
        else columns_[shelves_[upper].column].bottom = upper;
        release_shelf(lower);
    };
    if (const std::uint32_t below = shelves_[shelf].below; below != none && shelves_[below].allocations == 0) {
        absorb(shelf, below);
    }
    if (const std::uint32_t above = shelves_[shelf].above; above != none && shelves_[above].allocations == 0) {
        absorb(above, shelf);
    }
}

void AtlasAllocator::merge_free_column(std::uint32_t column) {
    // The left column absorbs the right one; both are one empty shelf.
    auto absorb = [&](std::uint32_t left, std::uint32_t right) {
        const int width = columns_[left].width + columns_[right].width;
        columns_[left].right = columns_[right].right;
        if (columns_[right].right != none) columns_[columns_[right].right].left = left;
        else rightmost_ = left;
        release_shelf(columns_[right].top);
        free_columns_.push_back(right);
        set_column_width(left, width);
    };
    if (const std::uint32_t right = columns_[column].right; right != none && columns_[right].allocations == 0) {
        absorb(column, right);
    }
    if (const std::uint32_t left = columns_[column].left; left != none && columns_[left].allocations == 0) {
        absorb(left, column);
    }
}

void AtlasAllocator::grow(int width, int height) {
    if (height > height_) {
        for (std::uint32_t c = leftmost_; c != none; c = columns_[c].right) {
            const std::uint32_t bottom = columns_[c].bottom;
            if (shelves_[bottom].allocations == 0) {
                shelves_[bottom].height += height - height_;
            } else {
                const std::uint32_t tail = new_shelf(c, height_, height - height_);
                shelves_[tail].above = bottom;
                shelves_[bottom].below = tail;
                columns_[c].bottom = tail;
            }
        }
        height_ = height;
    }
    if (width > width_) {
        if (columns_[rightmost_].allocations == 0) {
            set_column_width(rightmost_, columns_[rightmost_].width + width - width_);
        } else {
            const std::uint32_t tail = new_column(width_, width - width_);
            columns_[tail].left = rightmost_;
            columns_[rightmost_].right = tail;
            rightmost_ = tail;
        }
        width_ = width;
    }
}

}  // namespace lucid

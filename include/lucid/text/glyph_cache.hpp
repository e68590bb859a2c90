// The glyph cache: (font, size, glyph, raster settings (axis included), shift variant, halo) -> atlas
// entry and placement box. A hit is a table lookup by glyph id (a hash lookup
// for raster offsets other than 0) and allocates nothing. When the
// atlas is at its maximum size, glyphs are evicted by the EvictionPolicy,
// but never one used in the current frame (see begin_frame()). The raster
// work of new glyphs is budgeted per frame, so that no font, however hostile,
// makes a frame take seconds (see set_raster_budget()).
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <lucid/text/glyph_atlas.hpp>
#include <lucid/text/glyph_halo.hpp>
#include <lucid/text/glyph_raster.hpp>

namespace lucid {

// Sizes are quantized to 1/64 px for the key (as FreeType's 26.6), so
// sizes closer than that share one entry; the glyph is rasterized at the
// quantized size. Flatness is quantized to 1/1024 px, clamped to [0, 10].
inline constexpr int glyph_size_steps_per_px = 64;
// Every variant offset, index / count or index / (3 count) px with count <= 4,
// the pixel grids up to 12 and the exact phases, is a whole number of these:
// variants at one offset share an entry.
inline constexpr int shift_offset_units_per_px = exact_phases_per_px;

struct LUCID_API CachedGlyph {
    AtlasRect rect;   // where the RGB bitmap lives; width 0 for empty glyphs
    int left = 0;     // bitmap box relative to the glyph origin (see GlyphBitmap)
    int top = 0;
    bool deferred = false;  // empty for now: this frame's raster budget is spent (see set_raster_budget)
    bool empty() const { return rect.width == 0; }
};

struct GlyphCacheStats {
    std::uint64_t hits = 0, misses = 0;
    std::uint64_t evictions = 0;  // entries dropped to make room: their atlas rects are reused
    std::uint64_t flushes = 0;    // EvictionPolicy::flush_stale: times the atlas was emptied of stale glyphs
    std::uint64_t rasterizations = 0;     // glyphs rasterized (misses not answered by a remembered failure)
    std::uint64_t remembered_failures = 0;  // misses answered atlas_full again without rasterizing
    std::uint64_t deferred = 0;           // lookups left to a later frame by the raster budget (not misses)
    std::uint64_t raster_work = 0;        // raster work of the glyphs rasterized and halos made (lucid/text/glyph_raster.hpp)
    std::uint64_t halos = 0;              // halo entries made (lucid/text/glyph_halo.hpp)
};

// Raster work (lucid/text/glyph_raster.hpp) the new glyphs of one frame may
// cost: about 0.15 s at the 10 ns a sample measured for large glyphs. A
// real UI's first frame stays below it (3,000 distinct CJK glyphs at
// 16 px are about 9.4 million), while a hostile font whose every glyph is a
// 16 em square (1.8 million each at 48 px, 50 ms) stalls no frame by more.
inline constexpr std::uint64_t default_raster_budget = 16'000'000;

// What a full atlas gives up. Measured on a scrolling workload in
// docs/PERFORMANCE.md ("Atlas page size and eviction policy").
enum class EvictionPolicy : std::uint8_t {
    lru,          // the least recently used glyphs, one by one, until the new one fits (the default)
    flush_stale,  // every glyph not used this frame at once, as simple renderers flush a full atlas
};
inline constexpr EvictionPolicy default_eviction_policy = EvictionPolicy::lru;
inline constexpr std::uint64_t no_raster_budget = UINT64_MAX;

class LUCID_API GlyphCache {
public:
    explicit GlyphCache(GlyphAtlas& atlas, EvictionPolicy eviction = default_eviction_policy)
        : atlas_(atlas), eviction_(eviction) {}
    GlyphCache(const GlyphCache&) = delete;
    GlyphCache& operator=(const GlyphCache&) = delete;

    // Starts a frame. Glyphs looked up since the previous call become
    // evictable; glyphs looked up from now on are not evicted before the
    // next call, so every rect handed out this frame stays valid. Without
    // any call nothing is ever evicted (a full atlas is then atlas_full).
    // A DrawList kept from an earlier frame must look its glyphs up again
    // (or be rebuilt when stats().evictions changed) before it is drawn.
    void begin_frame() {
        ++frame_;
        frame_work_ = 0;
    }
    std::uint64_t frame() const { return frame_; }

    // Errors: those of rasterize_glyph and GlyphAtlas::insert; atlas_full
    // only once every glyph unused this frame has been evicted;
    // invalid_argument for a variant outside its count or a count outside
    // 1..max_shift_variants. A glyph that failed with atlas_full fails again
    // at once, without being rasterized, until the atlas can have changed
    // (the next begin_frame(), an eviction, or an entry count that differs):
    // a text repeating it, or a UI redrawn without new frames, does not
    // rasterize it again and again. Variants at the same offset share an entry
    // (index 1 of 2 is index 2 of 4, at either spacing).
    // A glyph whose bitmap no atlas page can hold is not an error: its entry
    // is the missing-glyph box (lucid/text/missing_glyph_box.hpp), or empty
    // when the box does not fit either, and the font warns once
    // (FontWarning::glyph_replaced), so one glyph never fails a whole text.
    // So is a glyph whose raster alone would cost more than the budget.
    // Once begin_frame() has been called, a miss that would take this
    // frame's raster work past the budget is not rasterized: it returns an
    // empty glyph marked `deferred`, is not cached, and counts in
    // stats().deferred; looked up again in a later frame it is drawn (the
    // UI repaints for it: lucid/ui/ui.hpp). The first miss of a frame always
    // fits, so every frame makes progress.
    //
    // With a halo (shape other than none), the entry is that glyph's halo
    // (make_glyph_halo of its bitmap, at the radius quantized to
    // 1/glyph_halo_steps_per_px px), and the glyph's own entry is looked up
    // or made first; its cost counts against the raster budget as
    // glyph_halo_work. A halo whose work alone exceeds the budget, or that
    // no atlas page can hold, is empty (the glyph is drawn without it) and
    // the font warns once (FontWarning::glyph_replaced). Errors as above,
    // and invalid_argument for a radius outside (0, max_glyph_halo_px].
    Result<CachedGlyph> get_or_insert(const Font& font, GlyphId glyph, double size_px,
                                      const RasterSettings& settings = {}, ShiftVariant variant = {},
                                      const GlyphHalo& halo = {});

    // Raster work per frame (default_raster_budget); no_raster_budget turns
    // both the deferral and the per-glyph limit off. Cached glyphs stay.
    void set_raster_budget(std::uint64_t work_per_frame) { raster_budget_ = work_per_frame; }
    std::uint64_t raster_budget() const { return raster_budget_; }
    std::uint64_t frame_work() const { return frame_work_; }  // raster work since begin_frame()

    // Takes effect at the next eviction; cached glyphs stay.
    void set_eviction(EvictionPolicy eviction) { eviction_ = eviction; }
    EvictionPolicy eviction() const { return eviction_; }

    std::size_t size() const { return entries_.size(); }  // cached glyphs, empty ones included
    GlyphAtlas& atlas() { return atlas_; }
    const GlyphCacheStats& stats() const { return stats_; }

private:
    struct Key {
        std::uint32_t font_id;
        std::uint32_t size_steps;
        GlyphId glyph;
        std::uint32_t mode_and_flatness;  // RasterMode in the low 7 bits, 0x80 a vertical axis, flatness in
                                          // 1/1024 px above, the top bit exact_size (size_steps in 1/65536 px)
        std::uint32_t offset_units;       // the variant's raster offset in 1/shift_offset_units_per_px px
        std::uint32_t halo;               // HaloShape above bit 16, radius in 1/glyph_halo_steps_per_px px below
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const;
    };
    // Map values never move, so the LRU list links them directly.
    struct Entry {
        CachedGlyph glyph;
        AtlasAllocId atlas_id;
        Key key;                  // to erase the entry when it is evicted
        std::uint64_t last_frame = 0;
        Entry* newer = nullptr;   // LRU neighbours; only glyphs with atlas texels are linked
        Entry* older = nullptr;
    };

    // The hit path indexes rather than hashes: per face (font, size, raster
    // settings, halo), the entries at raster offset 0 by glyph id. Tables
    // only point into entries_ (an evicted entry leaves its slot first), and
    // a lookup a table cannot answer asks entries_; at most max_face_tables
    // of them, the one used longest ago giving way.
    struct Face {
        std::uint32_t font_id = 0, size_steps = 0, mode_and_flatness = 0, halo = 0;
        bool operator==(const Face&) const = default;
    };
    struct FaceTable {
        Face face;
        std::uint64_t last_frame = 0;
        std::vector<Entry*> by_glyph;
    };
    static constexpr std::size_t max_face_tables = 16;
    static constexpr GlyphId max_table_glyph = 65535;  // 16 tables of 64 Ki pointers at most: 8 MiB
    // The key's slot in its face's table; nullptr when no table serves it
    // (or, unless `make`, none has a slot for it yet).
    Entry** table_slot(const Key& key, bool make);
    // The inputs of the last lookup, checked, and the key fields they made.
    struct FaceInputs {
        std::uint32_t font_id = 0;
        double size_px = 0;
        RasterSettings settings{};
        HaloShape halo_shape = HaloShape::none;
        float halo_radius = 0;
        bool operator==(const FaceInputs&) const = default;
    };
    Status prepare_face(const Font& font, double size_px, const RasterSettings& settings, const GlyphHalo& halo);
    CachedGlyph defer();  // a miss left to a later frame
    // The halo entry of `key` (a miss): made from the glyph's own entry.
    Result<CachedGlyph> insert_halo(const Key& key, const Font& font, GlyphId glyph, double size_px,
                                    const RasterSettings& settings, ShiftVariant variant, const GlyphHalo& halo);
    // Remembers an atlas_full failure of `key` until the atlas can have changed.
    void remember_failure(const Key& key, const Error& error);
    Entry& store(Entry entry);  // a new entry, linked as the newest when it has texels
    Result<AtlasAllocation> insert_evicting(const GlyphBitmap& bitmap);
    // What could have made room since the remembered failures (see get_or_insert).
    struct AtlasEpoch {
        std::uint64_t frame = 0, evictions = 0;
        std::size_t entries = 0;
        bool operator==(const AtlasEpoch&) const = default;
    };
    AtlasEpoch epoch() const { return {frame_, stats_.evictions, atlas_.entry_count()}; }
    // For a glyph no atlas page can hold (`why`): the missing-glyph box, or nothing.
    Status insert_replacement(const Font& font, GlyphId glyph, double size_px, const Error& why, Entry& entry);
    void link_newest(Entry& entry);
    void unlink(Entry& entry);
    void evict_oldest();

    GlyphAtlas& atlas_;
    EvictionPolicy eviction_;
    std::unordered_map<Key, Entry, KeyHash> entries_;
    std::vector<FaceTable> faces_;
    std::size_t last_face_ = 0;  // the table the last lookup used
    FaceInputs last_inputs_;
    bool last_inputs_valid_ = false;
    Face last_face_key_;
    std::unordered_map<Key, Error, KeyHash> failed_;  // atlas_full in failed_epoch_; cleared when it passes
    AtlasEpoch failed_epoch_;
    Entry* newest_ = nullptr;
    Entry* oldest_ = nullptr;
    std::uint64_t frame_ = 0;
    std::uint64_t raster_budget_ = default_raster_budget;
    std::uint64_t frame_work_ = 0;
    GlyphCacheStats stats_;
};

}  // namespace lucid

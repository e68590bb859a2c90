#include <lucid/text/glyph_cache.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <lucid/text/missing_glyph_box.hpp>

#include "text/glyph_raster_plan.hpp"

namespace lucid {

namespace {

std::string size_text(double px) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", px);
    return text;
}

// Pixel-spaced counts valid_pixel_variant_count accepts, as a mask for the
// lookup path; it names the same offset grid as shift_offset_units_per_px.
constexpr unsigned pixel_variant_counts = [] {
    unsigned mask = 0;
    for (int n = 1; n <= max_pixel_shift_variants; ++n)
        if (valid_pixel_variant_count(n) && shift_offset_units_per_px % n == 0) mask |= 1u << n;
    return mask;
}();
static_assert(pixel_variant_counts == (1u << 1 | 1u << 2 | 1u << 3 | 1u << 4 | 1u << 6 | 1u << 9 | 1u << 12));
static_assert(shift_offset_units_per_px % exact_phases_per_px == 0);
static_assert(std::uint64_t{exact_size_steps_per_px} * 1024 < (std::uint64_t{1} << 32));  // max_font_size_px
static_assert([] {  // and every subpixel-spaced count's offsets k/(3n) px
    for (int n = 1; n <= max_shift_variants; ++n)
        if (shift_offset_units_per_px % (3 * n) != 0) return false;
    return true;
}());

// The size key's steps per px: exact sizes (the exact mode) or the shared 1/64 px.
int size_steps_per_px(const RasterSettings& settings) {
    return settings.exact_size ? exact_size_steps_per_px : glyph_size_steps_per_px;
}

// On every lookup, so a mask rather than a division, and the message out of line.
bool valid_variant(ShiftVariant v) {
    if (v.index < 0 || v.index >= v.count || v.count < 1) return false;
    if (v.spacing == ShiftSpacing::subpixel) return v.count <= max_shift_variants;
    if (v.spacing != ShiftSpacing::pixel) return false;
    if (v.count == exact_phases_per_px) return true;
    return v.count <= max_pixel_shift_variants && ((pixel_variant_counts >> v.count) & 1u) != 0;
}

[[gnu::cold, gnu::noinline]] Error no_such_variant(ShiftVariant v) {
    return make_error(ErrorCode::invalid_argument,
                      "shift variant " + std::to_string(v.index) + " of " + std::to_string(v.count) +
                          " does not exist (1 to " + std::to_string(max_shift_variants) +
                          " per subpixel, or 1, 2, 3, 4, 6, 9, 12 or " + std::to_string(exact_phases_per_px) +
                          " per pixel; numbered from 0)");
}

}  // namespace

std::size_t GlyphCache::KeyHash::operator()(const Key& k) const {
    // Field by field, not a loop over an initializer list: GCC built that
    // list with vector stores and read the key's fields with a vector load
    // that waited on get_or_insert's scalar stores (profiled: the hash went
    // from 15 % to 31 % of a cache hit, 37.6 ns to 46.3 ns, on an unrelated
    // change to get_or_insert).
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    const auto mix = [&h](std::uint64_t v) { h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2); };
    mix(k.font_id);
    mix(k.size_steps);
    mix(k.glyph);
    mix(k.mode_and_flatness);
    mix(k.offset_units);
    mix(k.halo);
    return static_cast<std::size_t>(h);
}

void GlyphCache::link_newest(Entry& e) {
    e.newer = nullptr;
    e.older = newest_;
    if (newest_) newest_->newer = &e;
    else oldest_ = &e;
    newest_ = &e;
}

void GlyphCache::unlink(Entry& e) {
    if (e.newer) e.newer->older = e.older;
    else newest_ = e.older;
    if (e.older) e.older->newer = e.newer;
    else oldest_ = e.newer;
    e.newer = e.older = nullptr;
}

Status GlyphCache::prepare_face(const Font& font, double size_px, const RasterSettings& settings,
                                const GlyphHalo& halo) {
    last_inputs_valid_ = false;
    if (auto size_ok = check_font_size(size_px); !size_ok) return size_ok.error();
    const bool has_halo = halo.shape != HaloShape::none;
    if (has_halo && (!(halo.radius > 0.0f && halo.radius <= max_glyph_halo_px) ||
                     (halo.shape != HaloShape::outline && halo.shape != HaloShape::soft))) {
        return make_error(ErrorCode::invalid_argument, "glyph halo radius " + std::to_string(halo.radius) +
                                                           " px is outside (0, " + std::to_string(max_glyph_halo_px) +
                                                           "] (or its shape is unknown)");
    }
    const auto halo_steps = has_halo ? std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(
                                                                      halo.radius * glyph_halo_steps_per_px)))
                                     : 0u;
    const auto flatness = static_cast<std::uint32_t>(std::lround(
        std::fmin(std::fmax(settings.curve_flatness_px, 0.0), 10.0) * 1024.0));
    const bool vertical = settings.axis == RasterAxis::vertical && settings.mode != RasterMode::pixel;
    last_face_key_ = {font.id(), static_cast<std::uint32_t>(std::lround(size_px * size_steps_per_px(settings))),
                      static_cast<std::uint32_t>(settings.mode) | (vertical ? 0x80u : 0u) | (flatness << 8) |
                          (settings.exact_size ? 0x80000000u : 0u),
                      (static_cast<std::uint32_t>(halo.shape) << 16) | halo_steps};
    last_inputs_ = {font.id(), size_px, settings, halo.shape, has_halo ? halo.radius : 0.0f};
    last_inputs_valid_ = true;
    return Ok{};
}

Result<CachedGlyph> GlyphCache::get_or_insert(const Font& font, GlyphId glyph, double size_px,
                                              const RasterSettings& settings, ShiftVariant variant,
                                              const GlyphHalo& halo) {
    // A text asks glyph after glyph with the same font, size and settings:
    // their checks and quantization are done once.
    const bool has_halo = halo.shape != HaloShape::none;
    const FaceInputs inputs{font.id(), size_px, settings, halo.shape, has_halo ? halo.radius : 0.0f};
    if (!last_inputs_valid_ || !(inputs == last_inputs_)) {
        if (auto ok = prepare_face(font, size_px, settings, halo); !ok) return ok.error();
    }
    if (!valid_variant(variant)) return no_such_variant(variant);
    const std::uint32_t halo_steps = last_face_key_.halo & 0xFFFFu;
    const std::uint32_t size_steps = last_face_key_.size_steps;
    std::uint32_t offset_units = 0;
    if (variant.count > 1) {
        const int units_per_step = shift_offset_units_per_px / variant.count /
                                   (variant.spacing == ShiftSpacing::subpixel ? 3 : 1);
        offset_units = static_cast<std::uint32_t>(variant.index * units_per_step);
    }
    const Key key{font.id(), size_steps, glyph, last_face_key_.mode_and_flatness, offset_units, last_face_key_.halo};
    Entry** slot = table_slot(key, true);
    Entry* found = slot ? *slot : nullptr;
    if (!found) {
        if (auto it = entries_.find(key); it != entries_.end()) {
            found = &it->second;
            if (slot) *slot = found;
        }
    }
    if (found) {
        ++stats_.hits;
        Entry& e = *found;
        if (e.last_frame != frame_) {  // first use this frame: becomes the newest
            e.last_frame = frame_;
            if (!e.glyph.empty()) {
                unlink(e);
                link_newest(e);
            }
        }
        return e.glyph;
    }
    // A glyph that failed with atlas_full is answered so again, unread,
    // until the atlas can have changed.
    if (!failed_.empty()) {
        if (failed_epoch_ != epoch()) {
            failed_.clear();
        } else if (auto it = failed_.find(key); it != failed_.end()) {
            ++stats_.misses;
            ++stats_.remembered_failures;
            return it->second;
        }
    }
    // A frame whose budget is spent defers its other misses unread; one
    // with budget left reads the outline to know the cost, and a deferred
    // glyph is charged for that reading, so misses stop being read once
    // the budget is gone. The first miss of a frame is never deferred.
    const bool budgeted = frame_ > 0 && raster_budget_ != no_raster_budget;
    if (budgeted && frame_work_ >= raster_budget_) return defer();
    if (has_halo) {
        const GlyphHalo quantized{halo.shape, static_cast<float>(halo_steps) / glyph_halo_steps_per_px};
        return insert_halo(key, font, glyph, size_px, settings, variant, quantized);
    }
    const double quantized_size = static_cast<double>(size_steps) / size_steps_per_px(settings);
    auto plan = plan_glyph_raster(font, glyph, quantized_size, settings, shift_variant_offset_px(variant));
    if (!plan) return plan.error();
    const std::uint64_t work = plan->work();
    if (budgeted && work <= raster_budget_ && frame_work_ > 0 && work > raster_budget_ - frame_work_) {
        frame_work_ += std::min({work, glyph_raster_overhead_work, raster_budget_ - frame_work_});
        return defer();
    }
    ++stats_.misses;
    Entry entry;
    entry.key = key;
    entry.last_frame = frame_;
    if (raster_budget_ != no_raster_budget && work > raster_budget_) {
        if (auto ok = insert_replacement(font, glyph, quantized_size,
                                         Error{ErrorCode::glyph_too_large, "its raster would cost " + std::to_string(work) +
                                                                               ", more than a frame's budget of " +
                                                                               std::to_string(raster_budget_)},
                                         entry);
            !ok)
            return ok.error();
    } else {
        frame_work_ += work;
        stats_.raster_work += work;
        ++stats_.rasterizations;
        const GlyphBitmap bitmap = plan->rasterize();
        entry.glyph.left = bitmap.left;
        entry.glyph.top = bitmap.top;
        if (!bitmap.empty()) {
            auto placed = insert_evicting(bitmap);
            if (!placed && placed.error().code == ErrorCode::glyph_too_large) {
                if (auto ok = insert_replacement(font, glyph, quantized_size, placed.error(), entry); !ok) return ok.error();
            } else if (!placed) {
                if (placed.error().code == ErrorCode::atlas_full) remember_failure(key, placed.error());
                return placed.error();
            } else {
                entry.glyph.rect = placed->rect;
                entry.atlas_id = placed->id;
            }
        }
    }
    return store(entry).glyph;
}

GlyphCache::Entry** GlyphCache::table_slot(const Key& key, bool make) {
    if (key.offset_units != 0 || key.glyph > max_table_glyph) return nullptr;
    const Face face{key.font_id, key.size_steps, key.mode_and_flatness, key.halo};
    if (last_face_ >= faces_.size() || !(faces_[last_face_].face == face)) {
        const auto it = std::find_if(faces_.begin(), faces_.end(), [&](const FaceTable& t) { return t.face == face; });
        if (it != faces_.end()) {
            last_face_ = static_cast<std::size_t>(it - faces_.begin());
        } else if (!make) {
            return nullptr;
        } else if (faces_.size() < max_face_tables) {
            faces_.push_back({face, frame_, {}});
            last_face_ = faces_.size() - 1;
        } else {
            const auto oldest = std::min_element(faces_.begin(), faces_.end(), [](const FaceTable& a, const FaceTable& b) {
                return a.last_frame < b.last_frame;
            });
            oldest->face = face;
            oldest->by_glyph.clear();  // its entries stay in entries_
            last_face_ = static_cast<std::size_t>(oldest - faces_.begin());
        }
    }
    FaceTable& table = faces_[last_face_];
    if (!make) return key.glyph < table.by_glyph.size() ? &table.by_glyph[key.glyph] : nullptr;
    table.last_frame = frame_;
    if (key.glyph >= table.by_glyph.size()) {
        table.by_glyph.resize(std::size_t{key.glyph} + 1, nullptr);
    }
    return &table.by_glyph[key.glyph];
}

GlyphCache::Entry& GlyphCache::store(Entry entry) {
    Entry& stored = entries_.emplace(entry.key, entry).first->second;
    if (Entry** slot = table_slot(stored.key, true)) *slot = &stored;
    if (!stored.glyph.empty()) link_newest(stored);
    return stored;
}

void GlyphCache::remember_failure(const Key& key, const Error& error) {
    if (failed_.empty()) failed_epoch_ = epoch();
    if (failed_epoch_ == epoch()) failed_.emplace(key, error);
}

Result<CachedGlyph> GlyphCache::insert_halo(const Key& key, const Font& font, GlyphId glyph, double size_px,
                                            const RasterSettings& settings, ShiftVariant variant,
                                            const GlyphHalo& halo) {
    auto base = get_or_insert(font, glyph, size_px, settings, variant);
    if (!base) return base.error();
    if (base->deferred) return *base;  // counted as deferred by the glyph's own lookup
    Entry entry;
    entry.key = key;
    entry.last_frame = frame_;
    if (!base->empty()) {
        const std::uint64_t work = glyph_halo_work(base->rect.width, base->rect.height, halo);
        const bool budgeted = frame_ > 0 && raster_budget_ != no_raster_budget;
        const char* name = halo.shape == HaloShape::soft ? "shadow" : "outline";
        const auto skip = [&](const std::string& why) {
            font.warn_once(FontWarning::glyph_replaced,
                           "'" + font.name() + "': glyph " + std::to_string(glyph) + " at " + size_text(size_px) +
                               " px: its " + name + " " + why + "; it is drawn without it (the font's other such "
                               "glyphs are replaced without another warning)");
        };
        if (raster_budget_ != no_raster_budget && work > raster_budget_) {
            skip("would cost " + std::to_string(work) + ", more than a frame's raster budget of " +
                 std::to_string(raster_budget_));
        } else if (budgeted && frame_work_ > 0 && work > raster_budget_ - std::min(frame_work_, raster_budget_)) {
            return defer();  // the glyph's own entry stays; next frame the halo is the first miss
        } else {
            frame_work_ += work;
            stats_.raster_work += work;
            ++stats_.halos;
            const GlyphBitmap source{base->rect.width, base->rect.height, base->left, base->top,
                                     atlas_.copy_rect(base->rect)};
            const GlyphBitmap made = make_glyph_halo(source, halo);
            auto placed = insert_evicting(made);
            if (!placed && placed.error().code == ErrorCode::glyph_too_large) {
                skip("does not fit an atlas page (" + placed.error().message + ")");
            } else if (!placed) {
                if (placed.error().code == ErrorCode::atlas_full) remember_failure(key, placed.error());
                return placed.error();
            } else {
                entry.glyph.rect = placed->rect;
                entry.glyph.left = made.left;
                entry.glyph.top = made.top;
                entry.atlas_id = placed->id;
            }
        }
    }
    ++stats_.misses;
    return store(entry).glyph;
}

CachedGlyph GlyphCache::defer() {
    ++stats_.deferred;
    CachedGlyph later;
    later.deferred = true;
    return later;
}

// Cached like the glyph itself would be, so the rest of the text is drawn
// and the glyph is not tried again.
Status GlyphCache::insert_replacement(const Font& font, GlyphId glyph, double size_px, const Error& why,
                                      Entry& entry) {
    const GlyphBitmap box = missing_glyph_box(size_px);
    auto placed = insert_evicting(box);
    const bool skipped = !placed && placed.error().code == ErrorCode::glyph_too_large;
    if (!placed && !skipped) return placed.error();
    font.warn_once(FontWarning::glyph_replaced,
                   "'" + font.name() + "': glyph " + std::to_string(glyph) + " at " + size_text(size_px) +
                       " px: " + why.message + "; it is " +
                       (skipped ? "skipped, since the missing-glyph box does not fit either"
                                : "drawn as a missing-glyph box") +
                       " (the font's other such glyphs are replaced without another warning)");
    entry.glyph = CachedGlyph{};
    if (skipped) return Ok{};
    entry.glyph.rect = placed->rect;
    entry.glyph.left = box.left;
    entry.glyph.top = box.top;
    entry.atlas_id = placed->id;
    return Ok{};
}

// The list is ordered by last use, so the first entry used in this frame
// ends every search from the oldest end: it and every newer one stay, and so
// do their rects in this frame's instances. lru evicts from that end until
// the bitmap fits; flush_stale evicts the whole stale end, then tries once more.
Result<AtlasAllocation> GlyphCache::insert_evicting(const GlyphBitmap& bitmap) {
    for (;;) {
        auto placed = atlas_.insert(bitmap.width, bitmap.height, bitmap.rgb);
        if (placed || placed.error().code != ErrorCode::atlas_full) return placed;
        if (!oldest_ || oldest_->last_frame == frame_) {
            return make_error(ErrorCode::atlas_full,
                              placed.error().message + "; all of them were used in frame " +
                                  std::to_string(frame_) +
                                  ", so none can be evicted (draw fewer distinct glyphs per frame, call "
                                  "begin_frame() every frame, or allow a larger atlas)");
        }
        if (eviction_ == EvictionPolicy::flush_stale) {
            ++stats_.flushes;
            while (oldest_ && oldest_->last_frame != frame_) evict_oldest();
        } else {
            evict_oldest();
        }
    }
}

void GlyphCache::evict_oldest() {
    Entry& victim = *oldest_;
    unlink(victim);
    atlas_.remove(victim.atlas_id);
    ++stats_.evictions;
    const Key key = victim.key;  // not a reference into the node being erased
    if (Entry** slot = table_slot(key, false)) *slot = nullptr;
    entries_.erase(key);
}

}  // namespace lucid

#include "text/bidi_levels.hpp"

#include <algorithm>
#include <memory>

#include <unicode/ubidi.h>

#include <lucid/text/utf8.hpp>

namespace lucid {

namespace {

struct BidiCloser {
    void operator()(UBiDi* bidi) const { ubidi_close(bidi); }
};

// One ICU object per thread: opening one allocates.
UBiDi* thread_bidi() {
    thread_local std::unique_ptr<UBiDi, BidiCloser> bidi{ubidi_open()};
    return bidi.get();
}

}  // namespace

namespace {

// Whether `c` may raise a bidi level: Hebrew to Arabic's supplements (R, AL
// and Arabic digits, AN), the right-to-left presentation forms and
// supplementary blocks, the RLM, and the explicit embeddings, overrides and
// isolates.
bool may_raise_level(char32_t c) {
    if (c < 0x0590) return false;
    return c <= 0x08FF || (c >= 0xFB1D && c <= 0xFDFF) || (c >= 0xFE70 && c <= 0xFEFF) ||
           (c >= 0x10800 && c <= 0x10FFF) || (c >= 0x1E800 && c <= 0x1EFFF) || c == 0x200F ||
           (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069);
}

}  // namespace

std::uint8_t bidi_levels(std::string_view paragraph, std::vector<std::uint8_t>& levels, BaseDirection base) {
    levels.assign(paragraph.size(), 0);
    // Without any of those, a paragraph that is not forced right-to-left is
    // all level 0 (no rule raises one): most text skips ICU.
    if (base != BaseDirection::rtl) {
        bool rtl = false;
        for (std::size_t pos = 0; pos < paragraph.size() && !rtl;) {
            const auto byte = static_cast<unsigned char>(paragraph[pos]);
            if (byte < 0x80) {
                ++pos;
                continue;
            }
            const Utf8Step step = decode_utf8_step(paragraph, pos);
            rtl = may_raise_level(step.code_point);
            pos += step.length;
        }
        if (!rtl) return 0;
    }
    // ICU reads UTF-16; `start` maps each UTF-16 unit back to its code point's first byte.
    std::vector<UChar> units;
    std::vector<std::uint32_t> start;
    units.reserve(paragraph.size());
    start.reserve(paragraph.size());
    for (std::size_t pos = 0; pos < paragraph.size();) {
        const Utf8Step step = decode_utf8_step(paragraph, pos);
        const char32_t c = step.code_point;
        if (c >= 0x10000) {
            units.push_back(static_cast<UChar>(0xD7C0 + (c >> 10)));
            units.push_back(static_cast<UChar>(0xDC00 | (c & 0x3FF)));
            start.insert(start.end(), 2, static_cast<std::uint32_t>(pos));
        } else {
            units.push_back(static_cast<UChar>(c));
            start.push_back(static_cast<std::uint32_t>(pos));
        }
        pos += step.length;
    }
    UBiDi* bidi = thread_bidi();
    const std::uint8_t forced = base == BaseDirection::rtl ? 1 : 0;
    if (bidi == nullptr || units.empty()) {
        std::fill(levels.begin(), levels.end(), forced);
        return forced;
    }
    UErrorCode status = U_ZERO_ERROR;
    const UBiDiLevel para = base == BaseDirection::automatic ? UBIDI_DEFAULT_LTR : forced;
    ubidi_setPara(bidi, units.data(), static_cast<int32_t>(units.size()), para, nullptr, &status);
    if (U_FAILURE(status)) return forced;
    const UBiDiLevel* unit_levels = ubidi_getLevels(bidi, &status);
    if (U_FAILURE(status) || unit_levels == nullptr) return forced;
    for (std::size_t u = 0; u < units.size(); ++u) {
        const std::size_t end = u + 1 < start.size() ? start[u + 1] : paragraph.size();
        std::fill(levels.begin() + start[u], levels.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(end, start[u])),
                  static_cast<std::uint8_t>(unit_levels[u]));
    }
    return static_cast<std::uint8_t>(ubidi_getParaLevel(bidi) & 1);
}

void visual_order(const std::vector<std::uint8_t>& levels, std::vector<std::uint32_t>& order) {
    order.resize(levels.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    if (levels.empty()) return;
    std::uint8_t highest = 0, lowest_odd = 0xFF;
    for (const std::uint8_t level : levels) {
        highest = std::max(highest, level);
        if (level & 1) lowest_odd = std::min(lowest_odd, level);
    }
    for (int level = highest; level >= lowest_odd && level > 0; --level) {
        for (std::size_t i = 0; i < levels.size();) {
            if (levels[order[i]] < level) {
                ++i;
                continue;
            }
            std::size_t end = i;
            while (end < levels.size() && levels[order[end]] >= level) ++end;
            std::reverse(order.begin() + static_cast<std::ptrdiff_t>(i), order.begin() + static_cast<std::ptrdiff_t>(end));
            i = end;
        }
    }
}

}  // namespace lucid

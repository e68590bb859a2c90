#include "text/line_breaks.hpp"

#include <memory>

#include <unicode/ubrk.h>
#include <unicode/utext.h>

namespace lucid {

namespace {

struct BreakCloser {
    void operator()(UBreakIterator* it) const { ubrk_close(it); }
};

// One iterator per thread: opening one loads its rules and dictionaries.
UBreakIterator* thread_line_iterator() {
    thread_local std::unique_ptr<UBreakIterator, BreakCloser> iterator = [] {
        UErrorCode status = U_ZERO_ERROR;
        UBreakIterator* it = ubrk_open(UBRK_LINE, "", nullptr, 0, &status);
        if (U_FAILURE(status)) it = nullptr;
        return std::unique_ptr<UBreakIterator, BreakCloser>(it);
    }();
    return iterator.get();
}

}  // namespace

void line_break_opportunities(std::string_view paragraph, std::vector<std::uint32_t>& out) {
    out.clear();
    UBreakIterator* it = thread_line_iterator();
    if (it != nullptr && !paragraph.empty()) {
        // ICU reads the UTF-8 in place, and its indices are byte offsets.
        UErrorCode status = U_ZERO_ERROR;
        UText text = UTEXT_INITIALIZER;
        utext_openUTF8(&text, paragraph.data(), static_cast<int64_t>(paragraph.size()), &status);
        if (U_SUCCESS(status)) ubrk_setUText(it, &text, &status);
        if (U_SUCCESS(status)) {
            for (int32_t at = ubrk_following(it, 0); at != UBRK_DONE; at = ubrk_next(it)) {
                if (static_cast<std::size_t>(at) < paragraph.size()) out.push_back(static_cast<std::uint32_t>(at));
            }
        }
        utext_close(&text);
    }
    out.push_back(static_cast<std::uint32_t>(paragraph.size()));
}

}  // namespace lucid

#include <lucid/text/utf8.hpp>

namespace lucid {

namespace {

bool is_continuation(unsigned char byte) { return (byte & 0xC0) == 0x80; }

}  // namespace

Utf8Step decode_utf8_step(std::string_view text, std::size_t offset) {
    const auto* s = reinterpret_cast<const unsigned char*>(text.data()) + offset;
    const std::size_t left = text.size() - offset;
    const unsigned char lead = s[0];
    if (lead < 0x80) return {lead, 1, true};

    // Per Unicode Table 3-7: the lead byte fixes the length and the allowed
    // range of the second byte, which rules out overlongs and surrogates.
    std::size_t length = 0;
    unsigned char lo = 0x80, hi = 0xBF;
    char32_t value = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2; value = lead & 0x1F;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3; value = lead & 0x0F;
        if (lead == 0xE0) lo = 0xA0;        // overlong
        if (lead == 0xED) hi = 0x9F;        // surrogates D800..DFFF
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4; value = lead & 0x07;
        if (lead == 0xF0) lo = 0x90;        // overlong
        if (lead == 0xF4) hi = 0x8F;        // above U+10FFFF
    } else {
        return {replacement_character, 1, false};  // C0, C1, F5..FF, stray continuation
    }

    for (std::size_t i = 1; i < length; ++i) {
        if (i >= left) return {replacement_character, i, false};  // truncated
        const unsigned char byte = s[i];
        const bool in_range = i == 1 ? (byte >= lo && byte <= hi) : is_continuation(byte);
        if (!in_range) return {replacement_character, i, false};
        value = (value << 6) | (byte & 0x3F);
    }
    return {value, length, true};
}

std::u32string decode_utf8(std::string_view text) {
    std::u32string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const Utf8Step step = decode_utf8_step(text, i);
        out.push_back(step.code_point);
        i += step.length;
    }
    return out;
}

std::optional<std::size_t> find_invalid_utf8(std::string_view text) {
    for (std::size_t i = 0; i < text.size();) {
        const Utf8Step step = decode_utf8_step(text, i);
        if (!step.valid) return i;
        i += step.length;
    }
    return std::nullopt;
}

void append_utf8(std::string& out, char32_t cp) {
    if ((cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) cp = replacement_character;
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

std::string repair_utf8(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const Utf8Step step = decode_utf8_step(text, i);
        if (step.valid) out.append(text.substr(i, step.length));
        else append_utf8(out, replacement_character);
        i += step.length;
    }
    return out;
}

}  // namespace lucid

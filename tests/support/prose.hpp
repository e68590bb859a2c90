// Lines of about 70 characters of made-up prose, as a log or a document has,
// exactly `bytes` long and the same on every machine: the large texts of the
// text-area fault test and benchmark.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace lucid::test {

inline std::string prose(std::size_t bytes) {
    static const char* const words[] = {"harbour", "lantern", "brass", "the", "tide", "of", "a", "rope",
                                        "gull", "quay", "and", "fog", "north", "light", "keeper", "stone"};
    std::string out;
    out.reserve(bytes + 16);
    std::uint32_t seed = 17;
    std::size_t line = 0;
    while (out.size() < bytes) {
        seed = seed * 1664525u + 1013904223u;
        const std::string w = words[(seed >> 16) % 16];
        out += w;
        line += w.size() + 1;
        out += line > 70 ? '\n' : ' ';
        if (line > 70) line = 0;
    }
    out.resize(bytes);
    return out;
}

}  // namespace lucid::test

#include <lucid/text/utf8.hpp>

#include <gtest/gtest.h>

using namespace lucid;

TEST(Utf8, DecodesEveryEncodedLength) {
    EXPECT_EQ(decode_utf8("A\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80"), (std::u32string{U'A', 0xE9, 0x20AC, 0x1F600}));
    EXPECT_EQ(find_invalid_utf8("A\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80"), std::nullopt);
}

TEST(Utf8, DecodesRangeBoundaries) {
    EXPECT_EQ(decode_utf8("\x7F"), std::u32string{0x7F});
    EXPECT_EQ(decode_utf8("\xC2\x80"), std::u32string{0x80});
    EXPECT_EQ(decode_utf8("\xDF\xBF"), std::u32string{0x7FF});
    EXPECT_EQ(decode_utf8("\xE0\xA0\x80"), std::u32string{0x800});
    EXPECT_EQ(decode_utf8("\xEF\xBF\xBF"), std::u32string{0xFFFF});
    EXPECT_EQ(decode_utf8("\xF0\x90\x80\x80"), std::u32string{0x10000});
    EXPECT_EQ(decode_utf8("\xF4\x8F\xBF\xBF"), std::u32string{0x10FFFF});
}

TEST(Utf8, EmbeddedNulIsACharacter) {
    EXPECT_EQ(decode_utf8(std::string_view("a\0b", 3)), (std::u32string{U'a', 0, U'b'}));
}

TEST(Utf8, OverlongEncodingsAreReplaced) {
    // "/" as 2, 3 and 4 bytes; each byte of an overlong lead is its own error.
    EXPECT_EQ(decode_utf8("\xC0\xAF"), (std::u32string{0xFFFD, 0xFFFD}));
    EXPECT_EQ(decode_utf8("\xE0\x80\xAF"), (std::u32string{0xFFFD, 0xFFFD, 0xFFFD}));
    EXPECT_EQ(decode_utf8("\xF0\x80\x80\xAF"), (std::u32string{0xFFFD, 0xFFFD, 0xFFFD, 0xFFFD}));
    EXPECT_EQ(find_invalid_utf8("ab\xC1\xBF"), std::size_t{2});
}

TEST(Utf8, SurrogatesAreReplaced) {
    EXPECT_EQ(decode_utf8("\xED\xA0\x80"), (std::u32string{0xFFFD, 0xFFFD, 0xFFFD}));  // U+D800
    EXPECT_EQ(decode_utf8("\xED\xBF\xBF"), (std::u32string{0xFFFD, 0xFFFD, 0xFFFD}));  // U+DFFF
    EXPECT_EQ(decode_utf8("\xED\x9F\xBF"), std::u32string{0xD7FF});                    // last before
}

TEST(Utf8, AboveUnicodeRangeIsReplaced) {
    EXPECT_EQ(decode_utf8("\xF4\x90\x80\x80"), (std::u32string{0xFFFD, 0xFFFD, 0xFFFD, 0xFFFD}));
    EXPECT_EQ(decode_utf8("\xF5\x80"), (std::u32string{0xFFFD, 0xFFFD}));
    EXPECT_EQ(decode_utf8("\xFF"), std::u32string{0xFFFD});
}

TEST(Utf8, TruncatedSequenceIsOneReplacementAndReadsNothingBeyond) {
    // A maximal subpart becomes one U+FFFD; the next valid character survives.
    EXPECT_EQ(decode_utf8("\xE2\x82"), std::u32string{0xFFFD});
    EXPECT_EQ(decode_utf8("\xE2\x82" "A"), (std::u32string{0xFFFD, U'A'}));
    EXPECT_EQ(decode_utf8("\xF0\x9F\x98"), std::u32string{0xFFFD});
    // The view ends before the continuation bytes that follow in memory.
    const char buffer[] = "\xF0\x9F\x98\x80";
    EXPECT_EQ(decode_utf8(std::string_view(buffer, 2)), std::u32string{0xFFFD});
    EXPECT_EQ(find_invalid_utf8(std::string_view(buffer, 3)), std::size_t{0});
}

TEST(Utf8, StrayContinuationBytesAreEachReplaced) {
    EXPECT_EQ(decode_utf8("\x80\xBF" "a"), (std::u32string{0xFFFD, 0xFFFD, U'a'}));
}

TEST(Utf8, EmptyInputDecodesToNothing) {
    EXPECT_TRUE(decode_utf8("").empty());
    EXPECT_EQ(find_invalid_utf8(""), std::nullopt);
}

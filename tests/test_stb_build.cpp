// stb_truetype must be compiled inside Lucid (text/stb_truetype_impl.cpp),
// not taken from Debian's libstb.so: only then do the sanitizer builds
// instrument its table reads.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <filesystem>
#include <string>

#include "text/stb_truetype.hpp"

void* system_stbtt_init_font();  // tests/support/system_stb_truetype.cpp, linked with libstb

TEST(StbBuild, StbTruetypeLivesInThisBinary) {
    Dl_info info{};
    ASSERT_NE(dladdr(reinterpret_cast<void*>(&stbtt_InitFont), &info), 0);
    ASSERT_NE(info.dli_fname, nullptr);
    const auto self = std::filesystem::canonical("/proc/self/exe");
    EXPECT_EQ(std::filesystem::canonical(info.dli_fname), self) << "stbtt_InitFont comes from " << info.dli_fname;
}

// Lucid's copy goes by names of its own (text/stb_truetype.hpp): another
// stb_truetype in the same program keeps its functions. Under stb's names
// the linker kept Lucid's, and Dear ImGui's font atlas crashed in them.
TEST(StbBuild, AnotherStbTruetypeInTheProgramKeepsItsOwnFunctions) {
    void* theirs = system_stbtt_init_font();
    EXPECT_NE(theirs, reinterpret_cast<void*>(&stbtt_InitFont));
    Dl_info info{};
    ASSERT_NE(dladdr(theirs, &info), 0);
    ASSERT_NE(info.dli_fname, nullptr);
    EXPECT_NE(std::filesystem::canonical(info.dli_fname), std::filesystem::canonical("/proc/self/exe"))
        << "the application's stbtt_InitFont is Lucid's";
}

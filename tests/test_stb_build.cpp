// stb_truetype must be compiled inside Lucid (text/stb_truetype_impl.cpp),
// not taken from Debian's libstb.so: only then do the sanitizer builds
// instrument its table reads.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <filesystem>
#include <string>

#include <stb/stb_truetype.h>

TEST(StbBuild, StbTruetypeLivesInThisBinary) {
    Dl_info info{};
    ASSERT_NE(dladdr(reinterpret_cast<void*>(&stbtt_InitFont), &info), 0);
    ASSERT_NE(info.dli_fname, nullptr);
    const auto self = std::filesystem::canonical("/proc/self/exe");
    EXPECT_EQ(std::filesystem::canonical(info.dli_fname), self) << "stbtt_InitFont comes from " << info.dli_fname;
}

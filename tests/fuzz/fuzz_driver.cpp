// The ctest driver of a fuzz target (tests/CMakeLists.txt builds one per
// target in tests/fuzz): its LLVMFuzzerTestOneInput run over the seed corpus,
// the regression inputs of past findings, and deterministic mutations of the
// seeds, so the normal build checks the same invariants libFuzzer does
// (bounded: LUCID_FUZZ_MUTANTS mutants, stopped early after
// LUCID_FUZZ_SECONDS of wall time, as under ASan in a Debug build).
//
// Compile definitions: LUCID_FUZZ_TARGET (its name), LUCID_FUZZ_SEEDS
// (files and folders, '|'-separated), LUCID_FUZZ_REGRESSIONS (a folder),
// LUCID_FUZZ_MUTANTS, LUCID_FUZZ_SECONDS, LUCID_FUZZ_MAX_LEN.
// With LUCID_FUZZ_SAVE_MUTANT=FILE in the environment, each mutant is
// written there before it runs: after an abort, FILE is the input.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

namespace {

using Input = std::vector<std::uint8_t>;

Input read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return Input(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Regular files of `path` (a file, or a folder's files in name order).
std::vector<fs::path> files_of(const fs::path& path) {
    std::vector<fs::path> out;
    if (fs::is_regular_file(path)) {
        out.push_back(path);
    } else if (fs::is_directory(path)) {
        for (const auto& e : fs::directory_iterator(path))
            if (e.is_regular_file() && e.path().filename().string()[0] != '.') out.push_back(e.path());
        std::sort(out.begin(), out.end());
    }
    return out;
}

std::vector<fs::path> seed_files() {
    std::vector<fs::path> out;
    const std::string list = LUCID_FUZZ_SEEDS;
    for (std::size_t at = 0; at <= list.size();) {
        const std::size_t end = std::min(list.find('|', at), list.size());
        if (end > at) {
            const auto files = files_of(list.substr(at, end - at));
            out.insert(out.end(), files.begin(), files.end());
        }
        at = end + 1;
    }
    return out;
}

int feed(const Input& input) { return LLVMFuzzerTestOneInput(input.data(), input.size()); }

// One to four edits of the kinds libFuzzer makes most: bytes changed, set to
// boundary values, erased, inserted, copied from elsewhere, cut off.
void mutate(Input& m, std::mt19937& rng) {
    static constexpr std::uint8_t special[] = {0, 1, 0x7F, 0x80, 0xFF, 0xFE, 0x20, 0x0A, 0xC0, 0xE2, 0xF0, 0x22};
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
        if (m.empty()) m.push_back(static_cast<std::uint8_t>(rng()));
        const std::size_t at = rng() % m.size();
        switch (rng() % 9) {
            case 0: m[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
            case 1: m[at] = static_cast<std::uint8_t>(rng()); break;
            case 2: m[at] = special[rng() % std::size(special)]; break;
            case 3: {  // a 16- or 32-bit field at a boundary value
                const std::uint32_t v = (rng() % 2) ? 0xFFFFFFFFu : (rng() % 2 ? 0x80000000u : 0x7FFFu);
                for (std::size_t i = 0; i < 4 && at + i < m.size(); ++i) m[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
                break;
            }
            case 4: m.erase(m.begin() + at, m.begin() + std::min(m.size(), at + 1 + rng() % 16)); break;
            case 5: m.insert(m.begin() + at, 1 + rng() % 8, special[rng() % std::size(special)]); break;
            case 6: {  // a chunk of the input copied over another place
                const std::size_t from = rng() % m.size(), n = std::min<std::size_t>(1 + rng() % 32, m.size() - from);
                const Input chunk(m.begin() + from, m.begin() + from + n);
                m.insert(m.begin() + at, chunk.begin(), chunk.end());
                break;
            }
            case 7: if (rng() % 4 == 0) m.resize(at); break;
            default: m[at] = static_cast<std::uint8_t>(m[at] + 1 + rng() % 3); break;
        }
    }
    if (m.size() > LUCID_FUZZ_MAX_LEN) m.resize(LUCID_FUZZ_MAX_LEN);
}

}  // namespace

TEST(FuzzTarget, EverySeedPasses) {
    const auto seeds = seed_files();
    ASSERT_FALSE(seeds.empty()) << "no seed files in " << LUCID_FUZZ_SEEDS;
    for (const auto& path : seeds) {
        SCOPED_TRACE(path.string());
        Input input = read_file(path);
        if (input.size() > LUCID_FUZZ_MAX_LEN) input.resize(LUCID_FUZZ_MAX_LEN);
        ASSERT_EQ(feed(input), 0);
    }
    ASSERT_EQ(feed({}), 0);
}

// Every input a finding was made of, kept for good (docs/RELIABILITY.md).
TEST(FuzzTarget, EveryRegressionInputPasses) {
    for (const auto& path : files_of(LUCID_FUZZ_REGRESSIONS)) {
        SCOPED_TRACE(path.string());
        ASSERT_EQ(feed(read_file(path)), 0);
    }
}

TEST(FuzzTarget, DeterministicMutantsOfTheSeedsPass) {
    std::vector<Input> seeds;
    for (const auto& path : seed_files()) {
        seeds.push_back(read_file(path));
        if (seeds.back().size() > LUCID_FUZZ_MAX_LEN) seeds.back().resize(LUCID_FUZZ_MAX_LEN);
    }
    ASSERT_FALSE(seeds.empty());
    std::mt19937 rng(17);
    const char* save = std::getenv("LUCID_FUZZ_SAVE_MUTANT");
    const auto start = std::chrono::steady_clock::now();
    int run = 0;
    for (; run < LUCID_FUZZ_MUTANTS; ++run) {
        if (std::chrono::steady_clock::now() - start > std::chrono::duration<double>(LUCID_FUZZ_SECONDS)) break;
        Input m = seeds[static_cast<std::size_t>(run) % seeds.size()];
        // Every mutant after the first few of a seed grows from the last one,
        // so edits pile up as libFuzzer's do.
        for (int k = 0; k <= run / static_cast<int>(seeds.size()) % 3; ++k) mutate(m, rng);
        if (save) std::ofstream(save, std::ios::binary).write(reinterpret_cast<const char*>(m.data()), static_cast<std::streamsize>(m.size()));
        ASSERT_EQ(feed(m), 0) << "mutant " << run;
    }
    std::printf("%s: %d mutants of %zu seeds passed\n", LUCID_FUZZ_TARGET, run, seeds.size());
    EXPECT_GT(run, 0);
}

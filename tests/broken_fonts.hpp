// Test fonts for the font validation tests: small sfnt builders (so a test can
// hand-make exactly the damage it wants) and generators of deliberately
// broken variants of a real font (truncations, lying directories, huge
// counts, scrambled directories, random byte flips).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lucid::test_fonts {

using Bytes = std::vector<std::uint8_t>;

// ---- reading and patching ------------------------------------------------

Bytes read_file(const std::string& path);  // empty if it cannot be read

struct TableRecord {
    std::string tag;
    std::uint32_t offset = 0, length = 0;
    std::size_t record_at = 0;  // where this record sits in the table directory
};
// Table directory of a single-face font (no 'ttcf').
std::vector<TableRecord> table_records(std::span<const std::uint8_t> font);
std::optional<TableRecord> find_table(std::span<const std::uint8_t> font, const std::string& tag);

std::uint16_t get_u16(std::span<const std::uint8_t> b, std::size_t at);
std::uint32_t get_u32(std::span<const std::uint8_t> b, std::size_t at);
void put_u16(Bytes& b, std::size_t at, std::uint16_t v);
void put_u32(Bytes& b, std::size_t at, std::uint32_t v);

// A copy of `font` with a big-endian field inside table `tag` replaced
// (at = offset from the table start). The table must exist.
Bytes with_table_u16(const Bytes& font, const std::string& tag, std::size_t at, std::uint16_t v);
Bytes with_table_u32(const Bytes& font, const std::string& tag, std::size_t at, std::uint32_t v);
// A copy with the directory record of `tag` given a new offset or length.
Bytes with_record_offset(const Bytes& font, const std::string& tag, std::uint32_t offset);
Bytes with_record_length(const Bytes& font, const std::string& tag, std::uint32_t length);
// Offset, inside 'cmap', of the subtable stb_truetype selects (the last Unicode one).
std::size_t unicode_cmap_subtable(const Bytes& font);

// ---- building --------------------------------------------------------------

struct Table {
    std::string tag;
    Bytes data;
};
// An sfnt with the tables in the given order, each 4-byte aligned, with no
// padding after the last one.
Bytes build_sfnt(std::uint32_t version, const std::vector<Table>& tables);
std::vector<Table> split_sfnt(const Bytes& font);
// The same font with table `tag` moved to the very end of the file, so that a
// read running past that table runs past the buffer, where ASan sees it.
Bytes with_table_last(const Bytes& font, const std::string& tag);
// A 'ttcf' collection holding `faces` copies of a single-face font.
Bytes build_collection(const Bytes& font, int faces);

// TrueType glyph builders.
struct Point {
    int x, y;
    bool on_curve = true;
};
Bytes simple_glyph(const std::vector<std::vector<Point>>& contours);
struct Component {
    std::uint16_t glyph;
    int dx = 0, dy = 0;
};
Bytes composite_glyph(const std::vector<Component>& components);

// cmap subtables mapping 'A'.. to glyphs 1..count.
Bytes cmap_format0(std::uint16_t count);
Bytes cmap_format6(std::uint16_t count);
Bytes cmap_format12(std::uint16_t count);  // and U+1F600 to glyph 1

// A TrueType font whose glyph i is glyphs[i] (raw 'glyf' data, may be empty);
// cmap (format 4 unless a subtable is given) maps 'A' + i - 1 to glyph i;
// kern and GPOS (last in the file) kern glyphs 1..3. GPOS layout: LookupList
// at 10; PairPos format 1 at 24 (pairSetCount at 32, PairSet at 36, Coverage
// at 42); PairPos format 2 at 56 (class counts at 68/70, Coverage at 80,
// ClassDef1 at 90, ClassDef2 at 102).
Bytes tiny_truetype(const std::vector<Bytes>& glyphs, const Bytes& cmap_subtable = {});
// A CFF ('OTTO') font with a few glyphs using local and global subroutines
// and hint masks; `cid` makes it CID-keyed (FDArray + FDSelect).
// Glyph 4 ends in a hintmask with no mask bytes (stb would assert on it).
Bytes tiny_cff(bool cid);

// ---- hostile outlines (test_glyph_raster_bound, test_missing_glyph_box) ----
// Valid fonts (validation accepts them) without kerning, each glyph 600
// units wide unless said otherwise, whose outlines ask for too much.

// 1000 units per em. Glyph 0, the .notdef that every character missing
// from the cmap draws, is the 'A' square plus two 10-unit specks at
// (-32000, -32000) and (32000, 32000): its outline spans +-32 em, as the
// fuzzed font of issue #17 does, and the part within reach is the square.
// 'A' (glyph 1): the square [100, 600] x [0, 500] alone; 'B' (glyph 2):
// [100, 400] x [0, 700]; 'C' (glyph 3): a bar [0, 6000] x [0, 100], within
// reach but 6000 px long at 1000 px; 'D' (glyph 4): the square and 200
// thin spikes left of it, beyond reach, whose 400 long edges span +-16 em
// (beside the bitmap, each cost stb a loop over every row: seconds).
Bytes far_reaching_notdef_font();

// 256 units per em (ascender 205, descender -51, glyphs 160 units wide).
// Glyph 0: [16, 112] x [0, 160]; 'A' (glyph 1): [32, 160] x [0, 128]; 'B'
// (glyph 2): [32, 96] x [0, 192]; 'C' (glyph 3): a bar [0, 32000] x [0, 64],
// 125 em long: 6000 px at 48 px, more than any atlas page.
Bytes oversized_glyph_font();

// 1000 units per em; glyph 0 is the 'A' square of far_reaching_notdef_font,
// glyphs 1..count are each a square [-7400, 7400]^2 with a hole: within
// every per-glyph bound (7.4 em of the 8 em reach), and each a 712x710 px
// bitmap at 48 px, about 50 ms to rasterize. A text of such glyphs is what
// the glyph cache's raster budget per frame is for.
Bytes many_large_glyphs_font(int count);

// ---- mutants ---------------------------------------------------------------

struct Mutant {
    std::string name;
    Bytes bytes;
};
// Prefixes of every length 0..256, then `spread` lengths up to the full size.
std::vector<Mutant> truncations(const Bytes& font, int spread);
// Each directory record given lying offsets and lengths.
std::vector<Mutant> lying_directory(const Bytes& font);
// Count fields set to huge values: named ones (numTables, numGlyphs,
// numberOfHMetrics, segCount, INDEX counts...) and every 16-bit field in the
// first 48 bytes of each table.
std::vector<Mutant> huge_counts(const Bytes& font);
// Table records shuffled, or their offsets/lengths swapped between tables.
std::vector<Mutant> scrambled_directories(const Bytes& font, std::uint32_t seed, int count);
// 1-4 random bytes changed per mutant, aimed at the tables stb_truetype reads
// (and the directory), or only at table `only`.
std::vector<Mutant> byte_flips(const Bytes& font, std::uint32_t seed, int count, const std::string& only = "");

}  // namespace lucid::test_fonts

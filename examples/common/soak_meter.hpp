// What a soak run (--soak SEED) measures and prints: resident memory after
// warm-up, at the end and at its peak, the median and tail of the frame
// times, and the program's own figures (its atlases), as one line
//   soak program=hud frames=... seed=... rss_warm_kib=... rss_end_kib=... ...
// that tests parse, and a progress line at each tenth of the run with the
// same program fields, so that a step in resident memory can be matched to
// what grew (an atlas, the glyph cache, the heap).
// Resident memory is read from /proc/self (Linux); elsewhere it reads 0.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace lucid::examples {

std::uint64_t resident_kib();       // now (/proc/self/statm)
// The heap now (glibc's mallinfo2, one read), in KiB; zeros where it cannot
// be read. `in_use`: what the program holds from malloc, which is what
// resident memory would be without the driver's mappings and freed pages
// the allocator keeps. `free`: bytes freed to malloc that it keeps in its
// arenas (fordblks), resident where they were touched, reused by later
// allocations. A resident figure that grows with `free` and not with
// `in_use` is the allocator's fragmentation, not a leak.
struct HeapKib {
    std::uint64_t in_use = 0, free = 0;
};
HeapKib heap_kib();

// A program's own figures, (name, value), printed after the common ones.
using SoakFields = std::vector<std::pair<std::string, std::string>>;

// SIGINT and SIGTERM end a soak run after the frame in progress, with its
// summary (interrupted=1): `timeout -s INT 40m lucid-hud --soak 1 --frames
// 1000000` runs as many frames as fit and reports them.
void stop_soak_on_signal();
bool soak_stop_requested();
std::uint64_t peak_resident_kib();  // the process's peak (VmHWM in /proc/self/status)

class SoakMeter {
public:
    // `frames`: the run's length; the warm-up ends after a tenth of it, at
    // most 10,000 frames (at least 1).
    SoakMeter(std::string program, std::uint64_t seed, std::uint64_t frames);

    // After frame `f` (0-based), which took `frame_us` microseconds. A
    // progress line after each tenth of the run or 10,000 frames, whichever
    // comes first, with `fields()` (called only then).
    void frame_done(std::uint64_t f, double frame_us, const std::function<SoakFields()>& fields);

    std::uint64_t warm_frame() const { return warm_frame_; }
    // The summary line, with the program's fields (name, value) after the common ones.
    // interrupted=1 when soak_stop_requested().
    std::string summary(std::uint64_t frames_run, const SoakFields& fields) const;

private:
    double percentile(double p) const;

    std::string program_;
    std::uint64_t seed_, frames_, warm_frame_;
    std::uint64_t rss_warm_ = 0, rss_max_after_warm_ = 0, heap_warm_ = 0;
    std::vector<std::uint32_t> histogram_;  // frames per 10 us, the last bin: longer than 2 s
    std::uint64_t counted_ = 0;
    double max_us_ = 0;
};

}  // namespace lucid::examples

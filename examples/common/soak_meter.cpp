#include "examples/common/soak_meter.hpp"

#include <malloc.h>
#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace lucid::examples {

namespace {

constexpr std::size_t histogram_bins = 200'000;  // of bin_us each: up to 2 s, the last bin beyond
constexpr double bin_us = 10;
constexpr std::uint64_t rss_sample_every = 64;   // frames between samples of the peak after warm-up

volatile std::sig_atomic_t stop_requested = 0;

extern "C" void on_stop_signal(int) { stop_requested = 1; }

}  // namespace

void stop_soak_on_signal() {
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
}

bool soak_stop_requested() { return stop_requested != 0; }

std::uint64_t resident_kib() {
    FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return 0;
    unsigned long long size = 0, resident = 0;
    const int n = std::fscanf(f, "%llu %llu", &size, &resident);
    std::fclose(f);
    if (n != 2) return 0;
    return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE)) / 1024;
}

std::uint64_t peak_resident_kib() {
    FILE* f = std::fopen("/proc/self/status", "r");
    if (!f) return 0;
    char line[256];
    unsigned long long kib = 0;
    while (std::fgets(line, sizeof line, f)) {
        if (std::strncmp(line, "VmHWM:", 6) == 0) {
            kib = std::strtoull(line + 6, nullptr, 10);
            break;
        }
    }
    std::fclose(f);
    return kib;
}

HeapKib heap_kib() {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
    const struct mallinfo2 m = mallinfo2();
    return {(m.uordblks + m.hblkhd) / 1024, m.fordblks / 1024};  // small blocks in use and blocks mapped on their own
#else
    return {};
#endif
}

namespace {

std::string with_fields(std::string line, const SoakFields& fields) {
    for (const auto& [name, value] : fields) line += " " + name + "=" + value;
    return line;
}

}  // namespace

SoakMeter::SoakMeter(std::string program, std::uint64_t seed, std::uint64_t frames)
    : program_(std::move(program)),
      seed_(seed),
      frames_(frames),
      warm_frame_(std::clamp<std::uint64_t>(frames / 10, 1, 10'000)),
      histogram_(histogram_bins + 1, 0) {}

void SoakMeter::frame_done(std::uint64_t f, double frame_us, const std::function<SoakFields()>& fields) {
    const double us = std::max(0.0, frame_us);
    ++histogram_[std::min<std::size_t>(static_cast<std::size_t>(us / bin_us), histogram_bins)];
    ++counted_;
    max_us_ = std::max(max_us_, us);
    const std::uint64_t done = f + 1;
    if (done == warm_frame_) {
        rss_warm_ = rss_max_after_warm_ = resident_kib();
        heap_warm_ = heap_kib().in_use;
    }
    if (done > warm_frame_ && (done % rss_sample_every == 0 || done == frames_))
        rss_max_after_warm_ = std::max(rss_max_after_warm_, resident_kib());
    const std::uint64_t tenth = std::clamp<std::uint64_t>(frames_ / 10, 1, 10'000);
    if (done % tenth == 0 || done == frames_) {
        char buf[160];
        const HeapKib heap = heap_kib();
        std::snprintf(buf, sizeof buf, "soak progress program=%s frame=%llu rss_kib=%llu heap_kib=%llu heap_free_kib=%llu",
                      program_.c_str(), static_cast<unsigned long long>(done),
                      static_cast<unsigned long long>(resident_kib()), static_cast<unsigned long long>(heap.in_use),
                      static_cast<unsigned long long>(heap.free));
        std::printf("%s\n", with_fields(buf, fields ? fields() : SoakFields{}).c_str());
        std::fflush(stdout);
    }
}

double SoakMeter::percentile(double p) const {
    if (counted_ == 0) return 0;
    const auto rank = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(counted_)));
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < histogram_.size(); ++b) {
        seen += histogram_[b];
        if (seen >= std::max<std::uint64_t>(rank, 1)) return b == histogram_bins ? max_us_ : std::min(max_us_, (static_cast<double>(b) + 0.5) * bin_us);
    }
    return max_us_;
}

std::string SoakMeter::summary(std::uint64_t frames_run, const SoakFields& fields) const {
    const std::uint64_t end = resident_kib();
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "soak program=%s frames=%llu seed=%llu warm_frame=%llu rss_warm_kib=%llu rss_end_kib=%llu "
                  "rss_max_after_warm_kib=%llu rss_max_kib=%llu frame_us_median=%.0f frame_us_p99=%.0f "
                  "frame_us_max=%.0f interrupted=%d heap_warm_kib=%llu heap_end_kib=%llu",
                  program_.c_str(), static_cast<unsigned long long>(frames_run), static_cast<unsigned long long>(seed_),
                  static_cast<unsigned long long>(warm_frame_), static_cast<unsigned long long>(rss_warm_),
                  static_cast<unsigned long long>(end),
                  static_cast<unsigned long long>(std::max(rss_max_after_warm_, end)),
                  static_cast<unsigned long long>(peak_resident_kib()), percentile(0.5), percentile(0.99), max_us_,
                  soak_stop_requested() ? 1 : 0, static_cast<unsigned long long>(heap_warm_),
                  static_cast<unsigned long long>(heap_kib().in_use));
    return with_fields(buf, fields);
}

}  // namespace lucid::examples

#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <tuple>

namespace lucid::report {

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
    if (values.size() % 2) return values[mid];
    const double upper = values[mid];
    const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
    return (lower + upper) / 2;
}

std::string fixed(double value, int decimals) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", std::clamp(decimals, 0, 12), value);
    return text;
}

namespace {
double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

std::string trimmed(double value, int max_decimals) {
    std::string s = fixed(value, max_decimals);
    if (s.find('.') == std::string::npos) return s;
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
}

double median_seconds(int repetitions, const std::function<void()>& fn) {
    std::vector<double> seconds;
    for (int i = 0; i < std::max(1, repetitions); ++i) {
        const double start = thread_cpu_seconds();
        fn();
        seconds.push_back(thread_cpu_seconds() - start);
    }
    return median(std::move(seconds));
}

namespace {
// A function-local static: registrations run during static initialisation,
// in whatever order the linker chose, so the list must exist before the first.
std::vector<RegisteredSection>& registry() {
    static std::vector<RegisteredSection> sections;
    return sections;
}
}  // namespace

SectionRegistration::SectionRegistration(int order, const char* name, SectionFn fn) {
    registry().push_back({order, name, std::move(fn)});
}

std::vector<RegisteredSection> registered_sections() {
    std::vector<RegisteredSection> out = registry();
    std::sort(out.begin(), out.end(), [](const RegisteredSection& a, const RegisteredSection& b) {
        return std::tie(a.order, a.name) < std::tie(b.order, b.name);
    });
    return out;
}

}  // namespace lucid::report

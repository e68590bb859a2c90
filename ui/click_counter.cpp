#include <lucid/ui/click_counter.hpp>

#include <cmath>

namespace lucid::ui {

std::uint8_t ClickCounter::press(PointerButton button, float x, float y, double time_s) {
    const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(time_s);
    const double dt = time_s - time_s_;
    const double dx = static_cast<double>(x) - x_, dy = static_cast<double>(y) - y_;
    const double reach = settings_.max_distance;
    const bool continues = finite && count_ > 0 && count_ < settings_.max_clicks && button == button_ && dt >= 0 &&
                           dt <= settings_.max_interval_s && dx * dx + dy * dy <= reach * reach;
    count_ = continues ? static_cast<std::uint8_t>(count_ + 1) : std::uint8_t{1};
    if (!finite) {
        count_ = 0;  // nothing to measure the next press against
        return 1;
    }
    button_ = button;
    x_ = x;
    y_ = y;
    time_s_ = time_s;
    return count_;
}

}  // namespace lucid::ui

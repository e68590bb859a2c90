// Counts presses in quick succession at one place, for
// PointerButtonEvent::clicks (1, then 2 for a double click, 3 for a triple).
// Platform adapters own one: they know the clock; widgets never read it.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>

#include <lucid/ui/event.hpp>

namespace lucid::ui {

struct ClickSettings {
    double max_interval_s = 0.5;  // between two presses of one sequence (Windows' default; GNOME uses 0.4)
    float max_distance = 4.0f;    // logical units the pointer may move between them
    std::uint8_t max_clicks = 3;  // the press after a triple click starts a new sequence
};

class LUCID_API ClickCounter {
public:
    explicit ClickCounter(ClickSettings settings = {}) : settings_(settings) {}

    // A press of `button` at (x, y), `time_s` on any monotonic clock; returns
    // its count. Another button, a pause, a move, a clock running backwards or
    // a non-finite value starts a new sequence (1).
    std::uint8_t press(PointerButton button, float x, float y, double time_s);
    // The count of the last press: what its release reports.
    std::uint8_t last() const { return count_ > 0 ? count_ : std::uint8_t{1}; }
    // After focus loss or a pointer leaving the window: the next press is 1.
    void reset() { count_ = 0; }

    const ClickSettings& settings() const { return settings_; }

private:
    ClickSettings settings_;
    PointerButton button_ = PointerButton::left;
    float x_ = 0, y_ = 0;
    double time_s_ = 0;
    std::uint8_t count_ = 0;  // 0: no sequence
};

}  // namespace lucid::ui

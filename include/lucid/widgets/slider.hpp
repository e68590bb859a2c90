// Slider: a value in [min, max] on a horizontal track, with an accent fill up
// to a round thumb, and optionally the value printed beside it.
//  - Pointer: a press on the track jumps the thumb there and drags it (the
//    pointer is captured until the release); a press on the thumb drags it
//    from where it was grabbed, without a jump.
//  - Keys: Left/Down and Right/Up move by one keyboard step, Page Down/Up by
//    ten, Home/End go to min/max (the gamepad's left/right arrive as arrows).
//  - step 0: continuous, keyboard steps of 1/100 of the range; step > 0: the
//    value snaps to min + k * step (max stays reachable), an integer slider
//    is step 1 with 0 decimals.
// Values are doubles (integers up to 2^53 exactly).
#pragma once

#include <lucid/export.hpp>

#include <functional>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API Slider : public Widget {
public:
    // Range [0, 1], value 0, continuous, no value label.
    Slider(Context& ctx, ui::NodeId parent);

    double value() const { return value_; }
    double min() const { return min_; }
    double max() const { return max_; }
    double step() const { return step_; }

    // Programmatic changes do not call on_change. Each validates first and
    // changes nothing on error (invalid_argument, naming the problem).
    Status set_range(double min, double max);    // finite, min < max; the value is clamped into it
    Status set_value(double value);              // finite, within [min, max]; snapped to the step
    Status set_step(double step);                // finite, 0 <= step <= max - min; the value snaps
    Status set_length(float px);                 // the track's length, finite and >= its height
    // The value printed right of the track with `decimals` (0..9) digits.
    Status set_value_label(bool shown, int decimals = 2);

    ui::NodeId track_node() const { return track_; }
    ui::NodeId fill_node() const { return fill_; }
    ui::NodeId thumb_node() const { return thumb_; }
    ui::NodeId label_node() const { return label_; }

    // The user moved it (pointer or keys); called once per change of value.
    std::function<void(double value)> on_change;

    bool on_pointer_button(const ui::PointerButtonEvent& e) override;
    void on_pointer_move(const ui::PointerMove& e) override;
    bool on_key(const ui::KeyEvent& e) override;
    bool focusable() const override { return enabled(); }
    void apply_style() override;

private:
    double snap(double v) const;            // onto the step grid, within [min, max]
    double keyboard_step() const;
    float track_length() const;
    double value_at(float pointer_x) const; // the value under a pointer x (absolute)
    void set_from_user(double v);
    void place_value();                     // fill, thumb and label for value_
    void update_label_box();                // the label's fixed size, from the widest value

    ui::NodeId track_, rail_, fill_, thumb_, label_;
    double min_ = 0, max_ = 1, value_ = 0, step_ = 0;
    float length_ = 0;                      // 0: six control heights
    float grab_dx_ = 0;                     // pointer minus thumb centre at the press
    int decimals_ = 2;
    bool show_label_ = false;
};

}  // namespace lucid::widgets

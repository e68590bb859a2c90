// ProgressBar: a value in [0, 1] shown as an accent fill in a rounded track,
// optionally with the percentage beside it ("42 %", rounded to the nearest
// whole percent). Not focusable, no input.
#pragma once

#include <lucid/export.hpp>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API ProgressBar : public Widget {
public:
    ProgressBar(Context& ctx, ui::NodeId parent, double value = 0);  // value clamped into [0, 1], NaN: 0

    double value() const { return value_; }
    Status set_value(double value);      // finite, within [0, 1]; invalid_argument otherwise
    Status set_length(float px);         // the track's length, finite and >= its height
    void set_label(bool shown);

    ui::NodeId track_node() const { return track_; }
    ui::NodeId fill_node() const { return fill_; }
    ui::NodeId label_node() const { return label_; }

    void apply_style() override;

private:
    float track_length() const;
    void place_value();

    ui::NodeId track_, fill_, label_;
    double value_ = 0;
    float length_ = 0;  // 0: eight control heights
};

}  // namespace lucid::widgets
